#pragma once
// Shared helpers of the sim tests: paths to the robots and common controllers.

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "safeite/core/error.hpp"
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

// The iCub YAML with one textual edit, written under the build tree with its model and damage paths
// made absolute; returns its path.
inline std::string edited_icub(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = io::read_file(icub_path());
  const auto pos = text.find(from);
  if (pos == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not in the YAML");
  text.replace(pos, from.size(), to);
  text = std::regex_replace(text, std::regex("\\.\\./models/"), source_path("models/"));
  text = std::regex_replace(text, std::regex("damages/"), source_path("configs/damages/"));
  return write_temp(name, text);
}

// Loading `path` must throw a ConfigError naming the file and containing `fragment`.
inline void expect_config_error(const std::string& path, const std::string& fragment) {
  try {
    RobotModel::load(path);
    ADD_FAILURE() << "expected ConfigError mentioning '" << fragment << "'";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << "message should name the file: " << what;
  }
}

}  // namespace safeite::sim::testing
