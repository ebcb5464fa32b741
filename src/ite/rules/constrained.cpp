#include "constrained.hpp"

#include "safeite/bo/constrained_ei.hpp"

namespace safeite::ite {

bo::Incumbent best_safe_incumbent(const ChoiceInput& in) {
  Eigen::VectorXd observed(static_cast<Eigen::Index>(in.trials.size()));
  std::vector<bool> feasible;
  Eigen::Index k = 0;
  for (const auto& t : in.trials) {
    if (!t.ok) continue;
    observed(k++) = t.speed / in.speed_scale;
    feasible.push_back(t.safe);
  }
  observed.conservativeResize(k);
  return bo::Incumbent::best_feasible(observed, feasible);
}

bo::Selection select_eci(const ChoiceInput& in, const bo::Incumbent& incumbent, std::optional<double> delta) {
  bo::ConstrainedSelectionOptions options;
  options.delta = delta;
  return bo::select_constrained_expected_improvement(in.speed, in.constraints, incumbent, options,
                                                     in.excluded);
}

namespace {

class ExpectedConstrainedImprovement final : public SelectionRule {
 public:
  Choice choose(const ChoiceInput& in) override {
    return {select_eci(in, best_safe_incumbent(in), std::nullopt)};
  }
};

}  // namespace

std::unique_ptr<SelectionRule> eci_rule() { return std::make_unique<ExpectedConstrainedImprovement>(); }

}  // namespace safeite::ite
