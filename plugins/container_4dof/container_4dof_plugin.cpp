// Hull `container_4dof` and Actuator `container_4dof_shaft`: the Son and Nomoto (1982)
// container ship in its nonlinear 4-DOF form (surge, sway, roll, yaw), as coded in MSS
// container.m (numerical core: container_4dof_model.*, line by line). Helmsman states:
//   x_L, y_L, psi_rad, u, v, r (as every hull), then p (roll rate, rad per T) and phi_rad;
//   u = u_SI / U0, v = v_SI / U0, r = r_SI L / U0, p = p_SI L / U0, T = t U0 / L.
// The rudder angle and the shaft speed are signals (a steering_machine with the published
// stops and rate, and the container_4dof_shaft below); container.m's own rudder and shaft
// states are not used. Rudder sign: the signal follows Helmsman (positive turns to port);
// container.m's delta is its negative. See README.md beside this file.
#include <cmath>
#include <stdexcept>
#include <string>

#include "container_4dof_model.hpp"
#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"

namespace helmsman::container4dof {
namespace {

struct Field {
  const char* section;
  const char* key;
  double Params::*member;
};

// Every coefficient of the hull file, by section (hulls/container_4dof/container_4dof.yaml).
const Field kFields[] = {
    {"dimensions", "L", &Params::L},
    {"dimensions", "B", &Params::B},
    {"dimensions", "dF", &Params::dF},
    {"dimensions", "dA", &Params::dA},
    {"dimensions", "d", &Params::d},
    {"dimensions", "nabla", &Params::nabla},
    {"dimensions", "KM", &Params::KM},
    {"dimensions", "KB", &Params::KB},
    {"dimensions", "GM", &Params::GM_m},
    {"dimensions", "g", &Params::g},
    {"dimensions", "rho", &Params::rho},
    {"mass", "m", &Params::m},
    {"mass", "mx", &Params::mx},
    {"mass", "my", &Params::my},
    {"mass", "Ix", &Params::Ix},
    {"mass", "Jx", &Params::Jx},
    {"mass", "Iz", &Params::Iz},
    {"mass", "Jz", &Params::Jz},
    {"mass", "alphay", &Params::alphay},
    {"mass", "lx", &Params::lx},
    {"mass", "ly", &Params::ly},
    {"mass", "xG", &Params::xG},
    {"surge", "Xuu", &Params::Xuu},
    {"surge", "Xvr", &Params::Xvr},
    {"surge", "Xrr", &Params::Xrr},
    {"surge", "Xphiphi", &Params::Xphiphi},
    {"surge", "Xvv", &Params::Xvv},
    {"sway", "Yv", &Params::Yv},
    {"sway", "Yr", &Params::Yr},
    {"sway", "Yp", &Params::Yp},
    {"sway", "Yphi", &Params::Yphi},
    {"sway", "Yvvv", &Params::Yvvv},
    {"sway", "Yrrr", &Params::Yrrr},
    {"sway", "Yvvr", &Params::Yvvr},
    {"sway", "Yvrr", &Params::Yvrr},
    {"sway", "Yvvphi", &Params::Yvvphi},
    {"sway", "Yvphiphi", &Params::Yvphiphi},
    {"sway", "Yrrphi", &Params::Yrrphi},
    {"sway", "Yrphiphi", &Params::Yrphiphi},
    {"roll", "Kv", &Params::Kv},
    {"roll", "Kr", &Params::Kr},
    {"roll", "Kp", &Params::Kp},
    {"roll", "Kphi", &Params::Kphi},
    {"roll", "Kvvv", &Params::Kvvv},
    {"roll", "Krrr", &Params::Krrr},
    {"roll", "Kvvr", &Params::Kvvr},
    {"roll", "Kvrr", &Params::Kvrr},
    {"roll", "Kvvphi", &Params::Kvvphi},
    {"roll", "Kvphiphi", &Params::Kvphiphi},
    {"roll", "Krrphi", &Params::Krrphi},
    {"roll", "Krphiphi", &Params::Krphiphi},
    {"yaw", "Nv", &Params::Nv},
    {"yaw", "Nr", &Params::Nr},
    {"yaw", "Np", &Params::Np},
    {"yaw", "Nphi", &Params::Nphi},
    {"yaw", "Nvvv", &Params::Nvvv},
    {"yaw", "Nrrr", &Params::Nrrr},
    {"yaw", "Nvvr", &Params::Nvvr},
    {"yaw", "Nvrr", &Params::Nvrr},
    {"yaw", "Nvvphi", &Params::Nvvphi},
    {"yaw", "Nvphiphi", &Params::Nvphiphi},
    {"yaw", "Nrrphi", &Params::Nrrphi},
    {"yaw", "Nrphiphi", &Params::Nrphiphi},
    {"propeller", "D", &Params::D},
    {"propeller", "t", &Params::t},
    {"propeller", "wp", &Params::wp},
    {"propeller", "tau", &Params::tau},
    {"propeller", "xp", &Params::xp},
    {"propeller", "cpv", &Params::cpv},
    {"propeller", "cpr", &Params::cpr},
    {"propeller", "KT0", &Params::KT0},
    {"propeller", "KT1", &Params::KT1},
    {"rudder", "AR", &Params::AR},
    {"rudder", "Delta", &Params::Delta},
    {"rudder", "CN_num", &Params::CN_num},
    {"rudder", "CN_den", &Params::CN_den},
    {"rudder", "kk", &Params::kk},
    {"rudder", "epsilon", &Params::epsilon},
    {"rudder", "ga", &Params::ga},
    {"rudder", "cRr", &Params::cRr},
    {"rudder", "cRrrr", &Params::cRrrr},
    {"rudder", "cRrrv", &Params::cRrrv},
    {"rudder", "cRX", &Params::cRX},
    {"rudder", "aH", &Params::aH},
    {"rudder", "xR", &Params::xR},
    {"rudder", "xH", &Params::xH},
    {"rudder", "zR", &Params::zR},
    {"shaft", "max_rpm", &Params::n_max},
    {"shaft", "Tm_coeff", &Params::Tm_coeff},
    {"shaft", "Tm_n_switch", &Params::Tm_n_switch},
    {"shaft", "Tm_low", &Params::Tm_low},
    {"steering", "stops_deg", &Params::delta_max},
    {"steering", "rate_deg_s", &Params::Ddelta_max},
};

Params ReadParams(const ConfigNode& d) {
  Params p;
  for (const Field& f : kFields) p.*(f.member) = d.Child(f.section).Number(f.key);
  d.Child("steering").Number("time_constant_s", 1.0, 1e-9, 1e6);  // read by steering_machine
  ConfigNode c = d.OptionalChild("conventions");                  // documentation, as the file states it
  for (const auto& k : c.Keys()) {
    ConfigNode v = c.Child(k);
    if (v.IsSequence())
      for (const auto& it : v.Items()) it.As<std::string>();
    else
      v.As<std::string>();
  }
  return p;
}

constexpr const char* kRudder = "rudder_rad";  // Helmsman sign
constexpr const char* kShaft = "shaft_rpm";

class Container4Dof : public Hull {
 public:
  explicit Container4Dof(const HullContext& ctx) : p_(ReadParams(*ctx.data)) {
    geometry_ = ctx.geometry;
    length_ft_ = ctx.length_ft;
    speed_kt_ = ctx.speed_kt;
    time_scale_s_ = ctx.time_scale_s;
    L_ = length_m();
    U0_ = speed_m_s();
    if (std::fabs(p_.L - L_) > 1e-9 * L_)
      ctx.data->Child("dimensions")
          .Child("L")
          .Fail("L differs from the normalisation length", "make them equal");
    force_unit_N_ = moment_unit_Nm_ = 1;  // no external forces are taken (the model is closed)
  }
  std::vector<StateSpec> States() const override {
    return {{"x_L", 0, "L"}, {"y_L", 0, "L"},   {"psi_rad", 0, "rad"}, {"u", 1, "u1"},
            {"v", 0, "u1"},  {"r", 0, "rad/T"}, {"p", 0, "rad/T"},     {"phi_rad", 0, "rad"}};
  }
  std::vector<ChannelSpec> SignalsRead() const override {
    return {{kRudder, "rad", 0.0, true}, {kShaft, "rpm", 0.0, true}};
  }
  void Connect(const ChannelMap& m) override {
    rudder_ = m.Signal(kRudder);
    shaft_ = m.Signal(kShaft);
  }
  State ToMss(const double* x, const VesselSignals& s) const {
    State st;
    st.u = x[3] * U0_;
    st.v = x[4] * U0_;
    st.r = x[5] * U0_ / L_;
    st.x = x[0] * L_;
    st.y = x[1] * L_;
    st.psi = x[2];
    st.p = x[6] * U0_ / L_;
    st.phi = x[7];
    st.delta = -s[rudder_];
    st.n = s[shaft_];
    return st;
  }
  void Derivatives(double T, const double* x, const VesselSignals& s, double* dx) const override {
    const State st = ToMss(x, s);
    Vector10 xd;
    try {
      xd = container4dof::Derivatives(p_, st, Input{st.delta, st.n});
    } catch (const std::domain_error& e) {
      throw NumericalError("container_4dof at T = " + FormatNumber(T) + ": " + e.what() +
                           " (container.m needs a positive speed and shaft speed)");
    }
    const double k = L_ / (U0_ * U0_);
    dx[0] = xd(3) / U0_;  // x' = dx/dt / L * (L / U0)
    dx[1] = xd(4) / U0_;
    dx[2] = xd(5) * L_ / U0_;
    dx[3] = xd(0) * k;
    dx[4] = xd(1) * k;
    dx[5] = xd(2) * k * L_;
    dx[6] = xd(6) * k * L_;
    dx[7] = xd(7) * L_ / U0_;
  }
  Columns RecordColumns() const override {
    return {{"rudder_deg", "roll_deg", "roll_rate_deg_s", "shaft_rpm"}};
  }
  void Record(const double* x, const VesselSignals& s, double* out) const override {
    out[0] = s[rudder_] * kRadToDeg;
    out[1] = x[7] * kRadToDeg;
    out[2] = x[6] * U0_ / L_ * kRadToDeg;
    out[3] = s[shaft_];
  }

