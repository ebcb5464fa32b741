#include "safeite/pipeline/map_for_adaptation.hpp"

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/range.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/pipeline/map_robot.hpp"

namespace safeite::pipeline {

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
  if (m.file->metadata.has_number("safety_threshold")) {
    m.threshold = check_range(path + ": stored safety_threshold", m.file->metadata.number("safety_threshold"),
                              ite::safety_range());
  }
  if (!m.file->metadata.config_yaml.empty()) {
    config::Node cfg;
    try {
      cfg = config::Node::parse(m.file->metadata.config_yaml, path + " (stored config)");
      if (cfg.has("robot")) m.robot_path = cfg.get<std::string>("robot");
      m.has_config = true;
    } catch (const ConfigError&) {
      // a map from another tool: no robot path, the caller must name the robot
    }
    // A stored episode length outside what a map build accepts is refused, not used.
    if (m.has_config)
      m.episode_duration = cfg.get_in<double>("episode_duration", episode_duration_range(), 0.0);
  }
  return m;
}

sim::RobotModel load_robot_for(const MapForAdaptation& map, const std::string& override_path,
                               std::string* used_path) {
  const std::string robot_path = robot_path_for(map.robot_path, override_path);
  sim::RobotModel robot = sim::RobotModel::load(robot_path);
  check_map_robot(map.path, map.file->metadata, robot, robot_path);
  if (used_path != nullptr) *used_path = robot_path;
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

void check_same_descriptors(const MapForAdaptation& map, const MapForAdaptation& other) {
  const qd::Archive& a = map.file->archive;
  const qd::Archive& b = other.file->archive;
  const auto& da = a.config().dimensions;
  const auto& db = b.config().dimensions;
  auto refuse = [&](const std::string& what) {
    throw InvalidArgument(other.path + ": not in the descriptor space of " + map.path + " (" + what +
                          "); the maps weighed together must describe behaviors the same way");
  };
  if (da.size() != db.size())
    refuse(std::to_string(db.size()) + " descriptor dimensions, not " + std::to_string(da.size()));
  for (std::size_t i = 0; i < da.size(); ++i) {
    if (da[i].name != db[i].name || da[i].lower != db[i].lower || da[i].upper != db[i].upper) {
      refuse("dimension " + std::to_string(i + 1) + " is " + db[i].name + " [" + std::to_string(db[i].lower) +
             ", " + std::to_string(db[i].upper) + "], not " + da[i].name + " [" +
             std::to_string(da[i].lower) + ", " + std::to_string(da[i].upper) + "]");
    }
  }
  if (a.solution_dim() != b.solution_dim()) {
    refuse("controllers of " + std::to_string(b.solution_dim()) + " parameters, not " +
           std::to_string(a.solution_dim()));
  }
}

}  // namespace safeite::pipeline
