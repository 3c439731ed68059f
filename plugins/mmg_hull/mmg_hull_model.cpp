// MMG hull forces and motion equations; see mmg_hull_model.hpp and README.md.
#include "mmg_hull_model.hpp"

#include <cmath>

namespace helmsman {
namespace mmg {

namespace {

// One polynomial term of a hull force, written dimensionally:
//   U^2 * c v'^a r'^b = c L^b v^a r^b U^k,  k = 2 - a - b,  U = sqrt(u^2 + v^2).
// Adds the value to *f and its gradient w.r.t. (u, v, r) to *g. Requires U > 0.
void AddTerm(double c, int a, int b, double L, double u, double v, double r, double U, double* f,
             Eigen::RowVector3d* g) {
  const int k = 2 - a - b;
  const double Lb = std::pow(L, b);
  const double va = std::pow(v, a), rb = std::pow(r, b), Uk = std::pow(U, k);
  *f += c * Lb * va * rb * Uk;
  if (g == nullptr) return;
  // dU/du = u/U, dU/dv = v/U, so d(U^k)/du = k U^(k-2) u, d(U^k)/dv = k U^(k-2) v.
  const double dUk = k * std::pow(U, k - 2);
  const double dva = a == 0 ? 0.0 : a * std::pow(v, a - 1);
  const double drb = b == 0 ? 0.0 : b * std::pow(r, b - 1);
  (*g)(0) += c * Lb * va * rb * dUk * u;
  (*g)(1) += c * Lb * rb * (dva * Uk + va * dUk * v);
  (*g)(2) += c * Lb * va * drb * Uk;
}

// Evaluates (X_H, Y_H, N_H) and optionally the Jacobian; U > 0 required.
void Evaluate(const HullParams& p, double u, double v, double r, HullForcesResult* out,
              Eigen::Matrix3d* jac) {
  const double U = std::sqrt(u * u + v * v);
  const double L = p.L;
  double X = 0.0, Y = 0.0, N = 0.0;
  Eigen::RowVector3d gX = Eigen::RowVector3d::Zero(), gY = gX, gN = gX;
  Eigen::RowVector3d* pX = jac ? &gX : nullptr;
  Eigen::RowVector3d* pY = jac ? &gY : nullptr;
  Eigen::RowVector3d* pN = jac ? &gN : nullptr;
  // X_H' = -R_0' + X_vv' v'^2 + X_vr' v' r' + X_rr' r'^2 + X_vvvv' v'^4
  AddTerm(-p.R0_p, 0, 0, L, u, v, r, U, &X, pX);
  AddTerm(p.X_vv_p, 2, 0, L, u, v, r, U, &X, pX);
  AddTerm(p.X_vr_p, 1, 1, L, u, v, r, U, &X, pX);
  AddTerm(p.X_rr_p, 0, 2, L, u, v, r, U, &X, pX);
  AddTerm(p.X_vvvv_p, 4, 0, L, u, v, r, U, &X, pX);
  // Y_H' = Y_v' v' + Y_r' r' + Y_vvv' v'^3 + Y_vvr' v'^2 r' + Y_vrr' v' r'^2 + Y_rrr' r'^3
  AddTerm(p.Y_v_p, 1, 0, L, u, v, r, U, &Y, pY);
  AddTerm(p.Y_r_p, 0, 1, L, u, v, r, U, &Y, pY);
  AddTerm(p.Y_vvv_p, 3, 0, L, u, v, r, U, &Y, pY);
  AddTerm(p.Y_vvr_p, 2, 1, L, u, v, r, U, &Y, pY);
  AddTerm(p.Y_vrr_p, 1, 2, L, u, v, r, U, &Y, pY);
  AddTerm(p.Y_rrr_p, 0, 3, L, u, v, r, U, &Y, pY);
  // N_H' = N_v' v' + N_r' r' + N_vvv' v'^3 + N_vvr' v'^2 r' + N_vrr' v' r'^2 + N_rrr' r'^3
  AddTerm(p.N_v_p, 1, 0, L, u, v, r, U, &N, pN);
  AddTerm(p.N_r_p, 0, 1, L, u, v, r, U, &N, pN);
  AddTerm(p.N_vvv_p, 3, 0, L, u, v, r, U, &N, pN);
  AddTerm(p.N_vvr_p, 2, 1, L, u, v, r, U, &N, pN);
  AddTerm(p.N_vrr_p, 1, 2, L, u, v, r, U, &N, pN);
  AddTerm(p.N_rrr_p, 0, 3, L, u, v, r, U, &N, pN);
  // Forces scale with (1/2) rho L d, moments with (1/2) rho L^2 d (the U^2 is in the terms).
  const double qF = 0.5 * p.rho * L * p.d;
  const double qN = qF * L;
  if (out) {
    out->X_H = qF * X;
    out->Y_H = qF * Y;
    out->N_H = qN * N;
  }
  if (jac) {
    jac->row(0) = qF * gX;
    jac->row(1) = qF * gY;
    jac->row(2) = qN * gN;
  }
}

}  // namespace

// m = rho nabla; m_x, m_y = m_x', m_y' (1/2) rho L^2 d; J_z = J_z' (1/2) rho L^4 d;
// I_zG = m (0.25 L)^2 unless set (digest table).
HullMasses Masses(const HullParams& p) {
  HullMasses h;
  const double s = 0.5 * p.rho * p.L * p.L * p.d;
  h.m = p.rho * p.volume;
  h.m_x = p.m_x_p * s;
  h.m_y = p.m_y_p * s;
  h.J_z = p.J_z_p * s * p.L * p.L;
  h.I_zG = p.I_zG > 0.0 ? p.I_zG : h.m * (0.25 * p.L) * (0.25 * p.L);
  return h;
}

HullForcesResult HullForces(const HullParams& p, double u, double v_m, double r) {
  HullForcesResult f;
  if (u == 0.0 && v_m == 0.0) return f;  // U == 0: zeros (header)
  Evaluate(p, u, v_m, r, &f, nullptr);
  return f;
}

Eigen::Matrix3d HullForcesJacobian(const HullParams& p, double u, double v_m, double r) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  if (u == 0.0 && v_m == 0.0) return J;
  Evaluate(p, u, v_m, r, nullptr, &J);
  return J;
}

Eigen::Matrix3d MassMatrix(const HullParams& p) {
  const HullMasses h = Masses(p);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 0) = h.m + h.m_x;
  M(1, 1) = h.m + h.m_y;
  M(1, 2) = M(2, 1) = p.x_G * h.m;
  M(2, 2) = h.I_zG + p.x_G * p.x_G * h.m + h.J_z;
  return M;
}

// M a = b with b = (X + (m + m_y) v_m r + x_G m r^2,
//                   Y - (m + m_x) u r,
//                   N - x_G m u r)   (digest "Motion equations", terms moved right).
Eigen::Vector3d Accelerations(const HullParams& p, double u, double v_m, double r, double X_total,
                              double Y_total, double N_total) {
  const HullMasses h = Masses(p);
  Eigen::Vector3d b;
  b(0) = X_total + (h.m + h.m_y) * v_m * r + p.x_G * h.m * r * r;
  b(1) = Y_total - (h.m + h.m_x) * u * r;
  b(2) = N_total - p.x_G * h.m * u * r;
  return MassMatrix(p).ldlt().solve(b);
}

}  // namespace mmg
}  // namespace helmsman
