#include <gtest/gtest.h>

#include <set>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/experiment_maps.hpp"
#include "safeite/pipeline/experiment_plan.hpp"

namespace safeite::pipeline {
namespace {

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
