// helmsman optimize OPT.yaml [--out DIR] [--threads N] [--stop-after N]
// [--restarts N] [--seed N] (app/optimize.hpp). Exit codes as the other verbs;
// 130 when interrupted (SIGINT/SIGTERM or
// --stop-after), with DIR/checkpoint kept so that the same command resumes.
// Under mpirun the restarts are dealt to the ranks (--restarts N > 1 is then
// required).
#include <boost/program_options.hpp>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>

#include "app/optimize.hpp"
#include "dealing.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
using namespace helmsman;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

}  // namespace

int CliOptimize(const std::vector<std::string>& args, const CliContext& ctx) {
  po::options_description od("optimize");
  std::string out;
  std::vector<std::string> files;
  int threads = 0, restarts = 1;
  long stop_after = 0;
  double seed = 1975;
  od.add_options()("out", po::value(&out))("threads", po::value(&threads))(
      "stop-after", po::value(&stop_after))("restarts", po::value(&restarts))("seed", po::value(&seed))(
      "file", po::value(&files));
  po::positional_options_description pos;
  pos.add("file", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw po::error("optimize needs exactly one OPT.yaml");
  if (threads < 0 || stop_after < 0) throw po::error("--threads and --stop-after must be >= 0");
  if (restarts < 1 || restarts > 100000) throw po::error("--restarts must be in 1..100000");
  if (!(seed >= 0 && seed < 9e15) || seed != std::floor(seed))
    throw po::error("--seed must be a whole number >= 0");
  if (restarts > 1 && stop_after > 0)
    throw po::error(
        "--stop-after does not combine with --restarts (restarts "
        "do not resume)");
  if (sweep::Dealer::UnderMpi() && restarts == 1)
    throw po::error(
        "under mpirun, optimize deals restarts to the ranks: give "
        "--restarts N (N > 1)");

  app::OptimizeOptions o;
  o.file = files[0];
  o.out = out;
  o.threads = threads;
  o.stop_after = stop_after;
  o.restarts = restarts;
  o.seed = static_cast<std::uint64_t>(seed);
  o.stop = [] { return g_stop != 0; };
  const bool quiet = ctx.quiet, tty = !quiet && isatty(2);
  o.progress = [&](const app::OptimizeProgress& p) {
    switch (p.kind) {
      case app::OptimizeProgress::kResume:
        if (!quiet)
          std::cerr << p.name << ": resuming from " << p.checkpoint << " (" << p.recorded
                    << " recorded evaluations)\n";
        break;
      case app::OptimizeProgress::kDeparture:
        std::cerr << p.name << ": warning: the run departs from the checkpoint at evaluation " << p.evaluation
                  << "; the remaining " << p.recorded << " recorded evaluations are evaluated again\n";
        break;
      case app::OptimizeProgress::kTrial:
        if (tty)
          std::cerr << "\r" << p.name << ": trials " << p.trials << ", evaluations " << p.evaluations << " ("
                    << p.replayed << " replayed), best cost " << std::setprecision(8) << p.best_cost << "    "
                    << std::flush;
        break;
      case app::OptimizeProgress::kRestart:
        if (!quiet)
          std::cerr << p.name << ": restart " << p.restart + 1 << "/" << restarts << ": cost "
                    << std::setprecision(17) << p.best_cost
                    << (p.mpi ? " (rank " + std::to_string(p.rank) + ")" : "") << "\n";
        break;
    }
  };

  sweep::Dealer dealer("optimize");  // the restarts' counter, on threads or MPI ranks
  DealerDealing dealing(dealer);
  o.dealing = &dealing;
  return dealer.Run([&]() -> int {
    PluginHost& host = CliHost(ctx);
    auto prev_int = std::signal(SIGINT, OnSignal);
    auto prev_term = std::signal(SIGTERM, OnSignal);
    struct Restore {
      decltype(prev_int) a, b;
      ~Restore() {
        std::signal(SIGINT, a);
        std::signal(SIGTERM, b);
      }
    } restore{prev_int, prev_term};
    const app::OptimizeResult r = app::Optimize(o, host);
    if (!r.root) return r.interrupted ? 130 : 0;
    if (restarts > 1) {
      if (r.interrupted) {
        std::cerr << r.name << ": interrupted (" << r.interruption << "); restarts do not resume\n";
        return 130;
      }
      if (!quiet)
        std::cout << r.name << ": best of " << restarts << " restarts: cost " << std::setprecision(10)
                  << r.best.f << " (restart " << r.best_restart << "); wrote " << r.out
                  << "/restarts.csv and " << r.out << "/best.json\n";
      return 0;
    }
    if (tty) std::cerr << "\n";
    if (r.interrupted) {
      std::cerr << r.name << ": interrupted (" << r.interruption << ") after " << r.recorded
                << " evaluations; " << r.checkpoint << " and " << r.history
                << " are saved; run the same command to resume\n";
      return 130;
    }
    if (!quiet) {
      std::cout << r.name << ": cost " << std::setprecision(10) << r.best.f << " at";
      for (std::size_t i = 0; i < r.parameters.size(); ++i)
        std::cout << " " << r.parameters[i] << "=" << r.best.x[i];
      std::cout << "; " << r.best.evaluations << " evaluations (" << r.replayed << " replayed) in "
                << std::setprecision(3) << r.wall_s << " s; " << r.best.reason << "; wrote " << r.out
                << "/best.json and " << r.out << "/history.csv\n";
    }
    return 0;
  });
}
