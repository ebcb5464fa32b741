#pragma once
// Internal helpers for the Cholesky factors of GaussianProcess and CandidateGp.

#include <Eigen/Core>

#include "safeite/gp/gp_options.hpp"

namespace safeite::gp::detail {

// New diagonal entry of L when appending an observation with kernel diagonal `k_diag` (noise and jitter
// included) and new off-diagonal row `l` = L^-1 k(X, x): sqrt(k_diag - |l|^2). Throws NumericError if the
// pivot is not positive beyond kSingularTolerance; `index` names the observation in the message.
double extension_pivot(double k_diag, double l_squared_norm, Eigen::Index index);

// Dense factor L of a (n x n) symmetric matrix, with the same singularity rule.
Eigen::MatrixXd cholesky_lower(const Eigen::MatrixXd& a);

}  // namespace safeite::gp::detail
