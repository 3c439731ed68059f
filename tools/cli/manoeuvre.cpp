// helmsman manoeuvre HULL.yaml [--type T|all] [--out DIR] [--dt_T X]
// [--sample_T X]
// [--side starboard|port|both] [--no-plots] [--approach trimmed|zero_rudder]
// [--propeller-speed N]: the standard manoeuvres of one hull, their metrics,
// the IMO check and a report (app/manoeuvre.hpp, tools/manoeuvre/README.md).
#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>
#include <limits>

#include "app/manoeuvre.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

int CliManoeuvre(const std::vector<std::string>& args, const CliContext& ctx) {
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
    throw po::error(
        "--approach must be trimmed (the rudder that runs "
        "straight, found first) or zero_rudder");
  if (vm.count("propeller-speed") && !std::isfinite(command_value))
    throw po::error(
        "--propeller-speed must be a finite number (the approach "
        "command's unit, e.g. rps)");
  if (vm.count("sample_T")) {
    const double k = sample_T / dt_T;
    if (!(k >= 1) || std::fabs(k - std::round(k)) > 1e-9)
      throw po::error("--sample_T must be a whole number (>= 1) of --dt_T steps");
  }
  app::ManoeuvreOptions o;
  if (type != "all") {
    bool ok = false;
    for (const auto& t : manoeuvre::ManoeuvreTypes()) ok = ok || t == type;
    if (!ok)
      throw po::error("--type: unknown '" + type +
                      "'; known: turning_circle, zigzag_10_10, zigzag_20_20, "
                      "pull_out, spiral, all");
    o.types = {type};
  }
  o.hull = files[0];
  o.out = out;
  o.dt_T = dt_T;
  o.sample_T = sample_T;
  o.side = side;
  o.trimmed = approach == "trimmed";
  o.propeller_speed = command_value;
  if (!no_plots) o.plot_script = (fs::path(HELMSMAN_SOURCE_DIR) / "tools" / "plot").string();
  o.progress = [&](const app::ManoeuvreProgress& p) {
    if (p.kind == app::ManoeuvreProgress::kPlotFailed) {
      std::cerr << "helmsman manoeuvre: warning: plotting " << p.dir << " failed (see plot.log)\n";
      return;
    }
    if (ctx.quiet) return;
    std::cout << p.hull->name << " " << p.name << ": ";
    for (const auto& c : p.run->imo)
      std::cout << c.id << " " << c.value << " (limit " << c.limit << ") " << (c.pass ? "pass" : "FAIL")
                << "; ";
    std::cout << "wrote " << p.dir << "/summary.json\n";
  };
  app::ManoeuvreResult r;
  try {
    r = app::Manoeuvre(o, CliHost(ctx));
  } catch (const app::OptionError& e) {
    throw UsageError(e.what());
  }
  if (!ctx.quiet)
    std::cout << "manoeuvre: " << r.runs.size() << " run(s), " << r.imo_failed
              << " IMO criterion/criteria failed; wrote " << r.out << "/report.md\n";
  return 0;
}
