#pragma once
// The runs of an experiment: one per (damage, algorithm, map, replicate), each with its noise seed
// and trial log.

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
  std::string algorithm;
  int map = 1;        // 1-based
  int replicate = 1;  // 1-based
  std::uint64_t seed = 0;
  std::string log;  // ExperimentLayout::run_log: <out>/logs/<damage>/<algorithm>/map<k>_rep<r>.jsonl
};

// Every run, in a fixed order (damage, algorithm, map, replicate).
std::vector<RunSpec> plan_runs(const ExperimentConfig& config, const std::string& out);

}  // namespace safeite::pipeline
