// The verb table of the helmsman CLI and the usage text generated from it.
#include "verbs.hpp"

#include <sstream>

namespace {

// Column at which a verb's summary and details start in the usage text.
constexpr std::size_t kHelpColumn = 22;

// Each line of text, indented by `indent` spaces.
void Indented(std::ostringstream& os, const std::string& text, std::size_t indent) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) os << std::string(indent, ' ') << line << "\n";
}

}  // namespace

const std::vector<Verb>& Verbs() {
  static const std::vector<Verb> verbs = {
      {"run",
       "run SCENARIO.yaml [--out DIR] [--set key.path=value ...] [--format csv|hdf5]\n"
       "[--columns PATTERN,...]",
       "run a scenario, write DIR/timeseries.csv and DIR/summary.json (default DIR: out/<scenario>)",
       "--format hdf5: DIR/timeseries.h5 instead of the CSV (tools/plot_lib/README.md);\n"
       "--columns: only the columns matching the glob patterns, e.g. 'A.*,t_s';\n"
       "every N-th step only: --set time.record_every=N",
       CliRun},
      {"check", "check FILE...", "load and validate scenario (and optimisation) files without running them",
       "", CliCheck},
      {"plugins", "plugins", "list plugin libraries and the types they register", "", CliPlugins},
      {"interaction",
       "interaction [--model TYPE ...] [--param TYPE.key=value ...] [--dx-min L] [--dx-max L]\n"
       "[--dx-step L] [--dy L,L,...] [--cdot1 U] [--cdot2 U] [--out DIR]",
       "tabulate interaction models over an ADX x ADY grid (default DIR: out/interaction)",
       "DIR/interaction_grid.csv, DIR/interaction_compare.csv (SLOPES-FAMIC differences);\n"
       "plot with tools/plot DIR;\n"
       "--cdot1/--cdot2 (surge speeds of A/B) act only through a model's speed factor,\n"
       "e.g. --param interaction_famic.speed_factor=reference_speed_squared",
       CliInteraction},
      {"reproduce", "reproduce [--out DIR] [--source DIR] [--no-plots]",
       "measure the thesis's validation targets V01-V49 (default DIR: out/reproduce)",
       "DIR/reproduction.csv and DIR/reproduction.md with figures", CliReproduce},
      {"optimize", "optimize OPT.yaml [--out DIR] [--threads N] [--stop-after N] [--restarts N] [--seed N]",
       "minimise the cost of an optimisation file (configs/optimize) (default DIR: out/optimize/<name>)",
       "DIR/best.json, DIR/history.csv; resumes from DIR/checkpoint", CliOptimize},
      {"fit",
       "fit switching-curve [--orders 1-5] [--data FILE.csv] [--out DIR]\n"
       "fit interaction [--table y|n|both] [--orders thesis|auto|N|N,N,...] [--out DIR]",
       "least-squares polynomial fits (Table III-5; Tables C-1/C-2 on the SLOPES data)",
       "DIR/fit_*.csv and DIR/fit_*_summary.json (default DIR: out/fit);\n"
       "further options (--end-rows, --y-data, --n-data, --famic): tools/fit/README.md",
       CliFit},
      {"manoeuvre",
       "manoeuvre HULL.yaml [--type turning_circle|zigzag_10_10|zigzag_20_20|pull_out|spiral|all]\n"
       "[--out DIR] [--dt_T X] [--sample_T X] [--side starboard|port|both] [--no-plots]\n"
       "[--approach trimmed|zero_rudder] [--propeller-speed N]",
       "standard manoeuvres from a steady approach, metrics and the IMO MSC.137(76) check",
       "DIR/<type>[_port]/timeseries.csv, DIR/<type>[_port]/summary.json, DIR/report.md\n"
       "(default DIR: out/manoeuvre/<hull>)",
       CliManoeuvre},
      {"sweep", "sweep SWEEP.yaml [--out DIR] [--threads N] [--stop-after N] [--format csv|hdf5]",
       "a campaign of cases (grid, cases, latin_hypercube, monte_carlo) on threads, or on MPI ranks",
       "under mpirun: DIR/results.csv, DIR/summary.json; resumes from DIR/journal\n"
       "(default DIR: out/sweeps/<name>)",
       CliSweep},
  };
  return verbs;
}

std::string Usage() {
  std::ostringstream os;
  os << "usage: helmsman <command> [options]\ncommands:\n";
  for (const Verb& v : Verbs()) {
    const std::string synopsis = v.synopsis;
    // A short one-line synopsis shares its line with the summary.
    if (synopsis.find('\n') == std::string::npos && 2 + synopsis.size() < kHelpColumn) {
      os << "  " << synopsis << std::string(kHelpColumn - 2 - synopsis.size(), ' ') << v.summary << "\n";
    } else {
      // Lines that start with the verb are further forms of it; the others continue the line
      // above, indented under its first option.
      std::istringstream lines(synopsis);
      for (std::string line; std::getline(lines, line);)
        os << std::string(line.rfind(v.name, 0) == 0 ? 2 : 3 + std::string(v.name).size(), ' ') << line
           << "\n";
      Indented(os, v.summary, kHelpColumn);
    }
    Indented(os, v.details, kHelpColumn);
  }
  os << "common options:\n"
        "  --plugin-dir DIR    also load plugins from DIR (repeatable; HELMSMAN_PLUGIN_PATH too)\n"
        "  -q, --quiet         no progress output\n";
  return os.str();
}
