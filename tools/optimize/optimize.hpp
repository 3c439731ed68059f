// Optimisation objectives from configuration: an optimisation YAML names a scenario, maps
// named parameters to the search vector (bounds, start) and builds a cost from recorded
// signals. Candidates are evaluated in parallel std::threads on ONE loaded, immutable
// Scenario (a ScenarioData per candidate + ScenarioData::SetTunable); parameters that are not
// tunable may be given as `set:` overrides instead (the scenario is then re-loaded per
// candidate, serially, and the runs still go in parallel).
//
// File format: configs/optimize/README.md.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/optim.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"

namespace helmsman::optimize {

struct Parameter {
  std::string name;
  bool tunable = true;  // true: ScenarioData::SetTunable(path); false: --set path=value
  std::string path;
  double lower = 0, upper = 0, start = 0;
  ConfigNode node;  // its parameters[i] entry (error positions; null if built in code)
};

// One term of the cost: weight * integral over the window of w(T) * h(e), with
// e = scale * signal - target, w = 1 (iae, ise) or T (itae, itse), h = |e| (iae, itae) or
// e^2 (ise, itse). Trapezoidal rule over the recorded rows (record_every of the scenario).
struct CostTerm {
  std::string signal;
  enum Kind { kIAE, kITAE, kISE, kITSE } kind = kIAE;
  double weight = 1, target = 0, scale = 1;
  ConfigNode node;  // its cost.terms[i] entry (null if built in code)
};

// |scale * signal| > max_abs anywhere in the window: the run stops and the cost is `cost`
// (FEC: |ADX| > 2 -> FE = 1.0E06).
struct Limit {
  std::string signal;
  double max_abs = 0, scale = 1, cost = 1e6;
  ConfigNode node;  // its cost.limits[i] entry (null if built in code)
};

struct Spec {
  std::string name, description, file;  // file: the optimisation YAML
  std::string scenario_file;
  std::vector<Parameter> params;
  std::vector<CostTerm> terms;
  std::vector<Limit> limits;
  double t0 = 0, t1 = 1e300;          // cost window, T
  ConfigNode window;                  // cost.window_T (null: the whole run)
  double numerical_error_cost = 1e6;  // cost of a run that blows up (NaN: rethrow)
  std::string optimizer_type;
  OptimBudget budget;
  OptimTolerances tolerances;
  int threads = 0;   // 0: std::thread::hardware_concurrency()
  std::string text;  // the YAML text and the scenario text (fingerprint)
  // --set overrides of the scenario under every candidate (a sweep case's, tools/sweep), before
  // the `set:` parameters
  std::vector<std::string> overrides;
};

// Reads and checks an optimisation file (strict keys, file:line:col errors). The optimizer
// is built from `optimizer:` by the registry of `host`; the plugins must be loaded first.
struct Loaded {
  Spec spec;
  std::unique_ptr<Optimizer> optimizer;
};
Loaded LoadSpec(const std::string& path, PluginHost& host);

class Objective {
 public:
  // Loads the scenario (with the `set:` parameters at their start values) and checks, before
  // any optimisation, every tunable and `set:` path, every cost signal and the cost window
  // (within the run); errors point at the optimisation file's keys.
  Objective(const Spec& spec, PluginHost& host);
  ~Objective();
  // Cost of one candidate; thread-safe (own ScenarioData). Limits and numerical errors
  // give their penalty costs.
  double Evaluate(const std::vector<double>& x) const;
  // Costs of a batch, in parallel threads; the result does not depend on the thread count.
  void EvaluateBatch(const std::vector<std::vector<double>>& x, std::vector<double>& f) const;
  // The same on `threads` threads (concurrent batches: helmsman optimize --restarts).
  void EvaluateBatch(const std::vector<std::vector<double>>& x, std::vector<double>& f, int threads) const;
  OptimProblem Problem() const;  // bounds, start, names, budget, tolerances, evaluate
  const Spec& spec() const { return spec_; }
  const Scenario* scenario() const { return scenario_.get(); }
  void set_threads(int n) { threads_ = n; }
  int threads() const { return threads_; }

 private:
  double Run(const Scenario& s, const std::vector<double>& x) const;
  const Spec& spec_;
  PluginHost& host_;
  std::unique_ptr<Scenario> scenario_;  // when every parameter is tunable
  bool all_tunable_ = true;
  int threads_ = 1;
};

// A cost from a finished run's columns (tests, reports): the same rule as Objective.
double CostOfColumns(const Spec& spec, const std::vector<std::string>& columns,
                     const std::vector<std::vector<double>>& rows);

}  // namespace helmsman::optimize
