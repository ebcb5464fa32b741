// A sharded experiment (experiment_shards.hpp) on the quadruped test robot (MuJoCo: label sim):
// N shards merge to the single-process run, in one folder or several; a killed shard continues on
// rerun; a merge with a missing, foreign or conflicting shard is refused and writes no runs.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/error_of.hpp"
#include "pipeline_sim_fixture.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_runner.hpp"
#include "safeite/pipeline/experiment_shards.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;
using testing::runs_without_times;
using testing::scratch;
using testing::tiny_experiment;
using testing::write_text;
namespace fs = std::filesystem;

nlohmann::json run(const ExperimentConfig& c, const std::string& out, Shard shard = {}) {
  ExperimentRequest r;
  r.out = out;
  r.threads = 2;
  r.quiet = true;
  r.shard = shard;
  return run_experiment(c, r);
}

// The single-process run's runs.csv (without wall times) and curves.csv, in `dir`/single.
struct Reference {
  std::vector<std::string> runs;
  std::string curves;
};

Reference single_run(const ExperimentConfig& c, const std::string& dir) {
  run(c, dir + "/single");
  return {runs_without_times(dir + "/single"), io::read_file(ExperimentLayout(dir + "/single").curves_csv())};
}

// curves.csv's rows carry no wall time: equal runs give equal files.
void expect_same_tables(const Reference& want, const std::string& out) {
  EXPECT_EQ(runs_without_times(out), want.runs);
  EXPECT_EQ(io::read_file(ExperimentLayout(out).curves_csv()), want.curves);
}

TEST(ExperimentShards, ThreeShardsMergeToTheSingleProcessRun) {
  const std::string dir = scratch("shards_merge");
  const ExperimentConfig c = tiny_experiment(dir);
  const Reference want = single_run(c, dir);  // builds the shared map (maps.paths)
  const std::string out = dir + "/sharded";
  std::size_t total = 0;
  for (int i = 1; i <= 3; ++i) {
    const nlohmann::json r = run(c, out, Shard{i, 3});
    total += r["runs"].get<std::size_t>();
    EXPECT_TRUE(io::file_exists(ExperimentLayout(out).shard_record(i, 3)));
    EXPECT_FALSE(io::file_exists(ExperimentLayout(out).runs_csv())) << "a shard writes no runs.csv";
  }
  EXPECT_EQ(total, plan_runs(c, out).size());
  const nlohmann::json timing = merge_experiment(out, {});
  EXPECT_EQ(timing["runs"], plan_runs(c, out).size());
  EXPECT_EQ(timing["shards"].size(), 3u);
  EXPECT_TRUE(timing["merged"].get<bool>());
  expect_same_tables(want, out);
  // A shard run again skips its finished runs; the merge gives the same tables again.
  EXPECT_EQ(run(c, out, Shard{2, 3})["runs_skipped"], run(c, out, Shard{2, 3})["runs"]);
  merge_experiment(out, {});
  expect_same_tables(want, out);
}

TEST(ExperimentShards, AMissingShardIsNamedAndNothingIsMerged) {
  const std::string dir = scratch("shards_missing");
  const ExperimentConfig c = tiny_experiment(dir);
  run(c, dir + "/maps-first");  // builds the shared map
  const std::string out = dir + "/sharded";
  run(c, out, Shard{1, 3});
  run(c, out, Shard{3, 3});
  const std::string e = error_of<StateError>([&] { merge_experiment(out, {}); });
  EXPECT_NE(e.find("missing shard 2/3"), std::string::npos) << e;
  EXPECT_FALSE(io::file_exists(ExperimentLayout(out).runs_csv()));
  // Records of another split of the same experiment are refused, not mixed.
  run(c, out, Shard{2, 3});
  run(c, out, Shard{1, 2});
  const std::string mixed = error_of<StateError>([&] { merge_experiment(out, {}); });
  EXPECT_NE(mixed.find("different shard counts (2, 3)"), std::string::npos) << mixed;
  EXPECT_FALSE(io::file_exists(ExperimentLayout(out).runs_csv()));
}

