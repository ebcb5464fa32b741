#pragma once
// Pareto fronts and hypervolume in 2-D. Convention: BOTH objectives are MAXIMISED. To minimise one (a
// force, for MO-IT&E), negate it, and negate its reference coordinate too.

#include <Eigen/Core>
#include <vector>

namespace safeite::bo {

// Indices of the non-dominated rows of `points` (n x 2), sorted by the first objective descending (hence
// the second ascending). Of identical points only the lowest index is kept.
std::vector<Eigen::Index> pareto_front(const Eigen::MatrixXd& points);

// Area dominated by `points` (n x 2, any order, dominated points allowed) and bounded below by
// `reference` (r1, r2). Points not strictly better than the reference in both objectives add nothing.
double hypervolume_2d(const Eigen::MatrixXd& points, const Eigen::Vector2d& reference);

}  // namespace safeite::bo
