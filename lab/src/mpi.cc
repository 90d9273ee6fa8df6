#include "advat/lab/mpi.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include "advat/error.h"

#ifdef ADVAT_HAVE_MPI
// The C API only: Open MPI's deprecated C++ bindings need a library advat does not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace advat::lab {

bool MpiSession::launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef ADVAT_HAVE_MPI

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::wait_for_all() {
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  int done = 0;
  while (true) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

#else

MpiSession::MpiSession() {
  throw Error(
      "started by mpirun, but this advat was built without MPI (install libopenmpi-dev and "
      "reconfigure); use --shard K/N to split a sweep instead");
}
MpiSession::~MpiSession() = default;
void MpiSession::wait_for_all() {}

#endif

std::unique_ptr<RankGroup> join_mpi_ranks() {
  if (!MpiSession::launched_by_mpirun()) return nullptr;
  return std::make_unique<MpiSession>();
}

}  // namespace advat::lab
