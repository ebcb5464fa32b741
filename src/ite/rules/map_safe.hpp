#pragma once
// What the map-safe baselines share (random-mapsafe, greedy-mapsafe, ucb-mapsafe): a cell is
// map-safe when every one of its map safety values is at most its threshold; a rule chooses among
// the untried map-safe cells, and when none is left, the untried cell of lowest map safety.

#include <Eigen/Core>
#include <vector>

#include "safeite/bo/argmax.hpp"
#include "safeite/ite/selection_rule.hpp"

namespace safeite::ite {

// One flag per candidate: every map safety value <= its threshold.
std::vector<bool> map_safe_cells(const MapPrior& prior, const std::vector<double>& thresholds);

// The mask of the candidates a map-safe rule may not choose: excluded (tried) or not map-safe.
std::vector<bool> outside_map_safe(const ChoiceInput& in);

// The untried cell of lowest map safety: the largest smallest margin min_i (threshold_i - safety_i) /
// constraint_scale_i (constraint-GP units), lowest index among ties; threshold_fallback set.
bo::Selection least_map_unsafe(const ChoiceInput& in);

// The argmax of `score` among the untried map-safe cells; least_map_unsafe() when there is none.
bo::Selection argmax_map_safe(const ChoiceInput& in, const Eigen::VectorXd& score);

}  // namespace safeite::ite