 private:
  Params p_;
  double L_ = 1, U0_ = 1;
  std::size_t rudder_ = 0, shaft_ = 0;
};

// The shaft of container.m: n_c limited to +-n_max, dn/dt = (n_c - n) 60 / Tm (rpm/s) with
// Tm = Tm_coeff / n (n in rev/s) above Tm_n_switch, else Tm_low.
class Shaft : public Actuator {
 public:
  Shaft(Params p, double initial_rpm, double time_scale_s, std::string command)
      : p_(p), initial_(initial_rpm), time_scale_s_(time_scale_s), command_(std::move(command)) {}
  std::vector<StateSpec> States() const override { return {{"n_rpm", initial_, "rpm"}}; }
  std::vector<ChannelSpec> CommandsRead() const override { return {{command_, "rpm", 0.0, true}}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return {{kShaft, "rpm", 0.0}}; }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command(command_);
    sig_ = m.Signal(kShaft);
  }
  bool ReadsKinematics() const override { return false; }
  bool AssignsSignals() const override { return true; }  // s[sig_] = ... at every call
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override { s[sig_] = io.x[0]; }
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    double n_c = io.cmd[cmd_] / 60.0;  // rev/s
    if (std::fabs(n_c) >= p_.n_max / 60.0) n_c = (n_c > 0 ? 1.0 : -1.0) * p_.n_max / 60.0;
    const double n = io.x[0] / 60.0;
    const double Tm = n > p_.Tm_n_switch ? p_.Tm_coeff / n : p_.Tm_low;
    dx[0] = (n_c - n) * 60.0 / Tm * time_scale_s_;  // rpm per unit T
  }

