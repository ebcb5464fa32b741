#pragma once
// The per-cell acceptance thresholds of CMA-MAE (Fontaine & Nikolaidis 2023, "Covariance Matrix
// Adaptation MAP-Annealing", GECCO; arXiv:2205.10752, Algorithm 1), kept beside the map's elites:
// every cell starts at threshold_min; a solution whose objective f exceeds its cell's threshold t
// counts as added for the CMA-MAE emitters (value f - t) and moves t <- (1 - alpha) t + alpha f.
// The map itself keeps the best elite of each cell (pyribs' "result archive"): a learning rate
// alpha < 1 changes what the emitters rank by, never what the map holds.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "safeite/qd/archive.hpp"
#include "safeite/qd/state_bag.hpp"

namespace safeite::qd {

struct ThresholdConfig {
  double learning_rate = 0.01;  // alpha in [0, 1]; 1 gives CMA-ME's thresholds (the elite's objective)
  // The threshold of a cell no solution reached yet (the paper's min_f); unset: the archive's
  // qd_score_offset, which is by definition at or below every objective.
  std::optional<double> threshold_min;
};

// What adding one solution did to the thresholds: kNew for a cell reached for the first time,
// kImproved above the threshold, kNotAdded otherwise; value = objective - the threshold before.
struct ThresholdResult {
  AddStatus status = AddStatus::kNotAdded;
  double value = 0.0;
};

class ThresholdArchive {
 public:
  // threshold_min: the config's, or `fallback_min` if unset. Throws InvalidArgument unless
  // learning_rate is in [0, 1] and threshold_min is finite.
  ThresholdArchive(const ThresholdConfig& config, double fallback_min, std::size_t num_cells);

  // Solutions are added one at a time in batch order (Algorithm 1's loop); `objective` finite.
  ThresholdResult add(std::size_t cell, double objective);
  double threshold(std::size_t cell) const;
  bool reached(std::size_t cell) const { return reached_.at(cell) != 0; }
  const ThresholdConfig& config() const { return config_; }
  double threshold_min() const { return threshold_min_; }

  // The reached cells and their thresholds ("cells", "thresholds").
  void save(StateBag& bag) const;
  // Throws InvalidArgument on a cell out of range, twice, or a non-finite threshold.
  void load(const StateBag& bag);

 private:
  ThresholdConfig config_;
  double threshold_min_;
  std::vector<double> thresholds_;
  std::vector<std::uint8_t> reached_;
  std::vector<std::size_t> order_;  // reached cells in the order they were first reached
};

}  // namespace safeite::qd
