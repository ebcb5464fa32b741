#pragma once
// A Gaussian process over arbitrary inputs (Rasmussen & Williams 2006, algorithm 2.1), with a prior mean
// given as values at the inputs (a ConstantMean, a map's cell values, or anything else):
//   mu(x*)      = m(x*) + v*^T beta,           beta = L^-1 (y - m(X))
//   sigma^2(x*) = k(x*, x*) - v*^T v*,         v*   = L^-1 k(X, x*)
// where L L^T = K(X, X) + (s_n^2 + jitter s_f^2) I (see gp_options.hpp).
//
// fit() refactorises from scratch (O(n^3)); add_observation() extends the factor by one row (O(n^2)).
// It is the reference implementation for the incremental CandidateGp and the model that
// fit_hyperparameters() optimises; the adaptation loop itself uses CandidateGp.

#include <Eigen/Core>

#include "safeite/gp/gp_options.hpp"
#include "safeite/gp/kernel.hpp"
#include "safeite/gp/mean.hpp"
#include "safeite/gp/posterior.hpp"

namespace safeite::gp {

class GaussianProcess {
 public:
  explicit GaussianProcess(Kernel kernel, GpOptions options = {});

  // Replaces all observations. x: n x d (one input per row), y: n observations, prior_mean: m(X), n values.
  void fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& prior_mean);
  void fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const ConstantMean& mean);

  // Appends one observation y at input x with prior mean value m(x): rank-1 extension of L in O(n^2).
  void add_observation(const Eigen::VectorXd& x, double y, double prior_mean);

  // Posterior at the rows of xq (m x d) with prior mean values m(xq) (m values), in matrix form.
  Posterior predict(const Eigen::MatrixXd& xq, const Eigen::VectorXd& prior_mean) const;
  Posterior predict(const Eigen::MatrixXd& xq, const ConstantMean& mean) const;

  // log p(y | X) = -1/2 r^T K^-1 r - sum_i log L_ii - n/2 log(2 pi), r = y - m(X) (R&W eq. 2.30).
  double log_marginal_likelihood() const;
  // Gradient of log_marginal_likelihood() with respect to [kernel.log_params(), log noise_variance]
  // (R&W eq. 5.9). The last entry is 0 when noise_variance == 0 (it cannot be moved in log space).
  Eigen::VectorXd log_marginal_likelihood_gradient() const;

  const Kernel& kernel() const { return kernel_; }
  const GpOptions& options() const { return options_; }
  Eigen::Index num_observations() const { return x_.rows(); }
  Eigen::Index dimension() const { return x_.cols(); }
  const Eigen::MatrixXd& inputs() const { return x_; }
  const Eigen::VectorXd& observations() const { return y_; }
  // Lower Cholesky factor L of the observations' covariance (n x n).
  const Eigen::MatrixXd& cholesky_factor() const { return l_; }

 private:
  double diagonal() const {
    return kernel_.diagonal() + options_.noise_variance + options_.jitter * kernel_.signal_variance();
  }

  Kernel kernel_;
  GpOptions options_;
  Eigen::MatrixXd x_;
  Eigen::VectorXd y_;
  Eigen::VectorXd residual_;  // y - m(X)
  Eigen::MatrixXd l_;
  Eigen::VectorXd beta_;  // L^-1 residual
};

}  // namespace safeite::gp
