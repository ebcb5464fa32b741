#include "safeite/bo/pareto.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::bo {

std::vector<Eigen::Index> pareto_front(const Eigen::MatrixXd& points) {
  if (points.cols() != 2) {
    std::ostringstream msg;
    msg << "pareto_front: points has " << points.cols() << " columns, expected 2 (n x 2)";
    throw InvalidArgument(msg.str());
  }
  if (!points.allFinite()) throw InvalidArgument("pareto_front: points contain NaN or infinite values");
  std::vector<Eigen::Index> order(static_cast<std::size_t>(points.rows()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    if (points(a, 0) != points(b, 0)) return points(a, 0) > points(b, 0);
    if (points(a, 1) != points(b, 1)) return points(a, 1) > points(b, 1);
    return a < b;
  });
  std::vector<Eigen::Index> front;
  for (Eigen::Index i : order) {
    // sweep by f1 descending: a point is non-dominated iff its f2 beats every f2 seen so far
    if (front.empty() || points(i, 1) > points(front.back(), 1)) front.push_back(i);
  }
  return front;
}

double hypervolume_2d(const Eigen::MatrixXd& points, const Eigen::Vector2d& reference) {
  if (!reference.allFinite()) throw InvalidArgument("hypervolume_2d: reference is not finite");
  double volume = 0.0;
  double covered_f2 = reference[1];
  for (Eigen::Index i : pareto_front(points)) {
    if (points(i, 0) <= reference[0] || points(i, 1) <= reference[1]) continue;
    // horizontal band [covered_f2, f2_i] spans from r1 to f1_i
    volume += (points(i, 0) - reference[0]) * (points(i, 1) - covered_f2);
    covered_f2 = points(i, 1);
  }
  return volume;
}

}  // namespace safeite::bo
