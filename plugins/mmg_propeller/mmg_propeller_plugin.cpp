// Actuator `mmg_propeller`: the MMG standard method's propeller (Yasukawa and Yoshimura 2015;
// ../shared/data/mmg-kvlcc2.md "Propeller"): X_P = (1 - t_P) rho n^2 D^4 K_T(J_P), with the
// wake's drift correction. It reads the propeller speed command (rps), optionally through
// first-order shaft dynamics, adds X_P to the vessel's surge force, and writes the signals
// the MMG rudder needs for its inflow: <id>.n_rps, <id>.w_P, <id>.J_P, <id>.K_T.
// Parameters: the hull file's `propeller:` section (or `hull_data:`). See README.md.
#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "mmg_config.hpp"

namespace helmsman::mmg {
namespace {

class MmgPropeller : public Actuator {
 public:
  MmgPropeller(PropellerParams p, std::string id, std::string command, double tau_T, double L, double U0,
               double fu)
      : p_(p),
        id_(std::move(id)),
        command_(std::move(command)),
        tau_T_(tau_T),
        L_(L),
        U0_(U0),
        force_unit_(fu) {}
  std::vector<StateSpec> States() const override {
    if (tau_T_ > 0) return {{"n_rps", 0.0, "rps"}};
    return {};
  }
  std::vector<ChannelSpec> CommandsRead() const override { return {{command_, "rps", 0.0, true}}; }
  std::vector<ChannelSpec> SignalsWritten() const override {
    return {{id_ + ".n_rps", "rps", 0.0},
            {id_ + ".w_P", "1", 0.0},
            {id_ + ".J_P", "1", 0.0},
            {id_ + ".K_T", "1", 0.0}};
  }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command(command_);
    n_ = m.Signal(id_ + ".n_rps");
    w_ = m.Signal(id_ + ".w_P");
    j_ = m.Signal(id_ + ".J_P");
    kt_ = m.Signal(id_ + ".K_T");
  }
  double Rps(const ActuatorIO& io) const { return tau_T_ > 0 ? io.x[0] : io.cmd[cmd_]; }
  PropellerStateResult State(const ActuatorIO& io) const {
    return PropellerState(p_, io.kin.u * U0_, io.kin.v * U0_, io.kin.r * U0_ / L_, Rps(io));
  }
  // Outputs() assigns all four of its signals at every call (the thrust is added to s.X).
  bool AssignsSignals() const override { return true; }
  // io.kin holds the hull's states here (u, v, r before any speed override: none for MMG).
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    const PropellerStateResult st = State(io);
    s[n_] = Rps(io);
    s[w_] = st.w_P;
    s[j_] = st.J_P;
    s[kt_] = st.K_T;
    s.X += st.X_P / force_unit_;
  }
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    if (tau_T_ > 0) dx[0] = (io.cmd[cmd_] - io.x[0]) / tau_T_;
  }
  Columns RecordColumns() const override { return {{"thrust_N", "X_P_N"}}; }
  void Record(const ActuatorIO& io, double* out) const override {
    const PropellerStateResult st = State(io);
    out[0] = st.T;
    out[1] = st.X_P;
  }

 private:
  PropellerParams p_;
  std::string id_, command_;
  double tau_T_, L_, U0_, force_unit_;
  std::size_t cmd_ = 0, n_ = 0, w_ = 0, j_ = 0, kt_ = 0;
};

std::unique_ptr<Actuator> Make(const ConfigNode& c, const BuildContext& ctx) {
  if (!ctx.hull || !ctx.hull_data)
    c.Fail("mmg_propeller belongs to a vessel", "list it under a vessel's actuators");
  const std::string section = c.Optional<std::string>("hull_data", "propeller");
  if (!ctx.hull_data->Has(section))
    c.Fail("the hull file has no '" + section + "' section",
           "give the propeller data there (plugins/mmg_propeller/README.md)");
  const double L = ctx.hull->length_m(), U0 = ctx.hull->speed_m_s();
  const double rho = ctx.hull_data->Child("hull").Number("rho", 1025.0, 1.0, 1e4);
  const PropellerParams p = ReadPropeller(ctx.hull_data->Child(section), L, rho);
  const double tau_s = c.Number("shaft_time_constant_s", 0.0, 0.0, 1e6);
  const double tau_T = tau_s / ctx.time_scale_s;
  if (tau_s > 0 && ctx.dt_T > 2 * tau_T)  // explicit integrators: stable for h < 2 tau
    c.Child("shaft_time_constant_s")
        .Fail("less than half the integration step", "use a smaller dt or a longer time constant");
  return std::make_unique<MmgPropeller>(p, c.Optional<std::string>("id", "mmg_propeller"),
                                        c.Optional<std::string>("command", "propeller_rps"), tau_T, L, U0,
                                        ctx.hull->force_unit_N());
}

void Register(Registry& r) {
  r.Add<Actuator>("mmg_propeller", &Make,
                  "MMG propeller: K_T(J) thrust, t_P, wake with drift correction; rps command (Yasukawa & "
                  "Yoshimura 2015)");
}

}  // namespace
}  // namespace helmsman::mmg

HELMSMAN_PLUGIN("mmg_propeller", "1.0.0", helmsman::mmg::Register)
