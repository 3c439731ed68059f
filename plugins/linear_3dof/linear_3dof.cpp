#include "linear_3dof.hpp"

#include <cmath>

#include "helmsman/plugin.hpp"

namespace helmsman::linear3dof {

Coefficients ReadCoefficients(const ConfigNode& c) {
  Coefficients k{};
  k.Xudot_minus_m = c.Number("Xudot_minus_m");
  k.Xu = c.Number("Xu");
  k.Xdelta = c.Number("Xdelta");
  k.Yv = c.Number("Yv");
  k.Yvdot_minus_m = c.Number("Yvdot_minus_m");
  k.Yr_minus_mu = c.Number("Yr_minus_mu");
  k.Yrdot = c.Number("Yrdot");
  k.Ydelta = c.Number("Ydelta");
  k.Nv = c.Number("Nv");
  k.Nvdot = c.Number("Nvdot");
  k.Nr = c.Number("Nr");
  k.Nrdot_minus_Iz = c.Number("Nrdot_minus_Iz");
  k.Ndelta = c.Number("Ndelta");
  k.u0 = c.Number("u0");
  if (k.Xudot_minus_m >= 0)
    c.Child("Xudot_minus_m").Fail("must be negative (added mass plus mass)", "SNAME sign: X_udot - m < 0");
  return k;
}

CodeForm::CodeForm(const Coefficients& c)
    : A11(-c.Yvdot_minus_m),
      B11(-c.Yv),
      A21(-c.Yrdot),
      B21(-c.Yr_minus_mu),
      A12(-c.Nvdot),
      B12(-c.Nv),
      A22(-c.Nrdot_minus_Iz),
      B22(-c.Nr),
      A33(-c.Xudot_minus_m),
      B33(-c.Xu),
      KA1(c.Ydelta),
      KB1(c.Ndelta),
      KC1(c.Xdelta),
      NC(-c.Xu * c.u0),
      D(A11 * A22 - A12 * A21) {}

Linear3Dof::Linear3Dof(const HullContext& ctx) : k_(ReadCoefficients(ctx.data->Child("coefficients"))) {
  geometry_ = ctx.geometry;
  length_ft_ = ctx.length_ft;
  speed_kt_ = ctx.speed_kt;
  time_scale_s_ = ctx.time_scale_s;
  if (!(std::fabs(k_.D) > 0))
    ctx.data->Child("coefficients")
        .Fail("the sway-yaw mass matrix is singular (A11*A22 - A12*A21 = 0)",
              "check Yvdot_minus_m, Yrdot, Nvdot, Nrdot_minus_Iz");
}

std::vector<StateSpec> Linear3Dof::States() const {
  return {{"x_L", 0, "L"}, {"y_L", 0, "L"}, {"psi_rad", 0, "rad"},
          {"u", 1, "u1"},  {"v", 0, "u1"},  {"r", 0, "rad/T"}};
}

// State-space form of the thesis code (digest 2.3):
//   IF1 = KA1*d + Yext,  IF2 = KB1*d + Next,  IF3 = KC1*d + NC + Xext
//   I1 = -B11 v - B21 r + IF1;  I2 = -B12 v - B22 r + IF2;  I3 = -B33 u + IF3
//   v' = (I1 A22 - I2 A21)/D;   r' = (I2 A11 - I1 A12)/D;  u' = I3/A33
//   x' = u cos psi - v sin psi;  y' = u sin psi + v cos psi;  psi' = r
void Linear3Dof::Derivatives(double, const double* x, const VesselSignals& s, double* dx) const {
  // sin and cos first: nothing else is live across the call then (every xmm register is
  // caller-saved), so nothing is spilled around it.
  const double c = std::cos(x[2]), sn = std::sin(x[2]);
  const double u_state = x[3], v = x[4], r = x[5];
  const double u = sig_.Effective(x, s);
  const double d = s[sig_.rudder];
  const double IF1 = k_.KA1 * (d + s[sig_.eq_Y]) + s.Y;
  const double IF2 = k_.KB1 * (d + s[sig_.eq_N]) + s.N;
  const double IF3 = k_.KC1 * (d + s[sig_.eq_X]) + k_.NC + s.X;
  const double I1 = -k_.B11 * v - k_.B21 * r + IF1;
  const double I2 = -k_.B12 * v - k_.B22 * r + IF2;
  const double I3 = -k_.B33 * u_state + IF3;
  dx[0] = u * c - v * sn;
  dx[1] = u * sn + v * c;
  dx[2] = r;
  // When a propulsion plant sets the speed, the hull's surge equation is not used (the
  // thesis's CDDOT2 "computed but unused", digest 2.3); its state is frozen.
  dx[3] = sig_.SpeedSet(s) ? 0.0 : I3 / k_.A33;
  dx[4] = (I1 * k_.A22 - I2 * k_.A21) / k_.D;
  dx[5] = (I2 * k_.A11 - I1 * k_.A12) / k_.D;
}

namespace {
void Register(Registry& r) {
  r.AddHull(
      "linear_3dof", [](const HullContext& c) { return std::make_unique<Linear3Dof>(c); },
      "linearised 3-DOF hull (Uhrin 1976 ch. II.A), SNAME prime coefficients from the hull YAML");
}
}  // namespace

}  // namespace helmsman::linear3dof

HELMSMAN_PLUGIN("linear_3dof", "1.0.0", helmsman::linear3dof::Register)
