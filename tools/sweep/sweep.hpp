// Sweeps and Monte Carlo campaigns (helmsman sweep; tools/sweep/README.md): a base scenario,
// a design of cases (each a set of --set overrides), per-case metrics, a results table and
// statistics. The same cases give the same rows on 1 thread, N threads and N MPI ranks:
// every random number of a case derives from the master seed and the case index.
#pragma once
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "optimize.hpp"

namespace helmsman::sweep {

// One input of the design: a --set key path and its value for each case (as text).
struct Input {
  std::string key;
};

// A cost metric, defined as optimisation files define cost terms (configs/optimize/README.md).
struct CostMetric {
  std::string name;
  optimize::Spec spec;  // one term, the window, no limits
};

// The manoeuvre base of a sweep: the standard manoeuvre scenario of a hull, as helmsman
// manoeuvre builds it (tools/manoeuvre), and its metrics.
struct ManoeuvreBase {
  std::string hull, type, side = "starboard";
  bool trimmed = true;  // the steady approach with its trim rudder, or zero_rudder
  double dt_T = 0.02, sample_T = NAN, propeller_speed = NAN;
  std::vector<std::string> metrics;  // recorded as manoeuvre.<name> (ManoeuvreMetricNames)
  ConfigNode node;                   // the manoeuvre: entry (errors)
};

// The metric names a manoeuvre type offers to `metrics: manoeuvre: [...]`.
const std::vector<std::string>& ManoeuvreMetricNames(const std::string& type);

struct GeneratedScenario;  // the manoeuvre base's scenario file, written by Validate

struct Spec {
  // text: sweep + scenario, hull or optimisation files (the journal fingerprint)
  std::string name, file, scenario_file, text;
  // The base of every case: a scenario file (scenario_file); a standard manoeuvre of a hull
  // (manoeuvre; scenario_file is the hull file); an optimisation file (each case runs the
  // optimisation on its scenario, scenario_file, with the case's overrides and records the
  // optimum: best.<parameter>, cost, evaluations).
  enum Base { kScenario, kManoeuvre, kOptimization } base = kScenario;
  ManoeuvreBase manoeuvre;
  std::shared_ptr<GeneratedScenario> generated;  // kManoeuvre: made by Validate (it needs the plugins)
  std::string optimization_file;
  std::vector<std::string> optimum_names;       // kOptimization: the parameter names, in order
  std::vector<std::string> inputs;              // key paths, in column order
  std::vector<std::vector<std::string>> cases;  // per case: one value text per input
  std::vector<std::string> seed_keys;           // set per case to StreamSeed(seed, index)
  std::uint64_t seed = 1975;
  std::vector<std::string> finals;  // recorded columns: value at the last row
  std::vector<std::string> maxabs;  // recorded columns: max |value|
  std::vector<CostMetric> costs;
  std::vector<std::string> extra_set;    // overrides applied to every case
  ConfigNode design_node;                // for errors found when the cases load
  std::vector<ConfigNode> metric_nodes;  // per metric (finals, max_abs, costs)
  // Outputs (tools/sweep/README.md "Outputs"): `format: hdf5` (or --format hdf5) adds
  // DIR/results.h5; `series:` keeps decimated time series of the first max_cases cases.
  bool hdf5 = false;
  struct Series {
    bool on = false;
    std::size_t every = 1;             // every n-th recorded row, and the last
    std::vector<std::string> columns;  // glob patterns (SelectColumns); empty: every column
    std::vector<ConfigNode> column_nodes;
    std::size_t max_cases = 100;  // cases 0 .. max_cases - 1
  } series;
};

// Reads and checks a sweep file (strict keys, file:line:col errors), expanding the design.
Spec LoadSpec(const std::string& path);

// The seed of case `index` for seed key k: odd, below 2^31 (any generator, RANDU included).
std::uint32_t CaseSeed(std::uint64_t master, std::size_t index, std::size_t k);

// The overrides of case `index` (design values, derived seeds, extra `set:`).
std::vector<std::string> CaseOverrides(const Spec& s, std::size_t index);

// One finished case: its CSV row without the trailing wall time, and the wall time.
struct CaseResult {
  std::size_t index = 0;
  bool ok = false;
  std::string row;  // case,<inputs>,<metrics>,status,reason  (deterministic text)
  double wall_s = 0;
  std::vector<double> metrics;
  std::string series;  // the case's time series (Spec::series) as CSV text, or empty
};

// The results.csv header (without wall_s) and the metric names.
std::vector<std::string> MetricNames(const Spec& s);
std::string Header(const Spec& s);

// Runs one case (thread-safe: its own Scenario). Errors become status failed.
CaseResult RunCase(const Spec& s, PluginHost& host, std::size_t index);

// Runs cases on a pool of `threads` threads (the CLI and the Python package): each thread
// takes the position k = next() in `pending` of its next case (a local counter, or the MPI
// counter) until k >= pending.size() or stop() is true, runs pending[k] (RunCase) and calls
// done(result, k) under one lock. The first exception of any thread is rethrown once every
// thread has stopped.
void RunPool(const Spec& s, PluginHost& host, const std::vector<std::size_t>& pending, int threads,
             const std::function<std::size_t()>& next, const std::function<bool()>& stop,
             const std::function<void(const CaseResult&, std::size_t)>& done);

// The journal: DIR/journal/<writer>.csv lines "row,wall_s", one write per case (synced to disk
// at most once a second and at the end);
// DIR/journal/fingerprint holds a hash of the sweep and scenario texts.
class Journal {
 public:
  Journal(const std::string& dir, const Spec& s, const std::string& writer);
  ~Journal();
  void Append(const CaseResult& r);
  static std::string Fingerprint(const Spec& s);

 private:
  std::string dir_, file_;
  int fd_ = -1;
  std::chrono::steady_clock::time_point synced_ = std::chrono::steady_clock::now();  // last fdatasync
};

// Finished cases found in every journal file of DIR (any writer, any earlier run), by index.
std::map<std::size_t, CaseResult> ReadJournal(const std::string& dir, const Spec& s);

// Checks the sweep against its scenario before any case runs: case 0's overrides load, every
// metric column is recorded. Errors point at the sweep file's keys. A manoeuvre base's hull is
// probed (its steady approach found) and its scenario generated here, once.
void Validate(const Spec& s, PluginHost& host);

// The scenario file the cases load: the base scenario, or the generated manoeuvre scenario.
const std::string& CaseScenarioFile(const Spec& s);

// Writes DIR/results.csv (every case, by index) and DIR/summary.json (statistics of every
// metric over the ok cases, failure count); with s.hdf5 also DIR/results.h5 (the same rows,
// one dataset per column); with s.series the time series the journal holds, as
// DIR/series.h5 (hdf5) or DIR/series/case_<index>.csv.
void WriteOutputs(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done);

// Parses a journal row back into its metrics (for the statistics of resumed cases).
CaseResult ParseRow(const Spec& s, const std::string& line);

}  // namespace helmsman::sweep
