#pragma once
// The risk budget of site-budget, shared with site-multi-budget: built from the `risk_budget` options,
// charged after each trial with the predicted P(unsafe) of the choice, and logged as "risk_budget".

#include <string>

#include "safeite/bo/risk_budget.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/selection_rule.hpp"

namespace safeite::ite {

bo::RiskBudget risk_budget_from(const AdaptConfig& config);

// Charges 1 - p_feasible (settled to the outcome under observed accounting) and moves the choice's
// "risk_cap" from record.extra into record.fields["risk_budget"] with the budget's state.
// `algorithm` names the rule in the error for a figure that is not finite.
void charge_risk_budget(bo::RiskBudget& budget, const Choice& choice, double p_feasible, TrialRecord& record,
                        const std::string& algorithm);

}  // namespace safeite::ite
