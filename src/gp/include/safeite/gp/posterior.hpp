#pragma once
// Marginal Gaussian posterior at a set of points (the candidate cells, or a batch of query inputs):
// f(x_i) ~ N(mean[i], variance[i]). Acquisition functions (safeite::bo) consume it.

#include <Eigen/Core>

namespace safeite::gp {

struct Posterior {
  Eigen::VectorXd mean;      // mu(x_i), in the units of the observations
  Eigen::VectorXd variance;  // sigma^2(x_i) of the latent f (noise-free), >= 0 (rounding is clamped at 0)

  Eigen::Index size() const { return mean.size(); }
  Eigen::VectorXd stddev() const { return variance.cwiseSqrt(); }
};

}  // namespace safeite::gp
