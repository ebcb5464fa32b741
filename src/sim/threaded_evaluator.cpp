#include "safeite/sim/threaded_evaluator.hpp"

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/core/thread_pool.hpp"
#include "safeite/sim/controller.hpp"

namespace safeite::sim {

ThreadedEvaluator::ThreadedEvaluator(const RobotModel& robot, const Damage& damage, int threads)
    : robot_(&robot), damage_(damage) {
  if (threads < 1)
    throw InvalidArgument("ThreadedEvaluator: threads must be >= 1, got " + std::to_string(threads));
  model_ = damage_.apply(robot);
  for (int i = 0; i < threads; ++i) {
    workers_.push_back(std::make_unique<Evaluator>(robot, model_));
    workers_.back()->set_control_latency(damage_.gap().latency_steps());
  }
}

ThreadedEvaluator::~ThreadedEvaluator() = default;

void ThreadedEvaluator::set_duration(double seconds) {
  for (auto& w : workers_) w->set_duration(seconds);
}

std::vector<EvaluationResult> ThreadedEvaluator::evaluate(const std::vector<std::vector<double>>& params,
                                                          std::uint64_t first_eval_index,
                                                          const NoiseConfig& trial_noise,
                                                          std::uint64_t seed) {
  const NoiseConfig noise = damage_.gap().with_sensor_noise(trial_noise);
  noise.validate();
  for (std::size_t i = 0; i < params.size(); ++i) {
    try {
      PeriodicController::validate(robot_->config(), params[i]);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("solution " + std::to_string(i) + " of the batch: " + e.what());
    }
  }
  std::vector<EvaluationResult> results(params.size());
  // Result i depends on i alone (its seed is the global index), not on the worker that ran it.
  ThreadPool(threads()).run(params.size(), [&](std::size_t i, int worker) {
    results[i] = workers_[static_cast<std::size_t>(worker)]->evaluate(params[i], noise,
                                                                      mix_seed(seed, first_eval_index + i));
  });
  return results;
}

}  // namespace safeite::sim
