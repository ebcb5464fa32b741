#include "builtin.hpp"

namespace safeite::ite {

// Each returns its algorithm's declaration; defined in the file of the same name.
AlgorithmInfo ite_algorithm();
AlgorithmInfo moite_algorithm();
AlgorithmInfo site_algorithm();
AlgorithmInfo site_delta_algorithm();
AlgorithmInfo site_budget_algorithm();
AlgorithmInfo safeopt_algorithm();
// The baselines and ablations of issue 23.
AlgorithmInfo random_mapsafe_algorithm();
AlgorithmInfo greedy_mapsafe_algorithm();
AlgorithmInfo ucb_mapsafe_algorithm();
AlgorithmInfo site_flat_algorithm();
AlgorithmInfo site_speed_prior_algorithm();
AlgorithmInfo site_safety_prior_algorithm();
AlgorithmInfo site_stop_b_algorithm();
AlgorithmInfo cbo_algorithm();
// Several maps (issue 24).
AlgorithmInfo site_multi_algorithm();
AlgorithmInfo site_multi_budget_algorithm();

const std::vector<AlgorithmFactory>& builtin_algorithms() {
  // The order of `safe-ite algorithms`, of --help and of the experiment tables' defaults.
  static const std::vector<AlgorithmFactory> all = {
      ite_algorithm,
      moite_algorithm,
      site_algorithm,
      site_delta_algorithm,
      site_budget_algorithm,
      safeopt_algorithm,
      // baselines and ablations
      random_mapsafe_algorithm,
      greedy_mapsafe_algorithm,
      ucb_mapsafe_algorithm,
      site_flat_algorithm,
      site_speed_prior_algorithm,
      site_safety_prior_algorithm,
      site_stop_b_algorithm,
      cbo_algorithm,
      // several maps
      site_multi_algorithm,
      site_multi_budget_algorithm,
  };
  return all;
}

}  // namespace safeite::ite
