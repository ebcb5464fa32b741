#include "safeite/bo/normal.hpp"

#include <cmath>
#include <limits>

namespace safeite::bo {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
constexpr double kHalfLog2Pi = 0.91893853320467274178;
// Below this z the direct formulas give way to asymptotic series (erfc is still accurate to about -37, and
// at 25 the series converge to double precision in a dozen terms).
constexpr double kTail = -25.0;

// sum_{k>=1} (-1)^k (2k-1)!! / t^(2k): Phi(-t) = phi(t)/t (1 + mills_series(t)).
double mills_series(double t) {
  const double inv_t2 = 1.0 / (t * t);
  double term = 1.0, sum = 0.0;
  for (int k = 1; k < 40; ++k) {
    term *= -(2.0 * k - 1.0) * inv_t2;
    sum += term;
    if (std::abs(term) < 1e-17 * (1.0 + std::abs(sum))) break;
  }
  return sum;
}

// sum_{k>=2} (-1)^(k+1) (2k-1)!! / t^(2k-2): h(-t) = phi(t)/t^2 (1 + h_series(t)).
double h_series(double t) {
  const double inv_t2 = 1.0 / (t * t);
  double term = 1.0, sum = 0.0;
  for (int k = 2; k < 40; ++k) {
    term *= -(2.0 * k - 1.0) * inv_t2;
    sum += term;
    if (std::abs(term) < 1e-17 * (1.0 + std::abs(sum))) break;
  }
  return sum;
}

}  // namespace

double normal_pdf(double z) { return kInvSqrt2Pi * std::exp(-0.5 * z * z); }

double normal_cdf(double z) { return 0.5 * std::erfc(-z * kInvSqrt2); }

double log_normal_pdf(double z) { return -0.5 * z * z - kHalfLog2Pi; }

double log_normal_cdf(double z) {
  if (std::isnan(z)) return z;
  if (z > 5.0) return std::log1p(-0.5 * std::erfc(z * kInvSqrt2));
  if (z > kTail) return std::log(0.5 * std::erfc(-z * kInvSqrt2));
  if (z == -std::numeric_limits<double>::infinity()) return z;
  const double t = -z;
  return log_normal_pdf(z) - std::log(t) + std::log1p(mills_series(t));
}

double ei_h(double z) {
  if (z > -1.0) return normal_pdf(z) + z * normal_cdf(z);
  return std::exp(log_ei_h(z));
}

double log_ei_h(double z) {
  if (std::isnan(z)) return z;
  if (z > -1.0) return std::log(normal_pdf(z) + z * normal_cdf(z));
  if (z == -std::numeric_limits<double>::infinity()) return z;
  const double t = -z;
  if (z > kTail) {
    // h = phi(z) (1 - t R(t)), R(t) = Phi(-t) / phi(t) the Mills ratio; relative error about t^2 eps.
    const double mills = normal_cdf(z) / normal_pdf(z);
    return log_normal_pdf(z) + std::log1p(-t * mills);
  }
  return log_normal_pdf(z) - 2.0 * std::log(t) + std::log1p(h_series(t));
}

}  // namespace safeite::bo
