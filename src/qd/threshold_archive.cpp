#include "safeite/qd/threshold_archive.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

ThresholdArchive::ThresholdArchive(const ThresholdConfig& config, double fallback_min, std::size_t num_cells)
    : config_(config),
      threshold_min_(config.threshold_min.value_or(fallback_min)),
      thresholds_(num_cells, threshold_min_),
      reached_(num_cells, 0) {
  if (!(config.learning_rate >= 0.0 && config.learning_rate <= 1.0))
    throw InvalidArgument("thresholds: learning_rate must be in [0, 1], got " +
                          std::to_string(config.learning_rate));
  if (!std::isfinite(threshold_min_)) throw InvalidArgument("thresholds: threshold_min must be finite");
}

double ThresholdArchive::threshold(std::size_t cell) const { return thresholds_.at(cell); }

ThresholdResult ThresholdArchive::add(std::size_t cell, double objective) {
  ThresholdResult r;
  const double t = thresholds_.at(cell);
  r.value = objective - t;
  if (!(objective > t)) return r;
  r.status = reached_[cell] ? AddStatus::kImproved : AddStatus::kNew;
  if (!reached_[cell]) order_.push_back(cell);
  reached_[cell] = 1;
  // Algorithm 1, line 12; alpha = 1 replaces the threshold by the objective exactly.
  const double a = config_.learning_rate;
  thresholds_[cell] = a == 1.0 ? objective : (1.0 - a) * t + a * objective;
  return r;
}

void ThresholdArchive::save(StateBag& bag) const {
  std::vector<std::uint64_t> cells(order_.begin(), order_.end());
  std::vector<double> values;
  values.reserve(order_.size());
  for (const std::size_t c : order_) values.push_back(thresholds_[c]);
  bag.put("cells", std::move(cells));
  bag.put("thresholds", std::move(values));
}

void ThresholdArchive::load(const StateBag& bag) {
  const auto& cells = bag.counts("cells");
  const auto& values = bag.numbers("thresholds", cells.size());
  std::fill(thresholds_.begin(), thresholds_.end(), threshold_min_);
  std::fill(reached_.begin(), reached_.end(), 0);
  order_.clear();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] >= thresholds_.size() || reached_[cells[i]])
      throw InvalidArgument("thresholds: cell " + std::to_string(cells[i]) + " out of range or twice");
    if (!std::isfinite(values[i])) throw InvalidArgument("thresholds: a non-finite threshold");
    reached_[cells[i]] = 1;
    thresholds_[cells[i]] = values[i];
    order_.push_back(cells[i]);
  }
}

}  // namespace safeite::qd
