// helmsman run: one scenario, its time series (DIR/timeseries.csv or .h5) and DIR/summary.json.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"

namespace helmsman::app {

enum class SeriesFormat { kCsv, kHdf5 };  // DIR/timeseries.csv, DIR/timeseries.h5

struct RunProgress {
  std::string scenario;  // its name
  double T = 0;          // the simulated time reached
  double t_end_T = 0;    // where the run ends
};

struct RunOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;  // key.path=value, as --set
  std::string out_dir;                 // "" = out/<scenario name>
  SeriesFormat format = SeriesFormat::kCsv;
  // Glob patterns (* ? [...]) of the columns to record, as --columns 'A.*,t_s'; empty = all.
  // A pattern that matches nothing, or an empty one, is a ConfigError at its place in the
  // comma-joined list ("--columns:1:COL").
  std::vector<std::string> columns;
  std::function<void(const RunProgress&)> progress;  // now and then during the run, if set
};

struct RunResult {
  std::string scenario;    // its name
  std::string integrator;  // the scheme, e.g. rk4
  double dt_T = 0;
  std::string out_dir;      // the directory written
  std::string series_file;  // its file name there: timeseries.csv or timeseries.h5
  helmsman::RunResult run;  // steps, wall time, final state, events
  // Likely misspelt URDF extension elements (UnreadExtensionNotes, app/check.hpp): lines for
  // stderr; they do not stop the run.
  std::vector<std::string> notes;
};

// Loads the scenario (with `overrides`), runs it and writes out_dir/series_file and
// out_dir/summary.json. Nothing appears under the final names unless the run completes, and
// a directory created for a run that fails is removed again. Throws ConfigError,
// NumericalError, PluginError.
RunResult Run(const RunOptions& options, PluginHost& host);

// The text of summary.json of a completed run: the scenario, its plugins, the integrator, each
// vessel with its final state and commands, the whole final state and the events.
std::string SummaryJson(const Scenario& s, const PluginHost& host, const helmsman::RunResult& r,
                        const ScenarioData& d, const std::vector<std::string>& overrides);

}  // namespace helmsman::app
