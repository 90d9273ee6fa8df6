// MPI for `mpirun -n N advat experiment ...`: every rank trains its share of the trials, then
// rank 0 waits for all and writes the tables. Optional: libadvat_lab links MPI only when the
// build finds it; without it a launch by mpirun is refused with a message instead of N
// processes each training everything.
#pragma once

#include <memory>

#include "advat/lab/runner.h"

namespace advat::lab {

class MpiSession : public lab::RankGroup {
 public:
  // True when this process was started by mpirun / mpiexec (Open MPI, MPICH, PMIx).
  static bool launched_by_mpirun();
  // MPI_Init; throws advat::Error when this advat was built without MPI.
  MpiSession();
  ~MpiSession() override;  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  // Returns once every rank has called it; polls instead of spinning, so a waiting rank
  // leaves its core to the trainings of the others.
  void wait_for_all() override;

 private:
  int rank_ = 0, size_ = 1;
};

// The ranks this process is one of (an MpiSession), or nullptr when it was not started by
// mpirun: what ShareOptions::join_ranks wants.
std::unique_ptr<RankGroup> join_mpi_ranks();

}  // namespace advat::lab
