#pragma once
// A map loaded for adaptation: its file, hash, calibrated threshold and what it was built with
// (robot, episode length), the one source of truth for the trials run on it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/map_prior.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

struct MapForAdaptation {
  std::string path;
  std::string hash;  // FNV-1a of the file's bytes: trial logs refer to it
  std::shared_ptr<const qd::ArchiveFile> file;
  std::string threshold_measure;  // from the metadata (default "safety")
  std::optional<double> threshold;
  std::string robot_path;       // the robot file the map was built with (from its config), may be empty
  double episode_duration = 0;  // s, from its config; 0: the robot file's
  bool has_config = false;      // its config was read (a map from another tool may have none)
};

// Loads and validates a map file (IoError if corrupt or foreign; InvalidArgument if empty).
MapForAdaptation load_map_for_adaptation(const std::string& path);

// The robot for `map`: `override_path` if given, else the one the map was built with if it exists,
// else the built-in robot; InvalidArgument if it is another robot model than the map's.
sim::RobotModel load_robot_for(const MapForAdaptation& map, const std::string& override_path,
                               std::string* used_path);

// The adaptation's view of the map: `measures` (empty: the metadata's threshold measure) with
// `thresholds` (empty: the metadata's threshold; InvalidArgument if the map has none).
ite::MapPrior make_map_prior(const MapForAdaptation& map, std::vector<std::string> measures,
                             std::vector<double> thresholds);

// Checks that `other` can be weighed beside `map` (site-multi): the same descriptor dimensions (names,
// bounds) and controller length; their cells may differ. InvalidArgument naming both files and the
// first difference.
void check_same_descriptors(const MapForAdaptation& map, const MapForAdaptation& other);

}  // namespace safeite::pipeline
