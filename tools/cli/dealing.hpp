// The CLI's dealing of work items (app/dealing.hpp) over its sweep::Dealer: the
// threads of this process, or under mpirun the MPI ranks
// (tools/sweep/dealer.hpp).
#pragma once
#include <string>
#include <vector>

#include "app/dealing.hpp"
#include "sweep/dealer.hpp"

class DealerDealing : public helmsman::app::Dealing {
 public:
  explicit DealerDealing(helmsman::sweep::Dealer& d) : d_(d) {}
  bool mpi() const override { return d_.mpi(); }
  int rank() const override { return d_.rank(); }
  int size() const override { return d_.size(); }
  std::size_t Next() override { return d_.Next(); }
  void Barrier() override { d_.Barrier(); }
  std::vector<std::string> GatherOnRoot(const std::string& mine) override { return d_.GatherOnRoot(mine); }

 private:
  helmsman::sweep::Dealer& d_;
};
