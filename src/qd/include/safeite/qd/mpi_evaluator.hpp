#pragma once
// MPI evaluation backend (target safeite::qd_mpi): rank 0 runs MAP-Elites and hands solutions to
// the worker ranks, which run a caller-supplied EvaluationFunction and send the results back.
// A BatchEvaluator over MpiTaskFarm<solution, Evaluation> (mpi_task_farm.hpp): scheduling is
// dynamic, results are put back in batch order, so an MPI run gives the same archive as a serial
// run with the same seed.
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
#include "safeite/qd/mpi_session.hpp"
#include "safeite/qd/mpi_task_farm.hpp"

namespace safeite::qd {

// An evaluation on the wire.
template <>
struct MpiCodec<Evaluation> {
  static void put(MpiWriter& w, const Evaluation& e);
  static void get(MpiReader& r, Evaluation& e);
};

class MpiEvaluator : public BatchEvaluator {
 public:
  // Collective over `comm`: every rank constructs one. `chunk`: solutions per message (>= 1;
  // larger amortises latency for cheap evaluations, smaller balances load for slow ones).
  MpiEvaluator(MPI_Comm comm, EvaluationFunction function, std::size_t chunk = 1);
  // On rank 0, the farm sends the shutdown message if shutdown() was not called.
  ~MpiEvaluator() override = default;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  bool is_root() const { return farm_.is_root(); }
  int rank() const { return farm_.rank(); }
  int workers() const { return farm_.workers(); }

  // Rank 0 only (StateError elsewhere or after shutdown). With no worker rank, rank 0 evaluates
  // the batch itself. If a worker's function throws, the other results of the batch are still
  // collected (so the protocol stays in step) and then Error("MPI worker rank R failed on
  // evaluation I: <what>") is thrown; the workers keep serving.
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<Evaluation>& results) override;

  // Worker ranks: evaluate until rank 0 sends the shutdown message, then return.
  void serve() { farm_.serve(); }

  // Rank 0: tells every worker to return from serve(). Idempotent.
  void shutdown() { farm_.shutdown(); }

 private:
  static EvaluationFunction checked(EvaluationFunction function);
  MpiTaskFarm<std::vector<double>, Evaluation> farm_;
};

}  // namespace safeite::qd
