#pragma once
// A robot described by data only: a YAML file (configs/icub_crawler.yaml) naming an MJCF model,
// the actuated joints with their controller ranges, the contact groups that define the
// descriptor, the body whose displacement is the speed, episode and noise settings, and the
// robot's named damages. Loading validates everything eagerly against the compiled model:
// an unknown joint, geom or body name, a wrong type or a bad range is a ConfigError naming
// the file and the key. A RobotModel is cheap to copy (the compiled model is shared, read-only).

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "safeite/core/range.hpp"
#include "safeite/sim/model_ptr.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/physics_options.hpp"

namespace safeite::sim {

// One actuated joint driven by the controller (see controller.hpp).
struct ControlledJoint {
  std::string name;      // MJCF joint name (hinge or slide)
  std::string actuator;  // MJCF position actuator driving it
  int joint_id = -1;
  int qpos_adr = -1;
  int dof_adr = -1;
  int actuator_id = -1;
  double posture = 0.0;        // rad, the joint's angle in the initial posture (keyframe or qpos0)
  double amplitude_max = 0.0;  // rad, amplitude for parameter value 1 (sine controller)
  double offset_max = 0.0;     // rad, offset range: posture +- offset_max (sine controller)
  double ctrl_min = 0.0;       // rad, targets are clamped to the actuator's ctrlrange
  double ctrl_max = 0.0;
};

// Geoms of one limb; the descriptor holds one contact fraction per group, in file order.
struct ContactGroup {
  std::string name;
  std::vector<std::string> geoms;
  std::vector<int> geom_ids;
};

// The controller kind and its layout (`controller:` in the robot file; docs/controller.md).
//   sine:        per joint (amplitude, phase, offset), then the frequency: 3 J + 1 parameters
//                (the crawler's controller, the default);
//   square_wave: the Nature 2015 hexapod controller: per signal (amplitude, phase, duty cycle), each
//                a smoothed square wave at a fixed frequency driving one or more joints with a
//                signed scale: 3 S parameters.
struct SignalDrive {
  std::size_t joint = 0;  // index into RobotConfig::joints
  double scale = 0.0;     // rad at amplitude 1 (signed: the tibia follows the femur negated)
};
struct ControllerSignal {
  std::string name;
  std::vector<SignalDrive> drives;
};
struct ControllerConfig {
  enum class Kind { kSine, kSquareWave };
  Kind kind = Kind::kSine;
  double frequency = 1.0;                 // Hz (square_wave)
  int samples = 100;                      // table entries per period (square_wave; Nature: 100)
  double smoothing = 0.1;                 // Gaussian kernel half-width, fraction of a period (Nature: 0.1)
  std::vector<ControllerSignal> signals;  // square_wave, in parameter order
};

struct EpisodeConfig {
  double duration = 5.0;            // s, measured part of the episode
  double settle = 0.5;              // s, holding the posture before measuring (not measured)
  double ramp = 0.5;                // s, controller amplitude and offset ramp up from 0 to 1
  double safety_percentile = 0.95;  // the safety statistic (see evaluator.hpp)
};

// How long an episode may be, wherever its length enters (robot file, map config, --duration,
// --seconds): at most an hour of measured time, and at most kMaxEpisodeSteps physics steps at the
// model's timestep (the step count, and the force recorded at every step, must fit in memory).
inline constexpr double kMaxEpisodeSeconds = 3600.0;
inline constexpr double kMaxEpisodeSteps = 1e8;
inline Range episode_seconds() { return Range::above_up_to(0, kMaxEpisodeSeconds); }
// Throws InvalidArgument "<name>: <seconds> s at the model's timestep of <timestep> s is <n> physics
// steps, more than the 100000000 an episode may have" when `seconds` / `timestep` exceeds
// kMaxEpisodeSteps.
void check_episode_steps(const std::string& name, double seconds, double timestep);

// When a rollout stops being a valid gait.
struct ValidityConfig {
  std::string body;                   // body checked for flipping and height (default: speed body)
  std::array<double, 3> down_axis{};  // body-frame axis pointing at the floor when upright
  double min_down_cos = 0.0;          // flipped if cos(down_axis, world down) < this
  double min_height = 0.05;           // m, body origin below this height: collapsed
  double max_height = 2.0;            // m, above this: explosion
  double max_speed = 10.0;            // m/s, root linear speed above this: explosion
  double max_joint_speed = 100.0;     // rad/s, any joint faster: explosion
};

struct RobotConfig {
  std::string name;
  std::string file;        // the YAML file this was loaded from
  std::string model_file;  // MJCF path (resolved relative to the YAML file)
  std::string keyframe;    // initial state: this keyframe, or qpos0 if empty
  std::string speed_body;
  std::array<double, 3> forward_axis{};  // body-frame axis whose floor projection is the heading
  std::vector<std::string> ground_geoms;
  double frequency_min = 0.5;  // Hz, gait frequency for parameter value 0 (sine controller)
  double frequency_max = 1.5;  // Hz, for parameter value 1 (sine controller)
  ControllerConfig controller;
  std::vector<ControlledJoint> joints;
  std::vector<ContactGroup> contact_groups;
  EpisodeConfig episode;
  ValidityConfig validity;
  NoiseConfig noise;                           // replicate noise of this robot (not used unless asked)
  PhysicsOptions physics;                      // solver overrides applied to the model (empty: the MJCF's)
  std::vector<double> reference;               // reference gait, a solution in [0,1]^n
  std::map<std::string, std::string> damages;  // named damage -> YAML path (resolved)
  std::vector<std::string> damage_order;       // names in file order
};

class RobotModel {
 public:
  // Loads and validates a robot YAML file and compiles its MJCF model (with its `physics:`
  // settings applied).
  static RobotModel load(const std::string& yaml_path);
  // This robot on a copy of its model with `physics` applied over its own settings (a key set in
  // both takes `physics`'s value); config().physics is the merged settings and hash() also covers
  // them. Empty `physics`: this robot as it is. For comparing settings side by side (bench_physics).
  RobotModel with_physics(const PhysicsOptions& physics) const;

