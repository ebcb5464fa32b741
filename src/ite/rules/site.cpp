// sIT&E (Papaspyros et al. 2016): Expected Constrained Improvement over the map's cells, with the
// speed GP and one GP per safety constraint, all with the map as prior mean; the incumbent is the
// best safe observation. Until a trial is safe, the score is P(safe) alone.
#include "constrained.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

AlgorithmInfo site_algorithm() {
  AlgorithmInfo a;
  a.name = "site";
  a.title = "sIT&E";
  a.description =
      "safety-aware IT&E: speed and constraint GPs with the map as prior, Expected Constrained Improvement "
      "(Papaspyros et al. 2016)";
  a.make = [](const RuleSetup&) { return eci_rule(); };
  return a;
}

}  // namespace safeite::ite
