#pragma once
// The records of a trial log (format "safe-ite-trial-log", version 1; see
// trial_log.hpp for the file). Conversions to JSON validate eagerly: a record
// that would not read back (NaN, negative sigma, wrong trial number) is
// refused when written, not discovered on resume.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/robot.hpp"

namespace safeite::ite {

inline constexpr const char* kTrialLogFormat = "safe-ite-trial-log";
inline constexpr int kTrialLogVersion = 1;

// How a run's recommended gait (its best safe trial's controller) is re-validated once its trials are
// over: `noisy` re-runs with the robot's own noise (on a real robot, every re-run), then `noise_free`
// ones (a simulated robot without its per-trial noise). Re-runs are not trials: they update no model
// and count in no trial budget (docs/adaptation.md, "Re-validation").
struct RevalidationPlan {
  int noisy = 0;
  int noise_free = 0;

  static RevalidationPlan off() { return {}; }
  // `safe-ite adapt --robot-mode sim` and `safe-ite experiment`: 5 noisy and 1 noise-free re-run.
  static RevalidationPlan sim_default() { return {5, 1}; }
  // Each count: 0..100.
  static Range count_range() { return Range::count(0, 100); }

  int total() const { return noisy + noise_free; }
  // Re-run k (1..total()) is noisy for k <= noisy: the noisy re-runs come first.
  bool is_noisy(int rerun) const { return rerun <= noisy; }
  // Throws InvalidArgument naming the count ("revalidation.noisy: expected 0..100, got -1").
  void validate() const;
  // "5 noisy and 1 noise-free re-runs", "none".
  std::string text() const;
  bool operator==(const RevalidationPlan& o) const { return noisy == o.noisy && noise_free == o.noise_free; }
  bool operator!=(const RevalidationPlan& o) const { return !(*this == o); }
};

// {"noisy": N, "noise_free": M}, and back (InvalidArgument naming the key).
nlohmann::json to_json(const RevalidationPlan& plan);
RevalidationPlan revalidation_plan_from_json(const nlohmann::json& value);

// First line of a log: what the run was, so a resume can check it continues
// the same run. `config` is the resolved configuration, either a JSON object
// or a string of YAML text; it must be equal for a resume.
struct LogHeader {
  std::string map_hash;   // fingerprint of the map file (e.g. io::hex64 of its bytes)
  std::string algorithm;  // "ite", "moite", "site", "site-delta", ...
  nlohmann::json config;  // resolved config (object or YAML text)
  std::uint64_t seed = 0;
  std::string start_time;        // ISO 8601 UTC, e.g. utc_timestamp()
  std::string software_version;  // safeite::kVersion by default when created with make_header()
  std::string robot;             // Robot::name(), informative only (not checked on resume)
  nlohmann::json extra = nlohmann::json::object();  // free-form, not checked on resume
  // The run's re-validation ("revalidation" in the header); absent in logs written before
  // re-validation existed, which then take the plan of the run that continues them.
  std::optional<RevalidationPlan> revalidation;
};

// A model's prediction at the chosen cell before the trial (in the model's own units).
struct ModelPrediction {
  double mean = 0.0;
  double sigma = 0.0;  // standard deviation, >= 0
};

struct TrialRecord {
  int trial = 0;  // 1, 2, 3, ... without gaps
  std::int64_t cell = -1;
  std::vector<double> params;
  std::vector<double> descriptor;
  std::map<std::string, ModelPrediction> predictions;  // by model name ("speed", "safety", ...)
  double acquisition = 0.0;                            // value of the acquisition function at the chosen cell
  bool ok = true;              // false: the robot could not run the trial (speed/safety unused)
  double speed = 0.0;          // observed, m/s
  std::vector<double> safety;  // observed, one per safety measure
  bool safe = false;           // every safety value within its threshold (false when !ok)
  std::string message;         // from the robot, may be empty
  double wall_time = 0.0;      // time the robot took, s
  nlohmann::json extra = nlohmann::json::object();  // algorithm-specific numbers (e.g. "p_feasible")
  // Top-level entries an algorithm adds to the line, by key (site-budget's "risk_budget": the budget
  // after the trial). Keys other than the record's own read back into here.
  nlohmann::json fields = nlohmann::json::object();
};

// One re-run of the recommended gait, a "revalidation" line after the summary (trial_log.hpp).
struct RerunRecord {
  int rerun = 0;           // 1, 2, ... without gaps (the noisy re-runs first)
  bool noise = true;       // false: a noise-free re-run
  int trial = 0;           // the trial whose controller was re-run: the run's best safe trial
  std::int64_t cell = -1;  // its cell
  bool ok = true;          // false: the robot could not run it (speed/safety unused)
  double speed = 0.0;      // observed, m/s
  std::vector<double> safety;
  bool safe = false;  // every safety value within its threshold (false when !ok)
  std::string message;
  double wall_time = 0.0;  // s
};

// The record of a re-run from its request and what the robot observed. Throws InvalidArgument for
// an observation tell() would refuse (a speed or safety value not finite, the wrong safety count).
RerunRecord make_rerun_record(const RerunRequest& request, const Observation& observation,
                              const std::vector<double>& thresholds);

// The record of a trial from what was asked and what the robot observed:
// trial, cell, params, descriptor, ok, speed, safety, message, wall_time, and
// safe = is_safe(observation.safety, thresholds) when the trial ran (false
// otherwise). The caller adds predictions, acquisition and extra. Throws
// InvalidArgument if a ran trial's safety count differs from the thresholds'.
TrialRecord make_trial_record(const TrialRequest& request, const Observation& observation,
                              const std::vector<double>& thresholds);

// Header with start_time = now and software_version = safeite::kVersion.
LogHeader make_header(std::string map_hash, std::string algorithm, nlohmann::json config, std::uint64_t seed);
// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utc_timestamp();

// To and from the log's JSON lines ("type": "header" / "trial"). to_json
// throws InvalidArgument naming the field; from_json throws InvalidArgument
// naming the key and what was expected.
nlohmann::json to_json(const LogHeader& header);
nlohmann::json to_json(const TrialRecord& record);
nlohmann::json to_json(const RerunRecord& record);  // "type": "revalidation"
LogHeader header_from_json(const nlohmann::json& line);
TrialRecord trial_from_json(const nlohmann::json& line);
RerunRecord rerun_from_json(const nlohmann::json& line);

// Empty if `recorded` may be continued by a run described by `expected`,
// otherwise a sentence saying what differs (map hash, algorithm, seed, config keys, and the
// re-validation plan when both headers have one).
std::string header_mismatch(const LogHeader& recorded, const LogHeader& expected);

}  // namespace safeite::ite
