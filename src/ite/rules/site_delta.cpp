// site-delta (beyond the paper): sIT&E restricted to the cells with P(safe) >= 1 - delta; when no
// untried cell reaches it, the safest one (threshold_fallback).
#include "constrained.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class EciWithinDelta final : public SelectionRule {
 public:
  explicit EciWithinDelta(double delta) : delta_(delta) {}
  Choice choose(const ChoiceInput& in) override { return {select_eci(in, best_safe_incumbent(in), delta_)}; }

 private:
  double delta_;
};

}  // namespace

AlgorithmInfo site_delta_algorithm() {
  OptionSection section;
  section.name = "delta";
  section.fields = {config::Field::number("delta", 0.1, Range::probability(),
                                          "site-delta: a cell is eligible iff P(safe) >= 1 - delta")};
  section.always_written = true;  // in every header since safe-ite 0.1
  AlgorithmInfo a;
  a.name = "site-delta";
  a.title = "sIT&E (P(safe) >= 1 - delta)";
  a.description = "sIT&E among the cells whose probability of being safe is at least 1 - delta";
  a.sections = {section};
  a.make = [](const RuleSetup& s) { return std::make_unique<EciWithinDelta>(s.config.get<double>("delta")); };
  return a;
}

}  // namespace safeite::ite
