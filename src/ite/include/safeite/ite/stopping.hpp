#pragma once
// When an adaptation stops: after a fixed budget of trials (the paper's
// protocol: 30), or by IT&E's rule (Cully et al. 2015: stop once the best
// observation reaches alpha x the maximum predicted value), whichever fires
// first. Works on plain numbers, so it is independent of the models.
//
// For the safety-aware algorithms the best observation is the best *safe* one, and the maximum
// runs by default over the cells predicted safe (MaxOver::kPredictedSafe): compared with the
// fastest cell of any safety, a safe gait seldom reaches the bar (on the hexapod the rule fired in
// 5 of sIT&E's 660 runs, docs/results-hexapod.md).

#include <optional>
#include <string>

namespace safeite::ite {

// The cells whose predicted speeds the ratio rule's maximum runs over. kPredictedSafe: the cells
// whose probability of satisfying every constraint is at least one half; for IT&E, which has no
// constraint model, every cell. kAll: every cell, whatever the algorithm (Cully et al.'s rule as
// stated, and how logs written before the choice existed read back).
enum class MaxOver { kAll, kPredictedSafe };
const char* to_string(MaxOver m);                 // "all", "predicted_safe"
MaxOver parse_max_over(const std::string& text);  // throws InvalidArgument naming the choices

struct StoppingConfig {
  int max_trials = 30;                         // budget, >= 1
  bool ratio_rule = true;                      // IT&E's rule on/off
  double alpha = 0.9;                          // ratio of the rule, > 0
  MaxOver max_over = MaxOver::kPredictedSafe;  // the ratio rule's maximum

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct StopInput {
  int trials_done = 0;
  // The best observation so far, in the same units as max_predicted. For the
  // safety-aware algorithms pass the best *safe* observation (an unsafe fast
  // trial must not end the search); nullopt when there is none yet.
  std::optional<double> best_observation;
  // The maximum predicted value (e.g. of the speed GP's mean over the map); nullopt if unknown
  // (or no cell is predicted safe).
  std::optional<double> max_predicted;
  // What max_predicted is the maximum of, for the stop reason.
  const char* max_label = "max predicted";
};

enum class StopKind { kContinue, kBudget, kRatio };

struct StopDecision {
  StopKind kind = StopKind::kContinue;
  std::string reason;  // empty while continuing, else e.g. "budget: 30 of 30 trials done"
  bool stop() const { return kind != StopKind::kContinue; }
};

// Evaluates the rules after a trial. The ratio rule is tested first, so when
// both fire on the same trial the reason names the ratio rule.
StopDecision should_stop(const StoppingConfig& config, const StopInput& input);

}  // namespace safeite::ite
