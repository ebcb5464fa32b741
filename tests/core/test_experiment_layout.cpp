// safeite::ExperimentLayout (core): every path of an experiment folder, and which file names are runs' logs.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "safeite/core/experiment_layout.hpp"

namespace safeite {
namespace {

TEST(ExperimentLayout, EveryPathOfTheFolder) {
  const ExperimentLayout l("results/quick");
  EXPECT_EQ(l.dir(), "results/quick");
  EXPECT_EQ(l.resolved_config(), "results/quick/experiment.yaml");
  EXPECT_EQ(l.maps_dir(), "results/quick/maps");
  EXPECT_EQ(l.map(2), "results/quick/maps/map2.h5");
  EXPECT_EQ(l.logs_dir(), "results/quick/logs");
  EXPECT_EQ(l.algorithm_logs("locked_hip", "site-delta"), "results/quick/logs/locked_hip/site-delta");
  EXPECT_EQ(l.run_log("locked_hip", "site", 3, 12), "results/quick/logs/locked_hip/site/map3_rep12.jsonl");
  EXPECT_EQ(l.runs_csv(), "results/quick/runs.csv");
  EXPECT_EQ(l.curves_csv(), "results/quick/curves.csv");
  EXPECT_EQ(l.timing_json(), "results/quick/timing.json");
  EXPECT_EQ(l.summary_json(), "results/quick/summary.json");
  EXPECT_EQ(l.summary_md(), "results/quick/summary.md");
  EXPECT_EQ(l.videos_dir(), "results/quick/videos");
}

TEST(ExperimentLayout, TrailingSlashesOfTheFolderDoNotChangeThePaths) {
  EXPECT_EQ(ExperimentLayout("out/").runs_csv(), "out/runs.csv");
  EXPECT_EQ(ExperimentLayout("out//").map(1), "out/maps/map1.h5");
  EXPECT_EQ(ExperimentLayout("/").runs_csv(), "/runs.csv");
  EXPECT_EQ(ExperimentLayout("/abs/dir").logs_dir(), "/abs/dir/logs");
}

TEST(ExperimentLayout, OnlyTheNamesItWritesAreRunsLogs) {
  const std::vector<std::pair<int, int>> runs = {{1, 1}, {2, 20}, {10, 1000}, {123456789, 987654321}};
  for (const auto& [map, rep] : runs) {
    const std::string name = ExperimentLayout::run_log_name(map, rep);
    const auto parsed = ExperimentLayout::parse_run_log_name(name);
    ASSERT_TRUE(parsed) << name;
    EXPECT_EQ(parsed->map, map);
    EXPECT_EQ(parsed->replicate, rep);
  }
  EXPECT_EQ(ExperimentLayout::run_log_name(4, 7), "map4_rep7.jsonl");
  for (const char* other :
       {"", "map1_rep1.json", "map1_rep1.jsonl.bak", "map01_rep1.jsonl", "map1_rep01.jsonl",
        "map0_rep1.jsonl", "map-1_rep1.jsonl", "map+1_rep1.jsonl", "map_rep1.jsonl", "map1_rep.jsonl",
        "map1rep1.jsonl", "Map1_rep1.jsonl", "map1_rep1jsonl", "map1234567890_rep1.jsonl", "notes.jsonl",
        "map1_rep1.jsonl/"}) {
    EXPECT_FALSE(ExperimentLayout::parse_run_log_name(other)) << "'" << other << "'";
  }
}

TEST(ExperimentLayout, OnlyTheNamesItWritesAreShardRecords) {
  EXPECT_EQ(ExperimentLayout("out").shard_record(3, 8), "out/shards/shard-3-of-8.json");
  for (const auto& [i, n] : std::vector<std::pair<int, int>>{{1, 1}, {3, 8}, {100000, 100000}}) {
    const auto parsed = ExperimentLayout::parse_shard_record_name(ExperimentLayout::shard_record_name(i, n));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(parsed->index, i);
    EXPECT_EQ(parsed->count, n);
  }
  for (const char* other :
       {"", "shard-0-of-2.json", "shard-3-of-2.json", "shard-01-of-2.json", "shard-1-of-2.jsonl",
        "shard-1-of-2.json.tmp", "shard-1of-2.json", "shard--1-of-2.json", "shard-1-of-.json"}) {
    EXPECT_FALSE(ExperimentLayout::parse_shard_record_name(other)) << "'" << other << "'";
  }
}

}  // namespace
}  // namespace safeite
