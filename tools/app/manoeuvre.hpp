// helmsman manoeuvre as a function (tools/manoeuvre/README.md): the standard manoeuvres of
// one hull from a steady approach, their metrics, the IMO MSC.137(76) check and a report:
// OUT/<type>[_port]/scenario.yaml, timeseries.csv, summary.json, and OUT/report.md.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "app/option_error.hpp"
#include "helmsman/plugin.hpp"
#include "manoeuvre/manoeuvre_run.hpp"

namespace helmsman::app {

// What the manoeuvres report while they run (ManoeuvreOptions::progress).
struct ManoeuvreProgress {
  enum Kind {
    kRun,         // a manoeuvre has run: `run`, written to `dir` (its summary.json)
    kPlotFailed,  // plotting `dir` failed (see dir/plot.log); the report has no figures of it
  } kind = kRun;
  const manoeuvre::HullInfo* hull = nullptr;
  const manoeuvre::ManoeuvreRun* run = nullptr;
  std::string name;  // the run's directory name: <type> or <type>_port
  std::string dir;   // OUT/<name>
};

struct ManoeuvreOptions {
  std::string hull;                // the hull YAML
  std::vector<std::string> types;  // manoeuvre::ManoeuvreTypes() names; empty: all of them
  std::string out;                 // "": out/manoeuvre/<hull file stem>
  double dt_T = 0.02;              // the integration step, in (0, 1]
  double sample_T = std::numeric_limits<double>::quiet_NaN();  // guidance period; NaN: dt_T
  // starboard, port, or both: the turning circle and the zig-zags to starboard (in <type>/)
  // and to port (in <type>_port/); pull-out runs both sides anyway.
  std::string side = "both";
  bool trimmed = true;  // the approach with the rudder that runs straight, or zero_rudder
  double propeller_speed = std::numeric_limits<double>::quiet_NaN();  // finite: the approach command
  std::string plot_script;  // the plotter (tools/plot) for the report's figures; "": no figures
  std::function<void(const ManoeuvreProgress&)> progress;
};

struct ManoeuvreResult {
  manoeuvre::HullInfo hull;                   // the hull and its steady approach
  std::vector<manoeuvre::ManoeuvreRun> runs;  // in the order they ran
  std::vector<std::string> dirs;              // each run's directory
  int imo_failed = 0;                         // IMO criteria failed over every run
  std::string out, report;                    // the output directory; OUT/report.md
};

// Throws ConfigError (the hull, an unknown type), OptionError (propeller_speed for a hull
// without an approach command), NumericalError, Error.
ManoeuvreResult Manoeuvre(const ManoeuvreOptions& options, PluginHost& host);

}  // namespace helmsman::app
