// ucb-mapsafe (a baseline, issue 23): IT&E's UCB, mu + kappa sigma on the speed GP with the map as
// prior mean (kappa: ite's `ucb` section), among the untried map-safe cells only.
#include "map_safe.hpp"
#include "safeite/bo/ucb.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class UcbMapSafe final : public SelectionRule {
 public:
  explicit UcbMapSafe(double kappa) : kappa_(kappa) {}
  Choice choose(const ChoiceInput& in) override {
    return {argmax_map_safe(in, bo::upper_confidence_bound(in.speed, kappa_))};
  }

 private:
  double kappa_;
};

}  // namespace

AlgorithmInfo ucb_mapsafe_algorithm() {
  AlgorithmInfo a;
  a.name = "ucb-mapsafe";
  a.title = "IT&E (map-safe)";
  a.description =
      "baseline: IT&E's UCB (kappa, Cully et al. 2015) among the untried map-safe cells, no constraint model";
  a.uses = {"ucb"};
  a.make = [](const RuleSetup& s) { return std::make_unique<UcbMapSafe>(s.config.get<double>("kappa")); };
  return a;
}

}  // namespace safeite::ite
