#pragma once
// Evaluates many solutions on several threads: one Evaluator (mjData) per worker, the (damaged)
// mjModel shared read-only. Results are independent of the thread count and of scheduling:
// solution i is evaluated with noise seed mix_seed(seed, first_eval_index + i), so an evaluation
// is identified by its global index, never by the thread that ran it. The threads are those of
// safeite::ThreadPool (core/thread_pool.hpp), with its error rule.

#include <cstdint>
#include <memory>
#include <vector>

#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/evaluator.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::sim {

class ThreadedEvaluator {
 public:
  // Applies `damage` (and its gap) to a copy of the robot's model once (names are validated here:
  // ConfigError).
  // threads >= 1. The RobotModel must outlive the ThreadedEvaluator.
  ThreadedEvaluator(const RobotModel& robot, const Damage& damage = Damage(), int threads = 1);
  ~ThreadedEvaluator();
  ThreadedEvaluator(const ThreadedEvaluator&) = delete;
  ThreadedEvaluator& operator=(const ThreadedEvaluator&) = delete;

  // Evaluates every solution (each validated first: InvalidArgument naming the index), with the
  // damage's gap (its latency, and its sensor noise added to `noise` when that is on). If an
  // evaluation throws, no further one is started and its exception is rethrown once every worker
  // has stopped (ThreadPool's rule).
  std::vector<EvaluationResult> evaluate(const std::vector<std::vector<double>>& params,
                                         std::uint64_t first_eval_index = 0, const NoiseConfig& noise = {},
                                         std::uint64_t seed = 0);
  // Episode duration override for every worker (s); <= 0 restores the robot file's value.
  void set_duration(double seconds);

  int threads() const { return static_cast<int>(workers_.size()); }
  const RobotModel& robot() const { return *robot_; }
  const Damage& damage() const { return damage_; }
  const ModelPtr& model() const { return model_; }

 private:
  const RobotModel* robot_;
  Damage damage_;
  ModelPtr model_;
  std::vector<std::unique_ptr<Evaluator>> workers_;
};

}  // namespace safeite::sim
