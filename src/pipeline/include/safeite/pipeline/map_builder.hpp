#pragma once
// Building a behavior-performance map of the intact simulated robot: MAP-Elites with checkpoints
// into the output map, resume, statistics, a progress line, the safety-threshold calibration, and
// MPI when launched by mpirun. Used by `safe-ite map build` and by the experiment.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/core/map_paths.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/qd/archive.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

struct MapBuildRequest {
  std::string out;         // output map; also the checkpoint
  bool resume = false;     // continue the checkpoint in `out`
  bool overwrite = false;  // replace an existing `out`
  bool quiet = false;      // no progress line
  bool use_mpi = true;     // under mpirun, spread the evaluations over the ranks (false: threads only)
  // For embedding (the Python module): false leaves SIGINT/SIGTERM alone, `should_stop` is polled at
  // every batch boundary instead (true: final checkpoint, then return with "interrupted": true), and
  // `on_progress` sees each batch.
  bool handle_signals = true;
  std::function<bool()> should_stop = {};
  std::function<void(const qd::RunProgress&, const qd::ArchiveStats&)> on_progress = {};
};

// Builds (or, with resume, continues) a map as `config` says; writes `out`, <stem>.config.yaml and
// <stem>.stats.jsonl. Under mpirun every rank calls it: rank 0 returns the summary (the keys of
// `safe-ite map build --json`), worker ranks {"mpi_worker": rank}. SIGINT/SIGTERM end it cleanly at a
// batch boundary with a final checkpoint ("interrupted": true). The evaluations run on
// evaluated_robot(config, robot file) (the summary then has "physics"); resume refuses a map built
// with other physics overrides.
nlohmann::json build_map(const MapBuildConfig& config, const MapBuildRequest& request);

// Where the maps across gap profiles go beside a map (core/map_paths.hpp).
using safeite::map_variant_path;
using safeite::profile_map_path;

// One map of a build across several reality-gap profiles (`map build --gap-profiles`).
struct ProfileMapBuild {
  std::string profile;    // as given: "nominal", a built-in profile ("gap-medium") or a profile file
  std::string out;        // profile_map_path(out, profile)
  MapBuildConfig config;  // the base config across `profile`
};

// The maps of `profiles`, each `base` across one profile, planned and checked before any is built:
// InvalidArgument "gap profile <p>: <why>" for a profile the robot cannot take, "gap profile <p> is
// named twice (one map each)" for two profiles that would write the same map.
std::vector<ProfileMapBuild> plan_profile_maps(const MapBuildConfig& base,
                                               const std::vector<std::string>& profiles,
                                               const std::string& out);

// Builds the planned maps one after another, each as build_map(map.config, request with out =
// map.out); `on_built` sees each summary as it is done. Returns {"maps": [summaries]}. On threads,
// or under mpirun (request.use_mpi) over the ranks, all maps in one MPI session: worker ranks serve
// every map and return {"mpi_worker": rank}. An interrupted map (SIGINT/SIGTERM, should_stop) ends
// the build after its checkpoint: the later maps are not started. With request.resume, maps that
// already have their config's evaluations are skipped (not in the summaries) and maps not started
// are built from scratch, so resuming such a build continues at the map it was cut in.
nlohmann::json build_maps(
    const std::vector<ProfileMapBuild>& maps, const MapBuildRequest& request,
    const std::function<void(const ProfileMapBuild&, const nlohmann::json&)>& on_built = {});

// The calibrated threshold (ThresholdRule) of an archive; throws InvalidArgument if it is empty.
double calibrate_threshold(const qd::Archive& archive, const ThresholdRule& rule);
// Metadata of a map built from `config` on the robot file `robot` (config YAML, that robot's hash even
// with config.physics set, seed, gap profile, physics overrides as extra "physics").
qd::ArchiveMetadata map_metadata(const MapBuildConfig& config, const sim::RobotModel& robot);
// The robot a map's evaluations run on: the robot file's `robot` with config.physics applied over its
// own settings (RobotModel::with_physics; `robot` itself when there is none).
sim::RobotModel evaluated_robot(const MapBuildConfig& config, const sim::RobotModel& robot);
// The robot a map is built on: nominal (an empty Damage), or across config.gap at the profile's mean
// without its sensor noise (GapProfile::mean, without_sensor_noise). ConfigError for an unknown
// profile or one naming elements the robot lacks.
sim::Damage map_conditions(const MapBuildConfig& config, const sim::RobotModel& robot);
// Adds safety_threshold, safety_threshold_measure and safety_threshold_percentile to `metadata`.
void store_threshold(qd::ArchiveMetadata& metadata, const qd::Archive& archive, const ThresholdRule& rule);

}  // namespace safeite::pipeline
