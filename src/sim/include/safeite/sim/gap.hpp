#pragma once
// Reality-gap profiles as data (docs/reality-gap.md): how a "real" robot differs from the simulator
// its map was built on. A profile (YAML) lists perturbations, each optional:
//
//   name: gap-medium
//   description: RWRL-like medium perturbation
//   mass: {scale: {uniform: [0.85, 1.15]}}          # every body's (or `bodies:`) mass and inertia
//   friction: {scale: 0.8}                          # every geom's sliding friction
//   joint_damping: {scale: 1.5, joints: [l_knee]}   # dof damping (every actuated-robot joint if no list)
//   joint_armature: {scale: 1.2}                    # dof armature
//   actuator_gain: {scale: 0.9}                     # position servo gain kp (gainprm[0], biasprm[1])
//   torque_limit: {scale: 0.8}                      # forcerange of force-limited actuators
//   latency: {steps: {uniform: [0, 2]}}             # control steps between a command and the actuator
//   sensor_noise: {speed_std: 0.05, safety_std: 0.05}  # relative, on top of the robot's trial noise
//   ground: {solref: [0.03, 1], solimp: [0.9, 0.95, 0.001, 0.5, 2]}  # compliance of the ground geoms
//   terrain: {slope: 3, direction: 0}               # degrees: uphill towards +x rotated by direction
//   terrain: {steps: {height: 0.01, width: 0.2}}    # m: a heightfield of small square steps
//
// Every number is fixed or drawn per run ({uniform: [lo, hi]}, whole numbers for latency) with the
// seeded Rng passed down; draw() returns the resolved profile (every value fixed), which is what a
// run records and applies. Each number draws from its own split stream, fixed by its key, so adding a
// key or a distribution to one key changes no other key's draw. Values are checked where they are read
// (ConfigError naming the file and key); names of bodies, joints and actuators when the profile meets a robot
// (named(), check_names).

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/rng.hpp"
#include "safeite/sim/model_ptr.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::sim {

// The index of a run's gap draw: Rng(mix_seed(run seed, kGapDrawIndex)). Far from trial numbers
// (< 1000) and re-runs (2^32 + k), so the draw shares no stream with a trial's noise.
inline constexpr std::uint64_t kGapDrawIndex = std::uint64_t{1} << 40;
// The most control steps of latency a profile may ask for (0.5 s at the robots' 5 ms step).
inline constexpr int kMaxLatencySteps = 100;

// One number of a profile: fixed (lo == hi) or uniform in [lo, hi].
struct GapValue {
  double lo = 1.0;
  double hi = 1.0;
  bool integer = false;  // latency: a whole number, drawn uniformly among lo..hi
  bool fixed() const { return lo == hi; }
  double value() const { return lo; }  // the value of a fixed number
  static GapValue at(double v) { return {v, v, false}; }
};

// A scale applied to some named elements of the model (bodies, joints, actuators), or to all.
struct GapScale {
  GapValue factor;
  std::vector<std::string> names;  // empty: every element of its kind
  std::string where;               // "<file>: <key>" for error messages
};

class GapProfile {
 public:
  // The nominal robot (no perturbation).
  GapProfile() = default;
  static GapProfile parse(const std::string& yaml_text, const std::string& origin);
  static GapProfile load_file(const std::string& path);
  // A profile from to_json()'s output (a log header's record); `origin` names it in errors.
  static GapProfile from_json(const nlohmann::json& j, const std::string& origin);
  // "none"/"nominal" -> no gap; a built-in profile of the robot (builtin_dir()/<name>.yaml); else a
  // YAML file path. Names are checked against the robot. ConfigError listing the built-in names if
  // it is none of these.
  static GapProfile named(const RobotModel& robot, const std::string& name_or_file);
  // Where the robot's built-in profiles are: <robot file's folder>/gaps/<robot name>/.
  static std::string builtin_dir(const RobotModel& robot);
  static std::vector<std::string> builtin_names(const RobotModel& robot);

  // ConfigError "<file>: <key>: unknown body 'x' in the robot model" (joint, actuator), or for a
  // torque_limit on actuators without a forcerange.
  void check_names(const RobotModel& robot) const;

  // The resolved profile: every value fixed, drawn from rng's split streams. A fixed profile is
  // returned as it is (no draw).
  GapProfile draw(const Rng& rng) const;
  // The resolved profile of the run with this seed: draw(Rng(mix_seed(seed, kGapDrawIndex))).
  GapProfile draw_for_run(std::uint64_t seed) const;
  // The resolved profile at the middle of every range (whole numbers rounded half away from zero):
  // the typical robot of the profile, on which `map build --gap` builds its map.
  GapProfile mean() const;
  // The same profile without sensor noise: a map records what the simulator predicts, the noise
  // belongs to the trials.
  GapProfile without_sensor_noise() const;
  bool resolved() const;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  const std::string& source() const { return source_; }  // the file it came from ("" inline)
  bool empty() const;

  // The model a damage and this gap are applied to: a copy of the robot's, or with `terrain.steps`
  // the robot's MJCF compiled again with a heightfield ground (same geoms, bodies and joints).
  std::shared_ptr<mjModel> base_model(const RobotModel& robot) const;
  // Applies the model perturbations (everything but latency and sensor noise) to `m`, base_model()'s
  // copy after a damage's changes; recomputes the derived constants. Needs resolved().
  void apply(mjModel& m, const RobotModel& robot) const;
  // Control steps between a controller's command and the actuator (resolved profile).
  int latency_steps() const;
  // `noise` with the profile's sensor noise added in quadrature to the measurement noise, when
  // `noise` is enabled at all: noise-free evaluations (map transfer, noise-free re-runs) stay so.
  NoiseConfig with_sensor_noise(const NoiseConfig& noise) const;

  // The profile as JSON in its YAML layout (fixed numbers as numbers, draws as {"uniform": [lo,
  // hi]}), with its name, description and source: what a log header records. Without `source` it
  // parses back (JSON is YAML) to the same profile.
  nlohmann::json to_json() const;

  struct Ground {
    std::optional<std::array<GapValue, 2>> solref;
    std::optional<std::array<GapValue, 5>> solimp;
  };
  // Small square steps of a heightfield ground: each `width` m square at a height uniform in
  // [0, height] m, the heights drawn from `seed` (itself drawn per run unless given).
  struct Steps {
    GapValue height;  // m
    GapValue width;   // m
    GapValue seed;    // whole number
  };
  struct Terrain {
    GapValue slope = GapValue::at(0.0);      // degrees
    GapValue direction = GapValue::at(0.0);  // degrees, uphill direction from world +x
    std::optional<Steps> steps;
    std::string where;  // "<file>: terrain" for error messages
  };
  struct Perturbations {
    std::optional<GapScale> mass, friction, joint_damping, joint_armature, actuator_gain, torque_limit;
    std::optional<GapValue> latency;                    // steps
    std::optional<GapValue> speed_noise, safety_noise;  // relative std
    std::optional<Ground> ground;
    std::optional<Terrain> terrain;
  };
  const Perturbations& perturbations() const { return p_; }

 private:
  std::string name_ = "nominal";
  std::string description_;
  std::string source_;
  Perturbations p_;
};

}  // namespace safeite::sim
