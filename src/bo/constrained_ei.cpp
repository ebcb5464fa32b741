#include "safeite/bo/constrained_ei.hpp"

#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/feasibility.hpp"

namespace safeite::bo {

ConstrainedEiScores constrained_expected_improvement(const gp::Posterior& objective,
                                                     const std::vector<const gp::Posterior*>& constraints,
                                                     const Incumbent& incumbent) {
  ConstrainedEiScores out;
  out.log_feasibility = log_probability_of_feasibility(constraints, objective.size());
  out.feasibility_only = !incumbent.has_value();
  if (out.feasibility_only) {
    out.log_score = out.log_feasibility;
  } else {
    out.log_score = log_expected_improvement(objective, incumbent.value()) + out.log_feasibility;
  }
  return out;
}

Selection select_constrained_expected_improvement(const gp::Posterior& objective,
                                                  const std::vector<const gp::Posterior*>& constraints,
                                                  const Incumbent& incumbent,
                                                  const ConstrainedSelectionOptions& options,
                                                  const std::vector<bool>& excluded) {
  const ConstrainedEiScores scores = constrained_expected_improvement(objective, constraints, incumbent);
  Selection s = options.delta ? argmax_with_feasibility_threshold(scores.log_score, scores.log_feasibility,
                                                                  *options.delta, excluded)
                              : argmax(scores.log_score, excluded);
  s.feasibility_only = scores.feasibility_only;
  return s;
}

}  // namespace safeite::bo
