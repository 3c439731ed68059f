// Actuator `steering_machine`: a rate-limited steering gear with a first-order approach,
//   d(delta)/dt = LIMIT(+-rate, (LIMIT(+-stops, delta_c) - delta) / T_R)
// reading one command (deg) and writing one signal (rad). Several on one vessel drive several
// rudders (ids and channel names chosen in the scenario). See README.md beside this file.
#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"
#include "rudder_joint.hpp"  // plugins/rudder_servo

namespace helmsman::steering {
namespace {

class SteeringMachine : public Actuator {
 public:
  struct Params {
    double stops_deg, rate_deg_per_T, time_constant_T, initial_deg;
    std::string command, signal;
  };
  explicit SteeringMachine(Params p) : p_(std::move(p)) {}
  std::vector<StateSpec> States() const override { return {{"delta_deg", p_.initial_deg, "deg"}}; }
  std::vector<ChannelSpec> CommandsRead() const override { return {{p_.command, "deg", 0.0}}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return {{p_.signal, "rad", 0.0}}; }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command(p_.command);
    sig_ = m.Signal(p_.signal);
  }
  bool ReadsKinematics() const override { return false; }
  bool AssignsSignals() const override { return true; }  // s[sig_] = ... at every call
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override { s[sig_] = io.x[0] * kDegToRad; }
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    const double target = Limit(-p_.stops_deg, p_.stops_deg, io.cmd[cmd_]);
    dx[0] = Limit(-p_.rate_deg_per_T, p_.rate_deg_per_T, (target - io.x[0]) / p_.time_constant_T);
  }
  Columns RecordColumns() const override { return {{"command_limited_deg"}}; }
  void Record(const ActuatorIO& io, double* out) const override {
    out[0] = Limit(-p_.stops_deg, p_.stops_deg, io.cmd[cmd_]);
  }

 private:
  Params p_;
  std::size_t cmd_ = 0, sig_ = 0;
};

// Stops and rate: the parameters, else the hull file's `steering:` section (stops_deg,
// rate_deg_s, time_constant_s), else the URDF's rudder joint.
std::unique_ptr<Actuator> Make(const ConfigNode& p, const BuildContext& ctx) {
  double stops = NAN, rate = NAN, tau = 0.05;
  // The URDF's rudder joint (`joint:`, default rudder_joint), read and checked in any case.
  const rudder::RudderJoint j =
      ctx.hull ? rudder::ReadRudderJoint(ctx.hull->geometry(), p) : rudder::RudderJoint{};
  if (ctx.hull_data && ctx.hull_data->Has("steering")) {
    ConfigNode st = ctx.hull_data->Child("steering");
    stops = st.Number("stops_deg", 1e-6, 90.0);
    rate = st.Number("rate_deg_s", 1e-9, 1e6);
    tau = st.Number("time_constant_s", tau, 1e-9, 1e6);
  } else if (j.found) {
    stops = j.stops_deg;
    rate = j.max_rate_deg_s;
  }
  SteeringMachine::Params q;
  q.stops_deg =
      std::isnan(stops) ? p.Number("stops_deg", 1e-6, 90.0) : p.Number("stops_deg", stops, 1e-6, 90.0);
  const double rate_s =
      std::isnan(rate) ? p.Number("rate_deg_s", 1e-9, 1e6) : p.Number("rate_deg_s", rate, 1e-9, 1e6);
  const double tau_s = p.Number("time_constant_s", tau, 1e-9, 1e6);
  q.rate_deg_per_T = rate_s * ctx.time_scale_s;  // deg/s -> deg per unit T (T = t / time_scale_s)
  q.time_constant_T = tau_s / ctx.time_scale_s;
  q.initial_deg = p.Number("initial_deg", 0.0, -90.0, 90.0);
  q.command = p.Optional<std::string>("command", "rudder_deg");
  q.signal = p.Optional<std::string>("signal", "rudder_rad");
  // The explicit integrators are stable on a first-order lag for h < 2 T_R (Euler and Heun;
  // RK4 up to 2.78 T_R): a longer step would make the rudder oscillate and grow.
  if (ctx.dt_T > 0 && ctx.dt_T > 2 * q.time_constant_T)
    p.Fail("the integration step (" + FormatNumber(ctx.dt_T * ctx.time_scale_s) +
               " s) is more than twice the time constant " + FormatNumber(tau_s) +
               " s, the explicit integrators' stability limit",
           "use a step no longer than 2 time_constant_s, or a longer time_constant_s");
  return std::make_unique<SteeringMachine>(q);
}

void Register(Registry& r) {
  r.Add<Actuator>(
      "steering_machine", &Make,
      "rate-limited steering gear: stops, rate and time constant; one command (deg) -> one signal (rad)");
}

}  // namespace
}  // namespace helmsman::steering

HELMSMAN_PLUGIN("steering_machine", "1.0.0", helmsman::steering::Register)
