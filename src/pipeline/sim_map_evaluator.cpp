#include "safeite/pipeline/sim_map_evaluator.hpp"

#include <algorithm>
#include <thread>

#include "safeite/pipeline/measures.hpp"

namespace safeite::pipeline {

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

SimMapEvaluator::SimMapEvaluator(const sim::RobotModel& robot, const sim::Damage& conditions,
                                 const qd::ArchiveConfig& archive, int threads, double duration)
    : robot_(robot), archive_(archive), batch_(robot, conditions, resolve_threads(threads)) {
  if (duration > 0) batch_.set_duration(duration);
}

void SimMapEvaluator::evaluate(const std::vector<std::vector<double>>& solutions,
                               std::uint64_t first_eval_index, std::vector<qd::Evaluation>& results) {
  const auto sim_results = batch_.evaluate(solutions, first_eval_index);
  results.resize(sim_results.size());
  for (std::size_t i = 0; i < sim_results.size(); ++i)
    results[i] = to_evaluation(sim_results[i], robot_, archive_);
}

}  // namespace safeite::pipeline
