// helmsman sweep as a function (app/sweep.hpp).
#include "app/sweep.hpp"

#include <boost/filesystem.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "sweep/sweep.hpp"

namespace fs = boost::filesystem;

namespace helmsman::app {

SweepResult Sweep(const SweepOptions& o, PluginHost& host) {
  Dealing local;
  Dealing& dealing = o.dealing ? *o.dealing : local;
  const bool mpi = dealing.mpi();
  const int rank = dealing.rank();
  sweep::Spec loaded = sweep::LoadSpec(o.file);
  if (o.hdf5 >= 0) loaded.hdf5 = o.hdf5 == 1;  // overrides the file's `format:`
  const sweep::Spec& spec = loaded;
  sweep::Validate(spec, host);
  SweepResult res;
  res.name = spec.name;
  res.out = o.out.empty() ? "out/sweeps/" + spec.name : o.out;
  res.cases = spec.cases.size();
  res.root = rank == 0;
  const int threads = o.threads > 0 ? o.threads
                      : mpi         ? 1
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  // the journal: rank 0 (or the one process) checks the fingerprint first
  std::unique_ptr<sweep::Journal> journal;
  const std::string writer = !o.writer.empty() ? o.writer
                                               : (mpi ? "rank" + std::to_string(rank) : std::string("proc")) +
                                                     "-" + std::to_string(::getpid());
  if (rank == 0) journal = std::make_unique<sweep::Journal>(res.out, spec, writer);
  dealing.Barrier();
  if (rank != 0) journal = std::make_unique<sweep::Journal>(res.out, spec, writer);
  const auto done0 = sweep::ReadJournal(res.out, spec);
  res.already_done = done0.size();
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < spec.cases.size(); ++i)
    if (!done0.count(i)) pending.push_back(i);
  dealing.Barrier();  // every rank has read the same journal before any appends
  SweepProgress p;
  p.name = spec.name;
  p.cases = spec.cases.size();
  p.already_done = done0.size();
  p.pending = pending.size();
  p.threads = threads;
  p.ranks = dealing.size();
  p.mpi = mpi;
  auto report = [&](SweepProgress::Kind kind) {
    p.kind = kind;
    if (rank == 0 && o.progress) o.progress(p);
  };
  report(SweepProgress::kStart);
  std::atomic<long> finished_here{0};
  std::atomic<bool> stopped{false};
  sweep::RunPool(
      spec, host, pending, threads, [&]() { return dealing.Next(); },
      [&]() {
        if (o.stop && o.stop()) stopped = true;
        return stopped.load() || (o.stop_after >= 0 && finished_here.load() >= o.stop_after);
      },
      [&](const sweep::CaseResult& r, std::size_t k) {
        journal->Append(r);
        ++finished_here;
        p.ok = r.ok;
        p.dealt = k + 1 + done0.size();
        report(SweepProgress::kCase);
      });
  dealing.Barrier();  // every rank has journaled its cases
  journal.reset();
  res.stopped = stopped.load();
  if (rank != 0) return res;
  const auto done = sweep::ReadJournal(res.out, spec);
  res.finished = done.size();
  for (const auto& [i, r] : done) res.failed += r.ok ? 0 : 1;
  if (res.stopped) return res;
  sweep::WriteOutputs(res.out, spec, done);
  res.results_csv = (fs::path(res.out) / "results.csv").string();
  res.summary_json = (fs::path(res.out) / "summary.json").string();
  if (spec.hdf5) res.results_h5 = (fs::path(res.out) / "results.h5").string();
  return res;
}

}  // namespace helmsman::app
