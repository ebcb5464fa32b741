#include "safeite/pipeline/adaptation_session.hpp"

#include <chrono>
#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"

namespace safeite::pipeline {

nlohmann::json sim_robot_json(const std::string& robot_path, const std::string& damage, bool noise,
                              double episode_duration) {
  return {{"mode", "sim"},
          {"robot", robot_path},
          {"damage", damage},
          {"noise", noise},
          {"episode_duration", episode_duration}};  // 0: the robot file's
}

AdaptationSession::AdaptationSession(ite::Adapter adapter, ite::Robot& robot,
                                     const nlohmann::json& robot_json, std::uint64_t seed,
                                     nlohmann::json extra)
    : adapter_(std::move(adapter)), robot_(robot) {
  const ite::AdaptConfig& cfg = adapter_.config();
  const nlohmann::json config_json = {{"adapt", ite::to_json(cfg)},
                                      {"safety_measures", adapter_.prior().safety_names},
                                      {"thresholds", adapter_.thresholds()},
                                      {"robot", robot_json}};
  header_ = ite::make_header(adapter_.prior().map_hash, cfg.algorithm, config_json, seed);
  header_.robot = robot_.name();
  header_.extra = std::move(extra);
}

void AdaptationSession::create(const std::string& path) {
  if (log_) throw StateError(path + ": the session already has a log (" + log_->path() + ")");
  log_.emplace(ite::TrialLogWriter::create(path, header_));
}

std::size_t AdaptationSession::resume(const std::string& path) {
  if (log_) throw StateError(path + ": the session already has a log (" + log_->path() + ")");
  auto resumed = ite::TrialLogWriter::resume(path, header_);
  if (!resumed.contents.warning.empty()) log::warn("{}", resumed.contents.warning);
  for (const auto& record : resumed.contents.trials) adapter_.replay(record);
  log_.emplace(std::move(resumed.writer));
  return resumed.contents.trials.size();
}

AdaptationSession::Start AdaptationSession::open(const std::string& path) {
  if (io::file_exists(path) && std::filesystem::file_size(path) > 0) {
    if (ite::read_trial_log(path).summary) return Start::kFinished;
    resume(path);
    return Start::kResumed;
  }
  io::make_directories(io::parent_directory(path));
  create(path);  // an empty file (a run killed before its header) is started again
  return Start::kCreated;
}

ite::Summary AdaptationSession::run(const std::function<void(const ite::TrialRecord&)>& on_trial) {
  if (!log_) throw StateError("AdaptationSession::run: create(), resume() or open() a log first");
  const auto start = std::chrono::steady_clock::now();
  while (!adapter_.done()) {
    const ite::Proposal& proposal = adapter_.ask();
    const auto trial_start = std::chrono::steady_clock::now();
    ite::Observation obs = robot_.execute(proposal.request());
    if (obs.wall_time <= 0) {
      obs.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - trial_start).count();
    }
    const ite::TrialRecord record = adapter_.tell(obs);
    log_->append_trial(record);
    if (on_trial) on_trial(record);
  }
  nlohmann::json summary = ite::to_json(adapter_.summary());
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log_->append_summary(summary);
  return adapter_.summary();
}

const std::string& AdaptationSession::log_path() const {
  if (!log_) throw StateError("AdaptationSession: no log yet");
  return log_->path();
}

}  // namespace safeite::pipeline
