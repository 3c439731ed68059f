// The model interfaces of Helmsman. Every model object is immutable after loading
// (const methods only); everything that changes during a run lives in per-run memory
// (RunMemory) or in the state vector owned by ScenarioData.
//
// Conventions (helmsman/units.hpp states the unit convention once):
//  * time T is nondimensional, T = t u1 / L; lengths are in ship lengths L;
//    speeds in units of u1 (u = 1 is the hull's reference speed); r = dpsi/dT.
//  * earth frame: x north, y east; psi clockwise from north (positive = starboard turn);
//    v positive to starboard; rudder angles in the SNAME sense (positive = trailing edge to
//    port = turns the ship to port); plugins whose published equations use the other sign
//    convert at their boundary and say so.
//  * external forces and moments (VesselSignals X, Y, N, K) in the hull's own units,
//    Hull::force_unit_N() / moment_unit_Nm() (the thesis hulls: the SNAME prime system).
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/geometry.hpp"

namespace helmsman {

class ConfigNode;

// A state a component declares; the Scenario builds one flat layout from all of them.
struct StateSpec {
  std::string name;  // e.g. "delta_deg"; recorded as <vessel>.<component>.<name>
  double initial = 0;
  std::string unit;  // documentation only, e.g. "deg", "L", "1/T"
};

// Base class for per-run memory (gain-schedule counters, delay lines, RNG state).
struct RunMemory {
  virtual ~RunMemory() = default;
};

// Motion of one vessel as the other components see it (earth frame, nondimensional).
struct Kinematics {
  double x = 0, y = 0, psi = 0;  // L, L, rad
  double u = 0, v = 0, r = 0;    // effective surge speed, sway speed, yaw rate (1/T)
};

// The position of vessel b relative to vessel a in a's heading axes (earth-frame separation
// rotated by a's heading): `ahead` along a's centreline (forward positive), `starboard`
// across it. The one rotation every component uses (the thesis calls it TRANS, with ADX and
// ADY for ahead and starboard).
struct RelativePosition {
  double ahead = 0, starboard = 0;  // in the scenario's length unit
};
inline RelativePosition Relative(const Kinematics& a, const Kinematics& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double c = std::cos(a.psi), s = std::sin(a.psi);
  return {dx * c + dy * s, -dx * s + dy * c};
}

// A named channel a component reads or writes: a command (held between guidance samples,
// written by guidance laws, scripted events and the scenario's `commands:`), or a signal
// (computed at every derivative evaluation by one actuator or force model, read by the hull
// and by other actuators). Declared like StateSpec; the Scenario builds one layout per
// vessel from the declarations, and each component resolves its names to slots once, in
// Connect(), so the hot loop indexes arrays and compares no string.
struct ChannelSpec {
  std::string name;       // e.g. "rudder_deg", "port_rudder.angle_deg", "propeller_rps"
  std::string unit;       // e.g. "deg", "u1", "rps", "1" (documentation and `helmsman check`)
  double initial = 0;     // commands: the value until something writes it (NaN = unset);
                          // signals: the value every evaluation starts from
  bool required = false;  // a read that must be connected: a signal some component writes,
                          // or a command some guidance law, event or `commands:` entry sets
};

// The slots of one vessel's channels, handed to Connect() once the layout is built.
// Command(), Signal() throw InternalError for a name the component did not declare.
class ChannelMap {
 public:
  virtual ~ChannelMap() = default;
  virtual std::size_t Command(const std::string& name) const = 0;
  virtual std::size_t Signal(const std::string& name) const = 0;
  virtual bool HasCommand(const std::string& name) const = 0;
  virtual bool HasSignal(const std::string& name) const = 0;
};

// A command a component writes or reads, named by its configuration (with the component's
// default name): declared with Spec(), resolved once with Connect().
struct CommandPort {
  std::string name, unit;
  std::size_t slot = 0;
  ChannelSpec Spec(double initial = 0.0) const { return {name, unit, initial}; }
  void Connect(const ChannelMap& m) { slot = m.Command(name); }
};

// The commands of one vessel, by slot.
struct Commands {
  std::vector<double> v;
  double& operator[](std::size_t i) { return v[i]; }
  double operator[](std::size_t i) const { return v[i]; }
};

// Bitwise equality of two command sets (an unset command is NaN, equal to itself here),
// compared inline: these are one or two values, not worth a call to memcmp.
inline bool SameCommands(const Commands& a, const Commands& b) {
  const std::size_t n = a.v.size();
  if (n != b.v.size()) return false;
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t x, y;
    std::memcpy(&x, &a.v[k], sizeof x);
    std::memcpy(&y, &b.v[k], sizeof y);
    if (x != y) return false;
  }
  return true;
}

