#include "safeite/pipeline/experiment_maps.hpp"

#include <optional>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/pipeline/map_builder.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

void check_experiment_map(const ExperimentConfig& c, int k, const std::string& path,
                          const qd::ArchiveFile& file, bool resuming, const std::string& profile) {
  const MapBuildConfig wanted = map_build_config(c, k, 0, profile);
  if (file.metadata.seed != wanted.seed) {
    throw ConfigError(c.file + ": maps: " + path + " was built with seed " +
                      std::to_string(file.metadata.seed) + ", not map " + std::to_string(k) + "'s seed " +
                      std::to_string(wanted.seed) + " (set maps.seeds to match, or name another path)");
  }
  if (file.metadata.config_yaml.empty()) return;
  MapBuildConfig stored;
  try {
    stored = parse_map_build_config(file.metadata.config_yaml, path + " (stored config)");
  } catch (const ConfigError& e) {
    throw ConfigError(c.file + ": maps: " + path + ": its stored config does not read as a map config (" +
                      e.what() + "); name another path");
  }
  const std::string diff = map_config_difference(stored, wanted, /*with_budget=*/!resuming);
  if (!diff.empty()) {
    throw ConfigError(c.file + ": maps: " + path + " was built with another map config than map " +
                      std::to_string(k) + "'s (" + diff +
                      ", the map's vs the experiment's); remove it or name " + "another path");
  }
}

namespace {

// True if the checkpoint in `file` is short of the budget of `mc` (a build continues it); false
// if it is finished: MAP-Elites runs whole batches only, so a build stops once the next batch
// would exceed the budget (qd::run_map_elites).
bool continues(const qd::ArchiveFile& file, const MapBuildConfig& mc) {
  if (!file.is_checkpoint()) return false;
  const std::uint64_t done = file.map_elites_state->evaluations;
  if (!file.map_elites_config) return false;
  // The next batch of the checkpoint's own scheduler (its emitters' sizes).
  return done + qd::resume_map_elites(file).next_batch_size() <= mc.evaluations;
}

}  // namespace

void check_existing_maps(const ExperimentConfig& c, const std::string& out) {
  std::optional<sim::RobotModel> robot;
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
    for (const std::string& profile : map_variants(c)) {
      const std::string path = map_path(c, out, k, profile);
      if (!io::file_exists(path)) continue;
      const qd::ArchiveFile file = qd::load_archive(path);
      check_experiment_map(c, k, path, file, continues(file, map_build_config(c, k, 0, profile)), profile);
      if (!robot) robot.emplace(sim::RobotModel::load(c.map_build.robot));
      check_map_robot(path, file.metadata, *robot, c.map_build.robot);
    }
  }
}

void check_maps_ready(const ExperimentConfig& c, const std::string& out) {
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
    for (const std::string& profile : map_variants(c)) {
      const std::string path = map_path(c, out, k, profile);
      const bool missing = !io::file_exists(path);
      if (!missing && !continues(qd::load_archive(path), map_build_config(c, k, 0, profile))) continue;
      throw StateError("map " + std::to_string(k) + (profile.empty() ? "" : " (" + profile + ")") + ": " +
                       path + (missing ? " does not exist" : " is not finished") +
                       "; a shard never builds maps: build them first with `safe-ite experiment --config " +
                       c.file + " --out " + out + " --maps-only`");
    }
  }
}

nlohmann::json prepare_map(const ExperimentConfig& c, const std::string& path, int k, int threads, bool quiet,
                           const std::string& profile) {
  const MapBuildConfig mc = map_build_config(c, k, threads, profile);
  nlohmann::json j = {{"map", k}, {"path", path}, {"seed", mc.seed}};
  if (!profile.empty()) j["gap_profile"] = profile;
  bool resume = false;
  if (io::file_exists(path)) {
    const qd::ArchiveFile file = qd::load_archive(path);
    resume = continues(file, mc);
    check_experiment_map(c, k, path, file, resume, profile);
    if (!resume) {
      log::info("map {}: reusing {} ({} filled cells)", k, path, file.archive.size());
      j["action"] = "reused";
      return j;
    }
    log::info("map {}: {} has {} of {} evaluations: continuing it", k, path,
              file.map_elites_state->evaluations, mc.evaluations);
  } else {
    io::make_directories(io::parent_directory(path));
    log::info("map {}: building {} ({} evaluations, seed {})", k, path, mc.evaluations, mc.seed);
  }
  // Threads only: under mpirun the experiment owns the MPI session (its runs go to the ranks).
  const nlohmann::json built = build_map(mc, {path, resume, false, quiet, /*use_mpi=*/false});
  if (built.value("interrupted", false)) {
    throw StateError("map building was interrupted: rerun with --resume to continue it");
  }
  if (!io::file_exists(path))
    throw StateError("map " + std::to_string(k) + ": the build wrote no map " + path);
  j["action"] = resume ? "resumed" : "built";
  j["build"] = built;
  return j;
}

}  // namespace safeite::pipeline
