#pragma once
// The tables of an experiment folder, from its runs' trial logs (see docs/experiment.md), and
// the report on them (scripts/report.py).

#include <string>
#include <vector>

#include "safeite/core/script_runner.hpp"
#include "safeite/pipeline/experiment_plan.hpp"

namespace safeite::pipeline {

// Reads every run's log and writes <out>/runs.csv and <out>/curves.csv (StateError if a run has
// not finished).
void write_results(const std::vector<RunSpec>& runs, const std::string& out);

// Runs scripts/report.py on `dir` with `scripts` (the CLI's: apps/python_scripts.hpp). Throws
// IoError if `dir` has no runs.csv, python or its numpy/scipy/matplotlib are missing, or the
// script fails.
void run_report(const ScriptRunner& scripts, const std::string& dir, bool quiet);

}  // namespace safeite::pipeline
