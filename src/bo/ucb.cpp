#include "safeite/bo/ucb.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::bo {

Eigen::VectorXd upper_confidence_bound(const gp::Posterior& posterior, double kappa) {
  if (!(kappa >= 0.0) || !std::isfinite(kappa)) {
    std::ostringstream msg;
    msg << "upper_confidence_bound: kappa = " << kappa << ", expected a finite value >= 0";
    throw InvalidArgument(msg.str());
  }
  if (posterior.mean.size() != posterior.variance.size()) {
    throw InvalidArgument("upper_confidence_bound: posterior mean and variance differ in size");
  }
  return (posterior.mean.array() + kappa * posterior.variance.array().sqrt()).matrix();
}

}  // namespace safeite::bo
