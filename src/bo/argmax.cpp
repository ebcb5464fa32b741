#include "safeite/bo/argmax.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::bo {
namespace {

void check_mask(const std::vector<bool>& excluded, Eigen::Index n, const char* what) {
  if (!excluded.empty() && excluded.size() != static_cast<std::size_t>(n)) {
    std::ostringstream msg;
    msg << what << ": excluded mask has " << excluded.size() << " flags for " << n
        << " candidates, expected none or one per candidate";
    throw InvalidArgument(msg.str());
  }
}

inline bool is_excluded(const std::vector<bool>& excluded, Eigen::Index i) {
  return !excluded.empty() && excluded[static_cast<std::size_t>(i)];
}

void check_not_nan(double v, Eigen::Index i, const char* what) {
  if (std::isnan(v)) {
    std::ostringstream msg;
    msg << what << ": score of candidate " << i << " is NaN";
    throw NumericError(msg.str());
  }
}

}  // namespace

Selection argmax(const Eigen::VectorXd& scores, const std::vector<bool>& excluded) {
  check_mask(excluded, scores.size(), "argmax");
  if (scores.hasNaN()) {  // vectorised check first, then find the culprit for the message
    for (Eigen::Index i = 0; i < scores.size(); ++i) check_not_nan(scores[i], i, "argmax");
  }
  Selection best;
  const double* v = scores.data();
  const Eigen::Index n = scores.size();
  if (excluded.empty()) {
    if (n == 0) throw InvalidArgument("argmax: no candidate to choose from (none given)");
    Eigen::Index idx = 0;
    double top = v[0];
    for (Eigen::Index i = 1; i < n; ++i) {
      if (v[i] > top) {  // strict: the lowest index keeps a tie
        top = v[i];
        idx = i;
      }
    }
    best.index = idx;
    best.score = top;
    best.num_eligible = n;
    return best;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (excluded[static_cast<std::size_t>(i)]) continue;
    ++best.num_eligible;
    if (best.index < 0 || v[i] > best.score) {
      best.index = i;
      best.score = v[i];
    }
  }
  if (best.index < 0) throw InvalidArgument("argmax: no candidate to choose from (all excluded)");
  return best;
}

Selection argmax_with_feasibility_threshold(const Eigen::VectorXd& scores, const Eigen::VectorXd& log_pf,
                                            double delta, const std::vector<bool>& excluded) {
  const char* what = "argmax_with_feasibility_threshold";
  if (!(delta >= 0.0 && delta <= 1.0)) {
    std::ostringstream msg;
    msg << what << ": delta = " << delta << ", expected a value in [0, 1]";
    throw InvalidArgument(msg.str());
  }
  if (log_pf.size() != scores.size()) {
    std::ostringstream msg;
    msg << what << ": " << scores.size() << " scores but " << log_pf.size() << " log_pf values";
    throw InvalidArgument(msg.str());
  }
  check_mask(excluded, scores.size(), what);
  const double log_threshold = std::log1p(-delta);  // -inf for delta = 1: everything eligible
  Selection best;
  Eigen::Index safest = -1;
  for (Eigen::Index i = 0; i < scores.size(); ++i) {
    check_not_nan(scores[i], i, what);
    check_not_nan(log_pf[i], i, what);
    if (is_excluded(excluded, i)) continue;
    if (safest < 0 || log_pf[i] > log_pf[safest]) safest = i;
    if (!(log_pf[i] >= log_threshold)) continue;
    ++best.num_eligible;
    if (best.index < 0 || scores[i] > best.score) {
      best.index = i;
      best.score = scores[i];
    }
  }
  if (safest < 0) throw InvalidArgument(std::string(what) + ": no candidate to choose from (all excluded)");
  if (best.index < 0) {
    best.index = safest;
    best.score = scores[safest];
    best.threshold_fallback = true;
  }
  return best;
}

}  // namespace safeite::bo
