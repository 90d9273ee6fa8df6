// MPI for `mpirun -n N advat experiment ...`: every rank trains its share of the trials, then
// rank 0 waits for all and writes the tables. Optional: without ADVAT_HAVE_MPI a launch by
// mpirun is refused with a message instead of N processes each training everything.
#pragma once

#include "advat/lab/runner.h"

namespace advat::cli {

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

}  // namespace advat::cli
