// Scenario: the immutable description of a run, loaded from YAML. ScenarioData: all the
// mutable state of one run (allocated per run), so that many runs of one loaded
// scenario can go in parallel (e.g. candidate evaluations of an optimiser).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/model.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman {

// A component with states: where they sit in the flat state vector.
struct StateBlock {
  std::size_t offset = 0;
  std::vector<StateSpec> specs;
};

struct ActuatorSlot {
  std::string id;  // "rudder_servo" or the YAML `id:`
  std::string type;
  std::unique_ptr<Actuator> model;
  StateBlock states;
};

struct ForceSlot {
  std::string id, type;
  std::unique_ptr<ForceModel> model;
};

struct SensorSlot {
  std::string id, type;
  std::unique_ptr<Sensor> model;
  std::size_t channel_offset = 0;  // into the vessel's measurement vector
};

// The channels of one vessel, built at load from the components' declarations.
struct ChannelLayout {
  std::vector<ChannelSpec> commands;                        // initial = the value until something sets it
  std::vector<ChannelSpec> signals;                         // initial = the value each evaluation starts from
  std::vector<std::string> signal_writer;                   // the component writing each signal ("" = none)
  std::vector<std::string> command_readers;                 // the components reading each command
  std::size_t CommandIndex(const std::string& name) const;  // npos if absent
  std::size_t SignalIndex(const std::string& name) const;   // npos if absent
};

struct Vessel {
  std::string name;
  std::string hull_file;
  std::string hull_type;
  std::unique_ptr<Hull> hull;
  StateBlock hull_states;
  std::vector<ActuatorSlot> actuators;
  std::vector<ForceSlot> forces;
  std::vector<SensorSlot> sensors;
  std::vector<std::string> channels;          // all sensor channel names, "<sensor>.<channel>"
  ChannelLayout layout;                       // command and signal channels
  Commands initial_commands;                  // the `commands:` values, else the declared initials
  VesselSignals signal_defaults;              // what every evaluation starts from
  std::vector<std::size_t> recorded_signals;  // signals with a writer: <vessel>.sig.<name>
  // The hull file's `equipment.approach_command`: the command that sets the approach speed
  // (e.g. propeller_rps), with a starting guess for tools that trim it ("" if none).
  std::string approach_command;
  double approach_guess = 0;
  // This hull's own scales against the scenario's (the first vessel's): time_ratio =
  // (L/u1 of the scenario) / (L/u1 of this hull), length_ratio = L / L of the scenario.
  double time_ratio = 1.0, length_ratio = 1.0;
};

struct InteractionSlot {
  std::string id, type;
  std::unique_ptr<InteractionModel> model;
  std::size_t a = 0, b = 1;  // vessel indices (a = reference)
  bool per_step = true;      // hold over each step (DSL DYNAMIC) or every stage
};

struct GuidanceSlot {
  std::string id, type;
  std::unique_ptr<GuidanceLaw> model;
  std::size_t vessel = 0;
  double period_T = 0.04;  // sample period; a multiple of dt
  int period_steps = 1;
};

struct EventSlot {
  std::string type;
  std::unique_ptr<Event> model;
  std::size_t vessel = 0;
};

struct MonitorSlot {
  std::string id, type;
  std::unique_ptr<Monitor> model;
};

struct IntegratorConfig {
  std::string scheme = "rk4";
  double dt_T = 0.04;
  double t_end_T = 1.0;
  int record_every = 1;       // record every n-th step (and the last)
  double blowup_limit = 1e6;  // |state| above this is a blow-up
};

class ScenarioData;

class Scenario {
 public:
  // Loads a scenario file; all errors are ConfigError/PluginError with file:line:col.
  // Libraries listed under `plugins:` are loaded into `host` first.
  static std::unique_ptr<Scenario> Load(const std::string& path, PluginHost& host,
                                        const std::vector<std::string>& overrides = {});
  std::unique_ptr<ScenarioData> AllocateData() const;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  const std::string& file() const { return file_; }
  const std::vector<Vessel>& vessels() const { return vessels_; }
  const std::vector<InteractionSlot>& interactions() const { return interactions_; }
  const std::vector<GuidanceSlot>& guidance() const { return guidance_; }
  const std::vector<EventSlot>& events() const { return events_; }
  const IntegratorConfig& integrator() const { return integrator_; }
  const std::vector<MonitorSlot>& monitors() const { return monitors_; }
  double time_scale_s() const { return time_scale_s_; }
  // The scenario's length unit in feet: every position (x_L, y_L, ADX, ADY) is in it.
  double length_ft() const { return length_ft_; }
  std::size_t state_size() const { return state_size_; }
  bool has_continuous_guidance() const { return has_continuous_guidance_; }
  // "<vessel>.x_L", "<vessel>.rudder_servo.delta_deg", ... for every state.
  const std::vector<std::string>& state_names() const { return state_names_; }
  std::size_t VesselIndex(const std::string& name) const;  // npos if unknown

 private:
  Scenario() = default;
  std::string name_, description_, file_;
  std::vector<Vessel> vessels_;
  std::vector<InteractionSlot> interactions_;
  std::vector<GuidanceSlot> guidance_;
  std::vector<EventSlot> events_;
  IntegratorConfig integrator_;
  std::vector<MonitorSlot> monitors_;
  double time_scale_s_ = 1.0;
  double length_ft_ = 1.0;
  bool has_continuous_guidance_ = false;
  std::size_t state_size_ = 0;
  std::vector<std::string> state_names_;
  std::vector<double> initial_state_;
  std::vector<std::string> plugin_libraries_;

