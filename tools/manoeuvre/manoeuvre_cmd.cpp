// helmsman manoeuvre HULL.yaml [--type T|all] [--out DIR] [--dt_T X] [--sample_T X] [--side S] [--no-plots]:
// the standard manoeuvres of one hull, their metrics, the IMO check and
// a report (tools/manoeuvre/README.md).
#include <cmath>
#include "manoeuvre_cmd.hpp"

#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>
#include <cstdlib>
#include <limits>
#include <iostream>
#include <sstream>

#include "helmsman/output.hpp"
#include "manoeuvre_run.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {
void LoadManoeuvrePlugins(PluginHost& host, const std::vector<std::string>& extra) {
  host.LoadSearchPath(extra);
}
}  // namespace

int CmdManoeuvre(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs,
                 bool quiet) {
  po::options_description od("manoeuvre");
  std::string type = "all", out, side = "both", approach = "trimmed";
  double command_value = std::numeric_limits<double>::quiet_NaN();
  double dt_T = 0.02, sample_T = std::numeric_limits<double>::quiet_NaN();
  bool no_plots = false;
  std::vector<std::string> files;
  od.add_options()("type", po::value(&type))("out", po::value(&out))("dt_T", po::value(&dt_T))(
      "sample_T", po::value(&sample_T))("side", po::value(&side))("no-plots", po::bool_switch(&no_plots))(
      "hull", po::value(&files))("approach", po::value(&approach))("propeller-speed",
                                                                   po::value(&command_value));
  po::positional_options_description pos;
  pos.add("hull", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw po::error("manoeuvre needs exactly one HULL.yaml");
  if (!(dt_T > 0) || dt_T > 1) throw po::error("--dt_T must be in (0, 1]");
  if (side != "starboard" && side != "port" && side != "both")
    throw po::error("--side must be starboard, port or both");
  if (approach != "trimmed" && approach != "zero_rudder")
    throw po::error("--approach must be trimmed (the rudder that runs straight, found first) or zero_rudder");
  if (vm.count("propeller-speed") && !std::isfinite(command_value))
    throw po::error("--propeller-speed must be a finite number (the approach command's unit, e.g. rps)");
  if (vm.count("sample_T")) {
    const double k = sample_T / dt_T;
    if (!(k >= 1) || std::fabs(k - std::round(k)) > 1e-9)
      throw po::error("--sample_T must be a whole number (>= 1) of --dt_T steps");
  }
  std::vector<std::string> types;
  if (type == "all")
    types = manoeuvre::ManoeuvreTypes();
  else {
    bool ok = false;
    for (const auto& t : manoeuvre::ManoeuvreTypes()) ok = ok || t == type;
    if (!ok)
      throw po::error("--type: unknown '" + type +
                      "'; known: turning_circle, zigzag_10_10, zigzag_20_20, pull_out, spiral, all");
    types = {type};
  }
  PluginHost host;
  LoadManoeuvrePlugins(host, plugin_dirs);
  if (out.empty()) out = "out/manoeuvre/" + fs::path(files[0]).stem().string();
  const manoeuvre::HullInfo h = manoeuvre::ProbeHull(host, files[0], approach == "trimmed", command_value);
  if (vm.count("propeller-speed") && h.approach.command.empty())
    throw po::error("--propeller-speed: hull " + files[0] +
                    " has no approach command (equipment.approach_command)");
  OutputDir outdir(out);  // removed again if no manoeuvre completes
  outdir.Create();
  std::vector<manoeuvre::ManoeuvreRun> runs;
  std::vector<std::string> figures;
  const std::string plot = (fs::path(HELMSMAN_SOURCE_DIR) / "tools" / "plot").string();
  int failed = 0;
  // (type, side, directory): with --side both, the turning circle and the zig-zags run to
  // starboard (in <type>/) and to port (in <type>_port/); pull-out runs both sides anyway.
  struct Job {
    std::string type, side, name;
  };
  std::vector<Job> jobs;
  for (const auto& t : types) {
    const bool sided = t != "pull_out" && t != "spiral";
    if (side == "both" && sided) {
      jobs.push_back({t, "starboard", t});
      jobs.push_back({t, "port", t + "_port"});
    } else {
      jobs.push_back({t, side == "both" ? "starboard" : side, t});
    }
  }
  for (const auto& job : jobs) {
    const std::string& t = job.name;
    const std::string dir = (fs::path(out) / t).string();
    runs.push_back(
        manoeuvre::RunManoeuvre(host, h, job.type, dt_T, dir, job.side, manoeuvre::kNaN, sample_T));
    for (const auto& c : runs.back().imo) failed += c.pass ? 0 : 1;
    if (!quiet) {
      std::cout << h.name << " " << t << ": " << runs.back().metrics_json.substr(0, 0);
      for (const auto& c : runs.back().imo)
        std::cout << c.id << " " << c.value << " (limit " << c.limit << ") " << (c.pass ? "pass" : "FAIL")
                  << "; ";
      std::cout << "wrote " << dir << "/summary.json\n";
    }
    if (!no_plots && fs::exists(plot)) {
      const std::string cmd = "'" + plot + "' '" + dir + "' > '" + dir + "/plot.log' 2>&1";
      if (std::system(cmd.c_str()) != 0) {
        std::cerr << "helmsman manoeuvre: warning: plotting " << dir << " failed (see plot.log)\n";
      } else {
        for (const char* f : {"geographic.png", "yaw.png", "rudder.png", "speed.png"})
          if (fs::exists(fs::path(dir) / f)) figures.push_back(t + "/" + f);
      }
    }
  }
  WriteFileAtomic(outdir.File("report.md"), manoeuvre::ReportMarkdown(h, runs, dt_T, figures));
  outdir.Keep();
  if (!quiet)
    std::cout << "manoeuvre: " << runs.size() << " run(s), " << failed
              << " IMO criterion/criteria failed; wrote " << out << "/report.md\n";
  return 0;
}
