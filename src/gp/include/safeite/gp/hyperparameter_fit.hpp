#pragma once
// Hyperparameter fitting by maximum marginal likelihood (Rasmussen & Williams 2006, sec. 5.4.1): a separate
// step, not part of the adaptation loop. Parameters are optimised in log space (length-scales, signal
// variance and, unless fixed, noise variance) with iRprop+ (Igel & Huesken 2000; limbo's default), a
// gradient-sign method that needs no line search, from the initial kernel plus random restarts drawn
// uniformly in the log-space bounds from an explicit Rng.

#include <Eigen/Core>

#include "safeite/core/rng.hpp"
#include "safeite/gp/gp_options.hpp"
#include "safeite/gp/kernel.hpp"

namespace safeite::gp {

struct FitOptions {
  int restarts = 5;       // random starts in addition to the initial kernel
  int iterations = 200;   // iRprop+ steps per start
  bool fit_noise = true;  // false: keep GpOptions::noise_variance fixed
  double min_length_scale = 1e-3, max_length_scale = 1e2;
  double min_signal_variance = 1e-4, max_signal_variance = 1e4;
  double min_noise_variance = 1e-8, max_noise_variance = 1e2;
};

struct FitResult {
  Kernel kernel;
  GpOptions options;               // noise_variance fitted (or kept); jitter unchanged
  double log_marginal_likelihood;  // at the returned hyperparameters
  int starts_failed = 0;           // starts whose every evaluation hit a singular matrix
};

// x: n x d inputs, y: n observations, prior_mean: m(X). Throws InvalidArgument on bad sizes/options and
// NumericError if no start could evaluate the likelihood.
FitResult fit_hyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                              const Eigen::VectorXd& prior_mean, const Kernel& initial,
                              const GpOptions& options, const FitOptions& fit, Rng& rng);

}  // namespace safeite::gp
