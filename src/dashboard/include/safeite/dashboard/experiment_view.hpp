#pragma once
// What the experiment view shows of an experiment folder (docs/experiment.md), running or finished:
// one row per run from its trial log under logs/<damage>/<algo>/map<k>_rep<r>.jsonl (followed
// incrementally, like the adaptation's log), the progress against the plan in experiment.yaml,
// and summary.json (the statistics) when the report has been made.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "safeite/dashboard/log_follower.hpp"

namespace safeite::dashboard {

class ExperimentScanner {
 public:
  // Throws IoError if `dir` is not a folder.
  explicit ExperimentScanner(std::string dir);

  // {"runs": [{damage, algorithm, map, replicate, trials, unsafe_trials, failed_trials,
  //   best_safe_speed, first_safe_trial, finished, curve: [best safe speed after each trial]}],
  //  "progress": {"finished", "started", "total" (null without experiment.yaml), "eta_s" (null
  //   until two runs finished)}, "problems": [...]}. Rescans the folder (new logs, grown logs).
  nlohmann::json scan();
  // summary.json parsed, or null if there is none yet; {"error": ...} if it is not JSON.
  nlohmann::json summary() const;
  const std::string& dir() const { return dir_; }

 private:
  struct Run {
    std::string damage, algorithm;
    int map = 0, replicate = 0;
    LogFollower log;
    double finished_at = 0;  // mtime when its summary was first seen (0: not finished)
  };
  std::string dir_;
  std::map<std::string, Run> runs_;  // by path
};

// Total runs planned by a resolved experiment.yaml (maps x [gaps x] damages x algorithms x replicates), or
// -1 if the file is missing or does not say.
long planned_runs(const std::string& experiment_yaml);

// The registered algorithms as the page shows them (ite::describe_algorithms(): name, title,
// description, options), for /api/info.
nlohmann::json algorithms_json();

}  // namespace safeite::dashboard
