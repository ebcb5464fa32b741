#pragma once
// The config of `safe-ite experiment` (the paper's comparison, Papaspyros et al. 2016, Fig. 2):
// which maps, damages, algorithms and replicates. docs/experiment.md describes it.

#include <cstdint>
#include <string>
#include <vector>

#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/trial_record.hpp"
#include "safeite/pipeline/map_build_config.hpp"

namespace safeite::pipeline {

struct ExperimentConfig {
  std::string file;                      // the YAML file this came from
  std::string map_config;                // map build config (resolved relative to `file`)
  MapBuildConfig map_build;              // its contents, with the overrides below applied
  std::vector<std::uint64_t> map_seeds;  // one map per seed
  std::vector<std::string> map_paths;    // one per map; empty: <out>/maps/map<k>.h5
  // maps.gap_profiles: for each map, one more map per profile, built with the same seed across that gap
  // profile at its mean (MapBuildConfig::gap), at <map stem>.<profile>.h5: site-multi weighs the map
  // and these; `oracle` runs use the one of their run's gap.
  std::vector<std::string> gap_profiles;
  std::vector<std::string> damages;  // names known to the robot (sim::Damage::named)
  // gaps: gap profile names of the robot (sim::GapProfile::named; "nominal" for none): each run adapts
  // on gap + damage. Empty (no `gaps:` key): no gap, and the folder's files are as they always were.
  std::vector<std::string> gaps;
  std::vector<std::string> algorithms;  // ite::algorithm_names()
  // oracle: algorithms also run on the map built under the run's own gap profile (each gap must be
  // nominal or one of maps.gap_profiles), under the name "<algorithm>-oracle".
  std::vector<std::string> oracle;
  int replicates = 20;     // per map
  std::uint64_t seed = 1;  // base of the replicate seeds (replicate_seed)
  int trials = 30;
  bool noise = true;                         // the robot file's per-trial noise
  std::vector<std::string> safety_measures;  // empty: the map's threshold measure
  // maps.threshold: "per_map" (each map's calibrated threshold) or "pooled" (one threshold for every
  // map: the map config's percentile rule over the elites of all maps together).
  std::string threshold_rule = "per_map";
  // maps.threshold_percentile: the percentile of the elites' safety the threshold is set at, instead
  // of the map config's (the maps' stored thresholds). Negative: not set. A sensitivity knob
  // (docs/benchmark.md): the maps stay the same, only the line between safe and unsafe moves.
  double threshold_percentile = -1;
  ite::AdaptConfig adapt;  // shared settings; algorithm and trial budget set per run
  // revalidation: each run's re-runs of its recommended gait once its trials are over.
  ite::RevalidationPlan revalidation = ite::RevalidationPlan::sim_default();
};

// Parses and validates eagerly (unknown keys, damage, gap and algorithm names, the map config, the robot):
// ConfigError naming the file and key.
ExperimentConfig load_experiment_config(const std::string& path);
// The resolved config as YAML (absolute paths, every value filled in); `out` resolves default map paths.
// Loading it again gives the same experiment.
std::string to_yaml(const ExperimentConfig& config, const std::string& out);
// The resolved config as an experiment folder made before re-validation existed has it (to_yaml
// without the `revalidation` key): such a folder resumes, and its runs get their re-runs.
std::string to_yaml_before_revalidation(const ExperimentConfig& config, const std::string& out);
// Path of map k (1-based); with a gap profile (one of maps.gap_profiles; "" or "nominal": the map
// itself), the path of map k built across it: <stem>.<profile>.h5.
std::string map_path(const ExperimentConfig& config, const std::string& out, int map,
                     const std::string& profile = "");
// The build config of map k (1-based): the experiment's map config with that map's seed (and the gap
// profile, for one of maps.gap_profiles).
MapBuildConfig map_build_config(const ExperimentConfig& config, int map, int threads,
                                const std::string& profile = "");
// "" and every maps.gap_profiles entry: the variants of each map, the nominal one first.
std::vector<std::string> map_variants(const ExperimentConfig& config);

}  // namespace safeite::pipeline
