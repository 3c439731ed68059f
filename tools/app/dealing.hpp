// How a verb's independent work items (sweep cases, optimisation restarts) are dealt: to the
// threads of this process (the default), or to the ranks of an MPI job.
//
// Only the CLI is built with MPI (HELMSMAN_WITH_MPI): under mpirun it wraps its
// sweep::Dealer (tools/sweep/dealer.hpp) in a Dealing and passes it to the verb
// (tools/cli/dealing.hpp). The library itself never includes dealer.hpp, whose class differs
// with and without MPI.
#pragma once
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

namespace helmsman::app {

class Dealing {
 public:
  virtual ~Dealing() = default;
  virtual bool mpi() const { return false; }
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  // The next item index (0, 1, 2, ... over every thread of every rank); thread-safe.
  virtual std::size_t Next() { return next_.fetch_add(1); }
  // Every rank waits for the others (nothing in one process).
  virtual void Barrier() {}
  // Rank 0 gets every rank's text, in rank order (its own first); the other ranks get {}.
  virtual std::vector<std::string> GatherOnRoot(const std::string& mine) { return {mine}; }

 private:
  std::atomic<std::size_t> next_{0};
};

}  // namespace helmsman::app
