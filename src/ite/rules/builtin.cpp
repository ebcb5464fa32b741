#include "builtin.hpp"

namespace safeite::ite {

// Each returns its algorithm's declaration; defined in the file of the same name.
AlgorithmInfo ite_algorithm();
AlgorithmInfo moite_algorithm();
AlgorithmInfo site_algorithm();
AlgorithmInfo site_delta_algorithm();
AlgorithmInfo site_budget_algorithm();
AlgorithmInfo safeopt_algorithm();

const std::vector<AlgorithmFactory>& builtin_algorithms() {
  // The order of `safe-ite algorithms`, of --help and of the experiment tables' defaults.
  static const std::vector<AlgorithmFactory> all = {
      ite_algorithm,        moite_algorithm,       site_algorithm,
      site_delta_algorithm, site_budget_algorithm, safeopt_algorithm,
  };
  return all;
}

}  // namespace safeite::ite
