#pragma once
// The incumbent of constrained expected improvement: the best FEASIBLE observation so far, or none
// (Gardner et al. 2014, "Bayesian optimization with inequality constraints"). Build it from the
// observations, not from the GP mean: limbo's experimental ECI used the maximum GP mean over all samples,
// feasible or not, and users got "best" results that violated the constraints (limbo issue 327).

#include <Eigen/Core>
#include <vector>

namespace safeite::bo {

class Incumbent {
 public:
  // No feasible observation yet: ECI maximises the probability of feasibility alone.
  static Incumbent none();
  // objective: n observed objective values; constraints: n x m observed constraint values (column i is
  // constraint c_i), an observation being feasible iff every c_i >= 0. m may be 0 (all feasible).
  static Incumbent best_feasible(const Eigen::VectorXd& objective, const Eigen::MatrixXd& constraints);
  // The same with feasibility decided by the caller (feasible[j] for observation j).
  static Incumbent best_feasible(const Eigen::VectorXd& objective, const std::vector<bool>& feasible);

  bool has_value() const { return observation_ >= 0; }
  // Best feasible objective value; throws StateError if there is none.
  double value() const;
  // Index of that observation, or -1 if none.
  Eigen::Index observation() const { return observation_; }

 private:
  Incumbent(double value, Eigen::Index observation) : value_(value), observation_(observation) {}
  double value_;
  Eigen::Index observation_;
};

}  // namespace safeite::bo