// Signals of one vessel during one derivative evaluation: the external generalised forces
// (sums; in the hull's force units, Hull::force_unit_N / moment_unit_Nm) and the named
// signal slots. Filled in this order: actuators (Outputs), force models, interaction
// models; then the hull reads them.
struct VesselSignals {
  double X = 0, Y = 0, N = 0, K = 0;  // surge and sway force, yaw and roll moment
  std::vector<double> v;              // named signals, by slot
  double& operator[](std::size_t i) { return v[i]; }
  double operator[](std::size_t i) const { return v[i]; }
};

// Extra recorded columns of a component: names, and values written by Record().
struct Columns {
  std::vector<std::string> names;
};

// ---------------------------------------------------------------------------------------
// Checked entry points. Beside its virtual methods, each interface below has public
// non-virtual Checked...() methods (in the Drake style): each checks the inputs of one call,
// makes the call through the virtual method and checks its outputs, and throws
// NumericalError naming the component, e.g.
//   vessel 'A', actuator 'rudder_servo' (type rudder_servo): Derivatives: state 'delta_deg'
//   = nan is not finite
// Inputs that must be finite: T, the component's states, the kinematics it is given, the
// signals and forces it reads, measurements. A command may be NaN (unset, ChannelSpec): a
// NaN command is reported only if the component turns it into a non-finite output. Every
// output must be finite: derivatives, the signals it declares it writes, forces, the
// effective speed, measurements and the commands it writes.
// The simulator's hot loop calls the virtual methods directly and pays nothing for this;
// the conformance suite (tests/conformance) calls these, and so does the simulator when it
// meets a non-finite state (CheckedEvaluation in scenario.hpp names the first component that
// reads or returns a non-finite value). A command a component writes may stay NaN if it was
// NaN before the call (left unset); writing a non-finite value is an error. Defined in
// src/scenario.cpp, beside that evaluation.
struct CheckContext {
  std::string vessel;        // the vessel's name ("" for scenario-level components)
  std::string role;          // "hull", "actuator", "force model", "interaction", "sensor",
                             // "guidance law", "event", "monitor"
  std::string id;            // the component's id (a hull: its hull file's name without .yaml)
  std::string type;          // its registered type name
  std::string other_vessel;  // an interaction's second vessel ("" otherwise)
  // The vessel's channels by slot (Vessel::layout). With them the checks find and name the
  // commands and signals a component declares; without them (null) those are not checked.
  const std::vector<ChannelSpec>* commands = nullptr;
  const std::vector<ChannelSpec>* signals = nullptr;
  // "vessel 'A', actuator 'gear' (type steering_machine)",
  // "vessels 'A' and 'B', interaction 'pair' (type <the model's registered type>)"
  std::string Describe() const;
};

// ---------------------------------------------------------------------------------------
// Hull: equations of motion of one vessel. States 0..5 are always x_L, y_L, psi_rad,
// u, v, r (in that order); a hull model may declare more after them.
class Hull {
 public:
  virtual ~Hull() = default;
  virtual std::vector<StateSpec> States() const = 0;
  // dx/dT of the hull states, given the signals of this evaluation.
  virtual void Derivatives(double T, const double* x, const VesselSignals& s, double* dxdT) const = 0;
  // The signals the hull reads (e.g. a rudder angle), and their slots (once, at load).
  virtual std::vector<ChannelSpec> SignalsRead() const { return {}; }
  virtual void Connect(const ChannelMap& m) { (void)m; }
  // The surge speed the rest of the world sees (units of u1); a hull may let a signal set
  // it (the thesis's propulsion shortcut, plugins/linear_3dof).
  virtual double EffectiveSpeed(const double* x, const VesselSignals& s) const {
    (void)s;
    return x[3];
  }
  // Extra recorded columns <vessel>.<name> (e.g. the rudder angle the hull sees).
  virtual Columns RecordColumns() const { return {}; }
  virtual void Record(const double* x, const VesselSignals& s, double* out) const {
    (void)x;
    (void)s;
    (void)out;
  }
  // The units of VesselSignals::X, Y, K (force) and N, K (moment) for this hull, in SI.
  // Interaction models and force models that compute in SI divide by them.
  double force_unit_N() const { return force_unit_N_; }
  double moment_unit_Nm() const { return moment_unit_Nm_; }
  const HullGeometry& geometry() const { return geometry_; }
  double length_ft() const { return length_ft_; }
  double speed_kt() const { return speed_kt_; }
  double length_m() const { return length_ft_ * 0.3048; }             // L in metres
  double speed_m_s() const { return speed_kt_ * (1852.0 / 3600.0); }  // u1 in m/s
  double time_scale_s() const { return time_scale_s_; }               // L/u1 in seconds (LUC)

