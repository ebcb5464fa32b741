#pragma once
// `safe-ite experiment`: the paper's comparison (Papaspyros et al. 2016, Fig. 2) end to end —
// build or reuse the maps, run every (damage, algorithm, map, replicate) adaptation in parallel
// over runs, keep every run's trial log, write runs.csv and curves.csv, and call the report.
// docs/experiment.md describes the config and the output folder.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map_build.hpp"
#include "safeite/ite/adapt_config.hpp"

namespace safeite::app {

struct ExperimentConfig {
  std::string file;                      // the YAML file this came from
  std::string map_config;                // map build config (resolved relative to `file`)
  MapBuildConfig map_build;              // its contents, with the overrides below applied
  std::vector<std::uint64_t> map_seeds;  // one map per seed
  std::vector<std::string> map_paths;    // one per map; empty: <out>/maps/map<k>.h5
  std::vector<std::string> damages;      // names known to the robot (sim::Damage::named)
  std::vector<std::string> algorithms;   // ite::algorithm_names()
  int replicates = 20;                   // per map
  std::uint64_t seed = 1;                // base of the replicate seeds (replicate_seed)
  int trials = 30;
  bool noise = true;                     // the robot file's per-trial noise
  std::vector<std::string> safety_measures;  // empty: the map's threshold measure
  // maps.threshold: "per_map" (each map's calibrated threshold) or "pooled" (one threshold for every map:
  // the map config's percentile rule over the elites of all maps together).
  std::string threshold_rule = "per_map";
  ite::AdaptConfig adapt;                // shared settings; algorithm and trial budget set per run
};

// Parses and validates eagerly (unknown keys, damage and algorithm names, the map config, the robot):
// ConfigError naming the file and key.
ExperimentConfig load_experiment_config(const std::string& path);
// The resolved config as YAML (absolute paths, every value filled in); `out` resolves default map paths.
// Loading it again gives the same experiment.
std::string to_yaml(const ExperimentConfig& config, const std::string& out);
// Path of map k (1-based).
std::string map_path(const ExperimentConfig& config, const std::string& out, int map);

// The noise seed of replicate r (1-based) on map k (1-based): shared by every damage and algorithm,
// so that algorithms are compared on the same per-trial noise.
std::uint64_t replicate_seed(std::uint64_t base, int map, int replicate);

struct RunSpec {
  std::string damage;
  std::string algorithm;
  int map = 1;        // 1-based
  int replicate = 1;  // 1-based
  std::uint64_t seed = 0;
  std::string log;    // <out>/logs/<damage>/<algorithm>/map<k>_rep<r>.jsonl
};
// Every run, in a fixed order (damage, algorithm, map, replicate).
std::vector<RunSpec> plan_runs(const ExperimentConfig& config, const std::string& out);

struct ExperimentRequest {
  std::string out;       // output folder
  int threads = 0;       // 0: every core
  bool resume = false;   // continue a folder (finished runs are skipped, partial ones resumed)
  bool quiet = false;    // no progress line
};

// Runs the whole experiment into request.out and writes runs.csv and curves.csv (not the report).
// Returns {"runs", "runs_run", "runs_skipped", "runs_resumed", "maps": [...], "map_time_s",
// "adaptation_time_s", "threads"}. Refuses a non-empty folder without resume (IoError).
nlohmann::json run_experiment(const ExperimentConfig& config, const ExperimentRequest& request);

// Reads every run's log and writes <out>/runs.csv and <out>/curves.csv (see docs/experiment.md).
void write_results(const std::vector<RunSpec>& runs, const std::string& out);

// Runs scripts/report.py on `dir` (script folder: $SAFEITE_SCRIPTS_DIR, else the source tree's;
// python: $SAFEITE_PYTHON, else /usr/bin/python3). Throws IoError if `dir` has no runs.csv,
// python or its numpy/scipy/matplotlib are missing, or the script fails.
void run_report(const std::string& dir, bool quiet);

}  // namespace safeite::app
