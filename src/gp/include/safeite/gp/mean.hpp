#pragma once
// Prior means. A GP models the residual y - m(x); the posterior mean adds m back:
//   mu(x) = m(x) + k(x, X) (K + s_n^2 I)^-1 (y - m(X))        (Rasmussen & Williams 2006, eq. 2.41)
// With the map prior, m(x) = M(x) is the value stored in the map's cell: the IT&E mean
// (Cully et al. 2015, "Robots that can adapt like animals"; Papaspyros et al. 2016 use the same form for
// speed and for each safety constraint).

#include <Eigen/Core>

namespace safeite::gp {

// m(x) = c for every input.
class ConstantMean {
 public:
  explicit ConstantMean(double value = 0.0);
  double value() const { return value_; }
  // Values at the rows of x (n x d): a vector of n copies of c.
  Eigen::VectorXd operator()(const Eigen::Ref<const Eigen::MatrixXd>& x) const;

 private:
  double value_;
};

// m(cell i) = M_i: one prior value per candidate cell of a map. Observations at other inputs must bring
// their own prior value (CandidateGp::observe_input).
class MapPriorMean {
 public:
  explicit MapPriorMean(Eigen::VectorXd values);
  Eigen::Index num_cells() const { return values_.size(); }
  double at(Eigen::Index cell) const;
  const Eigen::VectorXd& values() const { return values_; }

 private:
  Eigen::VectorXd values_;
};

}  // namespace safeite::gp
