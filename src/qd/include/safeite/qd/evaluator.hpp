#pragma once
// The generic evaluation interface between MAP-Elites and whatever evaluates solutions (the
// planar arm, a simulated robot on threads, MPI ranks, a real robot). Nothing here knows what a
// solution means.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace safeite::qd {

// The outcome of evaluating one solution.
struct Evaluation {
  double objective = 0.0;
  std::vector<double> descriptor;  // descriptor_dim values (grid coordinates, unclipped)
  std::vector<double> measures;    // measure_dim values, in the archive's measure_names order
  // false: the evaluation failed (robot fell, simulation diverged); it is counted and never archived.
  bool valid = true;
  std::string reason;  // why it is invalid (short, stable text: it is tallied)
};

// Evaluates batches. Implementations may evaluate in parallel but must write results in the
// order of the solutions, and any randomness must depend on the eval index, not on timing, so
// that a run is reproducible whatever the number of threads or ranks.
class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // Evaluates solutions[i] as evaluation number first_eval_index + i into results[i]. The
  // implementation resizes `results` to solutions.size(); it may reuse the vectors already in
  // `results` (MAP-Elites passes the same vector every batch) to avoid allocations.
  virtual void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                        std::vector<Evaluation>& results) = 0;
};

// Evaluates one solution; used by SerialEvaluator and by the MPI workers.
using EvaluationFunction =
    std::function<Evaluation(const std::vector<double>& solution, std::uint64_t eval_index)>;

// Calls an EvaluationFunction on each solution in turn, on the calling thread.
class SerialEvaluator : public BatchEvaluator {
 public:
  explicit SerialEvaluator(EvaluationFunction function);
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<Evaluation>& results) override;

 private:
  EvaluationFunction function_;
};

}  // namespace safeite::qd
