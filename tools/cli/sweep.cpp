// helmsman sweep SWEEP.yaml [--out DIR] [--threads N] [--stop-after N]
// [--format csv|hdf5] (app/sweep.hpp, tools/sweep/README.md). On one machine
// the cases go to a thread pool; under mpirun (OpenMPI, Boost.MPI) they are
// dealt dynamically to the ranks through a shared counter on rank 0 (MPI
// one-sided fetch-and-add, tools/sweep/dealer.hpp), so slow cases do not idle
// the others. 130 when stopped early (--stop-after): the same command finishes
// the sweep.
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "app/sweep.hpp"
#include "dealing.hpp"
#include "helmsman/config.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
using namespace helmsman;

namespace {

// The progress line on stderr: cases done, rate, ETA, failures.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  void operator()(const app::SweepProgress& p) {
    if (p.kind == app::SweepProgress::kStart) {
      started_ = true;
      total_ = p.cases;
      done_ = start_done_ = p.already_done;
      t0_ = std::chrono::steady_clock::now();
      if (!quiet_)
        std::cerr << "sweep " << p.name << ": " << p.cases << " cases, " << p.already_done
                  << " already done, " << p.pending << " to run on "
                  << (p.mpi ? std::to_string(p.ranks) + " ranks" : std::to_string(p.threads) + " threads")
                  << "\n";
      return;
    }
    ++done_;
    failures_ += p.ok ? 0 : 1;
    if (quiet_) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = el > 0 ? static_cast<double>(done_ - start_done_) / el : 0;
    const std::size_t seen = std::max(done_, p.dealt);
    const double eta = rate > 0 ? static_cast<double>(total_ - std::min(seen, total_)) / rate : 0;
    std::cerr << "\rsweep: " << seen << "/" << total_ << " cases, " << FormatNumber(rate, 3)
              << " cases/s, ETA " << FormatNumber(eta, 3) << " s, " << failures_ << " failed   "
              << std::flush;
  }
  // Ends the progress line (once the cases have run, or failed).
  void End() const {
    if (started_ && !quiet_) std::cerr << "\n";
  }

 private:
  bool quiet_, started_ = false;
  std::size_t total_ = 0, done_ = 0, start_done_ = 0, failures_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

int CliSweep(const std::vector<std::string>& args, const CliContext& ctx) {
  po::options_description od("sweep");
  std::string out, format;
  int threads = 0;
  long stop_after = -1;
  std::vector<std::string> files;
  od.add_options()("out", po::value(&out))("threads", po::value(&threads))(
      "stop-after", po::value(&stop_after))("file", po::value(&files))("format", po::value(&format));
  po::positional_options_description pos;
  pos.add("file", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw po::error("sweep needs exactly one SWEEP.yaml");
  if (vm.count("threads") && (threads < 1 || threads > 1024)) throw po::error("--threads must be in 1..1024");
  if (vm.count("format") && format != "csv" && format != "hdf5")
    throw po::error("--format must be csv or hdf5 (hdf5: results.h5 beside results.csv)");

  app::SweepOptions o;
  o.file = files[0];
  o.out = out;
  o.threads = threads;
  o.stop_after = stop_after;
  if (vm.count("format")) o.hdf5 = format == "hdf5" ? 1 : 0;
  Progress progress(ctx.quiet);
  o.progress = [&](const app::SweepProgress& p) { progress(p); };

  sweep::Dealer dealer("sweep");  // the cases' counter, on threads or MPI ranks (dealer.hpp)
  DealerDealing dealing(dealer);
  o.dealing = &dealing;
  return dealer.Run([&]() -> int {
    PluginHost& host = CliHost(ctx);
    app::SweepResult r;
    try {
      r = app::Sweep(o, host);
    } catch (...) {
      progress.End();
      throw;
    }
    progress.End();
    if (!r.root) return 0;
    if (!ctx.quiet)
      std::cout << "sweep " << r.name << ": " << r.finished << "/" << r.cases << " cases done, " << r.failed
                << " failed; wrote " << r.out << "/results.csv and " << r.out << "/summary.json"
                << (r.results_h5.empty() ? "" : " and " + r.out + "/results.h5") << "\n";
    if (!r.complete()) return 130;  // stopped early (--stop-after): run again to finish
    return 0;
  });
}