 private:
  Params p_;
  double initial_, time_scale_s_;
  std::string command_;
  std::size_t cmd_ = 0, sig_ = 0;
};

std::unique_ptr<Actuator> MakeShaft(const ConfigNode& c, const BuildContext& ctx) {
  if (!ctx.hull_data)
    c.Fail("container_4dof_shaft belongs to a vessel", "list it under a vessel's actuators");
  const Params p = ReadParams(*ctx.hull_data);
  return std::make_unique<Shaft>(p, c.Number("initial_rpm", 70.0, 0.0, 1e4), ctx.time_scale_s,
                                 c.Optional<std::string>("command", "shaft_rpm"));
}

void Register(Registry& r) {
  r.AddHull(
      "container_4dof", [](const HullContext& c) { return std::make_unique<Container4Dof>(c); },
      "Son & Nomoto (1982) container ship, nonlinear 4-DOF surge-sway-roll-yaw (MSS container.m)");
  r.Add<Actuator>("container_4dof_shaft", &MakeShaft,
                  "container.m shaft: n_c limited, dn/dt = (n_c - n)/Tm(n)");
}

}  // namespace
}  // namespace helmsman::container4dof

HELMSMAN_PLUGIN("container_4dof", "1.0.0", helmsman::container4dof::Register)
