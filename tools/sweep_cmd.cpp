// helmsman sweep SWEEP.yaml [--out DIR] [--threads N] [--stop-after N] [--format csv|hdf5]
// On one machine the cases go to a thread pool; under mpirun (OpenMPI, Boost.MPI) they are
// dealt dynamically to the ranks through a shared counter on rank 0 (MPI one-sided
// fetch-and-add), so slow cases do not idle the others. Every finished case is appended to
// DIR/journal/<writer>.csv at once; a killed sweep started again with the same command
// runs only the missing cases. Rank 0 (or the one process) alone writes results.csv and
// summary.json, from the journal. tools/sweep/README.md.
#include <algorithm>
#include <atomic>
#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "commands.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "dealer.hpp"
#include "sweep.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

class Progress {
 public:
  Progress(std::size_t total, std::size_t already, bool quiet)
      : total_(total),
        done_(already),
        start_done_(already),
        quiet_(quiet),
        t0_(std::chrono::steady_clock::now()) {}
  void Done(bool ok, std::size_t dealt = 0) {
    ++done_;
    failures_ += ok ? 0 : 1;
    if (quiet_) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = el > 0 ? static_cast<double>(done_ - start_done_) / el : 0;
    const std::size_t seen = std::max(done_, dealt);
    const double eta = rate > 0 ? static_cast<double>(total_ - std::min(seen, total_)) / rate : 0;
    std::cerr << "\rsweep: " << seen << "/" << total_ << " cases, " << FormatNumber(rate, 3)
              << " cases/s, ETA " << FormatNumber(eta, 3) << " s, " << failures_ << " failed   "
              << std::flush;
  }
  void End() const {
    if (!quiet_) std::cerr << "\n";
  }
  std::size_t failures() const { return failures_; }

 private:
  std::size_t total_, done_, start_done_, failures_ = 0;
  bool quiet_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

int CmdSweep(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs, bool quiet) {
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

  sweep::Dealer dealer("sweep");  // the cases' counter, on threads or MPI ranks (dealer.hpp)
  return dealer.Run([&]() -> int {
    const bool mpi = dealer.mpi();
    const int rank = dealer.rank(), size = dealer.size();
    sweep::Spec loaded = sweep::LoadSpec(files[0]);
    if (vm.count("format")) loaded.hdf5 = format == "hdf5";  // overrides the file's `format:`
    const sweep::Spec& spec = loaded;
    PluginHost host;
    host.LoadSearchPath(plugin_dirs);
    sweep::Validate(spec, host);
    if (out.empty()) out = "out/sweeps/" + spec.name;
    if (!threads) threads = mpi ? 1 : std::max(1u, std::thread::hardware_concurrency());

    // the journal: rank 0 (or the one process) checks the fingerprint first
    std::unique_ptr<sweep::Journal> journal;
    const std::string writer =
        (mpi ? "rank" + std::to_string(rank) : std::string("proc")) + "-" + std::to_string(::getpid());
    if (rank == 0) journal = std::make_unique<sweep::Journal>(out, spec, writer);
    dealer.Barrier();
    if (rank != 0) journal = std::make_unique<sweep::Journal>(out, spec, writer);
    const auto done0 = sweep::ReadJournal(out, spec);
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < spec.cases.size(); ++i)
      if (!done0.count(i)) pending.push_back(i);
    dealer.Barrier();  // every rank has read the same journal before any appends
    if (rank == 0 && !quiet)
      std::cerr << "sweep " << spec.name << ": " << spec.cases.size() << " cases, " << done0.size()
                << " already done, " << pending.size() << " to run on "
                << (mpi ? std::to_string(size) + " ranks" : std::to_string(threads) + " threads") << "\n";
    Progress progress(spec.cases.size(), done0.size(), quiet || rank != 0);
    std::atomic<long> finished_here{0};

    try {
      sweep::RunPool(
          spec, host, pending, threads, [&]() { return dealer.Next(); },
          [&]() { return stop_after >= 0 && finished_here.load() >= stop_after; },
          [&](const sweep::CaseResult& r, std::size_t k) {
            journal->Append(r);
            ++finished_here;
            progress.Done(r.ok, k + 1 + done0.size());
          });
    } catch (...) {
      progress.End();
      throw;
    }
    progress.End();
    dealer.Barrier();  // every rank has journaled its cases
    journal.reset();
    if (rank != 0) return 0;
    const auto done = sweep::ReadJournal(out, spec);
    sweep::WriteOutputs(out, spec, done);
    std::size_t failed = 0;
    for (const auto& [i, r] : done) failed += r.ok ? 0 : 1;
    if (!quiet)
      std::cout << "sweep " << spec.name << ": " << done.size() << "/" << spec.cases.size() << " cases done, "
                << failed << " failed; wrote " << out << "/results.csv and " << out << "/summary.json"
                << (spec.hdf5 ? " and " + out + "/results.h5" : "") << "\n";
    if (done.size() < spec.cases.size()) return 130;  // stopped early (--stop-after): run again to finish
    return 0;
  });
}
