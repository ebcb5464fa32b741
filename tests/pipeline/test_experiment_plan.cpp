#include <gtest/gtest.h>

#include <set>

#include "common/error_of.hpp"
#include "safeite/core/error.hpp"
#include "safeite/pipeline/experiment_maps.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_shards.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

ExperimentConfig two_by_two() {
  ExperimentConfig c;
  c.file = "exp.yaml";
  c.map_build = load_map_build_config(std::string(SAFEITE_SOURCE_DIR) + "/configs/map_icub_crawler.yaml");
  c.map_seeds = {4, 9};
  c.damages = {"locked_hip", "combined"};
  c.algorithms = {"ite", "site"};
  c.replicates = 3;
  c.seed = 10;
  return c;
}

TEST(ExperimentPlan, OneRunPerDamageAlgorithmMapAndReplicateInAFixedOrder) {
  const auto runs = plan_runs(two_by_two(), "out");
  ASSERT_EQ(runs.size(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(runs.front().damage, "locked_hip");
  EXPECT_EQ(runs.front().algorithm, "ite");
  EXPECT_EQ(runs.front().log, "out/logs/locked_hip/ite/map1_rep1.jsonl");
  EXPECT_EQ(runs[3].map, 2);
  EXPECT_EQ(runs[3].replicate, 1);
  EXPECT_EQ(runs.back().log, "out/logs/combined/site/map2_rep3.jsonl");
  std::set<std::string> logs;
  for (const auto& r : runs) logs.insert(r.log);
  EXPECT_EQ(logs.size(), runs.size());
}

TEST(ExperimentPlan, ReplicatesShareTheirSeedAcrossDamagesAndAlgorithms) {
  const auto runs = plan_runs(two_by_two(), "out");
  for (const auto& r : runs) EXPECT_EQ(r.seed, replicate_seed(10, r.map, r.replicate));
  EXPECT_EQ(replicate_seed(10, 1, 1), 10u);
  EXPECT_EQ(replicate_seed(10, 2, 3), 1012u);
}

qd::ArchiveFile stored_map(const MapBuildConfig& built) {
  qd::ArchiveFile f{qd::Archive(built.archive, 37), {}, std::nullopt, std::nullopt};
  f.metadata.seed = built.seed;
  f.metadata.config_yaml = built.yaml;
  return f;
}

TEST(ExperimentShards, ParseShardTakesIOfNAndNamesWhatIsWrong) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_TRUE(parse_shard("1/1").active());
  EXPECT_FALSE(Shard{}.active());
  for (const char* bad : {"", "3", "3/", "/8", "a/8", "3/b", "3/8/1", " 3/8", "3/8 ", "+3/8", "3.0/8"}) {
    const std::string e = error_of<InvalidArgument>([&] { parse_shard(bad); });
    EXPECT_NE(e.find("expected I/N"), std::string::npos) << bad << ": " << e;
  }
  for (const char* bad : {"0/8", "9/8", "-1/8"}) {
    EXPECT_NE(error_of<InvalidArgument>([&] { parse_shard(bad); }).find("I must be between 1 and N"),
              std::string::npos)
        << bad;
  }
  for (const char* bad : {"1/0", "1/100001", "1/99999999999999999999"}) {
    const std::string e = error_of<InvalidArgument>([&] { parse_shard(bad); });
    EXPECT_TRUE(e.find("N must be between 1 and 100000") != std::string::npos ||
                e.find("expected I/N") != std::string::npos)
        << bad << ": " << e;
  }
}

// The shards partition the plan: every run in exactly one, in plan order, sizes within one.
TEST(ExperimentShards, TheShardsPartitionThePlan) {
  std::vector<RunSpec> plan;
  for (int i = 0; i < 23; ++i) {
    RunSpec r;
    r.replicate = i + 1;
    plan.push_back(r);
  }
  for (int n : {1, 2, 5, 23, 30}) {
    std::vector<int> seen(plan.size(), 0);
    for (int i = 1; i <= n; ++i) {
      const auto part = select_shard(plan, Shard{i, n});
      EXPECT_LE(part.size(), (plan.size() + n - 1) / n);
      EXPECT_GE(part.size(), plan.size() / n);
      for (std::size_t k = 0; k < part.size(); ++k) {
        ++seen.at(static_cast<std::size_t>(part[k].replicate - 1));
        if (k > 0) {
          EXPECT_LT(part[k - 1].replicate, part[k].replicate);
        }
      }
    }
    for (int count : seen) EXPECT_EQ(count, 1) << n << " shards";
  }
  EXPECT_EQ(select_shard(plan, Shard{}).size(), plan.size());
}

TEST(ExperimentMaps, AReusedMapMustMatchTheWholeMapConfig) {
  const ExperimentConfig c = two_by_two();
  const MapBuildConfig map2 = map_build_config(c, 2, 1);
  EXPECT_NO_THROW(check_experiment_map(c, 2, "m.h5", stored_map(map2), false));
  EXPECT_THROW(check_experiment_map(c, 1, "m.h5", stored_map(map2), false), ConfigError)
      << "map 1's seed is 4";
  MapBuildConfig other = map2;
  other.episode_duration = 1.5;
  other.yaml = to_yaml(other);
  try {
    check_experiment_map(c, 2, "m.h5", stored_map(other), false);
    ADD_FAILURE() << "another episode length was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("episode_duration: 1.5 vs 0"), std::string::npos) << e.what();
  }
  other = map2;
  other.evaluations = 10;
  other.yaml = to_yaml(other);
  EXPECT_THROW(check_experiment_map(c, 2, "m.h5", stored_map(other), false), ConfigError);
  EXPECT_NO_THROW(check_experiment_map(c, 2, "m.h5", stored_map(other), true))
      << "a checkpoint being continued";
}

}  // namespace
}  // namespace safeite::pipeline
