// IT&E (Cully et al. 2015, Nature): the speed GP with the map as prior mean, and the cell of highest
// upper confidence bound mu + kappa sigma. Safety plays no part.
#include "safeite/bo/ucb.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class UpperConfidenceBound final : public SelectionRule {
 public:
  explicit UpperConfidenceBound(double kappa) : kappa_(kappa) {}
  Choice choose(const ChoiceInput& in) override {
    return {bo::argmax(bo::upper_confidence_bound(in.speed, kappa_), in.excluded)};
  }

 private:
  double kappa_;
};

}  // namespace

AlgorithmInfo ite_algorithm() {
  OptionSection ucb;
  ucb.name = "ucb";
  ucb.fields = {config::Field::number("kappa", 0.05, Range::closed(0, 1e3),
                                      "ite: UCB exploration weight, mu + kappa sigma (IT&E's 0.05)")};
  ucb.always_written = true;  // in every header since safe-ite 0.1
  AlgorithmInfo a;
  a.name = "ite";
  a.title = "IT&E";
  a.description = "Intelligent Trial and Error: speed GP with the map as prior, UCB (Cully et al. 2015)";
  a.sections = {ucb};
  a.safety_aware = false;
  a.make = [](const RuleSetup& s) {
    return std::make_unique<UpperConfidenceBound>(s.config.get<double>("kappa"));
  };
  return a;
}

}  // namespace safeite::ite
