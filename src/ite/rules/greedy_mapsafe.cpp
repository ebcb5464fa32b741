// greedy-mapsafe (a baseline, issue 23): the untried map-safe cell of highest map speed. No model:
// the trials do not change the order, which is the map's (map-safe cells by decreasing speed, the lower
// index first among equal speeds), so the run shows what the map alone is worth as a ranking.
#include "map_safe.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class GreedyMapSafe final : public SelectionRule {
 public:
  Choice choose(const ChoiceInput& in) override { return {argmax_map_safe(in, in.prior.speed)}; }
};

}  // namespace

AlgorithmInfo greedy_mapsafe_algorithm() {
  AlgorithmInfo a;
  a.name = "greedy-mapsafe";
  a.title = "greedy (map-safe)";
  a.description =
      "baseline: the untried map-safe cell of highest map speed, no model (the map of Cully et al. 2015 as a "
      "ranking)";
  a.make = [](const RuleSetup&) { return std::make_unique<GreedyMapSafe>(); };
  return a;
}

}  // namespace safeite::ite
