#include "safeite/ite/summary.hpp"

#include <cstdio>

#include "safeite/core/format.hpp"

namespace safeite::ite {

Summary summarize(const std::vector<TrialRecord>& trials, const std::string& stop_reason) {
  Summary s;
  s.stop_reason = stop_reason;
  for (const TrialRecord& r : trials) {
    ++s.trials;
    if (!r.ok) {
      ++s.failed_trials;
      continue;
    }
    if (!r.safe) {
      ++s.unsafe_trials;
      continue;
    }
    if (!s.first_safe_trial) s.first_safe_trial = r.trial;
    // Strictly greater: on a tie the earlier trial stays the best.
    if (!s.best_safe || r.speed > s.best_safe->speed) s.best_safe = BestTrial{r.trial, r.cell, r.speed};
  }
  return s;
}

std::string to_text(const Summary& s) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "trials: %d (unsafe: %d, did not run: %d)\n", s.trials, s.unsafe_trials,
                s.failed_trials);
  out += line;
  if (s.best_safe) {
    std::snprintf(line, sizeof line, "best safe speed: %s m/s (cell %lld, trial %d)\n",
                  format_fixed(s.best_safe->speed, 4).c_str(), static_cast<long long>(s.best_safe->cell),
                  s.best_safe->trial);
  } else {
    std::snprintf(line, sizeof line, "best safe speed: none (no safe trial in %d)\n", s.trials);
  }
  out += line;
  if (s.first_safe_trial) {
    out += "first safe trial: " + std::to_string(*s.first_safe_trial) + "\n";
  } else {
    out += "first safe trial: none\n";
  }
  out += "stop reason: " + (s.stop_reason.empty() ? std::string("(none)") : s.stop_reason) + "\n";
  return out;
}

nlohmann::json to_json(const Summary& s) {
  nlohmann::json j = {
      {"trials", s.trials},   {"unsafe_trials", s.unsafe_trials}, {"failed_trials", s.failed_trials},
      {"best_safe", nullptr}, {"first_safe_trial", nullptr},      {"stop_reason", s.stop_reason}};
  if (s.best_safe) {
    j["best_safe"] = {
        {"trial", s.best_safe->trial}, {"cell", s.best_safe->cell}, {"speed_m_per_s", s.best_safe->speed}};
  }
  if (s.first_safe_trial) j["first_safe_trial"] = *s.first_safe_trial;
  return j;
}

}  // namespace safeite::ite
