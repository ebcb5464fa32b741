#pragma once
// Runtime definition of a grid archive: its descriptor dimensions (name, bins,
// bounds), the names of the measures stored with every elite, and the rule that
// decides when a newcomer replaces a cell's elite.

#include <cstddef>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"

namespace safeite::qd {

// One descriptor dimension: `bins` equal-width bins over [lower, upper].
struct GridDimension {
  std::string name;
  int bins = 10;
  double lower = 0.0;
  double upper = 1.0;
};

enum class ReplacementRule {
  // Replace if the newcomer's objective is strictly greater (pyribs, Mouret & Clune 2015).
  kBetter,
  // Nature IT&E / sferes2 rule (Cully et al. 2015): replace if better by more than epsilon,
  // or if within epsilon (|delta| <= epsilon) and its descriptor is closer to the cell centre.
  kEpsilonCentre,
};

// "better" or "epsilon_centre"; the inverse of replacement_rule_name.
ReplacementRule parse_replacement_rule(const std::string& name);
const char* replacement_rule_name(ReplacementRule rule);

struct ArchiveConfig {
  std::vector<GridDimension> dimensions;
  // Names of the measures every elite stores (e.g. speed, safety, contact_left_arm).
  std::vector<std::string> measure_names;
  ReplacementRule rule = ReplacementRule::kBetter;
  // Used by kEpsilonCentre only; in objective units, >= 0.
  double epsilon = 0.0;
  // QD-score = sum over elites of (objective - qd_score_offset); choose the offset at or below
  // the lowest objective the task can produce so that every elite adds a non-negative amount.
  double qd_score_offset = 0.0;

  std::size_t descriptor_dim() const { return dimensions.size(); }
  std::size_t measure_dim() const { return measure_names.size(); }
  // Product of the bins; validate() has checked it fits.
  std::size_t num_cells() const;
};

// Largest grid we allocate (dense storage: every cell has room for its elite).
inline constexpr std::size_t kMaxCells = std::size_t{1} << 26;
// Largest dense storage an Archive allocates (8 GiB).
inline constexpr double kMaxArchiveBytes = 8.0 * (1u << 30);

// Throws InvalidArgument naming the bad field: no dimension, bins < 1, non-finite or empty bounds,
// duplicate or empty names, negative epsilon, too many cells.
void validate(const ArchiveConfig& config);

// Parses
//   dimensions:            # one entry per descriptor dimension
//     - {name: x, bins: 64, lower: -1.0, upper: 1.0}
//   measures: [speed, safety]              # optional, default none
//   replacement: {rule: epsilon_centre, epsilon: 0.05}   # optional, default {rule: better}
//   qd_score_offset: 0.0                   # optional
// and validates it; errors name the file and key path.
ArchiveConfig parse_archive_config(const config::Node& node);

// The YAML text that parse_archive_config reads back to the same config.
std::string to_yaml(const ArchiveConfig& config);

}  // namespace safeite::qd
