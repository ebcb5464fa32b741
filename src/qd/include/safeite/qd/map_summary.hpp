#pragma once
// Summaries of a map for `safe-ite map show` / `map export`: distribution of a measure over the
// elites, the share of the fastest elites that are unsafe under a threshold, and CSV export.

#include <cstddef>
#include <string>
#include <vector>

#include "safeite/qd/archive.hpp"

namespace safeite::qd {

// Min, quartiles (linear interpolation between order statistics, as numpy's default), max, mean.
struct Distribution {
  std::size_t count = 0;
  double min = 0.0, q1 = 0.0, median = 0.0, q3 = 0.0, max = 0.0, mean = 0.0;
};

// Index of a measure by name; throws InvalidArgument listing the archive's measures if absent.
std::size_t measure_index(const Archive& archive, const std::string& name);
bool has_measure(const Archive& archive, const std::string& name);

// Values of one measure over the elites (filled order).
std::vector<double> measure_values(const Archive& archive, const std::string& name);
std::vector<double> objective_values(const Archive& archive);

// Throws InvalidArgument on an empty input.
Distribution distribution(std::vector<double> values);

// Among the ceil(fraction * n) elites with the largest `rank_by` values (ties: filled order), the
// share whose `safety` value is > threshold. Returns 0 for an empty archive.
double unsafe_share_of_top(const std::vector<double>& rank_by, const std::vector<double>& safety,
                           double threshold, double fraction = 0.1);

// One row per elite (filled order) with a header:
// cell, bin.<dim>..., descriptor.<dim>..., objective, measure.<name>..., eval_index, solution.<i>...
// Numbers with 17 significant digits (exact round trip).
std::string archive_to_csv(const Archive& archive);

}  // namespace safeite::qd
