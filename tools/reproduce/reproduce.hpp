// `helmsman reproduce`: runs what the thesis's validation targets need and reports, for
// every id V01-V49 of configs/uhrin1976/validation-targets.csv, the thesis value beside
// the measured one. The measurement functions are also used by tests/validation.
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

namespace helmsman::reproduce {

// One row of reproduction.csv.
struct Row {
  std::string id, quantity, thesis_value, measured_value, unit, tolerance, status, note;
  double value = 0.0 / 0.0;             // the primary measured number (for tests), NaN if none
  std::map<std::string, double> extra;  // secondary measured numbers by name (for tests)
};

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
  const std::string& out_dir() const { return out_dir_; }
  std::vector<std::string> extra_markdown;  // sections added to the report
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
  void WriteRunDir(Run& r, const std::string& name);
  PluginHost& host_;
  std::string source_dir_, out_dir_;
  int threads_ = 0;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<RunSlot>> cache_;
  std::map<std::string, std::shared_ptr<OptSlot>> opt_cache_;
  std::map<std::string, std::shared_ptr<CostSlot>> cost_cache_;
};

// The validation targets file, as rows with id/quantity/thesis_value/unit filled in.
std::vector<Row> LoadTargets(const std::string& csv_path);

// Measures one target id; returns false if this id is not measured (yet).
bool Measure(Context& c, Row& row);

// Everything: all rows, measured where possible, `not_yet` otherwise.
std::vector<Row> ReproduceAll(Context& c, const std::function<void(const std::string&)>& progress = {});

// Box's complex method against NLopt algorithms on FEA and FEB, each with `budget`
// evaluations: writes DIR/optimizer_comparison.csv and DIR/optimizer_history.csv (if the
// context has an output directory) and returns the report section (Markdown).
std::string CompareOptimizers(Context& c, long budget = 400);

// What `helmsman reproduce` writes into c.out_dir(): every target (ReproduceAll), the
// optimiser comparison, the figures (plotted by background Python processes with
// tools/plot's library while the rest is computed; none if `plots` is false; a run whose
// plot fails is reported on stderr and has no figures), reproduction.csv and
// reproduction.md. Returns the rows.
std::vector<Row> WriteReport(Context& c, bool plots,
                             const std::function<void(const std::string&)>& progress = {});

std::string ToCsv(const std::vector<Row>& rows);
std::string ToMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& figures);

}  // namespace helmsman::reproduce
