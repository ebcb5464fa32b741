#pragma once
// The config of a map build (the YAML of `safe-ite map build --config`, also stored in every map):
// the robot, the budget, the grid, MAP-Elites, the safety-threshold calibration rule and optional
// physics overrides.

#include <cstdint>
#include <optional>
#include <string>

#include "safeite/core/range.hpp"
#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/sim/physics_options.hpp"

namespace safeite::pipeline {

// How the safety threshold of the adaptation is calibrated from the intact map:
// the `percentile`-th percentile of the elites' values of `measure`.
struct ThresholdRule {
  std::string measure = "safety";
  double percentile = 50.0;
};

struct MapBuildConfig {
  std::string file;   // the YAML file this came from
  std::string robot;  // robot YAML (resolved relative to `file`)
  std::uint64_t seed = 1;
  std::uint64_t evaluations = 100000;
  std::uint64_t checkpoint_every = 10000;
  std::uint64_t stats_every = 1000;
  int threads = 0;              // 0: every core
  double episode_duration = 0;  // s; 0: the robot file's value
  // The simulated conditions the map is built under: a reality-gap profile of the robot (a built-in
  // name or a file, docs/reality-gap.md) at its mean, without its sensor noise; "": the nominal robot.
  std::string gap;
  // Overrides of the robot's solver settings for this map's evaluations only (`physics:`, the robot
  // file's keys and checks; docs/maps.md), applied over the robot file's own. The map stays the robot
  // file's (its robot_model_hash), so it adapts on that robot with its own physics: how a map built
  // with cheaper physics does there is what the key is for. Empty: the robot file's settings.
  sim::PhysicsOptions physics;
  qd::ArchiveConfig archive;  // dimension names must be contact group names or "safety"
  qd::MapElitesConfig map_elites;
  ThresholdRule threshold;
  std::string yaml;  // the resolved config as YAML text (stored in the map)
};

// The range of `episode_duration` (s; 0: the robot file's value), also that of the experiment's
// maps.episode_duration: [0, sim::kMaxEpisodeSeconds].
Range episode_duration_range();

// Parses and validates a map config; errors name the file and key (every number has its range:
// seed, evaluations, intervals, threads, episode_duration, percentile, physics, the archive's and
// MAP-Elites' keys).
MapBuildConfig load_map_build_config(const std::string& path);
// The same from YAML text (`origin` names it in errors), e.g. the config stored in a map; a
// relative robot path is taken as it is.
MapBuildConfig parse_map_build_config(const std::string& text, const std::string& origin);
// The resolved config as YAML (every field, defaults filled in).
std::string to_yaml(const MapBuildConfig& config);

// What `safe-ite map build`'s flags and safeite.build_map's arguments replace in the config file;
// an unset value keeps the file's.
struct MapBuildOverrides {
  std::optional<std::uint64_t> evaluations;  // --evals
  std::optional<int> threads;                // --threads (0: every core)
  std::optional<std::uint64_t> seed;         // --seed
  std::optional<std::uint64_t> checkpoint_every;
  std::optional<std::string> gap;  // --gap ("nominal": none)
};

// `config` with `overrides` applied and its `yaml` rewritten to match: the resolved config that a
// map stores, the same for the CLI and Python.
MapBuildConfig apply_overrides(MapBuildConfig config, const MapBuildOverrides& overrides);

// The first setting in which two configs would build different maps (seed, episode length, gap,
// physics, grid, MAP-Elites, threshold rule; `with_budget`: also the evaluation budget), as
// "seed: 1 vs 2"; empty if they build the same map. Threads, checkpoint and statistics intervals do
// not change a map and are not compared; nor is the robot's path (the robot is compared by model
// hash: a map folder may move to another machine).
std::string map_config_difference(const MapBuildConfig& a, const MapBuildConfig& b, bool with_budget);

// Physics overrides as maps and messages show them: the set keys as JSON
// ({"iterations":10,"solver":"pgs"}), or "none".
std::string physics_text(const sim::PhysicsOptions& physics);

// The `physics:` of a map's stored config (`origin` names it in errors); none when the key is absent,
// as in maps from before it. Only that key is read, so that an older map whose other keys no longer
// parse still resumes as before.
sim::PhysicsOptions stored_physics(const std::string& config_yaml, const std::string& origin);

}  // namespace safeite::pipeline
