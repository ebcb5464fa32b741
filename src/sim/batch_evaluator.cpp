#include "safeite/sim/batch_evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/sim/controller.hpp"

namespace safeite::sim {

BatchEvaluator::BatchEvaluator(const Robot& robot, const Damage& damage, int threads)
    : robot_(&robot), damage_(damage) {
  if (threads < 1)
    throw InvalidArgument("BatchEvaluator: threads must be >= 1, got " + std::to_string(threads));
  model_ = damage_.apply(robot);
  for (int i = 0; i < threads; ++i) workers_.push_back(std::make_unique<Evaluator>(robot, model_));
}

BatchEvaluator::~BatchEvaluator() = default;

void BatchEvaluator::set_duration(double seconds) {
  for (auto& w : workers_) w->set_duration(seconds);
}

std::vector<EvaluationResult> BatchEvaluator::evaluate(const std::vector<std::vector<double>>& params,
                                                       std::uint64_t first_eval_index,
                                                       const NoiseConfig& noise, std::uint64_t seed) {
  noise.validate();
  for (std::size_t i = 0; i < params.size(); ++i) {
    try {
      PeriodicController::validate(robot_->config(), params[i]);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("solution " + std::to_string(i) + " of the batch: " + e.what());
    }
  }
  std::vector<EvaluationResult> results(params.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](Evaluator& ev) {
    for (std::size_t i = next++; i < params.size(); i = next++) {
      try {
        results[i] = ev.evaluate(params[i], noise, mix_seed(seed, first_eval_index + i));
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  const std::size_t n_threads = std::min(workers_.size(), std::max<std::size_t>(params.size(), 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(work, std::ref(*workers_[t]));
  work(*workers_[0]);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace safeite::sim
