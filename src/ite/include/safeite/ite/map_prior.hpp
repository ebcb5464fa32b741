#pragma once
// What an adaptation needs from a behavior-performance map: one candidate per
// filled cell, with its solution, its descriptor scaled to [0,1]^d (the GP
// input), and the map's speed and safety values (the GP prior means).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "safeite/qd/archive.hpp"

namespace safeite::ite {

struct MapPrior {
  Eigen::MatrixXd inputs;  // N x d: each elite's descriptor scaled by the grid bounds to [0,1]^d
  Eigen::VectorXd speed;   // N: the map's speed (the archive objective), m/s
  Eigen::MatrixXd safety;  // N x m: the map's value of each safety measure
  std::vector<std::string> safety_names;  // m names (archive measure names)
  std::vector<double> thresholds;         // m: a trial is unsafe when a safety value exceeds its threshold
  std::vector<std::vector<double>> solutions;    // N controller parameter vectors
  std::vector<std::vector<double>> descriptors;  // N unscaled descriptors, as stored in the map
  std::vector<std::int64_t> cells;               // N archive cell indices
  std::string map_hash;                          // fingerprint of the map file, for trial logs
  // Fingerprint of the archive's cell layout (type, dimensions, bins, bounds, a CVT's centroids): two
  // maps with the same one index the same behaviors by the same cell. Empty: unknown.
  std::string grid_id;

  Eigen::Index size() const { return speed.size(); }
  Eigen::Index num_constraints() const { return static_cast<Eigen::Index>(safety_names.size()); }
  // Index of the candidate holding archive cell `cell`, or -1.
  Eigen::Index candidate_of_cell(std::int64_t cell) const;
  // Throws InvalidArgument on inconsistent sizes, non-finite values, no candidate or no constraint.
  void validate() const;
};

// Candidates from every elite of `archive`, in its filled order. The objective is the speed;
// `safety_measures` name archive measures (one constraint each) with their thresholds.
// Throws InvalidArgument if the archive is empty or a measure name is unknown.
MapPrior map_prior_from_archive(const qd::Archive& archive, const std::vector<std::string>& safety_measures,
                                const std::vector<double>& thresholds, std::string map_hash);

}  // namespace safeite::ite
