// Rudder models of Uhrin (1976):
//   rudder_servo  - the servo of ch. II.E / Fig. II-4 / Program #2 (seed lines 365-424, 6235-6246)
//   rudder_step   - Program #1's step rudder  D1 = 0.2618*STEP(2.0)        (seed line 6172)
//   rudder_ramp   - Program #1's ramp rudder  D2 = RAMP(2.0)*DELRM*DRC, capped (seed lines 6118-6121,
//   6173-6174)
// See README.md beside this file.
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"
#include "rudder_joint.hpp"

namespace helmsman::rudder {

// dδ/dT = K'g * LIMIT(±e_max, LIMIT(±stops, δc) - δ), δ in degrees, T nondimensional.
// Channels: reads the command `command` (default rudder_deg, deg), writes the signal
// `signal` (default rudder_rad, rad), so that two servos can drive two rudders.
struct Ports {
  std::string command = "rudder_deg", signal = "rudder_rad";
  std::size_t cmd = 0, sig = 0;
  static Ports Read(const ConfigNode& p, bool with_command) {
    Ports o;
    if (with_command) o.command = p.Optional<std::string>("command", o.command);
    o.signal = p.Optional<std::string>("signal", o.signal);
    return o;
  }
};

class RudderServo : public Actuator {
 public:
  RudderServo(double stops, double emax, double kg_T, double initial, Ports ports)
      : stops_(stops), emax_(emax), kg_T_(kg_T), initial_(initial), io_(std::move(ports)) {}
  std::vector<StateSpec> States() const override { return {{"delta_deg", initial_, "deg"}}; }
  std::vector<ChannelSpec> CommandsRead() const override { return {{io_.command, "deg", 0.0}}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return {{io_.signal, "rad", 0.0}}; }
  void Connect(const ChannelMap& m) override {
    io_.cmd = m.Command(io_.command);
    io_.sig = m.Signal(io_.signal);
  }
  bool ReadsKinematics() const override { return false; }
  bool AssignsSignals() const override { return true; }  // s[sig] = ... at every call
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    s[io_.sig] = io.x[0] * kDegToRad;  // D2 = DEGRAD(1,1,D2D)
  }
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    const double ds = Limit(-stops_, stops_, io.cmd[io_.cmd]);  // DLTS (rudder stops)
    const double de = Limit(-emax_, emax_, ds - io.x[0]);       // DLTBE (pump stroke)
    dx[0] = kg_T_ * de;                                         // KG*DLTBE*LUC
  }
  Columns RecordColumns() const override { return {{"command_limited_deg"}}; }
  void Record(const ActuatorIO& io, double* out) const override {
    out[0] = Limit(-stops_, stops_, io.cmd[io_.cmd]);
  }
  double gain_per_T() const { return kg_T_; }

 private:
  double stops_, emax_, kg_T_, initial_;
  Ports io_;
};

std::unique_ptr<Actuator> MakeServo(const ConfigNode& p, const BuildContext& ctx) {
  // Defaults: the URDF's rudder joint (`joint:`, default rudder_joint) and its
  // <helmsman:rudder_servo>, else the thesis's 30 deg, 2 deg/s and 7 deg (seed lines 365-381).
  const RudderJoint j = ReadRudderJoint(ctx.hull->geometry(), p);
  const double urdf_stops = j.found ? j.stops_deg : 30.0;
  const double urdf_rate = j.found ? j.max_rate_deg_s : 2.0;
  const double urdf_emax = j.error_limit_deg > 0 ? j.error_limit_deg : 7.0;
  const double stops = p.Number("stops_deg", urdf_stops, 1e-6, 90.0);
  const double emax = p.Number("error_limit_deg", urdf_emax, 1e-6, 90.0);
  const double rate = p.Number("max_rate_deg_s", urdf_rate, 1e-6, 100.0);
  const double kg = rate / emax;  // Kg = max rate / max error (seed line 381): 2/7 per s
  // Nondimensional gain K'g (seed lines 383-391 vs the code, seed lines 6240-6246):
  //   code: KG*LUC = 0.285714*20.84765 = 5.956471   (default: every program uses it)
  //   text: Kg*L/u1 with 1 kt = 1.689 ft/s   = 5.95224
  const std::string form = p.Choice("gain_form", {"code", "text"}, "code");
  const double hull_ft_per_s = ctx.hull->speed_kt() * 1.689;
  const double kg_T = form == "code" ? kg * ctx.time_scale_s : kg * ctx.hull->length_ft() / hull_ft_per_s;
  const double initial = p.Number("initial_deg", 0.0, -90.0, 90.0);
  return std::make_unique<RudderServo>(stops, emax, kg_T, initial, Ports::Read(p, true));
}

