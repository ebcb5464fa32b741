#pragma once
// The robot a map was built for: which robot file to load for it, and the one check that a robot
// is that model (used by map build --resume, adapt, map transfer and the experiment).

#include <string>

#include "safeite/qd/archive_file.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

// The robot file for a map whose config names `map_robot_path` (may be empty): `override_path` if
// given, else `map_robot_path` if it exists, else the built-in robot.
std::string robot_path_for(const std::string& map_robot_path, const std::string& override_path);

// InvalidArgument "<map_path>: the map was built for another robot model (hash H) than
// <robot_path> (hash R)" unless the map's robot model hash is empty or `robot`'s.
void check_map_robot(const std::string& map_path, const qd::ArchiveMetadata& metadata,
                     const sim::RobotModel& robot, const std::string& robot_path);

}  // namespace safeite::pipeline
