#pragma once
// A Gaussian process over a FIXED finite candidate set (the cells of a behavior-performance map), with one
// prior mean value per candidate (the map's value: the IT&E mean of Cully et al. 2015,
//   m(x) = M(x) + k(x, X) (K + s_n^2 I)^-1 (y - M(X)) ),
// kept up to date incrementally. This is the model of the adaptation loop (IT&E, MO-IT&E, sIT&E).
//
// State after n observations, with L L^T = K(X, X) + (s_n^2 + jitter s_f^2) I (gp_options.hpp):
//   V    = L^-1 K(X, C)             n x N whitened cross-covariance, stored row by row (each row contiguous)
//   beta = L^-1 (y - m(X))           n
//   mean = M + V^T beta,  variance = s_f^2 - colwise |V|^2      over all N candidates
// Adding observation n+1 extends L by one row l = L^-1 k(X, x) and pivot d (O(n^2)), V by one row
//   v = (k(x, C) - V^T l) / d        (one kernel row: N squared distances and N exps; one O(nN) product)
// and beta by one entry b = (r - l.beta) / d; earlier rows of V and entries of beta do not change, so
//   mean += b v,  variance -= v^2                                                 (O(N))
// (Rasmussen & Williams 2006, sec. 2.2 and app. A.4; the same factorisation as a full refit, so the
// incremental posterior equals GaussianProcess::fit + predict to rounding.)
//
// Memory: N doubles per observation (100,000 cells x 50 observations = 40 MB).
// The kernel is fixed for the lifetime of the object (candidates are stored pre-scaled by 1/l): to change
// hyperparameters, build a new CandidateGp and replay the observations.

#include <Eigen/Core>
#include <vector>

#include "safeite/gp/gp_options.hpp"
#include "safeite/gp/kernel.hpp"
#include "safeite/gp/mean.hpp"
#include "safeite/gp/posterior.hpp"

namespace safeite::gp {

class CandidateGp {
 public:
  // candidates: N x d, one cell per row (typically cell centres or descriptors in [0,1]^d);
  // prior_mean: the map prior M, N values.
  CandidateGp(Kernel kernel, const Eigen::MatrixXd& candidates, Eigen::VectorXd prior_mean,
              GpOptions options = {});
  CandidateGp(Kernel kernel, const Eigen::MatrixXd& candidates, const MapPriorMean& prior_mean,
              GpOptions options = {})
      : CandidateGp(std::move(kernel), candidates, prior_mean.values(), options) {}

  // Pre-allocates storage for this many observations (optional; storage otherwise grows geometrically).
  void reserve(Eigen::Index max_observations);

  // Observation y at candidate `cell` (its prior mean is prior_mean()[cell]). O(n^2 + nN).
  void observe(Eigen::Index cell, double y);
  // Observation y at an arbitrary input x (d values) whose prior mean is prior_mean_at_x. O(n^2 + nN).
  void observe_input(const Eigen::VectorXd& x, double prior_mean_at_x, double y);
  // Undoes the last observation in O(N) (posterior restored to rounding). Throws StateError if none.
  void remove_last_observation();
  // Drops every observation: the posterior is the prior again.
  void clear();

  // Posterior over all N candidates, always up to date (no work on call).
  const Posterior& posterior() const { return posterior_; }
  // Posterior covariance between every candidate and candidate `cell` (N values; entry `cell` is its
  // variance): k(C, x) - V^T V[:, cell], O(nN). SafeOpt's expanders use it for hypothetical updates.
  Eigen::VectorXd posterior_covariance(Eigen::Index cell) const;
  // Posterior at arbitrary inputs (rows of xq, m x d) with their prior mean values (m), in matrix form.
  Posterior predict(const Eigen::MatrixXd& xq, const Eigen::VectorXd& prior_mean) const;

  // log p(y | X) under this GP's prior (mean M, kernel, noise): -|beta|^2 / 2 - sum log L_ii - n log(2 pi) /
  // 2, O(n); 0 without observations. MLEI (Pautrat et al. 2018) weighs several priors by it.
  double log_marginal_likelihood() const;

  const Kernel& kernel() const { return kernel_; }
  const GpOptions& options() const { return options_; }
  const Eigen::VectorXd& prior_mean() const { return prior_; }
  Eigen::Index num_candidates() const { return prior_.size(); }
  Eigen::Index dimension() const { return scaled_candidates_.cols(); }
  Eigen::Index num_observations() const { return n_; }
  // Candidate index of observation i, or -1 if it was made at an arbitrary input.
  Eigen::Index observation_cell(Eigen::Index i) const;
  double observation_value(Eigen::Index i) const;

 private:
  void append(const double* scaled_x, double prior_mean, double y, Eigen::Index cell);
  void grow(Eigen::Index capacity);
  double diagonal() const;

  Kernel kernel_;
  GpOptions options_;
  Eigen::VectorXd inv_length_scales_;
  Eigen::MatrixXd scaled_candidates_;  // N x d column-major: one contiguous column per input dimension
  Eigen::VectorXd prior_;

  Eigen::Index n_ = 0;
  Eigen::Index capacity_ = 0;
  std::vector<double> scaled_inputs_;  // n x d, one contiguous point per observation
  std::vector<double> values_;         // y
  std::vector<double> residuals_;      // y - m(x)
  std::vector<Eigen::Index> cells_;
  Eigen::MatrixXd l_;      // capacity x capacity, lower-triangular top-left n x n in use
  Eigen::VectorXd beta_;   // capacity, first n in use
  std::vector<double> v_;  // n rows of N: row j of V at v_[j * N]
  Posterior posterior_;
};

}  // namespace safeite::gp
