#pragma once
// `safe-ite robot check robot.yaml` below its flags: runs the robot file's reference gait and N seeded
// random gaits, intact and under each named damage, and names what looks wrong with the robot file
// (docs/your-robot.md, "robot check"):
//   - invalid (flipped, collapsed) at once (within episode.ramp) in most gaits, or diverging in any;
//   - a contact group that never touches the ground in any intact gait;
//   - a safety measure that never varies across the valid gaits;
//   - a damage whose outcome is identical to the intact robot's in every gait;
//   - no movement: |speed| below 0.002 m/s in every valid gait.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/sim/evaluation_result.hpp"

namespace safeite::pipeline {

struct RobotCheckOptions {
  std::string robot;       // robot YAML
  int gaits = 10;          // random gaits besides the reference
  std::uint64_t seed = 1;  // of the random gaits
  int threads = 0;         // 0: every core
  double duration = 0.0;   // s; 0: the robot file's
};

// One row of the table: a set of gaits on the intact robot or one damage.
struct RobotCheckCase {
  std::string name;  // "reference", "random", or a damage name (on every gait)
  std::vector<sim::EvaluationResult> results;
  int changed = -1;  // damages: gaits whose outcome differs from the intact one's
};

struct RobotCheckReport {
  std::string robot;  // the robot's name
  std::vector<std::string> groups;
  std::vector<RobotCheckCase> cases;
  std::vector<std::string> problems;                  // one line each; empty: nothing looks wrong
  nlohmann::json physics = nlohmann::json::object();  // the robot file's `physics:` overrides (set keys)
  nlohmann::json to_json() const;
  // The physics overrides if any, the table, then the problems (or "no problem found").
  std::string text() const;
};

// Below this speed (m/s) in every valid gait the robot "does not move".
inline constexpr double kStillSpeed = 0.002;

// ConfigError/InvalidArgument for a robot file that does not load or bad options.
RobotCheckReport robot_check(const RobotCheckOptions& options);

// The problems of the measured cases (cases[0] the reference, cases[1] the random gaits, then the
// damages); a fall counts as "at once" up to at_once_s into the episode (robot_check: the robot
// file's episode.ramp). Exposed for tests.
std::vector<std::string> robot_check_problems(const std::vector<RobotCheckCase>& cases,
                                              const std::vector<std::string>& groups, double at_once_s);

}  // namespace safeite::pipeline