  const RobotConfig& config() const { return config_; }
  const std::string& name() const { return config_.name; }
  // The intact compiled model, shared read-only.
  const ModelPtr& model() const { return model_; }
  // Number of controller parameters (solution dimension).
  std::size_t num_params() const;
  // Number of contact groups (descriptor dimension).
  std::size_t num_contact_groups() const { return config_.contact_groups.size(); }
  // Total mass times |gravity| (N): the unit of the safety measure.
  double body_weight() const { return body_weight_; }
  int keyframe_id() const { return keyframe_id_; }
  int speed_body_id() const { return speed_body_id_; }
  int validity_body_id() const { return validity_body_id_; }
  // Per geom: contact group index, or -1; and whether it is ground.
  const std::vector<int>& geom_group() const { return geom_group_; }
  const std::vector<char>& geom_is_ground() const { return geom_is_ground_; }
  // FNV-1a hash (hex) of the YAML text and the MJCF text: identifies the robot a map was built for.
  const std::string& hash() const { return hash_; }
  // Named damages defined by the robot file, in file order.
  const std::vector<std::string>& damage_names() const { return config_.damage_order; }

 private:
  RobotConfig config_;
  ModelPtr model_;
  double body_weight_ = 0.0;
  int keyframe_id_ = -1;
  int speed_body_id_ = -1;
  int validity_body_id_ = -1;
  std::vector<int> geom_group_;
  std::vector<char> geom_is_ground_;
  std::string hash_;
};

// The built-in robot: <data dir>/configs/icub_crawler.yaml (safeite/core/data_dir.hpp).
std::string default_robot_path();

}  // namespace safeite::sim
