// helmsman optimize as a function: runs the optimiser of an optimisation file
// (tools/optimize, configs/optimize/README.md) and writes, atomically (temporary file +
// rename, after every batch of evaluations):
//   OUT/history.csv   every evaluation: evaluation, <parameter names...>, cost
//   OUT/checkpoint    the same evaluations (round-trip numbers) with a fingerprint of the
//                     optimisation file and its scenario
//   OUT/best.json     at the end: best point, cost, evaluation count, termination reason
// Resume: if OUT/checkpoint exists (same fingerprint), the recorded evaluations are replayed
// in order: the optimisers are deterministic given their seed, so the re-run asks for the
// same points, gets the recorded costs back without simulating, and continues from where the
// interrupted run stopped. No evaluation is lost: the checkpoint is rewritten after every
// batch, and a stop request ends the run after the current batch has been saved.
//
// restarts > 1: that many independent runs of the optimiser, the first from the file's start
// point, the others from start points drawn uniformly in the bounds (helmsman/random.hpp
// StreamSeed of the seed and the restart index, so the same options give the same starts).
// The restarts are dealt to threads, or to MPI ranks (app/dealing.hpp): `threads` workers per
// process take the next restart from the shared counter, each running its candidates on
// threads / workers threads (the costs do not depend on it). Rank 0 gathers the results and
// alone writes OUT/restarts.csv (one row per restart: start, best point, cost, evaluations;
// the same bytes on 1 thread, N threads and N ranks) and OUT/best.json (the best of all, with
// the spread of the optima). Restarts do not resume from a checkpoint.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/dealing.hpp"
#include "helmsman/optim.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::app {

// What an optimisation reports while it runs (OptimizeOptions::progress).
struct OptimizeProgress {
  enum Kind {
    kResume,     // before the run: `recorded` evaluations of `checkpoint` will be replayed
    kDeparture,  // the run asks for another point than the checkpoint's evaluation `evaluation`
                 // (1-based): the `recorded` remaining ones are evaluated again
    kTrial,      // the optimiser's progress: trials, evaluations (replayed of them), best_cost
    kRestart,    // restart `restart` (0-based) has finished with best_cost, on `rank`
  } kind = kTrial;
  std::string name;  // the optimisation's name
  std::string checkpoint;
  long recorded = 0, evaluation = 0;
  long trials = 0, evaluations = 0, replayed = 0;
  double best_cost = 0;
  std::size_t restart = 0;
  int rank = 0;
  bool mpi = false;
};

struct OptimizeOptions {
  std::string file;           // the optimisation YAML
  std::string out;            // "": out/optimize/<name>
  int threads = 0;            // > 0: overrides the file's `threads:`
  long stop_after = 0;        // > 0: interrupted after this many new evaluations (tests)
  int restarts = 1;           // > 1: independent runs from random start points (no resume)
  std::uint64_t seed = 1975;  // of the restarts' start points
  // Polled after every batch of evaluations (from any thread): true interrupts the run, after
  // the batch has been saved (reported as "signal": the CLI sets it on SIGINT/SIGTERM).
  std::function<bool()> stop;
  Dealing* dealing = nullptr;  // where the restarts go; null: the threads of this process
  std::function<void(const OptimizeProgress&)> progress;  // called under no lock but one at a time
};

struct OptimizeResult {
  std::string name, out;                                     // the optimisation's name; the output directory
  std::string checkpoint, history, best_json, restarts_csv;  // the files (restarts_csv: restarts > 1)
  std::vector<std::string> parameters;                       // the parameter names, in order
  OptimResult best;                        // the optimum (x, f, evaluations, trials, reason...)
  std::string optimizer;                   // its Describe()
  long replayed = 0, new_evaluations = 0;  // evaluations taken from the checkpoint / run now
  std::size_t recorded = 0;                // evaluations in the checkpoint and history.csv
  double wall_s = 0;
  int restarts = 1;
  std::size_t best_restart = 0;
  // Interrupted (stop, stop_after, or a rank stopped): nothing more is written; the checkpoint
  // is kept so that the same options resume (not with restarts).
  bool interrupted = false;
  std::string interruption;  // "signal", "--stop-after N", "a rank stopped"
  bool root = true;          // false on the MPI ranks other than 0: they write and report nothing
};

// Throws ConfigError (the file, a checkpoint of another optimisation), NumericalError (a run
// that blows up with numerical_error_cost: error), Error.
OptimizeResult Optimize(const OptimizeOptions& options, PluginHost& host);

}  // namespace helmsman::app
