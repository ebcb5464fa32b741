#pragma once
// The candidates of site-multi (several maps): the union of the maps' elites, and each map's value at
// every one of them (that map's prior mean). docs/adaptation.md, "site-multi".

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "safeite/ite/map_prior.hpp"

namespace safeite::ite {

struct MultiMapCandidates {
  // Every elite of every map, in map order then each map's order; an elite whose controller an earlier
  // map already holds is left out (it is one candidate). Its "cell" is its own map's archive cell, and
  // its speed and safety are the first map's values (below).
  MapPrior candidates;
  // Where each candidate comes from: (map, row in that map).
  std::vector<std::pair<std::size_t, Eigen::Index>> source;
  // Map k's value at each candidate: its own for its elites and, when both maps have the same grid
  // (MapPrior::grid_id), for a cell it also filled; else its nearest elite's in the scaled descriptor
  // space (the GPs' input; the lowest row on a tie).
  struct Values {
    Eigen::VectorXd speed;   // N
    Eigen::MatrixXd safety;  // N x m
  };
  std::vector<Values> values;  // one per map
};

// Throws InvalidArgument if the maps differ in descriptor dimensions, controller length or safety
// measures, or there is no map.
MultiMapCandidates multi_map_candidates(const std::vector<const MapPrior*>& maps);

}  // namespace safeite::ite
