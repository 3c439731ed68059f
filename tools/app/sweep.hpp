// helmsman sweep as a function (tools/sweep/README.md): the cases of a sweep file on the
// threads of this process, or dealt to the ranks of an MPI job (app/dealing.hpp). Every
// finished case is appended to OUT/journal/<writer>.csv at once; a sweep started again with
// the same options runs only the missing cases. Rank 0 (or the one process) alone writes
// OUT/results.csv and OUT/summary.json (and OUT/results.h5 with hdf5), from the journal.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "app/dealing.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::app {

// What a sweep reports while it runs, on rank 0 only (SweepOptions::progress).
struct SweepProgress {
  enum Kind {
    kStart,  // before the first case: `cases`, `already_done` (the journal's), `pending`
    kCase,   // a case has finished (ok or not); `dealt`: cases dealt so far, over every rank
  } kind = kCase;
  std::string name;  // the sweep's name
  std::size_t cases = 0, already_done = 0, pending = 0;
  int threads = 1, ranks = 1;  // threads per process; MPI ranks (1 without MPI)
  bool mpi = false;
  bool ok = true;
  std::size_t dealt = 0;
};

struct SweepOptions {
  std::string file;      // the sweep YAML
  std::string out;       // "": out/sweeps/<name>
  int threads = 0;       // per process; 0: one per hardware thread (1 per rank under MPI)
  long stop_after = -1;  // >= 0: each process takes no new case after this many (tests)
  int hdf5 = -1;         // 1: also results.h5, 0: not, -1: as the file's `format:` says
  // Polled before each case: true stops the sweep after the running cases (journaled);
  // results.csv and summary.json are then not written.
  std::function<bool()> stop;
  std::string writer;          // the journal file's name; "": proc-<pid> (rank<r>-<pid> under MPI)
  Dealing* dealing = nullptr;  // where the cases go; null: the threads of this process
  std::function<void(const SweepProgress&)> progress;  // one call at a time
};

struct SweepResult {
  std::string name, out;                              // the sweep's name; the output directory
  std::string results_csv, summary_json, results_h5;  // results_h5: "" without hdf5
  std::size_t cases = 0;                              // in the design
  std::size_t finished = 0;                           // in the journal (this run's and earlier ones)
  std::size_t already_done = 0;                       // of them, before this run
  std::size_t failed = 0;                             // finished with status failed
  bool stopped = false;                               // by `stop`: nothing was written but the journal
  bool root = true;  // false on the MPI ranks other than 0: they write and report nothing
  bool complete() const { return finished == cases; }
};

// Throws ConfigError (the sweep file, its scenario, a journal of another sweep), Error.
SweepResult Sweep(const SweepOptions& options, PluginHost& host);

}  // namespace helmsman::app
