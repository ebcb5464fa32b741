#pragma once
// Shared by `safe-ite adapt` and `safe-ite experiment`: loading a map for adaptation, and the
// trial loop (ask, execute on the robot, tell, append to the durable trial log).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/adapter.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/sim/robot.hpp"

namespace safeite::app {

struct MapForAdaptation {
  std::string path;
  std::string hash;  // FNV-1a of the file's bytes: trial logs refer to it
  std::shared_ptr<const qd::ArchiveFile> file;
  std::string threshold_measure;  // from the metadata (default "safety")
  std::optional<double> threshold;
  std::string robot_path;         // the robot file the map was built with (from its config), may be empty
  double episode_duration = 0;    // s, from its config; 0: the robot file's
};

// Loads and validates a map file (IoError if corrupt or foreign; InvalidArgument if empty).
MapForAdaptation load_map_for_adaptation(const std::string& path);

// The robot file for `map`: `override_path` if given, else the one the map was built with if it
// exists, else the built-in robot.
std::string robot_path_for(const MapForAdaptation& map, const std::string& override_path);
// Loads that robot; InvalidArgument if the map was built for another robot model (hash mismatch).
sim::Robot load_robot_for(const MapForAdaptation& map, const std::string& robot_path);

// The adaptation's view of the map: `measures` (empty: the metadata's threshold measure) with
// `thresholds` (empty: the metadata's threshold; InvalidArgument if the map has none).
ite::MapPrior make_map_prior(const MapForAdaptation& map, std::vector<std::string> measures,
                             std::vector<double> thresholds);

// Runs trials until the adapter stops; every record is appended (fsynced) to `log` before the next
// trial starts, then the summary line. `on_trial` is called after each logged trial.
void run_trials(ite::Adapter& adapter, ite::Robot& robot, ite::TrialLogWriter& log,
                const std::function<void(const ite::TrialRecord&)>& on_trial = {});

}  // namespace safeite::app
