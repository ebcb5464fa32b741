#pragma once
// The test functions of CMA-ES's convergence tests and of the python3-cmaes comparison, and one
// run to a target: shared by test_cma_es.cpp and cma_es_runs.cpp.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "safeite/qd/cma_es.hpp"

namespace safeite::qd::testing {

using Function = std::function<double(const Eigen::VectorXd&)>;

inline double sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

// Axis-parallel ellipsoid with condition number 1e6: sum 10^(6 i / (n - 1)) x_i^2.
inline double ellipsoid(const Eigen::VectorXd& x) {
  const auto n = static_cast<double>(x.size());
  double f = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    f += std::pow(1e6, static_cast<double>(i) / (n - 1.0)) * x[i] * x[i];
  return f;
}

inline double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

inline Function test_function(const std::string& name) {
  if (name == "sphere") return sphere;
  if (name == "ellipsoid") return ellipsoid;
  return rosenbrock;
}

struct RunResult {
  std::uint64_t evaluations = 0;  // when the best value first fell below the target (or the budget)
  double best = 0.0;
  bool reached = false;
};

// Minimises f from mean x0 with step sigma0 until a value below `target`, a degenerate
// distribution or `budget` evaluations.
inline RunResult minimise(const Function& f, Eigen::VectorXd x0, double sigma0, std::uint64_t seed,
                          CmaWeights weights = CmaWeights::kActive, double target = 1e-8,
                          std::uint64_t budget = 100000) {
  CmaEs es(std::move(x0), sigma0, 0, weights);
  Rng rng(seed);
  RunResult r;
  r.best = INFINITY;
  std::vector<double> values(es.population_size());
  std::vector<std::size_t> ranking(values.size());
  while (r.evaluations < budget && es.degenerate().empty()) {
    const Eigen::MatrixXd& x = es.sample(rng);
    for (std::size_t k = 0; k < values.size(); ++k) {
      values[k] = f(x.col(static_cast<Eigen::Index>(k)));
      ++r.evaluations;
      if (values[k] < r.best) r.best = values[k];
      if (r.best < target) {
        r.reached = true;
        return r;
      }
    }
    for (std::size_t k = 0; k < ranking.size(); ++k) ranking[k] = k;
    std::stable_sort(ranking.begin(), ranking.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    es.update(ranking);
  }
  return r;
}

}  // namespace safeite::qd::testing
