#pragma once
// The tables of an experiment folder, from its runs' trial logs (see docs/experiment.md), and
// the report on them (scripts/report.py).

#include <string>
#include <vector>

#include "safeite/core/script_runner.hpp"
#include "safeite/pipeline/experiment_plan.hpp"

namespace safeite::pipeline {

// runs.csv's header. Columns 1-13 are those of every earlier version, in their order (an identity
// check compares columns 1-12 with older runs); the re-validation's six follow (docs/experiment.md).
inline constexpr const char* kRunsCsvHeader =
    "damage,algorithm,map,replicate,seed,best_safe_speed,unsafe_trials,trials,failed_trials,first_safe_trial,"
    "best_cell,stop_reason,wall_time_s,"
    "reval_speed,reval_noise_free_speed,reval_safe_share,reval_noisy_reruns,reval_noise_free_safe,recovered";

// Reads every run's log and writes <out>/runs.csv and <out>/curves.csv (StateError if a run has
// not finished). runs.csv's columns after wall_time_s are the re-validation's (docs/experiment.md).
// When the runs have gap profiles (`gaps:`), both tables end with a `gap` column; otherwise they
// have none, as before gaps existed.
void write_results(const std::vector<RunSpec>& runs, const std::string& out);

// Runs scripts/report.py on `dir` with `scripts` (the CLI's: apps/python_scripts.hpp). Throws
// IoError if `dir` has no runs.csv, python or its numpy/scipy/matplotlib are missing, or the
// script fails.
void run_report(const ScriptRunner& scripts, const std::string& dir, bool quiet);

}  // namespace safeite::pipeline
