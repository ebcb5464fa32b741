#pragma once
// The maps of an experiment: built if missing, continued if their checkpoint is short of the
// budget, reused if finished, and refused if they were built with another config.

#include <nlohmann/json.hpp>
#include <string>

#include "safeite/pipeline/experiment_config.hpp"
#include "safeite/qd/archive_file.hpp"

namespace safeite::pipeline {

// ConfigError unless the map in `file` (at `path`) was built as map `k` of the experiment would
// build it: the same resolved map config (seed, budget unless `resuming`, episode length, grid,
// MAP-Elites, threshold rule). A map that stores no config is checked on its seed only.
void check_experiment_map(const ExperimentConfig& config, int k, const std::string& path,
                          const qd::ArchiveFile& file, bool resuming, const std::string& profile = "");

// Checks every map of the experiment that exists already (check_experiment_map, and its robot
// model against the experiment's robot), before anything is written.
void check_existing_maps(const ExperimentConfig& config, const std::string& out);

// StateError unless every map of the experiment exists and is finished (what a shard needs: it
// never builds one), naming the first that is not and the command that builds them.
void check_maps_ready(const ExperimentConfig& config, const std::string& out);

// Builds map k (1-based) at `path` if missing, continues it if its checkpoint is short of the
// budget, else reuses it; returns {"map", "path", "seed", "action": built|resumed|reused[, "build"]}.
// With a gap profile (one of maps.gap_profiles), the same for map k built across it.
nlohmann::json prepare_map(const ExperimentConfig& config, const std::string& path, int k, int threads,
                           bool quiet, const std::string& profile = "");

}  // namespace safeite::pipeline