  // Checked entry points (CheckContext above).
  void CheckedDerivatives(const CheckContext& c, double T, const double* x, const VesselSignals& s,
                          double* dxdT) const;
  double CheckedEffectiveSpeed(const CheckContext& c, const double* x, const VesselSignals& s) const;

 protected:
  HullGeometry geometry_;
  double length_ft_ = 0, speed_kt_ = 0, time_scale_s_ = 0;
  double force_unit_N_ = 1, moment_unit_Nm_ = 1;
};

// What a hull model's factory receives: its data file (the hull YAML, opened at
// `coefficients`'s parent) and the geometry from the URDF it names.
struct HullContext {
  const ConfigNode* data;  // the whole hull YAML
  HullGeometry geometry;
  double length_ft, speed_kt, time_scale_s;
};

// ---------------------------------------------------------------------------------------
// What actuators, force models and guidance see of their vessel at one evaluation.
struct ActuatorIO {
  double T;
  const double* x;    // this actuator's own states
  RunMemory* memory;  // from AllocateMemory() (may be null)
  const Commands& cmd;
  const Kinematics& kin;  // the vessel's motion (effective speed already set)
};

// Actuator: rudder servo, propulsion plant... declares its own states.
class Actuator {
 public:
  virtual ~Actuator() = default;
  virtual std::vector<StateSpec> States() const { return {}; }
  // Channels: the commands it reads, the signals it writes and those it reads (written by
  // an actuator listed before it); resolved to slots in Connect().
  virtual std::vector<ChannelSpec> CommandsRead() const { return {}; }
  virtual std::vector<ChannelSpec> SignalsWritten() const { return {}; }
  virtual std::vector<ChannelSpec> SignalsRead() const { return {}; }
  virtual void Connect(const ChannelMap& m) { (void)m; }
  virtual std::unique_ptr<RunMemory> AllocateMemory() const { return nullptr; }
  // Writes the actuator's outputs (its signals, forces) into `s`.
  // io.kin is not yet valid here (the speed may depend on this very output).
  virtual void Outputs(const ActuatorIO& io, VesselSignals& s) const = 0;
  // dx/dT of the actuator's own states.
  virtual void Derivatives(const ActuatorIO& io, const VesselSignals& s, double* dxdT) const {
    (void)io;
    (void)s;
    (void)dxdT;
  }
  // Whether Outputs() assigns every signal of SignalsWritten() at every call (s[k] = ...,
  // whatever s[k] held before; not s[k] += ..., and not only on some calls). The evaluation
  // then does not reset those signals to their defaults before the actuators run. The
  // conformance suite checks the declaration: with those signals NaN beforehand, its outputs
  // must be bitwise those with the defaults. The default, false, is always correct.
  virtual bool AssignsSignals() const { return false; }
  // Whether Outputs() or Derivatives() read io.kin. An actuator that reads only T, its
  // states, commands, memory and signals returns false. When no actuator of a vessel reads
  // its kinematics and nothing else in an evaluation does (no continuous guidance, force
  // model or interaction: the integrator's stages of most runs), Simulate() does not compute
  // that vessel's kinematics (io.kin then holds those of an earlier evaluation). The
  // conformance suite checks the declaration: with NaN kinematics such an actuator's outputs
  // and derivatives must be bitwise unchanged. The default, true, is always correct.
  virtual bool ReadsKinematics() const { return true; }
  // Once after each accepted integration step (delay lines, start-up switches).
  virtual void EndStep(const ActuatorIO& io) const { (void)io; }
  // Extra recorded values, beside its states.
  virtual Columns RecordColumns() const { return {}; }
  virtual void Record(const ActuatorIO& io, double* out) const {
    (void)io;
    (void)out;
  }

  // Checked entry points (CheckContext above).
  void CheckedOutputs(const CheckContext& c, const ActuatorIO& io, VesselSignals& s) const;
  void CheckedDerivatives(const CheckContext& c, const ActuatorIO& io, const VesselSignals& s,
                          double* dxdT) const;
};

