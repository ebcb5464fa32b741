// site-budget (beyond the paper): sIT&E under a whole-run risk budget of B expected unsafe trials
// (bo::RiskBudget): trial t may take P(unsafe) up to a cap from what is left of B, and only cells
// within the cap are eligible; ECI (or EI) ranks them. docs/adaptation.md gives the rule.
#include <algorithm>
#include <cmath>

#include "budget.hpp"
#include "constrained.hpp"
#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/risk_budget.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class RiskBudgetRule final : public SelectionRule {
 public:
  RiskBudgetRule(const AdaptConfig& c)
      : budget_(risk_budget_from(c)), ei_within_cap_(c.get<std::string>("budget_acquisition") == "ei") {}

  Choice choose(const ChoiceInput& in) override {
    const double cap = budget_.cap(in.trial);
    const bo::Incumbent incumbent = best_safe_incumbent(in);
    Choice choice;
    if (ei_within_cap_ && incumbent.has_value()) {
      // The cap handles safety; EI alone ranks the cells within it.
      choice.selection = bo::argmax_with_feasibility_threshold(
          bo::log_expected_improvement(in.speed, incumbent.value()), in.log_pf, cap, in.excluded);
    } else {
      choice.selection = select_eci(in, incumbent, cap);
    }
    choice.extra["risk_cap"] = cap;
    return choice;
  }

  // The charge is the predicted P(unsafe); the record gets the budget's state as "risk_budget" (the
  // cap is logged there, not in "extra").
  void observe(const Choice& choice, double p_feasible, TrialRecord& r) override {
    charge_risk_budget(budget_, choice, p_feasible, r, "site-budget");
  }

 private:
  bo::RiskBudget budget_;
  bool ei_within_cap_;
};

OptionSection budget_section() {
  using config::Field;
  OptionSection s;
  s.name = "risk_budget";
  s.fields = {
      Field::number(
          "budget", 1.0, Range::closed(0, limits::trials().hi),
          "site-budget: B, the expected number of unsafe trials accepted over the run (<= the trials)"),
      Field::number("budget_spending", 1.0, Range::closed(0, 10),
                    "site-budget: gamma, how front-loaded the spending is (trial t's weight t^-gamma)"),
      Field::choice("budget_accounting", "observed", {"observed", "predicted"},
                    "site-budget: a trial's charge settles to its outcome (observed) or stays predicted"),
      Field::choice("budget_acquisition", "eci", {"eci", "ei"},
                    "site-budget: ranks the cells within the cap"),
      Field::number(
          "budget_floor", 0.4, Range::probability(),
          "site-budget: while budget is left a trial may take P(unsafe) up to min(floor, what is left)"),
      Field::number("budget_tolerance", 0.0, Range::probability(),
                    "site-budget: the P(unsafe) a trial may take once the budget is spent"),
      Field::flag("budget_calibration", true,
                  "site-budget: scale each cap by min(1, predicted / observed unsafe trials so far)"),
  };
  // Logged before these keys existed, site-budget had neither allowance nor calibration.
  s.absent_in_old_logs = {{"budget_floor", 0.0}, {"budget_tolerance", 0.0}, {"budget_calibration", false}};
  s.check = [](const AdaptConfig& c) {
    check_range("budget (expected unsafe trials over the run; at most the run's trials)",
                c.get<double>("budget"), Range::closed(0, c.stopping.max_trials));
  };
  return s;
}

}  // namespace

bo::RiskBudget risk_budget_from(const AdaptConfig& c) {
  return bo::RiskBudget(
      c.get<double>("budget"), c.stopping.max_trials, c.get<double>("budget_spending"),
      c.get<std::string>("budget_accounting") == "predicted" ? bo::RiskAccounting::kPredicted
                                                             : bo::RiskAccounting::kObserved,
      c.get<double>("budget_floor"), c.get<double>("budget_tolerance"), c.get<bool>("budget_calibration"));
}

void charge_risk_budget(bo::RiskBudget& budget, const Choice& choice, double p_feasible, TrialRecord& r,
                        const std::string& algorithm) {
  const double charge = 1.0 - p_feasible;
  budget.charge(charge, r.ok && !r.safe);
  const double cap = choice.extra.at("risk_cap").get<double>();
  r.extra.erase("risk_cap");
  const double charged = std::clamp(charge, 0.0, 1.0);
  for (double v : {budget.total(), cap, charged, budget.expected(), budget.remaining()}) {
    if (!std::isfinite(v) || v < 0)
      throw NumericError(algorithm + ": a risk budget figure is not a finite number >= 0");
  }
  r.fields["risk_budget"] = {{"total", budget.total()},
                             {"cap", cap},
                             {"charged", charged},
                             {"expected", budget.expected()},
                             {"unsafe", budget.unsafe_observed()},
                             {"remaining", budget.remaining()}};
}

AlgorithmInfo site_budget_algorithm() {
  AlgorithmInfo a;
  a.name = "site-budget";
  a.title = "sIT&E (risk budget)";
  a.description = "sIT&E under a whole-run risk budget of B expected unsafe trials, spent front-loaded";
  a.sections = {budget_section()};
  a.make = [](const RuleSetup& s) { return std::make_unique<RiskBudgetRule>(s.config); };
  return a;
}

}  // namespace safeite::ite
