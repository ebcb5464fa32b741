#pragma once
// Expected improvement with constraints (Gardner et al. 2014, "Bayesian optimization with inequality
// constraints"; the acquisition of sIT&E, Papaspyros et al. 2016):
//   ECI(x) = EI(x; f*) * prod_i P(c_i(x) >= 0),
// f* = the best FEASIBLE observation (Incumbent). While no observation is feasible, the acquisition is
// PF(x) alone. Scores are returned in log space, log ECI = log EI + sum_i log Phi(mu_i / sigma_i), so that
// candidates whose EI and PF are tiny stay ordered instead of tying at 0.
// Unlike limbo's experimental ECI, the incumbent is an observation (not the GP mean), constraint GPs are
// continuous (not binary with a fixed threshold), and ALL constraints enter the product.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "safeite/bo/argmax.hpp"
#include "safeite/bo/incumbent.hpp"
#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

struct ConstrainedEiScores {
  Eigen::VectorXd log_score;        // log ECI (or log PF when feasibility_only), N values, may be -inf
  Eigen::VectorXd log_feasibility;  // log PF, N values
  bool feasibility_only = false;    // true iff the incumbent was Incumbent::none()
};

// objective: posterior of the objective (maximised); constraints: one posterior per constraint (c_i >= 0 is
// safe), each of the objective's size.
ConstrainedEiScores constrained_expected_improvement(const gp::Posterior& objective,
                                                     const std::vector<const gp::Posterior*>& constraints,
                                                     const Incumbent& incumbent);

struct ConstrainedSelectionOptions {
  // Threshold mode: only candidates with PF >= 1 - delta are eligible (argmax_with_feasibility_threshold).
  // Unset: plain argmax of ECI.
  std::optional<double> delta;
};

// The whole step: scores, then argmax over the non-excluded candidates (threshold mode if set). The result
// carries feasibility_only and threshold_fallback.
Selection select_constrained_expected_improvement(const gp::Posterior& objective,
                                                  const std::vector<const gp::Posterior*>& constraints,
                                                  const Incumbent& incumbent,
                                                  const ConstrainedSelectionOptions& options = {},
                                                  const std::vector<bool>& excluded = {});

}  // namespace safeite::bo