// ---------------------------------------------------------------------------------------
// ForceModel: environmental forces on one vessel (waves, wind, ...).
class ForceModel {
 public:
  virtual ~ForceModel() = default;
  virtual std::vector<ChannelSpec> SignalsWritten() const { return {}; }
  virtual void Connect(const ChannelMap& m) { (void)m; }
  virtual std::unique_ptr<RunMemory> AllocateMemory() const { return nullptr; }
  // Once per integration step, before it (e.g. draw a random number held over the step).
  virtual void BeginStep(double T, const Kinematics& kin, RunMemory* m) const {
    (void)T;
    (void)kin;
    (void)m;
  }
  // Adds this model's forces to `s`. kin.u excludes any speed offset the model adds itself.
  virtual void Apply(double T, const Kinematics& kin, const RunMemory* m, VesselSignals& s) const = 0;
  // Once after each step of length dT.
  virtual void EndStep(double T, double dT, const Kinematics& kin, RunMemory* m) const {
    (void)T;
    (void)dT;
    (void)kin;
    (void)m;
  }
  virtual Columns RecordColumns() const { return {}; }
  virtual void Record(double T, const Kinematics& kin, const RunMemory* m, double* out) const {
    (void)T;
    (void)kin;
    (void)m;
    (void)out;
  }

  // Checked entry point (CheckContext above).
  void CheckedApply(const CheckContext& c, double T, const Kinematics& kin, const RunMemory* m,
                    VesselSignals& s) const;
};

// ---------------------------------------------------------------------------------------
// InteractionModel: forces that need two vessels (ship-ship interaction).
// `a` is the reference (supply) ship, `b` the other one.
struct PairForces {
  double Xa = 0, Ya = 0, Na = 0;  // on vessel a, prime units
  double Xb = 0, Yb = 0, Nb = 0;  // on vessel b
};
struct VesselInfo {
  const Hull* hull;
  Kinematics kin;
};
class InteractionModel {
 public:
  virtual ~InteractionModel() = default;
  virtual PairForces Calc(double T, const VesselInfo& a, const VesselInfo& b) const = 0;

  // Checked entry point (CheckContext above; c.vessel and c.other_vessel name a and b).
  PairForces CheckedCalc(const CheckContext& c, double T, const VesselInfo& a, const VesselInfo& b) const;
};

// ---------------------------------------------------------------------------------------
// World view for sensors and guidance: every vessel's motion at one instant.
struct WorldView {
  double T = 0;
  std::vector<VesselInfo> vessels;
  std::vector<std::string> names;
  std::vector<const Commands*> commands;      // every vessel's commands this evaluation
  std::vector<const VesselSignals*> signals;  // every vessel's signals this evaluation
};

// What a reader of the world at the start of a step reads (Sensor::Measure,
// Monitor::Check, GuidanceLaw::Update). A component that reads of every vessel only its
// hull states (kin.x, kin.y, kin.psi, kin.v, kin.r: in the world they equal the state
// vector) and fixed data (T, names, hulls, its own measurements and held commands), and not
// the effective surge speed kin.u, the commands or the signals of this evaluation, returns
// true from ReadsStatesOnly(). When every reader of a step does, and the step records
// nothing, Simulate() does not evaluate the outputs at T_k for them: their world then holds
// the states and kin.u = NaN (so that a wrong declaration shows as a non-finite value). The
// default, false, is always correct.

// Sensor: measurements taken by one vessel (e.g. range and bearing to another).
class Sensor {
 public:
  virtual ~Sensor() = default;
  virtual std::vector<std::string> Channels() const = 0;
  virtual void Measure(const WorldView& w, std::size_t own, double* out) const = 0;
  virtual bool ReadsStatesOnly() const { return false; }  // see above

  // Checked entry point (CheckContext above).
  void CheckedMeasure(const CheckContext& c, const WorldView& w, std::size_t own, double* out) const;
};

