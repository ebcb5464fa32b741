#include "cholesky.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::gp {

void validate(const GpOptions& options) {
  if (!(options.noise_variance >= 0.0) || !std::isfinite(options.noise_variance)) {
    std::ostringstream msg;
    msg << "GpOptions: noise_variance = " << options.noise_variance << ", expected a finite value >= 0";
    throw InvalidArgument(msg.str());
  }
  if (!(options.jitter >= 0.0) || !std::isfinite(options.jitter)) {
    std::ostringstream msg;
    msg << "GpOptions: jitter = " << options.jitter << ", expected a finite value >= 0";
    throw InvalidArgument(msg.str());
  }
}

namespace detail {

double extension_pivot(double k_diag, double l_squared_norm, Eigen::Index index) {
  const double d2 = k_diag - l_squared_norm;
  if (!std::isfinite(d2) || !(d2 > kSingularTolerance * k_diag)) {
    std::ostringstream msg;
    msg << "Gaussian process: covariance of the observations is singular at observation " << index
        << " (Cholesky pivot " << d2 << " for diagonal " << k_diag
        << "): a duplicate or near-duplicate input with noise_variance = 0 and jitter = 0?"
        << " Set GpOptions::noise_variance or GpOptions::jitter > 0";
    throw NumericError(msg.str());
  }
  return std::sqrt(d2);
}

Eigen::MatrixXd cholesky_lower(const Eigen::MatrixXd& a) {
  // Plain right-looking loop with our singularity rule (Eigen's LLT only reports negative pivots).
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double ljj = extension_pivot(a(j, j), l.row(j).head(j).squaredNorm(), j);
    l(j, j) = ljj;
    if (j + 1 < n) {
      l.col(j).tail(n - j - 1) =
          (a.col(j).tail(n - j - 1) - l.bottomLeftCorner(n - j - 1, j) * l.row(j).head(j).transpose()) / ljj;
    }
  }
  return l;
}

}  // namespace detail
}  // namespace safeite::gp
