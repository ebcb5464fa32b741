// Prints, as JSON, what tests/qd/cmaes_reference.py compares with python3-cmaes:
//   cma_es_runs parameters N LAMBDA    the default strategy parameters (active weights)
//   cma_es_runs run FUNCTION N SEEDS   evaluations to 1e-8 from x0 = 1 (Rosenbrock: 0), sigma0 0.5
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cma_test_functions.hpp"

using namespace safeite::qd;

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::cerr << "usage: cma_es_runs parameters N LAMBDA | run FUNCTION N SEEDS\n";
    return 2;
  }
  const std::string what = argv[1];
  nlohmann::json out;
  if (what == "parameters") {
    const std::size_t n = std::stoul(argv[2]), lambda = std::stoul(argv[3]);
    const CmaParameters p = cma_parameters(n, lambda, lambda / 2, CmaWeights::kActive);
    out = {{"lambda", p.lambda},   {"mu", p.mu},          {"mu_eff", p.mu_eff}, {"c_sigma", p.c_sigma},
           {"d_sigma", p.d_sigma}, {"c_c", p.c_c},        {"c_1", p.c_1},       {"c_mu", p.c_mu},
           {"chi_n", p.chi_n},     {"weights", p.weights}};
  } else if (argc == 5) {
    const std::string function = argv[2];
    const auto n = static_cast<Eigen::Index>(std::stoul(argv[3]));
    const double x0 = function == "rosenbrock" ? 0.0 : 1.0;
    for (std::uint64_t seed = 1; seed <= std::stoul(argv[4]); ++seed) {
      const testing::RunResult r =
          testing::minimise(testing::test_function(function), Eigen::VectorXd::Constant(n, x0), 0.5, seed);
      out.push_back({{"evaluations", r.evaluations}, {"reached", r.reached}});
    }
  }
  std::cout << out.dump() << "\n";
  return 0;
}
