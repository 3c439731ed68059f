// Optimizer: minimisation of f(x) over a box lower <= x <= upper from a start point.
//
// An optimiser is a plugin type like any other model (Registry, `type:` in YAML; the
// factory receives the `optimizer:` map of the optimisation file as its parameters). It is
// immutable after loading: Minimize() keeps all of its working state on the stack, so one
// loaded optimiser can serve several problems.
//
// Evaluations go through OptimProblem::evaluate, which receives a BATCH of candidate points
// and writes one cost per point. The caller may evaluate a batch in parallel (e.g. one
// std::thread per candidate, each with its own ScenarioData of one loaded Scenario and
// ScenarioData::SetTunable). An optimiser batches whatever its algorithm allows (Box's
// complex method: the random initial complex; NLopt: one point at a time) and must make
// its path independent of how the batch is evaluated, so that serial and parallel runs,
// and a run resumed from a checkpoint, give identical results.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace helmsman {

// Costs of a batch: f[i] = cost(x[i]); f has the size of x on return.
using BatchEvaluator = std::function<void(const std::vector<std::vector<double>>& x, std::vector<double>& f)>;

// Stopping rules every optimiser honours (0 = not used). Algorithm-specific settings (Box's
// EP and KV, NLopt's population...) are parameters of the optimiser's own factory.
struct OptimBudget {
  long max_evaluations = 0;  // cost evaluations (batch elements)
  long max_trials = 0;       // optimiser iterations/trials (BOXPLX's NTA); 0 = its default
  double max_time_s = 0;     // wall time
};
struct OptimTolerances {
  double ftol_rel = 0, ftol_abs = 0;  // on the change of the best cost
  double xtol_rel = 0, xtol_abs = 0;  // on the change of the best point
};

struct OptimProgress {
  long trials = 0;       // iterations/trials so far (optimiser-defined)
  long evaluations = 0;  // cost evaluations so far
  double best_f = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
};

struct OptimProblem {
  std::vector<std::string> names;    // one per coordinate (messages)
  std::vector<double> lower, upper;  // explicit bounds
  std::vector<double> start;         // feasible start point
  BatchEvaluator evaluate;           // required
  // Implicit constraints (BOXPLX's KE): true if x is feasible. May be empty (no constraints).
  std::function<bool(const std::vector<double>& x)> feasible;
  OptimBudget budget;
  OptimTolerances tolerances;
  std::function<void(const OptimProgress&)> progress;  // after every batch; may be empty
};

struct OptimResult {
  std::vector<double> x;  // best point found
  double f = std::numeric_limits<double>::infinity();
  long evaluations = 0;
  long trials = 0;
  int code = 0;          // the optimiser's own return code (BOXPLX's IER, nlopt_result)
  std::string reason;    // human-readable termination reason
  bool success = false;  // the code is a normal termination
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Minimises problem.evaluate over the box. Throws ConfigError on an ill-posed problem
  // (sizes, bounds, start outside the box where the method cannot repair it); exceptions
  // thrown by the evaluator propagate.
  virtual OptimResult Minimize(const OptimProblem& problem) const = 0;
  virtual std::string Describe() const = 0;  // for best.json
};

// Checks sizes and bounds of a problem (lower < upper, finite, start given); ConfigError
// naming the coordinate otherwise. Optimisers call it first.
void ValidateProblem(const OptimProblem& p, const std::string& who);

// Wraps problem.evaluate: counts evaluations, keeps the best point and calls progress.
// Optimisers use it so that every one reports the same way.
class EvaluationCounter {
 public:
  explicit EvaluationCounter(const OptimProblem& p) : p_(p) {}
  void Evaluate(const std::vector<std::vector<double>>& x, std::vector<double>& f);
  double Evaluate1(const std::vector<double>& x);
  void SetTrials(long t) { progress_.trials = t; }
  const OptimProgress& progress() const { return progress_; }
  bool BudgetExhausted() const {
    return p_.budget.max_evaluations > 0 && progress_.evaluations >= p_.budget.max_evaluations;
  }
  double ElapsedSeconds() const;

 private:
  const OptimProblem& p_;
  OptimProgress progress_;
  double t0_ = -1;
};

}  // namespace helmsman
