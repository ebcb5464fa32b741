#pragma once
// Numerical conventions shared by GaussianProcess and CandidateGp.
//
// The covariance of the observations is  K(X, X) + (noise_variance + jitter * s_f^2) I.
// - noise_variance is s_n^2, the variance of the observation noise (limbo's `noise`; the safe-ite paper's
//   0.01, IT&E's 0.001). It is in squared observation units: normalise observations (see docs/gp.md).
// - jitter is a relative diagonal term (times the kernel's signal variance s_f^2), always added, so that
//   noise-free GPs with duplicate inputs stay positive definite. It is the same in a full refit and in the
//   incremental update, so both factorise the same matrix. Set it to 0 to factorise exactly
//   K + s_n^2 I: then a singular matrix (zero noise and a duplicate input) throws NumericError.
// - A Cholesky pivot d^2 <= kSingularTolerance * (diagonal entry) is treated as singular and throws
//   NumericError naming the observation, instead of returning garbage.
// Posterior variances are of the latent function f (no noise added) and are clamped at 0 from below.

namespace safeite::gp {

struct GpOptions {
  double noise_variance = 0.01;
  double jitter = 1e-10;
};

inline constexpr double kSingularTolerance = 1e-13;

// Throws InvalidArgument unless both values are finite and >= 0.
void validate(const GpOptions& options);

}  // namespace safeite::gp
