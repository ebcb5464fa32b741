#include "safeite/pipeline/adaptation_session.hpp"

#include <chrono>
#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"

namespace safeite::pipeline {

nlohmann::json sim_robot_json(const std::string& robot_path, const std::string& damage, bool noise,
                              double episode_duration, const sim::GapProfile& gap,
                              const std::string& model_hash, const nlohmann::json& physics) {
  nlohmann::json j = {{"mode", "sim"},
                      {"robot", robot_path},
                      {"damage", damage},
                      {"noise", noise},
                      {"episode_duration", episode_duration}};  // 0: the robot file's
  if (!gap.empty()) j["gap"] = gap.to_json();
  if (!model_hash.empty()) j["model_hash"] = model_hash;
  if (!physics.empty()) j["physics"] = physics;
  return j;
}

namespace {

bool has_model_hash(const nlohmann::json& config) {
  return config.is_object() && config.contains("robot") && config["robot"].is_object() &&
         config["robot"].contains("model_hash");
}

}  // namespace

AdaptationSession::AdaptationSession(ite::Adapter adapter, ite::Robot& robot,
                                     const nlohmann::json& robot_json, std::uint64_t seed,
                                     nlohmann::json extra, ite::RevalidationPlan revalidation)
    : adapter_(std::move(adapter)), robot_(robot), plan_(revalidation) {
  plan_.validate();
  const ite::AdaptConfig& cfg = adapter_.config();
  const nlohmann::json config_json = {{"adapt", ite::to_json(cfg)},
                                      {"safety_measures", adapter_.prior().safety_names},
                                      {"thresholds", adapter_.thresholds()},
                                      {"robot", robot_json}};
  header_ = ite::make_header(adapter_.prior().map_hash, cfg.algorithm, config_json, seed);
  header_.robot = robot_.name();
  header_.extra = std::move(extra);
  header_.revalidation = plan_;
}

void AdaptationSession::create(const std::string& path) {
  if (log_) throw StateError(path + ": the session already has a log (" + log_->path() + ")");
  log_.emplace(ite::TrialLogWriter::create(path, header_));
}

std::size_t AdaptationSession::resume(const std::string& path) {
  if (log_) throw StateError(path + ": the session already has a log (" + log_->path() + ")");
  if (has_model_hash(header_.config)) {
    // A log from before headers recorded the robot's model hash continues with its header as it was.
    try {
      if (!has_model_hash(ite::read_trial_log(path).header.config))
        header_.config["robot"].erase("model_hash");
    } catch (const Error&) {
      // unreadable: TrialLogWriter::resume says why
    }
  }
  auto resumed = ite::TrialLogWriter::resume(path, header_);
  if (!resumed.contents.warning.empty()) log::warn("{}", resumed.contents.warning);
  std::size_t replayed = 0;
  if (resumed.contents.summary) {
    // The trials are over: they are kept as logged (a log of an older version need not replay).
    reruns_ = resumed.contents.reruns;
    logged_.emplace(std::move(resumed.contents));
  } else {
    for (const auto& record : resumed.contents.trials) adapter_.replay(record);
    replayed = resumed.contents.trials.size();
  }
  log_.emplace(std::move(resumed.writer));
  return replayed;
}

AdaptationSession::Start AdaptationSession::open(const std::string& path) {
  if (io::file_exists(path) && std::filesystem::file_size(path) > 0) {
    const ite::TrialLogContents contents = ite::read_trial_log(path);
    if (ite::log_is_finished(contents, plan_)) return Start::kFinished;
    resume(path);
    return logged_ ? Start::kRevalidating : Start::kResumed;
  }
  io::make_directories(io::parent_directory(path));
  create(path);  // an empty file (a run killed before its header) is started again
  return Start::kCreated;
}

void AdaptationSession::run_trials(const std::function<void(const ite::TrialRecord&)>& on_trial) {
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
}

ite::Summary AdaptationSession::run(const std::function<void(const ite::TrialRecord&)>& on_trial,
                                    const std::function<void(const ite::RerunRecord&)>& on_rerun) {
  if (!log_) throw StateError("AdaptationSession::run: create(), resume() or open() a log first");
  if (!log_->has_summary()) run_trials(on_trial);
  if (const auto gait = ite::recommended_gait(trials())) {
    ite::revalidate(robot_, plan_, *gait, adapter_.thresholds(), static_cast<int>(reruns_.size()),
                    [&](const ite::RerunRecord& r) {
                      log_->append_rerun(r);
                      reruns_.push_back(r);
                      if (on_rerun) on_rerun(r);
                    });
  }
  return summary();
}

const std::vector<ite::TrialRecord>& AdaptationSession::trials() const {
  return logged_ ? logged_->trials : adapter_.trials();
}

ite::Summary AdaptationSession::summary() const {
  if (!logged_) return adapter_.summary();
  return ite::summarize(logged_->trials, logged_->summary->value("stop_reason", ""));
}

const std::string& AdaptationSession::log_path() const {
  if (!log_) throw StateError("AdaptationSession: no log yet");
  return log_->path();
}

}  // namespace safeite::pipeline