// Program #1 step rudder: δ = angle_rad for T >= at_T (DSL STEP), else 0.
class RudderStep : public Actuator {
 public:
  RudderStep(double angle, double at, Ports ports) : angle_(angle), at_(at), io_(std::move(ports)) {}
  std::vector<ChannelSpec> SignalsWritten() const override { return {{io_.signal, "rad", 0.0}}; }
  void Connect(const ChannelMap& m) override { io_.sig = m.Signal(io_.signal); }
  bool ReadsKinematics() const override { return false; }
  bool AssignsSignals() const override { return true; }  // s[sig] = ... at every call
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    s[io_.sig] = io.T >= at_ ? angle_ : 0.0;
  }

 private:
  double angle_, at_;
  Ports io_;
};

std::unique_ptr<Actuator> MakeStep(const ConfigNode& p, const BuildContext&) {
  return std::make_unique<RudderStep>(p.Number("angle_rad", 0.2618, -1.6, 1.6),
                                      p.Number("at_T", 2.0, -INFINITY, INFINITY), Ports::Read(p, false));
}

// Program #1 ramp rudder: δ = RAMP(start_T)*DELRM*DRC, with IF (D2.GE.cap) D2 = cap.
// DELRM = 41.6953 deg per unit T (= 2 deg/s * LUC); DRC = pi/180. Evaluated at every
// integrator stage, as DSL does (digest 2.4: a zero-order hold would change the result).
class RudderRamp : public Actuator {
 public:
  RudderRamp(double start, double rate, double cap, Ports ports)
      : start_(start), rate_(rate), cap_(cap), io_(std::move(ports)) {}
  std::vector<ChannelSpec> SignalsWritten() const override { return {{io_.signal, "rad", 0.0}}; }
  void Connect(const ChannelMap& m) override { io_.sig = m.Signal(io_.signal); }
  bool ReadsKinematics() const override { return false; }
  bool AssignsSignals() const override { return true; }  // s[sig] = ... at every call
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    const double ramp = io.T > start_ ? io.T - start_ : 0.0;  // DSL RAMP(t0)
    double d = ramp * rate_ * kDegToRad;
    if (cap_ >= 0 ? d >= cap_ : d <= cap_) d = cap_;
    s[io_.sig] = d;
  }

 private:
  double start_, rate_, cap_;
  Ports io_;
};

std::unique_ptr<Actuator> MakeRamp(const ConfigNode& p, const BuildContext&) {
  return std::make_unique<RudderRamp>(p.Number("start_T", 2.0, -INFINITY, INFINITY),
                                      p.Number("rate_deg_per_T", 41.6953, -1e6, 1e6),
                                      p.Number("cap_rad", 0.2618, -1.6, 1.6), Ports::Read(p, false));
}

void Register(Registry& r) {
  r.Add<Actuator>("rudder_servo", &MakeServo,
                  "rudder servo: stops, error limiter, Kg/s (Fig. II-4, Program #2)");
  r.Add<Actuator>("rudder_step", &MakeStep, "step rudder of Program #1");
  r.Add<Actuator>("rudder_ramp", &MakeRamp, "rate-limited ramp rudder of Program #1");
}

}  // namespace helmsman::rudder

HELMSMAN_PLUGIN("rudder_servo", "1.0.0", helmsman::rudder::Register)
