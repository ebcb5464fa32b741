#pragma once
// Upper confidence bound  UCB(x) = mu(x) + kappa sigma(x)  (Srinivas et al. 2010, "Gaussian process
// optimization in the bandit setting"). IT&E (Cully et al. 2015) uses kappa = 0.05 with the map prior.

#include <Eigen/Core>

#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

// One score per candidate of `posterior` (N values). kappa: finite, >= 0.
Eigen::VectorXd upper_confidence_bound(const gp::Posterior& posterior, double kappa);

}  // namespace safeite::bo
