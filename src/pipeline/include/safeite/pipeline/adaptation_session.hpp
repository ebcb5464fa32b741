#pragma once
// One adaptation run, shared by `safe-ite adapt` and every run of `safe-ite experiment`: the log
// header, a new or resumed durable trial log (the resumed trials replayed into the models), the
// trial loop (ask, execute on the robot, tell, append to the log before the next trial), and the
// re-validation of the recommended gait once the trials are over (ite/revalidation.hpp).

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "safeite/ite/adapter.hpp"
#include "safeite/ite/revalidation.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/sim/gap.hpp"

namespace safeite::pipeline {

// What a log header records of a simulated robot; with a gap profile, its resolved draw as `gap`
// (none without one, so the headers of runs without a gap are as they always were); with
// `model_hash` (sim::RobotModel::hash), "model_hash", so that a gait replayed from the log is
// replayed on the same model (logs written before it have none: they resume, and replay unchecked);
// with the robot file's `physics:` overrides (sim::PhysicsOptions::to_json, not empty), "physics".
nlohmann::json sim_robot_json(const std::string& robot_path, const std::string& damage, bool noise,
                              double episode_duration, const sim::GapProfile& gap = {},
                              const std::string& model_hash = "",
                              const nlohmann::json& physics = nlohmann::json::object());

class AdaptationSession {
 public:
  // kRevalidating: the log's trials were over (it has its summary), its re-runs were not.
  enum class Start { kCreated, kResumed, kRevalidating, kFinished };

  // `robot` must outlive the session. The header records the adapter's config, safety measures
  // and thresholds, `robot_json` (sim_robot_json, or the bridge's or operator's description),
  // `seed` and the re-validation plan, so that a resume checks that it continues the same run;
  // `extra` is informative.
  AdaptationSession(ite::Adapter adapter, ite::Robot& robot, const nlohmann::json& robot_json,
                    std::uint64_t seed, nlohmann::json extra = nlohmann::json::object(),
                    ite::RevalidationPlan revalidation = ite::RevalidationPlan::off());

  // A new log at `path`; refuses a file that exists and is not empty.
  void create(const std::string& path);
  // Continues the run logged in `path` (IoError if its header differs, StateError if it is
  // finished: its summary and every re-run of the plan are there; a header written before headers
  // recorded robot.model_hash is taken without it). An interrupted run's trials are
  // replayed into the adapter: returns how many. A log whose trials are over but whose re-runs are
  // missing (killed during the re-validation, or written before re-validation existed) continues
  // with its re-runs: its trials are kept as logged, not replayed (returns 0).
  std::size_t resume(const std::string& path);
  // A finished log is left as it is (kFinished, nothing to run), a partial one resumed (kResumed,
  // or kRevalidating when only re-runs are missing), else created.
  Start open(const std::string& path);

  // Runs trials until the adapter stops (none if the resumed log's trials were over); every record
  // is appended (fsynced) to the log before the next trial starts, then the summary line (with the
  // loop's wall_time_s). Then the re-runs of the plan not yet logged, each appended (fsynced) before
  // the next: none if no trial was safe. `on_trial` and `on_rerun` are called after each logged line.
  ite::Summary run(const std::function<void(const ite::TrialRecord&)>& on_trial = {},
                   const std::function<void(const ite::RerunRecord&)>& on_rerun = {});

  const ite::Adapter& adapter() const { return adapter_; }
  const ite::LogHeader& header() const { return header_; }
  const std::string& log_path() const;
  const ite::RevalidationPlan& revalidation_plan() const { return plan_; }
  // The resumed log's trials were over: run() only re-validates.
  bool resumed_after_trials() const { return logged_.has_value(); }
  // The run's trials: the adapter's, or those of a resumed log whose trials were over.
  const std::vector<ite::TrialRecord>& trials() const;
  // Every re-run in the log so far, the resumed log's first.
  const std::vector<ite::RerunRecord>& reruns() const { return reruns_; }
  ite::Summary summary() const;
  ite::RevalidationSummary revalidation() const { return ite::summarize_revalidation(trials(), reruns_); }

 private:
  void run_trials(const std::function<void(const ite::TrialRecord&)>& on_trial);

  ite::Adapter adapter_;
  ite::Robot& robot_;
  ite::LogHeader header_;
  ite::RevalidationPlan plan_;
  std::optional<ite::TrialLogWriter> log_;
  // A resumed log whose trials were over: its trials and summary line, as logged.
  std::optional<ite::TrialLogContents> logged_;
  std::vector<ite::RerunRecord> reruns_;
};

}  // namespace safeite::pipeline
