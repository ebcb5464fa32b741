#pragma once
// The algorithms safe-ite ships, one file each in this folder; the registry adds them, in this
// order, before anything else.

#include <vector>

#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

using AlgorithmFactory = AlgorithmInfo (*)();

// In registration order: ite, moite, site, site-delta, site-budget, safeopt.
const std::vector<AlgorithmFactory>& builtin_algorithms();

}  // namespace safeite::ite