// GuidanceLaw: a digital controller sampled at its own period; commands are held
// between samples. Per-run memory from AllocateMemory().
struct GuidanceContext {
  double T;
  const WorldView& world;
  std::size_t controlled;                   // index of the controlled vessel
  const std::vector<double>& measurements;  // the controlled vessel's sensor channels
  const std::vector<std::string>& channels;
};
class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  // The commands of the controlled vessel it writes (by name: a law driving two rudders
  // is told their names in its configuration), resolved to slots in Connect().
  virtual std::vector<ChannelSpec> CommandsWritten() const = 0;
  virtual void Connect(const ChannelMap& m) { (void)m; }
  virtual std::unique_ptr<RunMemory> AllocateMemory() const { return nullptr; }
  // The sampled part: runs once every sample period (at T = k * period), may change the
  // per-run memory (gain-schedule counters...) and the held commands.
  virtual void Update(const GuidanceContext& c, RunMemory* m, Commands& out) const = 0;
  // Update() reads of the world only the vessels' states (see Sensor::ReadsStatesOnly).
  virtual bool ReadsStatesOnly() const { return false; }
  // An optional continuous part, evaluated at every derivative evaluation (the DSL
  // DERIVATIVE section of the thesis programs) from the memory the last Update left; it
  // overwrites the commands it owns. Sensors are measured at every evaluation too.
  virtual bool HasContinuousPart() const { return false; }
  virtual void EvaluateContinuous(const GuidanceContext& c, const RunMemory* m, Commands& out) const {
    (void)c;
    (void)m;
    (void)out;
  }
  virtual Columns RecordColumns() const { return {}; }
  virtual void Record(const RunMemory* m, double* out) const {
    (void)m;
    (void)out;
  }
  // Tunable parameters: values a caller may change in ONE run's memory, after
  // AllocateMemory() and before the run starts, without touching the loaded (shared, immutable)
  // law; e.g. an optimiser's candidate gains, evaluated in parallel on one Scenario.
  // Names are the law's own (e.g. "gains.approach.RSENS"); ScenarioData::SetTunable prefixes
  // them with "guidance[i].". SetTunable returns false for an unknown name.
  virtual std::vector<std::string> Tunables() const { return {}; }
  virtual bool SetTunable(RunMemory* m, const std::string& name, double v) const {
    (void)m;
    (void)name;
    (void)v;
    return false;
  }

  // Checked entry points (CheckContext above).
  void CheckedUpdate(const CheckContext& c, const GuidanceContext& g, RunMemory* m, Commands& out) const;
  void CheckedEvaluateContinuous(const CheckContext& c, const GuidanceContext& g, const RunMemory* m,
                                 Commands& out) const;
};

// ---------------------------------------------------------------------------------------
// Event: a scripted input. Apply() runs at every derivative evaluation (like DSL's STEP),
// after the held commands and before the actuators.
class Event {
 public:
  virtual ~Event() = default;
  // The commands of its vessel it writes, resolved to slots in Connect().
  virtual std::vector<ChannelSpec> CommandsWritten() const = 0;
  virtual void Connect(const ChannelMap& m) { (void)m; }
  virtual void Apply(double T, std::vector<Commands>& cmds) const = 0;
  virtual std::string Describe() const = 0;  // for summary.json
  // Apply() changes nothing for T outside [ActiveFrom(), ActiveTo()): the evaluation does not
  // call it there (a command pulse, a step). The default: active at every T.
  virtual double ActiveFrom() const { return -std::numeric_limits<double>::infinity(); }
  virtual double ActiveTo() const { return std::numeric_limits<double>::infinity(); }
  // Whether Apply() writes the same values at every T in [ActiveFrom(), ActiveTo()) (given
  // the same commands before it): a pulse or a step, not a ramp. When every event of a run
  // says so, the commands of an integrator stage are a function of which events are active,
  // and Simulate() reuses them between the events' boundaries instead of applying the events
  // at every stage. The default, false, is always correct.
  virtual bool ConstantWhileActive() const { return false; }

  // Checked entry point (CheckContext above); `vessel` is the index of the event's vessel.
  void CheckedApply(const CheckContext& c, double T, std::size_t vessel, std::vector<Commands>& cmds) const;
};

// ---------------------------------------------------------------------------------------
// Monitor: a per-step check of the world (e.g. a proximity warning) that records events
// in summary.json; it changes nothing.
struct MonitorEvent {
  double T;
  std::string what;
};
class Monitor {
 public:
  virtual ~Monitor() = default;
  virtual std::unique_ptr<RunMemory> AllocateMemory() const { return nullptr; }
  // Once per step, at T_k, after the outputs and the measurements.
  virtual void Check(const WorldView& w, RunMemory* m, std::vector<MonitorEvent>& events) const = 0;
  // Check() reads of the world only the vessels' states (see Sensor::ReadsStatesOnly).
  virtual bool ReadsStatesOnly() const { return false; }

  // Checked entry point (CheckContext above).
  void CheckedCheck(const CheckContext& c, const WorldView& w, RunMemory* m,
                    std::vector<MonitorEvent>& events) const;
};

// Recorder: receives the recorded rows.
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Begin(const std::vector<std::string>& columns) = 0;
  virtual void Row(const std::vector<double>& values) = 0;
  virtual void End() = 0;    // commit (e.g. rename the temporary file)
  virtual void Abort() = 0;  // discard
};

}  // namespace helmsman
