#include "safeite/bo/feasibility.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "safeite/bo/normal.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {

Eigen::VectorXd log_probability_of_feasibility(const std::vector<const gp::Posterior*>& constraints,
                                               Eigen::Index num_candidates) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(num_candidates);
  for (std::size_t c = 0; c < constraints.size(); ++c) {
    const gp::Posterior* p = constraints[c];
    if (p == nullptr) throw InvalidArgument("log_probability_of_feasibility: constraint posterior is null");
    if (p->mean.size() != num_candidates || p->variance.size() != num_candidates) {
      std::ostringstream msg;
      msg << "log_probability_of_feasibility: constraint " << c << " has " << p->mean.size() << " means and "
          << p->variance.size() << " variances, expected " << num_candidates;
      throw InvalidArgument(msg.str());
    }
    for (Eigen::Index i = 0; i < num_candidates; ++i) {
      const double sigma = std::sqrt(p->variance[i]);
      const double mu = p->mean[i];
      out[i] += sigma > 0.0 ? log_normal_cdf(mu / sigma)
                            : (mu >= 0.0 ? 0.0 : -std::numeric_limits<double>::infinity());
    }
  }
  return out;
}

}  // namespace safeite::bo
