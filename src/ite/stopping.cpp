#include "safeite/ite/stopping.hpp"

#include <cmath>
#include <cstdio>

#include "safeite/core/error.hpp"

namespace safeite::ite {

const char* to_string(MaxOver m) { return m == MaxOver::kAll ? "all" : "predicted_safe"; }

MaxOver parse_max_over(const std::string& text) {
  if (text == "all") return MaxOver::kAll;
  if (text == "predicted_safe") return MaxOver::kPredictedSafe;
  throw InvalidArgument("stopping: max_over must be 'all' or 'predicted_safe', got '" + text + "'");
}

void StoppingConfig::validate() const {
  if (max_trials < 1) {
    throw InvalidArgument("stopping: max_trials must be >= 1, got " + std::to_string(max_trials));
  }
  if (!std::isfinite(alpha) || alpha <= 0.0) {
    throw InvalidArgument("stopping: alpha must be a positive number, got " + std::to_string(alpha));
  }
}

StopDecision should_stop(const StoppingConfig& config, const StopInput& input) {
  config.validate();
  if (input.trials_done < 0) throw InvalidArgument("stopping: trials_done must be >= 0");
  const bool have_best = input.best_observation.has_value();
  const bool have_max = input.max_predicted.has_value();
  if ((have_best && !std::isfinite(*input.best_observation)) ||
      (have_max && !std::isfinite(*input.max_predicted))) {
    throw InvalidArgument("stopping: best_observation and max_predicted must be finite");
  }
  StopDecision d;
  if (config.ratio_rule && have_best && have_max) {
    const double bar = config.alpha * *input.max_predicted;
    if (*input.best_observation >= bar) {
      char text[200];
      std::snprintf(text, sizeof text, "ratio: best observation %.6g >= %.6g x %s %.6g (after %d trials)",
                    *input.best_observation, config.alpha, input.max_label, *input.max_predicted,
                    input.trials_done);
      d.kind = StopKind::kRatio;
      d.reason = text;
      return d;
    }
  }
  if (input.trials_done >= config.max_trials) {
    d.kind = StopKind::kBudget;
    d.reason = "budget: " + std::to_string(input.trials_done) + " of " + std::to_string(config.max_trials) +
               " trials done";
  }
  return d;
}

}  // namespace safeite::ite
