#include "safeite/pipeline/map_robot.hpp"

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::pipeline {

std::string robot_path_for(const std::string& map_robot_path, const std::string& override_path) {
  if (!override_path.empty()) return override_path;
  return io::file_exists(map_robot_path) ? map_robot_path : sim::default_robot_path();
}

void check_map_robot(const std::string& map_path, const qd::ArchiveMetadata& metadata,
                     const sim::RobotModel& robot, const std::string& robot_path) {
  const std::string& hash = metadata.robot_model_hash;
  if (hash.empty() || hash == robot.hash()) return;
  throw InvalidArgument(map_path + ": the map was built for another robot model (hash " + hash + ") than " +
                        robot_path + " (hash " + robot.hash() + ")");
}

}  // namespace safeite::pipeline
