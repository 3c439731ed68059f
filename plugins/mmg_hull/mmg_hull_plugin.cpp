// Hull `mmg_3dof`: the MMG standard method's hull (Yasukawa and Yoshimura 2015), surge, sway
// and yaw about midship, in SI inside and in Helmsman's nondimensional states outside:
//   u = u_SI / U0, v = v_m / U0, r = r_SI L / U0, T = t U0 / L   (U0 = the hull's speed_m_s)
//   du/dT = (du_SI/dt) L / U0^2,  dv/dT = (dv_m/dt) L / U0^2,  dr/dT = (dr_SI/dt) L^2 / U0^2.
// External forces (VesselSignals X, Y, N: the propeller, rudders, thrusters...) are in newtons
// and newton metres (force_unit_N = moment_unit_Nm = 1). See README.md beside this file.
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"
#include "mmg_config.hpp"
#include "mmg_hull_model.hpp"

namespace helmsman::mmg {
namespace {

HullParams ReadHull(const ConfigNode& h) {
  HullParams p;
  p.L = h.Number("L", 1e-6, 1e5);
  p.B = h.Number("B", 1e-6, 1e5);
  p.d = h.Number("d", 1e-6, 1e5);
  p.volume = h.Number("volume", 1e-9, 1e12);
  h.Number("C_b", 0.0, 0.0, 1.0);  // documentation only
  p.x_G = h.Number("x_G", -1e5, 1e5);
  p.rho = h.Number("rho", 1025.0, 1.0, 1e4);
  p.m_x_p = h.Number("m_x_p", 0.0, 10.0);
  p.m_y_p = h.Number("m_y_p", 0.0, 10.0);
  p.J_z_p = h.Number("J_z_p", 0.0, 10.0);
  p.I_zG = h.Number("I_zG", -1.0, -1.0, 1e20);  // default: m (0.25 L)^2
  p.R0_p = h.Number("R0_p", -1.0, 1.0);
  double* xs[] = {&p.X_vv_p,  &p.X_vr_p,  &p.X_rr_p,  &p.X_vvvv_p, &p.Y_v_p, &p.Y_r_p,
                  &p.Y_vvv_p, &p.Y_vvr_p, &p.Y_vrr_p, &p.Y_rrr_p,  &p.N_v_p, &p.N_r_p,
                  &p.N_vvv_p, &p.N_vvr_p, &p.N_vrr_p, &p.N_rrr_p};
  const char* names[] = {"X_vv_p",  "X_vr_p",  "X_rr_p",  "X_vvvv_p", "Y_v_p", "Y_r_p",
                         "Y_vvv_p", "Y_vvr_p", "Y_vrr_p", "Y_rrr_p",  "N_v_p", "N_r_p",
                         "N_vvv_p", "N_vvr_p", "N_vrr_p", "N_rrr_p"};
  for (int i = 0; i < 16; ++i) *xs[i] = h.Number(names[i], -100.0, 100.0);
  return p;
}

class Mmg3Dof : public Hull {
 public:
  explicit Mmg3Dof(const HullContext& ctx) : p_(ReadHull(ctx.data->Child("hull"))) {
    geometry_ = ctx.geometry;
    length_ft_ = ctx.length_ft;
    speed_kt_ = ctx.speed_kt;
    time_scale_s_ = ctx.time_scale_s;
    L_ = length_m();
    U0_ = speed_m_s();
    if (std::fabs(p_.L - L_) > 1e-9 * L_)
      ctx.data->Child("hull").Child("L").Fail("L = " + FormatNumber(p_.L, 10) +
                                                  " m differs from the normalisation length " +
                                                  FormatNumber(L_, 10) + " m",
                                              "make them equal");
    ctx.data->Optional<double>("scale", 1.0);  // documentation: model scale
    // The component sections, validated now (plugins mmg_propeller, mmg_rudder, steering_machine).
    const ConfigNode& d = *ctx.data;
    if (d.Has("propeller")) {
      const PropellerParams pp = ReadPropeller(d.Child("propeller"), p_.L, p_.rho);
      if (d.Has("rudder")) ReadRudder(d.Child("rudder"), p_.L, p_.rho, pp.D_P);
    } else if (d.Has("rudder")) {
      d.Child("rudder").Fail("the MMG rudder needs the propeller's data (its inflow)",
                             "add a 'propeller:' section");
    }
    if (d.Has("steering")) ReadSteering(d.Child("steering"));
  }
  std::vector<StateSpec> States() const override {
    return {{"x_L", 0, "L"}, {"y_L", 0, "L"}, {"psi_rad", 0, "rad"},
            {"u", 1, "u1"},  {"v", 0, "u1"},  {"r", 0, "rad/T"}};
  }
  void Derivatives(double, const double* x, const VesselSignals& s, double* dx) const override {
    const double psi = x[2], u = x[3] * U0_, v = x[4] * U0_, r = x[5] * U0_ / L_;
    const HullForcesResult h = HullForces(p_, u, v, r);
    const Eigen::Vector3d a = Accelerations(p_, u, v, r, h.X_H + s.X, h.Y_H + s.Y, h.N_H + s.N);
    dx[0] = x[3] * std::cos(psi) - x[4] * std::sin(psi);
    dx[1] = x[3] * std::sin(psi) + x[4] * std::cos(psi);
    dx[2] = x[5];
    const double k = L_ / (U0_ * U0_);
    dx[3] = a(0) * k;
    dx[4] = a(1) * k;
    dx[5] = a(2) * k * L_;
  }
  Columns RecordColumns() const override { return {{"U_m_s", "drift_deg", "X_H_N", "Y_H_N", "N_H_Nm"}}; }
  void Record(const double* x, const VesselSignals&, double* out) const override {
    const double u = x[3] * U0_, v = x[4] * U0_, r = x[5] * U0_ / L_;
    const HullForcesResult h = HullForces(p_, u, v, r);
    out[0] = std::hypot(u, v);
    out[1] = std::atan2(-v, u) * kRadToDeg;  // beta, the MMG drift angle
    out[2] = h.X_H;
    out[3] = h.Y_H;
    out[4] = h.N_H;
  }
  const HullParams& params() const { return p_; }

 private:
  HullParams p_;
  double L_ = 1, U0_ = 1;
};

void Register(Registry& r) {
  r.AddHull(
      "mmg_3dof", [](const HullContext& c) { return std::make_unique<Mmg3Dof>(c); },
      "MMG standard method hull (Yasukawa & Yoshimura 2015): surge-sway-yaw about midship, SI forces");
}

}  // namespace
}  // namespace helmsman::mmg

HELMSMAN_PLUGIN("mmg_hull", "1.0.0", helmsman::mmg::Register)
