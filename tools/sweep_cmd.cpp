// helmsman sweep SWEEP.yaml [--out DIR] [--threads N] [--stop-after N]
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
#include "sweep.hpp"

#ifdef HELMSMAN_WITH_MPI
#include <mpi.h>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#endif

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

// Started by mpirun/srun: OpenMPI, MPICH/Hydra and Slurm set these.
bool UnderMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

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
  std::string out;
  int threads = 0;
  long stop_after = -1;
  std::vector<std::string> files;
  od.add_options()("out", po::value(&out))("threads", po::value(&threads))(
      "stop-after", po::value(&stop_after))("file", po::value(&files));
  po::positional_options_description pos;
  pos.add("file", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw po::error("sweep needs exactly one SWEEP.yaml");
  if (vm.count("threads") && (threads < 1 || threads > 1024)) throw po::error("--threads must be in 1..1024");

  const bool mpi = UnderMpi();
#ifdef HELMSMAN_WITH_MPI
  std::unique_ptr<boost::mpi::environment> env;
  if (mpi) env = std::make_unique<boost::mpi::environment>();
  boost::mpi::communicator world;
  const int rank = mpi ? world.rank() : 0, size = mpi ? world.size() : 1;
#else
  if (mpi)
    throw Error(
        "helmsman sweep: started under mpirun, but this build has no MPI (install libboost-mpi-dev "
        "and openmpi-bin: tools/setup does)");
  const int rank = 0, size = 1;
#endif
  const sweep::Spec spec = sweep::LoadSpec(files[0]);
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
#ifdef HELMSMAN_WITH_MPI
  if (mpi) world.barrier();
#endif
  if (rank != 0) journal = std::make_unique<sweep::Journal>(out, spec, writer);
  const auto done0 = sweep::ReadJournal(out, spec);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < spec.cases.size(); ++i)
    if (!done0.count(i)) pending.push_back(i);
#ifdef HELMSMAN_WITH_MPI
  if (mpi) world.barrier();  // every rank has read the same journal before any appends
#endif
  if (rank == 0 && !quiet)
    std::cerr << "sweep " << spec.name << ": " << spec.cases.size() << " cases, " << done0.size()
              << " already done, " << pending.size() << " to run on "
              << (mpi ? std::to_string(size) + " ranks" : std::to_string(threads) + " threads") << "\n";
  Progress progress(spec.cases.size(), done0.size(), quiet || rank != 0);
  std::mutex mu;
  std::atomic<long> finished_here{0};
  std::exception_ptr error;

  // next(): the position in `pending` of the next case to run, or pending.size()
  std::function<std::size_t()> next;
  std::atomic<std::size_t> local{0};
#ifdef HELMSMAN_WITH_MPI
  MPI_Win win = MPI_WIN_NULL;
  long* counter = nullptr;
  if (mpi) {
    MPI_Win_allocate(rank == 0 ? sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD, &counter,
                     &win);
    if (rank == 0) {
      MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win);
      *counter = 0;
      MPI_Win_unlock(0, win);
    }
    world.barrier();
    next = [&]() {
      const long one = 1;
      long got = 0;
      MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
      MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, win);
      MPI_Win_unlock(0, win);
      return static_cast<std::size_t>(got);
    };
  }
#endif
  if (!next) next = [&]() { return local.fetch_add(1); };

  auto worker = [&]() {
    try {
      for (;;) {
        if (stop_after >= 0 && finished_here.load() >= stop_after) return;
        const std::size_t k = next();
        if (k >= pending.size()) return;
        sweep::CaseResult r = sweep::RunCase(spec, host, pending[k]);
        std::lock_guard<std::mutex> lock(mu);
        journal->Append(r);
        ++finished_here;
        progress.Done(r.ok, k + 1 + done0.size());
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.End();
  if (error) std::rethrow_exception(error);
#ifdef HELMSMAN_WITH_MPI
  if (mpi) {
    world.barrier();
    MPI_Win_free(&win);
  }
#endif
  journal.reset();
  if (rank != 0) return 0;
  const auto done = sweep::ReadJournal(out, spec);
  sweep::WriteOutputs(out, spec, done);
  std::size_t failed = 0;
  for (const auto& [i, r] : done) failed += r.ok ? 0 : 1;
  if (!quiet)
    std::cout << "sweep " << spec.name << ": " << done.size() << "/" << spec.cases.size() << " cases done, "
              << failed << " failed; wrote " << out << "/results.csv and " << out << "/summary.json\n";
  if (done.size() < spec.cases.size()) return 130;  // stopped early (--stop-after): run again to finish
  return 0;
}
