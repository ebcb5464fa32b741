#pragma once
// MPI evaluation backend (target safeite::qd_mpi): rank 0 runs MAP-Elites and hands solutions to
// the worker ranks, which run a caller-supplied EvaluationFunction and send the results back.
// Scheduling is dynamic (a chunk of solutions at a time to whichever worker is free); results are
// put back in batch order, so an MPI run gives the same archive as a serial run with the same seed.
//
//   safeite::qd::MpiSession mpi(argc, argv);
//   safeite::qd::MpiEvaluator evaluator(MPI_COMM_WORLD, function);
//   if (!evaluator.is_root()) { evaluator.serve(); return 0; }   // workers
//   ... run_map_elites(map_elites, evaluator, options) ...      // rank 0
//   evaluator.shutdown();
//
// Only rank 0 should write files (HDF5 1.10 locks them; see docs/cluster.md).

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "safeite/qd/evaluator.hpp"

namespace safeite::qd {

// MPI_Init_thread (MPI_THREAD_FUNNELED) / MPI_Finalize, once per process. Destroyed while an
// exception unwinds: on a worker rank it calls MPI_Abort (rank 0 would otherwise wait for that
// worker forever); on rank 0 it sends the shutdown message to every worker first, so that the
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

// True if the process was started by mpirun/mpiexec/srun (OpenMPI, PMI or PMIx variables).
bool launched_by_mpi_launcher();

class MpiEvaluator : public BatchEvaluator {
 public:
  // Collective over `comm`: every rank constructs one. `chunk`: solutions per message (>= 1;
  // larger amortises latency for cheap evaluations, smaller balances load for slow ones).
  MpiEvaluator(MPI_Comm comm, EvaluationFunction function, std::size_t chunk = 1);
  // On rank 0, sends the shutdown message if shutdown() was not called.
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  bool is_root() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int workers() const { return size_ - 1; }

  // Rank 0 only (StateError elsewhere or after shutdown). With no worker rank, rank 0 evaluates
  // the batch itself. If a worker's function throws, the other results of the batch are still
  // collected (so the protocol stays in step) and then Error("MPI worker rank R failed on
  // evaluation I: <what>") is thrown; the workers keep serving.
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<Evaluation>& results) override;

  // Worker ranks: evaluate until rank 0 sends the shutdown message, then return.
  void serve();

  // Rank 0: tells every worker to return from serve(). Idempotent.
  void shutdown();

 private:
  MPI_Comm comm_;
  EvaluationFunction function_;
  std::size_t chunk_;
  int rank_ = 0;
  int size_ = 1;
  bool shut_down_ = false;
};

}  // namespace safeite::qd
