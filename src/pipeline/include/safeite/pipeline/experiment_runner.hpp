#pragma once
// `safe-ite experiment` end to end: build or reuse the maps, run every (damage, algorithm, map,
// replicate) adaptation in parallel over runs (threads, or MPI ranks under mpirun), keep every
// run's trial log, and write runs.csv and curves.csv. docs/experiment.md describes the folder.

#include <nlohmann/json.hpp>
#include <string>

#include "safeite/pipeline/experiment_config.hpp"
#include "safeite/pipeline/experiment_shards.hpp"

namespace safeite::pipeline {

struct ExperimentRequest {
  std::string out;         // output folder
  int threads = 0;         // 0: every core
  bool resume = false;     // continue a folder (finished runs are skipped, partial ones resumed)
  bool quiet = false;      // no progress line
  bool maps_only = false;  // build (or resume) the maps, then stop: no runs, no runs.csv
  // Only this shard's runs (experiment_shards.hpp): the maps must be built already, the folder may
  // hold other shards' work (a shard resumes its own), and a shard record replaces runs.csv.
  Shard shard;
};

// Runs the whole experiment into request.out and writes runs.csv and curves.csv (not the report).
// Returns {"runs", "runs_run", "runs_skipped", "runs_resumed", "runs_revalidated" (runs whose trials
// were over and only their re-runs ran; counted in runs_run), "maps": [...], "map_time_s",
// "adaptation_time_s", "threads"}; under mpirun, worker ranks return {"mpi_worker": rank}. With
// maps_only: {"maps", "map_time_s", "map_cpu_s", "threads", "maps_only": true} once the maps are there.
// Refuses a non-empty folder without resume (IoError), and a map that was built with another
// config, robot or episode length than the experiment's (ConfigError). A shard refuses maps that
// are missing or unfinished (StateError) and maps_only (InvalidArgument).
nlohmann::json run_experiment(const ExperimentConfig& config, const ExperimentRequest& request);

}  // namespace safeite::pipeline
