// Son and Nomoto (1982) 4-DOF container ship: a line-by-line C++ transcription of MSS
// CRAFT/SHIP/models/container.m (cybergalactic/MSS @ 23c307eb). Comments "% ..." quote the
// .m section headings; local variable names are the .m names.
#include "container_4dof_model.hpp"

#include <cmath>
#include <stdexcept>

namespace helmsman::container4dof {
namespace {
const double kPi = 3.14159265358979323846;
double sign(double a) { return (a > 0) - (a < 0); }  // MATLAB sign()
}  // namespace

Vector10 ToVector(const State& s) {
  Vector10 x;
  x << s.u, s.v, s.r, s.x, s.y, s.psi, s.p, s.phi, s.delta, s.n;
  return x;
}

State FromVector(const Vector10& x) {
  State s;
  s.u = x(0);
  s.v = x(1);
  s.r = x(2);
  s.x = x(3);
  s.y = x(4);
  s.psi = x(5);
  s.p = x(6);
  s.phi = x(7);
  s.delta = x(8);
  s.n = x(9);
  return s;
}

Terms ComputeTerms(const Params& P, const State& s, const Input& in) {
  Terms o;
  const double pi = kPi;

  // % Normalization variables
  const double L = P.L;
  const double U = std::sqrt(s.u * s.u + s.v * s.v);  // U = sqrt(x(1)^2 + x(2)^2)

  // % Check service speed
  if (!(U > 0)) throw std::domain_error("The ship must have speed greater than zero");
  if (!(s.n > 0)) throw std::domain_error("The propeller RPM must be greater than zero");

  const double delta_max = P.delta_max;    // (deg)
  const double Ddelta_max = P.Ddelta_max;  // (deg/s)
  const double n_max = P.n_max;            // (rpm)

  // % Nondimensional states and inputs
  double delta_c = in.delta_c;
  double n_c = in.n_c / 60 * L / U;
  const double u = s.u / U, v = s.v / U;
  const double p = s.p * L / U, r = s.r * L / U;
  const double phi = s.phi;  // psi = x(6) is used directly below
  const double delta = s.delta;
  double n = s.n / 60 * L / U;

  // % Parameters, hydrodynamic derivatives and main dimensions
  const double GM = P.GM_m / L;  // GM = 0.3/L
  const double rho = P.rho, g = P.g;
  const double W = rho * g * P.nabla / (rho * L * L * U * U / 2);

  // % Masses and moments of inertia
  const double m11 = (P.m + P.mx);
  const double m22 = (P.m + P.my);
  const double m32 = -P.my * P.ly;
  const double m42 = P.my * P.alphay;
  const double m33 = (P.Ix + P.Jx);
  const double m44 = (P.Iz + P.Jz);

  // % Rudder saturation and dynamics
  if (std::abs(delta_c) >= delta_max * pi / 180) delta_c = sign(delta_c) * delta_max * pi / 180;

  double delta_dot = delta_c - delta;
  if (std::abs(delta_dot) >= Ddelta_max * pi / 180) delta_dot = sign(delta_dot) * Ddelta_max * pi / 180;

  // % Shaft velocity saturation and dynamics  (from here on n and n_c are in rev/s)
  n_c = n_c * U / L;
  n = n * U / L;
  if (std::abs(n_c) >= n_max / 60) n_c = sign(n_c) * n_max / 60;

  double Tm;
  if (n > P.Tm_n_switch)
    Tm = P.Tm_coeff / n;
  else
    Tm = P.Tm_low;

  const double n_dot = 1 / Tm * (n_c - n) * 60;  // rpm/s

  // % Calculation of state derivatives
  const double vR = P.ga * v + P.cRr * r + P.cRrrr * r * r * r + P.cRrrv * r * r * v;
  const double uP = u * ((1 - P.wp) + P.tau * ((v + P.xp * r) * (v + P.xp * r) + P.cpv * v + P.cpr * r));
  const double J = uP * U / (n * P.D);
  const double KT = P.KT0 + P.KT1 * J;  // 0.527 - 0.455*J
  const double uR = uP * P.epsilon * std::sqrt(1 + 8 * P.kk * KT / (pi * J * J));
  const double alphaR = delta + std::atan(vR / uR);
  const double FN = -((P.CN_num * P.Delta) / (P.Delta + P.CN_den)) * (P.AR / (L * L)) * (uR * uR + vR * vR) *
                    std::sin(alphaR);
  const double D4 = P.D * P.D * P.D * P.D;
  const double T = 2 * rho * D4 / (U * U * L * L * rho) * KT * n * std::abs(n);

  // % Forces and moments
  const double cd = std::cos(delta), sd = std::sin(delta);
  const double X = P.Xuu * u * u + (1 - P.t) * T + P.Xvr * v * r + P.Xvv * v * v + P.Xrr * r * r +
                   P.Xphiphi * phi * phi + P.cRX * FN * sd + (P.m + P.my) * v * r;

  const double Y = P.Yv * v + P.Yr * r + P.Yp * p + P.Yphi * phi + P.Yvvv * v * v * v + P.Yrrr * r * r * r +
                   P.Yvvr * v * v * r + P.Yvrr * v * r * r + P.Yvvphi * v * v * phi +
                   P.Yvphiphi * v * phi * phi + P.Yrrphi * r * r * phi + P.Yrphiphi * r * phi * phi +
                   (1 + P.aH) * FN * cd - (P.m + P.mx) * u * r;

  const double K = P.Kv * v + P.Kr * r + P.Kp * p + P.Kphi * phi + P.Kvvv * v * v * v + P.Krrr * r * r * r +
                   P.Kvvr * v * v * r + P.Kvrr * v * r * r + P.Kvvphi * v * v * phi +
                   P.Kvphiphi * v * phi * phi + P.Krrphi * r * r * phi + P.Krphiphi * r * phi * phi -
                   (1 + P.aH) * P.zR * FN * cd + P.mx * P.lx * u * r - W * GM * phi;

  const double N = P.Nv * v + P.Nr * r + P.Np * p + P.Nphi * phi + P.Nvvv * v * v * v + P.Nrrr * r * r * r +
                   P.Nvvr * v * v * r + P.Nvrr * v * r * r + P.Nvvphi * v * v * phi +
                   P.Nvphiphi * v * phi * phi + P.Nrrphi * r * r * phi + P.Nrphiphi * r * phi * phi +
                   (P.xR + P.aH * P.xH) * FN * cd;

  const double detM = m22 * m33 * m44 - m32 * m32 * m44 - m42 * m42 * m33;

  o.U = U;
  o.u = u;
  o.v = v;
  o.r = r;
  o.p = p;
  o.n_rps = n;
  o.n_c_rps = n_c;
  o.delta_c = delta_c;
  o.delta_dot = delta_dot;
  o.Tm = Tm;
  o.n_dot = n_dot;
  o.W = W;
  o.vR = vR;
  o.uP = uP;
  o.J = J;
  o.KT = KT;
  o.uR = uR;
  o.alphaR = alphaR;
  o.FN = FN;
  o.T = T;
  o.X = X;
  o.Y = Y;
  o.K = K;
  o.N = N;
  o.m11 = m11;
  o.m22 = m22;
  o.m32 = m32;
  o.m42 = m42;
  o.m33 = m33;
  o.m44 = m44;
  o.detM = detM;
  return o;
}

Vector10 Derivatives(const Params& P, const State& s, const Input& in) {
  const Terms o = ComputeTerms(P, s, in);
  const double L = P.L, U = o.U;
  const double u = o.u, v = o.v, r = o.r, p = o.p, phi = s.phi, psi = s.psi;
  const double X = o.X, Y = o.Y, K = o.K, N = o.N;
  const double m11 = o.m11, m22 = o.m22, m32 = o.m32, m42 = o.m42, m33 = o.m33, m44 = o.m44;
  const double detM = o.detM;

  // % Dimensional state derivatives  xdot = [ u v r x y psi p phi delta n ]'
  // The sway-roll-yaw rows are the closed-form solution of
  // [m22 m32 m42; m32 m33 0; m42 0 m44] [v' p' r']_dot = [Y K N].
  Vector10 xdot;
  xdot << X * (U * U / L) / m11, -((-m33 * m44 * Y + m32 * m44 * K + m42 * m33 * N) / detM) * (U * U / L),
      ((-m42 * m33 * Y + m32 * m42 * K + N * m22 * m33 - N * m32 * m32) / detM) * (U * U / (L * L)),
      (std::cos(psi) * u - std::sin(psi) * std::cos(phi) * v) * U,
      (std::sin(psi) * u + std::cos(psi) * std::cos(phi) * v) * U, std::cos(phi) * r * (U / L),
      ((-m32 * m44 * Y + K * m22 * m44 - K * m42 * m42 + m32 * m42 * N) / detM) * (U * U / (L * L)),
      p * (U / L), o.delta_dot, o.n_dot;
  return xdot;
}

double SteadySurgeSpeed(const Params& P, double n_rpm, double u_lo, double u_hi) {
  auto udot = [&](double u) {
    State s;
    s.u = u;
    s.n = n_rpm;
    Input in;
    in.n_c = n_rpm;
    return Derivatives(P, s, in)(0);
  };
  if (!(udot(u_lo) > 0 && udot(u_hi) < 0))
    throw std::domain_error("SteadySurgeSpeed: udot does not change sign on [u_lo, u_hi]");
  for (int i = 0; i < 200 && u_hi - u_lo > 1e-13; ++i) {
    const double mid = 0.5 * (u_lo + u_hi);
    (udot(mid) > 0 ? u_lo : u_hi) = mid;
  }
  return 0.5 * (u_lo + u_hi);
}

}  // namespace helmsman::container4dof
