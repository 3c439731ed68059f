// The runner of `helmsman reproduce`: a cache of runs, optimisations and costs in which each
// is computed once (when two threads ask for the same one at once, the second waits for the
// first), and ReproduceAll, which measures every target, the independent ones in parallel.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "helmsman/optim.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "targets.hpp"

namespace helmsman::reproduce {

// A finished run kept in memory (and optionally written as a run directory).
struct Run {
  std::unique_ptr<Scenario> scenario;
  MemoryRecorder rec;
  RunResult result;
  std::string run_dir;   // where timeseries.csv/summary.json were written ("" if not)
  bool figures = false;  // plot it for the report
  std::vector<double> Col(const std::string& name) const { return rec.Column(name); }
};

// A finished optimisation (objective from configs/optimize, optimiser from the registry).
struct OptRun {
  std::string file, optimizer;
  OptimResult result;
  double cost_at_start = 0, wall_s = 0;
  std::vector<std::pair<long, double>> best_history;  // (evaluations, best cost so far)
};

class Context {
 public:
  // source_dir: the repository (configs/ lives there); out_dir: "" = keep runs in memory.
  Context(PluginHost& host, std::string source_dir, std::string out_dir);
  ~Context();
  // Runs (once; cached by file + overrides) a scenario file relative to source_dir.
  // `figures`: write the run directory and plot it for the report.
  // Thread-safe: a run asked for by two threads at once is computed once, the second waits.
  const Run& RunScenario(const std::string& rel_file, const std::vector<std::string>& overrides = {},
                         const std::string& name = "", bool figures = false);
  PluginHost& host() { return host_; }
  const std::string& source_dir() const { return source_dir_; }
  // Every run, in the order a serial reproduction would first have asked for it (by target,
  // then within the target), whatever order the threads computed them in.
  const std::vector<const Run*> runs() const;
  // Runs (once; cached) the optimisation file `rel_file` (relative to source_dir) with its
  // own optimiser, or with `optimizer_yaml` (e.g. "type: nlopt:LN_SBPLX") and an
  // evaluation budget. Thread-safe like RunScenario.
  const OptRun& Optimize(const std::string& rel_file, const std::string& optimizer_yaml = "",
                         long max_evaluations = 0);
  const std::vector<const OptRun*> optimizations() const;
  // The cost of the optimisation file's objective at x (once per file and x; thread-safe).
  double CostAt(const std::string& rel_file, const std::vector<double>& x);
  // The scenario file `rel_file` loaded, not run (once; thread-safe): for the lengths and
  // speeds of a target that runs no scenario of its own.
  const Scenario& Load(const std::string& rel_file);
  const std::string& out_dir() const { return out_dir_; }
  // Threads of ReproduceAll (0, the default: one per hardware thread; 1: serial).
  void set_threads(int n) { threads_ = n; }
  int threads() const;
  // Called (from any thread) once a figure run's directory is written, e.g. to plot it while
  // the rest is computed.
  std::function<void(const Run&)> on_figure_run;
  // Which target is being measured on this thread (for the order of runs()); ReproduceAll
  // sets it, a caller measuring by hand need not.
  static void SetCurrentTarget(int index);

 private:
  struct RunSlot;
  struct OptSlot;
  struct CostSlot;
  struct LoadSlot;
  PluginHost& host_;
  std::string source_dir_, out_dir_;
  int threads_ = 0;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<RunSlot>> cache_;
  std::map<std::string, std::shared_ptr<OptSlot>> opt_cache_;
  std::map<std::string, std::shared_ptr<CostSlot>> cost_cache_;
  std::map<std::string, std::shared_ptr<LoadSlot>> load_cache_;
};

// What ReproduceAll and WriteReport report while they work (from any thread, one at a time).
struct Progress {
  enum Kind {
    kTargetStarted,  // `what` is the target id
    kTargetDone,     // `what` is the target id, `seconds` its wall time
    kStageDone,      // `what` names the stage ("targets and optimisations", "figures"),
                     // `seconds` the wall time since the report began
  };
  Kind kind;
  std::string what;
  double seconds = 0;
};
using ProgressFn = std::function<void(const Progress&)>;

// Runs `tasks` on `threads` threads (the calling thread is one of them), each task once, in
// the order given as threads become free. The first exception stops the remaining tasks
// and is rethrown.
void RunTasks(const std::vector<std::function<void()>>& tasks, int threads);

// Everything: all rows, measured where possible, `not_yet` otherwise; the optimisations of
// the comparison (ComparedOptimisations) are run beside the targets, on c.threads() threads.
std::vector<Row> ReproduceAll(Context& c, const ProgressFn& progress = {});

}  // namespace helmsman::reproduce
