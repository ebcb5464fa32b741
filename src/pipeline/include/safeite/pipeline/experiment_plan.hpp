#pragma once
// The runs of an experiment: one per (damage, algorithm, map, replicate), and per gap profile when the
// config lists `gaps:`, each with its noise seed and trial log.

#include <cstdint>
#include <string>
#include <vector>

#include "safeite/pipeline/experiment_config.hpp"

namespace safeite::pipeline {

// The noise seed of replicate r (1-based) on map k (1-based): shared by every damage and algorithm,
// so that algorithms are compared on the same per-trial noise.
std::uint64_t replicate_seed(std::uint64_t base, int map, int replicate);

struct RunSpec {
  std::string damage;
  std::string gap;        // a gap profile name ("" without `gaps:`); its draw comes from `seed`
  std::string algorithm;  // as the tables name it: the algorithm, or "<algorithm>-oracle" for an oracle run
  int map = 1;            // 1-based
  int replicate = 1;      // 1-based
  std::uint64_t seed = 0;
  std::string log;  // ExperimentLayout::run_log: <out>/logs/<condition>/<algorithm>/map<k>_rep<r>.jsonl
  // An oracle run (ExperimentConfig::oracle): `rule` on map k built across the run's own gap profile.
  bool oracle = false;
  std::string rule() const { return oracle ? algorithm.substr(0, algorithm.size() - 7) : algorithm; }
  // The folder name of the run's robot: the damage, or "<damage>+<gap>" with a gap.
  std::string condition() const { return gap.empty() ? damage : damage + "+" + gap; }
};

// Every run, in a fixed order ([gap,] damage, algorithm (then the oracle runs), map, replicate). Paired runs
// of a gap share its draw: it comes from the replicate's seed, like the trial noise.
std::vector<RunSpec> plan_runs(const ExperimentConfig& config, const std::string& out);

}  // namespace safeite::pipeline
