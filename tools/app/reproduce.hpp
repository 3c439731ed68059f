// helmsman reproduce as a function: measures every validation target of Uhrin (1976)
// (configs/uhrin1976/validation-targets.csv, V01-V49) and writes, into OUT,
//   reproduction.csv, reproduction.md (with the figures), optimizer_comparison.csv,
//   optimizer_history.csv, optimizer_comparison.png and runs/<run>/ (timeseries.csv,
//   summary.json and the figures of the runs the report shows).
// The targets, the run cache and the writers are tools/reproduce.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"
#include "reproduce/reproduce.hpp"

namespace helmsman::app {

// A target started or done, or a stage of the report done (reproduce::Progress).
using ReproduceProgress = reproduce::Progress;

struct ReproduceOptions {
  std::string out = "out/reproduce";
  // The repository (configs/, tools/reproduce/plot_runs.py); "": the source tree this was
  // built from, else <prefix>/share/helmsman of the install tree.
  std::string source;
  bool plots = true;  // the figures (Python with matplotlib); false: the tables only
  int threads = 0;    // 0: one per hardware thread
  // Called from the worker threads, one call at a time.
  std::function<void(const ReproduceProgress&)> progress;
};

struct ReproduceResult {
  std::string out, source;           // the directories used
  std::vector<reproduce::Row> rows;  // every target, by id
  int pass = 0, deviate = 0, not_yet = 0;
  std::string csv, markdown;          // reproduction.csv and reproduction.md
  std::vector<std::string> figures;   // shown by reproduction.md, relative to out
  std::vector<std::string> warnings;  // a figure that could not be plotted, ...
};

// Throws OptionError (no repository found), ConfigError (a scenario or the targets file),
// NumericalError, Error. The output directory is left as it was if it throws.
ReproduceResult Reproduce(const ReproduceOptions& options, PluginHost& host);

}  // namespace helmsman::app
