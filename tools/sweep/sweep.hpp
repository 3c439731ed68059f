// Sweeps and Monte Carlo campaigns (helmsman sweep; tools/sweep/README.md): a base scenario,
// a design of cases (each a set of --set overrides), per-case metrics, a results table and
// statistics. The same cases give the same rows on 1 thread, N threads and N MPI ranks:
// every random number of a case derives from the master seed and the case index.
#pragma once
#include <functional>
#include <map>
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

struct Spec {
  std::string name, file, scenario_file, text;  // text: sweep + scenario (the journal fingerprint)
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
};

// The results.csv header (without wall_s) and the metric names.
std::vector<std::string> MetricNames(const Spec& s);
std::string Header(const Spec& s);

// Runs one case (thread-safe: its own Scenario). Errors become status failed.
CaseResult RunCase(const Spec& s, PluginHost& host, std::size_t index);

// The journal: DIR/journal/<writer>.csv lines "row,wall_s", appended and flushed per case;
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
};

// Finished cases found in every journal file of DIR (any writer, any earlier run), by index.
std::map<std::size_t, CaseResult> ReadJournal(const std::string& dir, const Spec& s);

// Checks the sweep against its scenario before any case runs: case 0's overrides load, every
// metric column is recorded. Errors point at the sweep file's keys.
void Validate(const Spec& s, PluginHost& host);

// Writes DIR/results.csv (every case, by index) and DIR/summary.json (statistics of every
// metric over the ok cases, failure count).
void WriteOutputs(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done);

// Parses a journal row back into its metrics (for the statistics of resumed cases).
CaseResult ParseRow(const Spec& s, const std::string& line);

}  // namespace helmsman::sweep
