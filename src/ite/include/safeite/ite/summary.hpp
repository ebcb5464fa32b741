#pragma once
// The result of one adaptation, computed from its trial records. The best is
// always the best *safe* trial; with no safe trial there is no best, said so
// explicitly (an unsafe trial is never reported as the result).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

struct BestTrial {
  int trial = 0;
  std::int64_t cell = -1;
  double speed = 0.0;  // m/s
};

struct Summary {
  int trials = 0;                       // all recorded trials, including those that did not run
  int unsafe_trials = 0;                // ran (ok) and violated a safety threshold
  int failed_trials = 0;                // did not run (ok = false)
  std::optional<BestTrial> best_safe;   // none if no trial was safe
  std::optional<int> first_safe_trial;  // trials needed to reach the first safe one (its number)
  std::string stop_reason;
};

Summary summarize(const std::vector<TrialRecord>& trials, const std::string& stop_reason);

// Several lines of text for people ("best safe speed: none (no safe trial in 30)").
std::string to_text(const Summary& summary);
// {"trials", "unsafe_trials", "failed_trials", "best_safe": {"trial", "cell", "speed_m_per_s"} | null,
//  "first_safe_trial": N | null, "stop_reason"}.
nlohmann::json to_json(const Summary& summary);

}  // namespace safeite::ite
