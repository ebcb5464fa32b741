#include "safeite/bo/ehvi.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/pareto.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {

gp::Posterior negated(const gp::Posterior& posterior) {
  return gp::Posterior{-posterior.mean, posterior.variance};
}

ExpectedHypervolumeImprovement2d::ExpectedHypervolumeImprovement2d(const Eigen::MatrixXd& observed,
                                                                   const Eigen::Vector2d& reference)
    : reference_(reference) {
  if (!reference.allFinite())
    throw InvalidArgument("ExpectedHypervolumeImprovement2d: reference is not finite");
  if (observed.rows() > 0 && observed.cols() != 2) {
    std::ostringstream msg;
    msg << "ExpectedHypervolumeImprovement2d: observed has " << observed.cols() << " columns, expected 2";
    throw InvalidArgument(msg.str());
  }
  std::vector<Eigen::Index> front;
  if (observed.rows() > 0) {
    for (Eigen::Index i : pareto_front(observed)) {
      if (observed(i, 0) > reference[0] && observed(i, 1) > reference[1]) front.push_back(i);
    }
  }
  const std::size_t k = front.size();
  front_.resize(static_cast<Eigen::Index>(k), 2);
  for (std::size_t j = 0; j < k; ++j) front_.row(static_cast<Eigen::Index>(j)) = observed.row(front[j]);
  hypervolume_ = k > 0 ? hypervolume_2d(front_, reference) : 0.0;

  // strip 0 right of the front; strip j (1..k) between front points j+1 and j (1-based), ending at r1
  lo_.resize(k + 1);
  hi_.resize(k + 1);
  h_.resize(k + 1);
  hi_[0] = std::numeric_limits<double>::infinity();
  lo_[0] = k > 0 ? front_(0, 0) : reference[0];
  h_[0] = reference[1];
  for (std::size_t j = 1; j <= k; ++j) {
    const auto row = static_cast<Eigen::Index>(j - 1);
    hi_[j] = front_(row, 0);
    lo_[j] = j < k ? front_(row + 1, 0) : reference[0];
    h_[j] = front_(row, 1);
  }
}

double ExpectedHypervolumeImprovement2d::operator()(double mu1, double sigma1, double mu2,
                                                    double sigma2) const {
  double total = 0.0;
  for (std::size_t j = 0; j < lo_.size(); ++j) {
    const double width = expected_improvement(mu1, sigma1, lo_[j]) -
                         (std::isinf(hi_[j]) ? 0.0 : expected_improvement(mu1, sigma1, hi_[j]));
    if (width <= 0.0) continue;
    total += width * expected_improvement(mu2, sigma2, h_[j]);
  }
  return total;
}

Eigen::VectorXd ExpectedHypervolumeImprovement2d::operator()(const gp::Posterior& f1,
                                                             const gp::Posterior& f2) const {
  if (f1.size() != f2.size() || f1.variance.size() != f1.size() || f2.variance.size() != f2.size()) {
    throw InvalidArgument("ExpectedHypervolumeImprovement2d: the two posteriors differ in size");
  }
  Eigen::VectorXd out(f1.size());
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    out[i] = (*this)(f1.mean[i], std::sqrt(f1.variance[i]), f2.mean[i], std::sqrt(f2.variance[i]));
  }
  return out;
}

}  // namespace safeite::bo
