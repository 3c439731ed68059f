// Simulator: fixed-step integration of a Scenario with sampled-data guidance.
//
// Per step k (T_k -> T_k + dt):
//   1. if k is a multiple of a guidance law's period: measure (sensors), Update() ->
//      commands, held until the next sample;
//   2. per-step models: interaction forces in `per_step` mode are evaluated once and
//      held (DSL DYNAMIC section), force models' BeginStep();
//   3. one step of the chosen integrator; derivatives evaluate events, actuators, force
//      models, per-stage interactions and hulls at every stage;
//   4. EndStep() of actuators/force models; NaN/Inf/blow-up check; record.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "helmsman/scenario.hpp"

namespace helmsman {

// One step of a fixed-step scheme: x(T) -> x(T + h).
using DerivFn = std::function<void(double T, const std::vector<double>& x, std::vector<double>& dxdT)>;
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void Step(const DerivFn& f, double T, double h, std::vector<double>& x) = 0;
};
// Known schemes: "rk4" (classical RK4, Boost.odeint), "rk_gill" (Runge-Kutta-Gill as the
// thesis's RKLDEQ, seed lines 3930-4160), "trapz" (DSL INTEG TRAPZ: Heun's method),
// "euler". An unknown name is a ConfigError listing these.
std::unique_ptr<Stepper> MakeStepper(const std::string& name);
std::vector<std::string> KnownSteppers();

using RecordedEvent = MonitorEvent;

struct RunResult {
  long steps = 0;
  double T_end = 0;
  double wall_s = 0;
  std::vector<double> final_state;
  std::vector<RecordedEvent> events;
};

// Runs the scenario from its initial state. `recorder` may be null. Throws
// NumericalError with the time and state on NaN/Inf/blow-up. `progress`, if given, is
// called with T_k before the step from T_k every max(1, steps/1000) steps (for display).
RunResult Simulate(const Scenario& s, ScenarioData& d, Recorder* recorder,
                   const std::function<void(double T)>& progress = {});

// The column names Simulate() records, and a helper other tools can reuse.
std::vector<std::string> RecordColumns(const Scenario& s);

}  // namespace helmsman
