// helmsman run SCENARIO.yaml [--out DIR] [--set key.path=value ...] [--format csv|hdf5]
// [--columns PATTERN,...]
#include <boost/program_options.hpp>
#include <unistd.h>

#include <iomanip>
#include <iostream>

#include "app/run.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
using namespace helmsman;

namespace {

// --columns 'A.*,t_s': the patterns between the commas (an empty one is the library's error).
std::vector<std::string> SplitColumns(const std::string& text) {
  std::vector<std::string> patterns;
  for (std::size_t a = 0;;) {
    const std::size_t b = std::min(text.find(',', a), text.size());
    patterns.push_back(text.substr(a, b - a));
    if (b == text.size()) return patterns;
    a = b + 1;
  }
}

}  // namespace

int CliRun(const std::vector<std::string>& args, const CliContext& ctx) {
  po::options_description od("run");
  std::string out, format = "csv", columns;
  std::vector<std::string> sets, files;
  od.add_options()("out", po::value(&out))("set", po::value(&sets)->composing())(
      "scenario", po::value(&files))("format", po::value(&format))("columns", po::value(&columns));
  po::positional_options_description pos;
  pos.add("scenario", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw UsageError("run needs exactly one SCENARIO.yaml");
  if (format != "csv" && format != "hdf5")
    throw UsageError("--format " + format + ": give csv (timeseries.csv) or hdf5 (timeseries.h5)");
  app::RunOptions o;
  o.scenario_file = files[0];
  o.overrides = sets;
  o.out_dir = out;
  o.format = format == "hdf5" ? app::SeriesFormat::kHdf5 : app::SeriesFormat::kCsv;
  if (vm.count("columns")) o.columns = SplitColumns(columns);
  // Progress on a terminal only, every twentieth of the run.
  const bool show = !ctx.quiet && isatty(2);
  double next_report = 0;
  if (show)
    o.progress = [&](const app::RunProgress& p) {
      if (p.T < next_report) return;
      std::cerr << "\r" << p.scenario << ": T = " << std::fixed << std::setprecision(2) << p.T << " / "
                << p.t_end_T << std::flush;
      next_report = p.T + p.t_end_T / 20;
    };
  const app::RunResult r = app::Run(o, CliHost(ctx));
  if (show) std::cerr << "\r" << std::string(60, ' ') << "\r";
  for (const auto& n : r.notes) std::cerr << n << "\n";
  if (!ctx.quiet) {
    std::cout << r.scenario << ": " << r.run.steps << " steps of " << r.integrator << " (dt_T = " << r.dt_T
              << ") in " << std::setprecision(3) << r.run.wall_s << " s; wrote " << r.out_dir << "/"
              << r.series_file << " and " << r.out_dir << "/summary.json\n";
  }
  return 0;
}