// As a kill (or a Slurm preemption) leaves a shard: one of its logs cut inside a trial, no record.
TEST(ExperimentShards, AKilledShardContinuesOnRerunAndThenMerges) {
  const std::string dir = scratch("shards_killed");
  const ExperimentConfig c = tiny_experiment(dir);
  const Reference want = single_run(c, dir);
  const std::string out = dir + "/sharded";
  run(c, out, Shard{1, 2});
  run(c, out, Shard{2, 2});
  const std::vector<RunSpec> mine = select_shard(plan_runs(c, out), Shard{2, 2});
  const std::string text = io::read_file(mine.at(1).log);
  write_text(mine.at(1).log, text.substr(0, text.find('\n', text.find('\n') + 1) + 25));
  fs::remove(ExperimentLayout(out).shard_record(2, 2));
  const std::string e = error_of<StateError>([&] { merge_experiment(out, {}); });
  EXPECT_NE(e.find("missing shard 2/2"), std::string::npos) << e;
  const nlohmann::json again = run(c, out, Shard{2, 2});  // the requeue: the same command
  EXPECT_EQ(again["runs_resumed"], 1);
  EXPECT_EQ(again["runs_skipped"].get<std::size_t>(), mine.size() - 1);
  merge_experiment(out, {});
  expect_same_tables(want, out);
}

TEST(ExperimentShards, ShardsRunInOtherFoldersAreCopiedInAndConflictsRefused) {
  const std::string dir = scratch("shards_folders");
  const ExperimentConfig c = tiny_experiment(dir);
  const Reference want = single_run(c, dir);
  run(c, dir + "/a", Shard{1, 2});
  run(c, dir + "/b", Shard{2, 2});
  EXPECT_NE(error_of<StateError>([&] { merge_experiment(dir + "/a", {}); }).find("missing shard 2/2"),
            std::string::npos);
  merge_experiment(dir + "/a", {dir + "/b"});
  expect_same_tables(want, dir + "/a");
  // The same run with another outcome in a third folder: refused, naming both files.
  fs::create_directories(dir + "/c");
  fs::copy(dir + "/b", dir + "/c", fs::copy_options::recursive);
  const RunSpec r = select_shard(plan_runs(c, dir + "/c"), Shard{2, 2}).front();
  write_text(r.log, io::read_file(r.log) + "\n");
  const std::string e = error_of<StateError>([&] { merge_experiment(dir + "/a", {dir + "/c"}); });
  EXPECT_NE(e.find(r.log), std::string::npos) << e;
  EXPECT_NE(e.find("differs"), std::string::npos) << e;
  // Another experiment's folder is refused before anything is copied.
  const std::string other = dir + "/other";
  fs::create_directories(other);
  std::string yaml = io::read_file(ExperimentLayout(dir + "/a").resolved_config());
  yaml.replace(yaml.find("replicates: 2"), 13, "replicates: 3");
  write_text(other + "/experiment.yaml", yaml);
  const std::string foreign = error_of<ConfigError>([&] { merge_experiment(dir + "/a", {other}); });
  EXPECT_NE(foreign.find("another experiment"), std::string::npos) << foreign;
}

// With `gaps:` each (damage, gap) is its own run: the shards' keys and the merged tables hold the gap.
TEST(ExperimentShards, AnExperimentWithGapsMergesToTheSingleProcessRun) {
  const std::string dir = scratch("shards_gaps");
  write_text(dir + "/map.yaml", testing::map_config_yaml(40, 20));
  write_text(dir + "/experiment.yaml",
             "maps:\n  config: map.yaml\n  seeds: [5]\n  paths: [map.h5]\n"
             "damages: [intact]\nalgorithms: [site]\nreplicates: 2\nseed: 3\ntrials: 3\nnoise: true\n"
             "gaps: [nominal, gap-test]\n");
  const ExperimentConfig c = load_experiment_config(dir + "/experiment.yaml");
  const Reference want = single_run(c, dir);
  const std::string out = dir + "/sharded";
  for (int i = 1; i <= 2; ++i) run(c, out, Shard{i, 2});
  const std::string record = io::read_file(ExperimentLayout(out).shard_record(1, 2));
  EXPECT_NE(record.find("gap-test"), std::string::npos) << record;
  merge_experiment(out, {});
  expect_same_tables(want, out);
  EXPECT_EQ(plan_runs(c, out).size(), 4u);
}

TEST(ExperimentShards, AShardNeverBuildsAMap) {
  const std::string dir = scratch("shards_no_map");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string e = error_of<StateError>([&] { run(c, dir + "/out", Shard{1, 2}); });
  EXPECT_NE(e.find("a shard never builds maps"), std::string::npos) << e;
  EXPECT_NE(e.find("--maps-only"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir + "/out")) << "refused before anything is written";
  EXPECT_FALSE(io::file_exists(dir + "/map.h5"));
}

}  // namespace
}  // namespace safeite::pipeline
