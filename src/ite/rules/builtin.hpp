#pragma once
// The algorithms safe-ite ships, one file each in this folder; the registry adds them, in this
// order, before anything else.

#include <vector>

#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

using AlgorithmFactory = AlgorithmInfo (*)();

// In registration order: ite, moite, site, site-delta, site-budget, safeopt, then the baselines and
// ablations: random-mapsafe, greedy-mapsafe, ucb-mapsafe, site-flat, site-speed-prior,
// site-safety-prior, site-stop-b, cbo.
const std::vector<AlgorithmFactory>& builtin_algorithms();

}  // namespace safeite::ite
