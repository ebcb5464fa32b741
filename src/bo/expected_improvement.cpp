#include "safeite/bo/expected_improvement.hpp"

#include <cmath>
#include <limits>

#include "safeite/bo/normal.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {
namespace {

void check(const gp::Posterior& posterior, double incumbent, const char* what) {
  if (!std::isfinite(incumbent)) throw InvalidArgument(std::string(what) + ": incumbent is not finite");
  if (posterior.mean.size() != posterior.variance.size()) {
    throw InvalidArgument(std::string(what) + ": posterior mean and variance differ in size");
  }
}

}  // namespace

double expected_improvement(double mu, double sigma, double incumbent) {
  if (sigma <= 0.0) return std::max(mu - incumbent, 0.0);
  return sigma * ei_h((mu - incumbent) / sigma);
}

double log_expected_improvement(double mu, double sigma, double incumbent) {
  if (sigma <= 0.0) {
    return mu > incumbent ? std::log(mu - incumbent) : -std::numeric_limits<double>::infinity();
  }
  return std::log(sigma) + log_ei_h((mu - incumbent) / sigma);
}

Eigen::VectorXd expected_improvement(const gp::Posterior& posterior, double incumbent) {
  check(posterior, incumbent, "expected_improvement");
  Eigen::VectorXd out(posterior.size());
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    out[i] = expected_improvement(posterior.mean[i], std::sqrt(posterior.variance[i]), incumbent);
  }
  return out;
}

Eigen::VectorXd log_expected_improvement(const gp::Posterior& posterior, double incumbent) {
  check(posterior, incumbent, "log_expected_improvement");
  Eigen::VectorXd out(posterior.size());
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    out[i] = log_expected_improvement(posterior.mean[i], std::sqrt(posterior.variance[i]), incumbent);
  }
  return out;
}

}  // namespace safeite::bo
