#pragma once
// What sIT&E and its variants share: ECI (Gardner et al. 2014) with the best safe observation as
// incumbent, optionally among the candidates within a cap on P(unsafe).

#include <memory>
#include <optional>

#include "safeite/bo/incumbent.hpp"
#include "safeite/ite/selection_rule.hpp"

namespace safeite::ite {

// The best speed (GP units) among the trials that ran and were safe; none while there is none.
bo::Incumbent best_safe_incumbent(const ChoiceInput& in);

// ECI over the candidates; with `delta`, only among those with P(safe) >= 1 - delta (the safest
// one when none is, with threshold_fallback set).
bo::Selection select_eci(const ChoiceInput& in, const bo::Incumbent& incumbent, std::optional<double> delta);

// sIT&E's rule: ECI over every untried candidate, P(safe) alone until a trial is safe (site, its
// prior-mean ablations, cbo).
std::unique_ptr<SelectionRule> eci_rule();

}  // namespace safeite::ite
