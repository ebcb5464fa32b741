#pragma once
// The MPI session of a process (target safeite::qd_mpi), shared by MpiTaskFarm and MpiEvaluator.

#include <mpi.h>

namespace safeite::qd {

// MPI_Init_thread (MPI_THREAD_FUNNELED) / MPI_Finalize, once per process. Destroyed while an
// exception unwinds: on a worker rank it calls MPI_Abort (rank 0 would otherwise wait for that
// worker forever); on rank 0 it sends the stop message to every worker first, so that the
// workers leave serve() and the error reaches the user instead of a hang.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace safeite::qd
