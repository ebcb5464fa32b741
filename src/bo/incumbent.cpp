#include "safeite/bo/incumbent.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::bo {

Incumbent Incumbent::none() { return Incumbent(0.0, -1); }

Incumbent Incumbent::best_feasible(const Eigen::VectorXd& objective, const std::vector<bool>& feasible) {
  if (static_cast<std::size_t>(objective.size()) != feasible.size()) {
    std::ostringstream msg;
    msg << "Incumbent::best_feasible: " << objective.size() << " objective values but " << feasible.size()
        << " feasibility flags, expected one per observation";
    throw InvalidArgument(msg.str());
  }
  Eigen::Index best = -1;
  for (Eigen::Index j = 0; j < objective.size(); ++j) {
    if (!std::isfinite(objective[j])) {
      std::ostringstream msg;
      msg << "Incumbent::best_feasible: objective[" << j << "] = " << objective[j] << " is not finite";
      throw InvalidArgument(msg.str());
    }
    // strict > keeps the earliest of equal observations
    if (feasible[static_cast<std::size_t>(j)] && (best < 0 || objective[j] > objective[best])) best = j;
  }
  return best < 0 ? none() : Incumbent(objective[best], best);
}

Incumbent Incumbent::best_feasible(const Eigen::VectorXd& objective, const Eigen::MatrixXd& constraints) {
  if (constraints.rows() != objective.size()) {
    std::ostringstream msg;
    msg << "Incumbent::best_feasible: constraints has " << constraints.rows() << " rows for "
        << objective.size() << " observations, expected one row per observation (n x m)";
    throw InvalidArgument(msg.str());
  }
  if (!constraints.allFinite())
    throw InvalidArgument("Incumbent::best_feasible: constraints are not all finite");
  std::vector<bool> feasible(static_cast<std::size_t>(objective.size()));
  for (Eigen::Index j = 0; j < objective.size(); ++j) {
    feasible[static_cast<std::size_t>(j)] = constraints.cols() == 0 || constraints.row(j).minCoeff() >= 0.0;
  }
  return best_feasible(objective, feasible);
}

double Incumbent::value() const {
  if (!has_value()) throw StateError("Incumbent::value: no feasible observation yet (Incumbent::none())");
  return value_;
}

}  // namespace safeite::bo