 public:
  const std::vector<double>& initial_state() const { return initial_state_; }
  friend class ScenarioData;
  friend struct ScenarioLoader;
};

// Everything that changes during one run.
class ScenarioData {
 public:
  explicit ScenarioData(const Scenario& s);
  const Scenario& scenario() const { return scenario_; }

  double T = 0;
  long step = 0;
  std::vector<double> x;                          // the flat state vector
  std::vector<Commands> held;                     // commands held since the last sample
  std::vector<Commands> cmd;                      // held + events, this evaluation
  std::vector<VesselSignals> signals;             // this evaluation
  std::vector<Kinematics> kin;                    // this evaluation
  std::vector<std::vector<double>> measurements;  // per vessel
  std::vector<PairForces> held_interaction;       // per interaction, per-step mode
  std::vector<std::vector<std::unique_ptr<RunMemory>>> actuator_memory;  // [vessel][actuator]
  std::vector<std::vector<std::unique_ptr<RunMemory>>> force_memory;     // [vessel][force]
  std::vector<std::unique_ptr<RunMemory>> guidance_memory;
  std::vector<std::unique_ptr<RunMemory>> monitor_memory;
  std::vector<Kinematics> kin_before_forces;  // per vessel with force models: the motion they see

  // Evaluates every component at (T, x) and writes dx/dT. Fills signals/kin/cmd.
  void Derivatives(double T, const std::vector<double>& x, std::vector<double>& dxdT);
  // Evaluates the outputs (signals, kinematics, commands) at (T, x): actuator outputs,
  // force models, interactions, then continuous guidance parts and scripted events.
  void EvaluateOutputs(double T, const std::vector<double>& x);
  WorldView World() const;
  // Sets a tunable parameter of this run only (before Simulate()): `path` is
  // "guidance[i].<name>" with <name> one of that law's Tunables() (the law's `id:` may stand
  // for i: "guidance[my_autopilot].Kp"). ConfigError listing the known tunables otherwise.
  void SetTunable(const std::string& path, double v);
  // Every tunable path of the scenario, "guidance[i].<name>".
  std::vector<std::string> TunablePaths() const;
  // Every sensor of every vessel measures the current kinematics into `measurements`.
  void Measure();
  void Measure(const WorldView& w);
  // The world view of this run, built once with the data and refreshed in place (T and
  // every vessel's current kinematics; no allocation). World() returns a fresh copy.
  const WorldView& RefreshWorld(double T);
  // The hull and actuator derivatives from the outputs of the last EvaluateOutputs(T, x):
  // Derivatives(T, x, dxdT) is EvaluateOutputs(T, x) followed by this.
  void DerivativesFromOutputs(double T, const std::vector<double>& x, std::vector<double>& dxdT);
  // Simulate()'s integrator stages: Derivatives(T, x, dxdT), except that without continuous
  // guidance, force models or interactions, the commands (held + events at T) of the last
  // StageDerivatives() call are used again while they hold: at the same T (bitwise), and,
  // when every event declares Event::ConstantWhileActive, at any T between the same two event
  // edges. Call ForgetStageCommands() after changing `held` or `cmd`; Derivatives() and
  // EvaluateOutputs() forget them too.
  void StageDerivatives(double T, const std::vector<double>& x, std::vector<double>& dxdT);
  void ForgetStageCommands();

 private:
  void ActuatorOutputs(double T, const std::vector<double>& x);
  const Scenario& scenario_;
  WorldView world_;  // RefreshWorld(); points into cmd and signals (sized once, never resized)
  // The evaluation's flat list of calls and the places they read and write, built once by
  // the constructor (scenario.cpp): the hot loop walks it instead of the Scenario's slots.
  struct Plan;
  struct PlanDeleter {
    void operator()(Plan* p) const { Destroy(p); }
    static void Destroy(void* p);
  };
  std::unique_ptr<Plan, PlanDeleter> plan_;
};

// The checked evaluation: every component of the run at (T, x) through its checked entry
// point (model.hpp, "Checked entry points"), in the order of one step of Simulate(): actuator
// outputs and force models with the held commands; sensors, monitors and guidance samples
// (Update, into the held commands); then one stage: actuator outputs, continuous guidance
// parts, events, actuator outputs again, force models, interactions (evaluated now, also
// per-step ones); then the hull and actuator derivatives into dxdT (sized like x). Throws
// NumericalError naming the first component that reads a non-finite input or returns a
// non-finite value. It changes the run's held commands, measurements and interaction forces
// as a step would. Slow (it builds names): for the conformance suite and for diagnosis.
void CheckedEvaluation(ScenarioData& d, double T, const std::vector<double>& x, std::vector<double>& dxdT);
// What Simulate() adds to its NumericalError on a non-finite state: the message of
// CheckedEvaluation(d, T, x), or "" if it finds nothing.
std::string DiagnoseNonFinite(ScenarioData& d, double T, const std::vector<double>& x);
// The CheckContext (model.hpp) of each component of a loaded scenario, as CheckedEvaluation
// names it: vessel, role, id (a hull: its file name without .yaml) and type.
CheckContext HullContextOf(const Vessel& v);
CheckContext ActuatorContextOf(const Vessel& v, const ActuatorSlot& a);
CheckContext ForceContextOf(const Vessel& v, const ForceSlot& f);
CheckContext SensorContextOf(const Vessel& v, const SensorSlot& sn);
CheckContext InteractionContextOf(const Scenario& s, const InteractionSlot& in);
CheckContext GuidanceContextOf(const Scenario& s, const GuidanceSlot& g);
CheckContext EventContextOf(const Scenario& s, const EventSlot& e);
CheckContext MonitorContextOf(const MonitorSlot& m);

}  // namespace helmsman
