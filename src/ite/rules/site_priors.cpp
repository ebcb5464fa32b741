// The ablations of sIT&E's map prior (issue 23): sIT&E's rule (ECI) with the map as prior mean of
// neither GP (site-flat), of the speed GP only (site-speed-prior) or of the constraint GPs only
// (site-safety-prior). A GP without the map prior has a constant prior mean, the mean of the map's
// values in its units (AlgorithmInfo::map_prior_mean): only the per-cell information is removed. The
// map stays the candidate set and the kernel's input space.
#include "constrained.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

AlgorithmInfo site_with_priors(std::string name, std::string title, std::string description, PriorMeans use) {
  AlgorithmInfo a;
  a.name = std::move(name);
  a.title = std::move(title);
  a.description = std::move(description);
  a.map_prior_mean = use;
  a.make = [](const RuleSetup&) { return eci_rule(); };
  return a;
}

}  // namespace

AlgorithmInfo site_flat_algorithm() {
  return site_with_priors(
      "site-flat", "sIT&E (flat priors)",
      "ablation of sIT&E (Papaspyros et al. 2016): constant prior means (the map's mean) in every "
      "GP; the map only gives the candidates",
      {false, false});
}

AlgorithmInfo site_speed_prior_algorithm() {
  return site_with_priors(
      "site-speed-prior", "sIT&E (speed prior only)",
      "ablation of sIT&E (Papaspyros et al. 2016): the map as prior mean of the speed GP only, "
      "constraint GPs flat",
      {true, false});
}

AlgorithmInfo site_safety_prior_algorithm() {
  return site_with_priors(
      "site-safety-prior", "sIT&E (safety prior only)",
      "ablation of sIT&E (Papaspyros et al. 2016): the map as prior mean of the constraint GPs "
      "only, speed GP flat",
      {false, true});
}

}  // namespace safeite::ite
