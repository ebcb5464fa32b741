#pragma once
// Re-validation of the gait a run would deploy (docs/adaptation.md, "Re-validation"). The best safe
// speed of a run is the largest of noisy measurements among the trials measured safe, so the gait
// it recommends may be unsafe or slower when run again. Once the trials are over, the best safe
// trial's controller is re-run on the robot: the plan's noisy re-runs, then its noise-free ones.
// Re-runs are not trials: they update no model and count in no trial budget and no unsafe trials.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/robot.hpp"
#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

// A run counts as recovered when its gait is safe on re-test: every noise-free re-run ran and was
// safe, and at least this share of its noisy re-runs did (4 of 5 at the default plan).
inline constexpr double kRecoveredSafeShare = 0.8;

// The gait a run would deploy: the request of its best safe trial (summarize()'s best_safe: the
// fastest safe trial, the earlier one on a tie); none if no trial was safe.
std::optional<TrialRequest> recommended_gait(const std::vector<TrialRecord>& trials);

// Re-run `rerun` (1..plan.total()) of `gait` under `plan`: noisy for the first plan.noisy.
RerunRequest rerun_request(const RevalidationPlan& plan, const TrialRequest& gait, int rerun);

// Runs the re-runs after the first `done` of `plan` on `robot`, in order; `on_rerun` receives each
// record before the next re-run starts (the trial log appends and fsyncs it). A re-run whose robot
// reports no wall time gets the time robot.rerun() took. Returns the new records.
std::vector<RerunRecord> revalidate(Robot& robot, const RevalidationPlan& plan, const TrialRequest& gait,
                                    const std::vector<double>& thresholds, int done,
                                    const std::function<void(const RerunRecord&)>& on_rerun = {});

// What the re-runs say of the deployed gait (runs.csv's reval_* and recovered columns).
struct RevalidationSummary {
  std::optional<int> trial;                // the trial whose gait was re-run; none: no safe trial
  int noisy = 0;                           // noisy re-runs recorded
  int noisy_safe = 0;                      // ... that ran and were safe
  std::optional<double> speed;             // mean speed of the noisy re-runs that ran (safe or not), m/s
  int noise_free = 0;                      // noise-free re-runs recorded
  int noise_free_safe = 0;                 // ... that ran and were safe
  std::optional<double> noise_free_speed;  // mean speed of the noise-free re-runs that ran, m/s

  // noisy_safe / noisy; none without noisy re-runs.
  std::optional<double> safe_share() const;
  // Every noise-free re-run ran and was safe; none without noise-free re-runs.
  std::optional<bool> noise_free_is_safe() const;
  // No safe trial: false (nothing to deploy). A safe trial but no re-run (re-validation off): none.
  // Otherwise: every noise-free re-run safe and safe_share() >= kRecoveredSafeShare (each condition
  // holds when there are no re-runs of its kind).
  std::optional<bool> recovered() const;
};

RevalidationSummary summarize_revalidation(const std::vector<TrialRecord>& trials,
                                           const std::vector<RerunRecord>& reruns);
// One line for people: "re-validation of trial 17's gait: 4 of 5 noisy re-runs safe, mean 0.231 m/s;
// noise-free 0.240 m/s, safe; recovered".
std::string to_text(const RevalidationSummary& summary);
// {"trial": 17 | null, "noisy_reruns", "noisy_safe", "safe_share", "speed_m_per_s", "noise_free_reruns",
//  "noise_free_safe", "noise_free_speed_m_per_s", "recovered"} (null where there is no value).
nlohmann::json to_json(const RevalidationSummary& summary);

}  // namespace safeite::ite
