#pragma once
// Probability of feasibility  PF(x) = prod_i P(c_i(x) >= 0) = prod_i Phi(mu_i / sigma_i), one independent GP
// per constraint (Gardner et al. 2014; Papaspyros et al. 2016 use one per safety measure). A constraint is
// satisfied when c_i >= 0: model "force <= threshold" as c = threshold - force. Computed as a sum of
// log Phi, so that products of tiny probabilities still differ instead of all underflowing to 0.
// sigma_i = 0 gives log 1 = 0 for mu_i >= 0 and -inf otherwise.

#include <Eigen/Core>
#include <vector>

#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

// log PF over the candidates (N values); every posterior must have the same size N. With no constraint,
// all zeros of size `num_candidates` (PF = 1).
Eigen::VectorXd log_probability_of_feasibility(const std::vector<const gp::Posterior*>& constraints,
                                               Eigen::Index num_candidates);

}  // namespace safeite::bo
