#include "map_safe.hpp"

#include <algorithm>
#include <cmath>

namespace safeite::ite {

std::vector<bool> map_safe_cells(const MapPrior& prior, const std::vector<double>& thresholds) {
  std::vector<bool> safe(static_cast<std::size_t>(prior.size()), true);
  for (Eigen::Index c = 0; c < prior.size(); ++c) {
    for (std::size_t i = 0; i < thresholds.size(); ++i) {
      if (prior.safety(c, static_cast<Eigen::Index>(i)) > thresholds[i])
        safe[static_cast<std::size_t>(c)] = false;
    }
  }
  return safe;
}

std::vector<bool> outside_map_safe(const ChoiceInput& in) {
  std::vector<bool> mask = map_safe_cells(in.prior, in.thresholds);
  for (std::size_t c = 0; c < mask.size(); ++c)
    mask[c] = !mask[c] || (!in.excluded.empty() && in.excluded[c]);
  return mask;
}

bo::Selection least_map_unsafe(const ChoiceInput& in) {
  Eigen::VectorXd margin = Eigen::VectorXd::Constant(in.prior.size(), INFINITY);
  for (std::size_t i = 0; i < in.thresholds.size(); ++i) {
    const Eigen::VectorXd m = (in.thresholds[i] - in.prior.safety.col(static_cast<Eigen::Index>(i)).array()) /
                              in.constraint_scale[i];
    margin = margin.cwiseMin(m);
  }
  bo::Selection s = bo::argmax(margin, in.excluded);
  s.threshold_fallback = true;
  return s;
}

bo::Selection argmax_map_safe(const ChoiceInput& in, const Eigen::VectorXd& score) {
  const std::vector<bool> mask = outside_map_safe(in);
  if (std::all_of(mask.begin(), mask.end(), [](bool out) { return out; })) return least_map_unsafe(in);
  return bo::argmax(score, mask);
}

}  // namespace safeite::ite
