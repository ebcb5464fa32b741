#include "adaptation.hpp"

#include <chrono>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::app {

MapForAdaptation load_map_for_adaptation(const std::string& path) {
  MapForAdaptation m;
  m.path = path;
  m.file = std::make_shared<const qd::ArchiveFile>(qd::load_archive(path));
  if (m.file->archive.empty()) throw InvalidArgument(path + ": the map is empty (no elite to try)");
  m.hash = io::hex64(io::fnv1a64(io::read_file(path)));
  const auto& extra = m.file->metadata.extra;
  m.threshold_measure = "safety";
  if (auto it = extra.find("safety_threshold_measure"); it != extra.end()) {
    if (const auto* s = std::get_if<std::string>(&it->second)) m.threshold_measure = *s;
  }
  if (m.file->metadata.has_number("safety_threshold")) m.threshold = m.file->metadata.number("safety_threshold");
  if (!m.file->metadata.config_yaml.empty()) {
    try {
      const auto cfg = config::Node::parse(m.file->metadata.config_yaml, path + " (stored config)");
      if (cfg.has("robot")) m.robot_path = cfg.get<std::string>("robot");
      if (cfg.has("episode_duration")) m.episode_duration = cfg.get<double>("episode_duration");
    } catch (const ConfigError&) {
      // a map from another tool: no robot path, the caller must name the robot
    }
  }
  return m;
}

std::string robot_path_for(const MapForAdaptation& map, const std::string& override_path) {
  if (!override_path.empty()) return override_path;
  return io::file_exists(map.robot_path) ? map.robot_path : sim::default_robot_path();
}

sim::Robot load_robot_for(const MapForAdaptation& map, const std::string& robot_path) {
  sim::Robot robot = sim::Robot::load(robot_path);
  const std::string& hash = map.file->metadata.robot_model_hash;
  if (!hash.empty() && hash != robot.hash()) {
    throw InvalidArgument(map.path + ": the map was built for another robot model (hash " + hash + ") than " +
                          robot_path + " (hash " + robot.hash() + ")");
  }
  return robot;
}

ite::MapPrior make_map_prior(const MapForAdaptation& map, std::vector<std::string> measures,
                             std::vector<double> thresholds) {
  if (measures.empty()) measures = {map.threshold_measure};
  if (thresholds.empty()) {
    if (measures.size() != 1 || measures[0] != map.threshold_measure || !map.threshold) {
      throw InvalidArgument(map.path + ": the map stores no safety threshold for '" + measures[0] +
                            "'; give thresholds explicitly (--threshold)");
    }
    thresholds = {*map.threshold};
  }
  return ite::map_prior_from_archive(map.file->archive, measures, thresholds, map.hash);
}

void run_trials(ite::Adapter& adapter, ite::Robot& robot, ite::TrialLogWriter& log,
                const std::function<void(const ite::TrialRecord&)>& on_trial) {
  while (!adapter.done()) {
    const ite::Proposal& proposal = adapter.ask();
    const auto start = std::chrono::steady_clock::now();
    ite::Observation obs = robot.execute(proposal.request());
    if (obs.wall_time <= 0) obs.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ite::TrialRecord record = adapter.tell(obs);
    log.append_trial(record);
    if (on_trial) on_trial(record);
  }
  log.append_summary(ite::to_json(adapter.summary()));
}

}  // namespace safeite::app
