#pragma once
// One adaptation run, shared by `safe-ite adapt` and every run of `safe-ite experiment`: the log
// header, a new or resumed durable trial log (the resumed trials replayed into the models), and
// the trial loop (ask, execute on the robot, tell, append to the log before the next trial).

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "safeite/ite/adapter.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"

namespace safeite::pipeline {

// What a log header records of a simulated robot.
nlohmann::json sim_robot_json(const std::string& robot_path, const std::string& damage, bool noise,
                              double episode_duration);

class AdaptationSession {
 public:
  enum class Start { kCreated, kResumed, kFinished };

  // `robot` must outlive the session. The header records the adapter's config, safety measures
  // and thresholds, `robot_json` (sim_robot_json, or the bridge's or operator's description) and
  // `seed`, so that a resume checks that it continues the same run; `extra` is informative.
  AdaptationSession(ite::Adapter adapter, ite::Robot& robot, const nlohmann::json& robot_json,
                    std::uint64_t seed, nlohmann::json extra = nlohmann::json::object());

  // A new log at `path`; refuses a file that exists and is not empty.
  void create(const std::string& path);
  // Continues the interrupted run logged in `path` (IoError if its header differs, StateError if
  // it is finished): its trials are replayed into the adapter. Returns how many.
  std::size_t resume(const std::string& path);
  // A finished log is left as it is (kFinished, nothing to run), a partial one resumed, else created.
  Start open(const std::string& path);

  // Runs trials until the adapter stops; every record is appended (fsynced) to the log before the
  // next trial starts, then the summary line (with the loop's wall_time_s). `on_trial` is called
  // after each logged trial.
  ite::Summary run(const std::function<void(const ite::TrialRecord&)>& on_trial = {});

  const ite::Adapter& adapter() const { return adapter_; }
  const ite::LogHeader& header() const { return header_; }
  const std::string& log_path() const;

 private:
  ite::Adapter adapter_;
  ite::Robot& robot_;
  ite::LogHeader header_;
  std::optional<ite::TrialLogWriter> log_;
};

}  // namespace safeite::pipeline
