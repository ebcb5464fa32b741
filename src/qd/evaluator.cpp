#include "safeite/qd/evaluator.hpp"

#include "safeite/core/error.hpp"

namespace safeite::qd {

SerialEvaluator::SerialEvaluator(EvaluationFunction function) : function_(std::move(function)) {
  if (!function_) throw InvalidArgument("SerialEvaluator: empty evaluation function");
}

void SerialEvaluator::evaluate(const std::vector<std::vector<double>>& solutions,
                               std::uint64_t first_eval_index, std::vector<Evaluation>& results) {
  results.resize(solutions.size());
  for (std::size_t i = 0; i < solutions.size(); ++i)
    results[i] = function_(solutions[i], first_eval_index + i);
}

}  // namespace safeite::qd
