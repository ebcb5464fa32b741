#pragma once
// Expected hypervolume improvement in 2-D for independent Gaussian predictions, exact closed form
// (Emmerich et al. 2006, "Single- and multiobjective evolutionary optimization assisted by Gaussian random
// field metamodels"; Hupkens et al. 2015 and Yang et al. 2019 for the strip decomposition): the acquisition
// of MO-IT&E. Convention: both objectives MAXIMISED (see pareto.hpp); for "maximise speed, minimise force"
// pass the force posterior through negated() and a negated reference force.
//
// The region the current front does not dominate (above the reference r) is cut into k+1 vertical strips
// [lo_j, hi_j) x [h_j, inf) at the front's sorted f1 values. With g(Y, t) = E[max(Y - t, 0)] (an EI term),
//   EHVI = sum_j (g(Y1, lo_j) - g(Y1, hi_j)) g(Y2, h_j),
// O(front size) per candidate once the front is sorted (done once in the constructor).

#include <Eigen/Core>
#include <vector>

#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

// The same posterior with the mean negated (variance unchanged): turns a minimised objective into a
// maximised one.
gp::Posterior negated(const gp::Posterior& posterior);

class ExpectedHypervolumeImprovement2d {
 public:
  // observed: n x 2 objective values of the observations so far (any order, dominated rows allowed; n may be
  // 0); reference: (r1, r2), below every point that should count.
  ExpectedHypervolumeImprovement2d(const Eigen::MatrixXd& observed, const Eigen::Vector2d& reference);

  // EHVI of one candidate with f1 ~ N(mu1, sigma1^2), f2 ~ N(mu2, sigma2^2) independent (sigma >= 0).
  double operator()(double mu1, double sigma1, double mu2, double sigma2) const;
  // EHVI of every candidate (both posteriors of size N).
  Eigen::VectorXd operator()(const gp::Posterior& f1, const gp::Posterior& f2) const;

  // Hypervolume of the current front with respect to the reference.
  double hypervolume() const { return hypervolume_; }
  // The front points that dominate the reference, sorted by f1 descending (k x 2).
  const Eigen::MatrixXd& front() const { return front_; }
  const Eigen::Vector2d& reference() const { return reference_; }

 private:
  Eigen::Vector2d reference_;
  Eigen::MatrixXd front_;
  // strip j: f1 in [lo_[j], hi_[j]) (hi_[0] = +inf), non-dominated above f2 = h_[j]
  std::vector<double> lo_, hi_, h_;
  double hypervolume_;
};

}  // namespace safeite::bo
