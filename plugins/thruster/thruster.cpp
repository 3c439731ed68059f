// Actuator `tunnel_thruster`: a transverse (bow or stern) thruster. The command is the thrust
// demand in percent of the maximum, positive pushing the bow to starboard (positive Y); the
// thrust follows it with a first-order lag and adds
//   Y = T_max * c / 100,   N = x_T * Y,   c = the lagged demand, limited to +-100 %
// to the vessel's forces, in the hull's force units (Hull::force_unit_N). The thrust's loss
// with forward speed is not modelled. See README.md beside this file.
#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"

namespace helmsman::thruster {
namespace {

class TunnelThruster : public Actuator {
 public:
  TunnelThruster(double tmax_N, double x_m, double tau_T, std::string command, double fu, double mu)
      : tmax_(tmax_N), x_(x_m), tau_T_(tau_T), command_(std::move(command)), fu_(fu), mu_(mu) {}
  std::vector<StateSpec> States() const override { return {{"thrust_percent", 0.0, "%"}}; }
  std::vector<ChannelSpec> CommandsRead() const override { return {{command_, "%", 0.0}}; }
  void Connect(const ChannelMap& m) override { cmd_ = m.Command(command_); }
  bool ReadsKinematics() const override { return false; }
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    const double Y = tmax_ * io.x[0] / 100.0;
    s.Y += Y / fu_;
    s.N += x_ * Y / mu_;
  }
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    dx[0] = (Limit(-100.0, 100.0, io.cmd[cmd_]) - io.x[0]) / tau_T_;
  }
  Columns RecordColumns() const override { return {{"Y_N"}}; }
  void Record(const ActuatorIO& io, double* out) const override { out[0] = tmax_ * io.x[0] / 100.0; }

 private:
  double tmax_, x_, tau_T_;
  std::string command_;
  double fu_, mu_;
  std::size_t cmd_ = 0;
};

std::unique_ptr<Actuator> Make(const ConfigNode& p, const BuildContext& ctx) {
  if (!ctx.hull) p.Fail("tunnel_thruster belongs to a vessel", "list it under a vessel's actuators");
  const double L = ctx.hull->length_m();
  const double tmax = p.Number("max_thrust_N", 1e-9, 1e9);
  // position: x_m (metres forward of the hull origin) or x_L (ship lengths)
  if (p.Has("x_m") && p.Has("x_L")) p.Child("x_L").Fail("give x_m or x_L", "not both");
  const double x = p.Has("x_m") ? p.Number("x_m", -1e4, 1e4) : p.Number("x_L", 0.45, -1.0, 1.0) * L;
  const double tau_s = p.Number("time_constant_s", 1.0, 1e-6, 1e6);
  const double tau_T = tau_s / ctx.time_scale_s;
  if (ctx.dt_T > 2 * tau_T)  // explicit integrators: stable for h < 2 tau
    p.Child("time_constant_s")
        .Fail("less than half the integration step", "use a smaller step or a longer time constant");
  return std::make_unique<TunnelThruster>(tmax, x, tau_T,
                                          p.Optional<std::string>("command", "thruster_percent"),
                                          ctx.hull->force_unit_N(), ctx.hull->moment_unit_Nm());
}

void Register(Registry& r) {
  r.Add<Actuator>("tunnel_thruster", &Make,
                  "transverse thruster: thrust demand in % of max_thrust_N at x, first-order lag");
}

}  // namespace
}  // namespace helmsman::thruster

HELMSMAN_PLUGIN("thruster", "1.0.0", helmsman::thruster::Register)
