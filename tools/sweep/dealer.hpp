// The engine that deals independent work items (sweep cases, optimisation restarts) to the
// threads of one process, or to the ranks of an MPI job (tools/sweep/README.md "Execution").
// Items are dealt dynamically: every worker takes the next index from one counter (an atomic
// in the process; under mpirun a counter on rank 0, read and incremented by MPI one-sided
// fetch-and-add), so that slow items do not idle the others. Which worker runs an item never
// changes its result: the results depend only on the item's index.
//
// Header-only, for the verbs of build/bin/helmsman (the only target built with
// HELMSMAN_WITH_MPI and the MPI libraries).
#pragma once
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "helmsman/errors.hpp"

#ifdef HELMSMAN_WITH_MPI
#include <mpi.h>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#endif

namespace helmsman::sweep {

class Dealer {
 public:
  // Started by mpirun/srun (OpenMPI, MPICH/Hydra and Slurm set these variables)?
  static bool UnderMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
      if (std::getenv(v)) return true;
    return false;
  }

  // Under mpirun: initialises MPI (once per process) and makes the counter (collective: every
  // rank constructs its Dealer at the same point). Else one process, rank 0 of 1.
  explicit Dealer(const std::string& verb) : mpi_(UnderMpi()) {
#ifdef HELMSMAN_WITH_MPI
    (void)verb;
    if (!mpi_) return;
    // serialized: the progress thread below and the workers call MPI one at a time (mu_)
    env_ = std::make_unique<boost::mpi::environment>(boost::mpi::threading::serialized);
    rank_ = world_.rank();
    size_ = world_.size();
    MPI_Win_allocate(rank_ == 0 ? sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD, &counter_,
                     &win_);
    if (rank_ == 0) {
      MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win_);
      *counter_ = 0;
      MPI_Win_unlock(0, win_);
    }
    world_.barrier();
    // Where the counter's window needs the target's help (osc pt2pt or rdma over TCP, between
    // nodes; not osc sm on one node, nor hardware atomics), a fetch-and-add on rank 0 waits
    // until rank 0 enters MPI: while it runs a case, every other rank would wait for it. So
    // rank 0 enters MPI every millisecond (MPI_Iprobe drives the progress engine).
    if (rank_ == 0 && size_ > 1)
      progress_ = std::thread([this] {
        while (!stop_.load()) {
          {
            std::lock_guard<std::mutex> lock(mu_);
            int flag = 0;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      });
#else
    if (mpi_)
      throw Error("helmsman " + verb +
                  ": started under mpirun, but this build has no MPI (install libboost-mpi-dev "
                  "and openmpi-bin: tools/setup does)");
#endif
  }
  ~Dealer() {
#ifdef HELMSMAN_WITH_MPI
    stop_ = true;
    if (progress_.joinable()) progress_.join();
    if (win_ != MPI_WIN_NULL) MPI_Win_free(&win_);
#endif
  }
  Dealer(const Dealer&) = delete;
  Dealer& operator=(const Dealer&) = delete;

  bool mpi() const { return mpi_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Runs the verb's work. Under MPI an error is printed here, before it propagates: the
  // boost::mpi::environment then calls MPI_Abort, which ends every rank (no rank waits for one
  // that failed) but would lose the message with the process.
  template <class F>
  int Run(F&& work) {
    try {
      return work();
    } catch (const std::exception& e) {
      if (mpi_) std::cerr << e.what() << "\n" << std::flush;
      throw;
    }
  }

  // The next item index (0, 1, 2, ... over every thread of every rank); thread-safe.
  std::size_t Next() {
#ifdef HELMSMAN_WITH_MPI
    if (mpi_) {
      const long one = 1;
      long got = 0;
      std::lock_guard<std::mutex> lock(mu_);  // one thread in MPI at a time (serialized)
      MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win_);
      MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, win_);
      MPI_Win_unlock(0, win_);
      return static_cast<std::size_t>(got);
    }
#endif
    return local_.fetch_add(1);
  }

  // Every rank waits for the others (nothing without MPI).
  void Barrier() {
#ifdef HELMSMAN_WITH_MPI
    if (mpi_) {
      std::lock_guard<std::mutex> lock(mu_);
      world_.barrier();
    }
#endif
  }

  // Rank 0 gets every rank's text, in rank order (its own first); the other ranks get {}.
  // Without MPI: {mine}. Collective under MPI.
  std::vector<std::string> GatherOnRoot(const std::string& mine) {
#ifdef HELMSMAN_WITH_MPI
    if (mpi_) {
      std::lock_guard<std::mutex> lock(mu_);
      int n = static_cast<int>(mine.size());
      std::vector<int> lens(static_cast<std::size_t>(size_)), offs(static_cast<std::size_t>(size_));
      MPI_Gather(&n, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
      std::string all;
      if (rank_ == 0) {
        long total = 0;
        for (int r = 0; r < size_; ++r) {
          offs[static_cast<std::size_t>(r)] = static_cast<int>(total);
          total += lens[static_cast<std::size_t>(r)];
        }
        all.resize(static_cast<std::size_t>(total));
      }
      MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), lens.data(), offs.data(), MPI_CHAR, 0,
                  MPI_COMM_WORLD);
      std::vector<std::string> out;
      if (rank_ == 0)
        for (int r = 0; r < size_; ++r)
          out.push_back(all.substr(static_cast<std::size_t>(offs[static_cast<std::size_t>(r)]),
                                   static_cast<std::size_t>(lens[static_cast<std::size_t>(r)])));
      return out;
    }
#endif
    return {mine};
  }

 private:
  bool mpi_ = false;
  int rank_ = 0, size_ = 1;
  std::atomic<std::size_t> local_{0};
#ifdef HELMSMAN_WITH_MPI
  std::unique_ptr<boost::mpi::environment> env_;
  boost::mpi::communicator world_;
  MPI_Win win_ = MPI_WIN_NULL;
  long* counter_ = nullptr;
  std::mutex mu_;
  std::thread progress_;  // rank 0: enters MPI every millisecond
  std::atomic<bool> stop_{false};
#endif
};

}  // namespace helmsman::sweep
