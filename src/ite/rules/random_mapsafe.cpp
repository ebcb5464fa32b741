// random-mapsafe (a baseline, issue 23): a uniformly random untried map-safe cell, with no model.
// Trial t draws from setup.rng("random-mapsafe").split(t): the choice depends on the run's seed, the
// trial number and the cells still untried only, so a resumed run replays it exactly.
#include "map_safe.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class RandomMapSafe final : public SelectionRule {
 public:
  explicit RandomMapSafe(Rng rng) : rng_(rng) {}
  Choice choose(const ChoiceInput& in) override {
    const std::vector<bool> out = outside_map_safe(in);
    std::vector<Eigen::Index> eligible;
    for (std::size_t c = 0; c < out.size(); ++c) {
      if (!out[c]) eligible.push_back(static_cast<Eigen::Index>(c));
    }
    Choice choice;
    choice.extra["map_safe_untried"] = eligible.size();
    if (eligible.empty()) {
      choice.selection = least_map_unsafe(in);
      return choice;
    }
    Rng draw = rng_.split(static_cast<std::uint64_t>(in.trial));
    const auto k = static_cast<std::size_t>(draw.below(eligible.size()));
    choice.selection.index = eligible[k];
    choice.selection.score = 1.0 / static_cast<double>(eligible.size());  // the chance of this cell
    choice.selection.num_eligible = static_cast<Eigen::Index>(eligible.size());
    return choice;
  }

 private:
  Rng rng_;
};

}  // namespace

AlgorithmInfo random_mapsafe_algorithm() {
  AlgorithmInfo a;
  a.name = "random-mapsafe";
  a.title = "random (map-safe)";
  a.description =
      "baseline: a uniformly random untried map-safe cell, seeded by the run, no model (the safety filter of "
      "Papaspyros et al. 2016's map alone)";
  a.make = [](const RuleSetup& s) { return std::make_unique<RandomMapSafe>(s.rng("random-mapsafe")); };
  return a;
}

}  // namespace safeite::ite
