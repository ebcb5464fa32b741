#pragma once
// An experiment split into independent shards (a Slurm job array, several machines) and merged
// again (docs/cluster.md, "Experiments as job arrays"). Shard I of N runs every run whose index in
// plan_runs' fixed order is I - 1 modulo N, writes their trial logs as usual and, instead of
// runs.csv, a shard record DIR/shards/shard-<I>-of-<N>.json. Every run depends on its own seed only,
// so the merged runs.csv is the one a single process would write.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/pipeline/experiment_config.hpp"
#include "safeite/pipeline/experiment_plan.hpp"

namespace safeite::pipeline {

struct Shard {
  int index = 0;  // 1-based; 0: not sharded
  int count = 0;
  bool active() const { return count > 0; }
};

inline constexpr int kMaxShards = 100000;

// "I/N" with 1 <= I <= N <= kMaxShards; InvalidArgument naming --shard otherwise.
Shard parse_shard(const std::string& text);

// The runs of shard `s` (all of them if it is not active), in plan order.
std::vector<RunSpec> select_shard(const std::vector<RunSpec>& runs, Shard s);

// DIR/shards/shard-<I>-of-<N>.json: the shard's tallies, times, machine and software, and the keys
// of its runs (what a merge checks the plan against).
void write_shard_record(const std::string& out, Shard s, const std::vector<RunSpec>& runs,
                        const nlohmann::json& result);

// `safe-ite experiment merge DIR [MORE...]`: copies the trial logs and shard records of each MORE
// folder (shards run elsewhere; the same experiment, checked) into DIR, then writes DIR's runs.csv,
// curves.csv and timing.json from every run's log. Refuses, naming what is wrong, and writes no
// runs.csv when a shard is missing, a shard of another count or plan is present, the same shard or
// run differs between folders, the shards ran with other algorithm defaults, or a run did not
// finish. Returns timing.json's contents.
nlohmann::json merge_experiment(const std::string& dir, const std::vector<std::string>& more);

}  // namespace safeite::pipeline
