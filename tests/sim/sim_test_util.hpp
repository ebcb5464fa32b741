#pragma once
// Shared helpers of the sim tests: paths to the robots and common controllers.

#include <string>
#include <vector>

#include "safeite/core/io.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::sim::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(SAFEITE_SOURCE_DIR) + "/" + relative;
}
inline std::string icub_path() { return source_path("configs/icub_crawler.yaml"); }
inline std::string test_robot_path(const std::string& file) {
  return source_path("tests/data/robots/" + file);
}

// Loaded once: compiling the MJCF is the slow part.
inline const RobotModel& icub() {
  static const RobotModel robot = RobotModel::load(icub_path());
  return robot;
}

// Zero amplitude, centred offsets: the robot holds its posture.
inline std::vector<double> still_controller(const RobotModel& robot) {
  std::vector<double> x(robot.num_params(), 0.5);
  for (std::size_t j = 0; j < robot.config().joints.size(); ++j) x[3 * j] = 0.0;
  return x;
}

// Writes `text` to a fresh file under the build tree and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string dir = std::string(SAFEITE_BINARY_DIR) + "/test_sim_tmp";
  io::make_directories(dir);
  const std::string path = dir + "/" + name;
  io::atomic_write_file(path, text);
  return path;
}

}  // namespace safeite::sim::testing
