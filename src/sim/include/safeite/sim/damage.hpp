#pragma once
// Damages as data. A damage spec (YAML) lists changes to the robot:
//
//   name: locked_shoulder
//   description: right shoulder pitch locked at the crawl angle
//   changes:
//     - {type: lock_joint, joint: r_shoulder_pitch, angle: -1.4}   # rad
//     - {type: passive_joint, joint: l_elbow}                       # actuator off, joint free
//     - {type: scale_torque, actuator: l_knee, factor: 0.3}         # forcerange *= factor
//     - {type: remove_segment, body: l_forearm}                     # body and subtree vanish
//     - {type: shorten_segment, body: l_shank, factor: 0.5}         # segment length *= factor
//
// Damages edit a COPY of the compiled mjModel (MuJoCo 2.2.2 has no model-editing API, and editing
// the compiled arrays keeps the intact MJCF the single source of truth); the shared intact model is
// never modified. How each change is made is documented in docs/damages.md. Names are checked
// when the damage is applied: an unknown joint, actuator or body is a ConfigError naming the file
// and the key.

#include <cstdint>
#include <string>
#include <vector>

#include "safeite/sim/gap.hpp"
#include "safeite/sim/model_ptr.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::sim {

class Damage {
 public:
  enum class Kind { kLockJoint, kPassiveJoint, kScaleTorque, kRemoveSegment, kShortenSegment };
  struct Change {
    Kind kind;
    std::string target;  // joint, actuator or body name
    double value = 0.0;  // lock angle (rad) or factor
    std::string where;   // "<file>: changes[i]" for error messages
  };

  // The intact robot (no change).
  Damage() = default;
  static Damage parse(const std::string& yaml_text, const std::string& origin);
  static Damage load_file(const std::string& path);
  // "none"/"intact" -> no damage; a name from the robot's `damages:` table; else a YAML file path.
  // Throws ConfigError listing the known names if it is neither.
  static Damage named(const RobotModel& robot, const std::string& name_or_file);
  // The damage `name_or_file` across the gap profile `gap` (GapProfile::named; "" or "nominal": none),
  // drawn for the run with `seed` (GapProfile::draw_for_run).
  static Damage named(const RobotModel& robot, const std::string& name_or_file, const std::string& gap,
                      std::uint64_t seed);

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  const std::vector<Change>& changes() const { return changes_; }
  // No change and no gap: the intact, nominal robot.
  bool empty() const { return changes_.empty() && gap_.empty(); }

  // This damage on a robot across a reality gap (gap.hpp): apply() makes the damage's changes, then
  // the gap's model perturbations; evaluators take its latency and sensor noise from gap(). The
  // profile must be resolved (GapProfile::draw); InvalidArgument otherwise. The name stays the damage's.
  Damage with_gap(GapProfile gap) const;
  const GapProfile& gap() const { return gap_; }

  // The robot's model with this damage (and gap), as a new copy (the intact model itself if empty).
  ModelPtr apply(const RobotModel& robot) const;

 private:
  std::string name_ = "intact";
  std::string description_;
  std::vector<Change> changes_;
  GapProfile gap_;
};

}  // namespace safeite::sim
