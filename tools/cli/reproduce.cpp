// helmsman reproduce [--out DIR] [--source DIR] [--no-plots]: the thesis's validation targets
// (app/reproduce.hpp). Prints the progress on a terminal, the warnings and a summary line;
// HELMSMAN_REPRODUCE_TIMES=1 adds each target's wall time and the stages' on stderr.
#include <boost/program_options.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/option_error.hpp"
#include "app/reproduce.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
using namespace helmsman;

int CliReproduce(const std::vector<std::string>& args, const CliContext& cli) {
  app::ReproduceOptions o;
  bool no_plots = false;
  po::options_description od("reproduce");
  od.add_options()("out", po::value(&o.out))("source", po::value(&o.source))("no-plots",
                                                                             po::bool_switch(&no_plots));
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).run(), vm);
  po::notify(vm);
  o.plots = !no_plots;
  const bool show = !cli.quiet && isatty(2);
  const bool times = std::getenv("HELMSMAN_REPRODUCE_TIMES") != nullptr;
  o.progress = [&](const app::ReproduceProgress& p) {
    if (p.kind == app::ReproduceProgress::kTargetStarted && show)
      std::cerr << "\rreproduce: " << p.what << "   " << std::flush;
    else if (p.kind == app::ReproduceProgress::kTargetDone && times)
      std::fprintf(stderr, "reproduce: %s %.3f s\n", p.what.c_str(), p.seconds);
    else if (p.kind == app::ReproduceProgress::kStageDone && times)
      std::fprintf(stderr, "reproduce: %s done at %.2f s\n", p.what.c_str(), p.seconds);
  };
  PluginHost& host = CliHost(cli);
  app::ReproduceResult r;
  try {
    r = app::Reproduce(o, host);
  } catch (const app::OptionError& e) {
    throw UsageError(e.what());
  }
  if (show) std::cerr << "\r" << std::string(40, ' ') << "\r";
  for (const auto& w : r.warnings) std::cerr << "helmsman reproduce: warning: " << w << "\n";
  std::cout << "reproduce: " << r.pass << " pass, " << r.deviate << " deviate, " << r.not_yet
            << " not yet, of " << r.rows.size() << " targets; wrote " << o.out << "/reproduction.csv and "
            << o.out << "/reproduction.md\n";
  return 0;
}
