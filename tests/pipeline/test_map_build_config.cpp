#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/qd/map_elites.hpp"

namespace safeite::pipeline {
namespace {

const std::string kShipped = std::string(SAFEITE_SOURCE_DIR) + "/configs/map_icub_crawler.yaml";

TEST(MapBuildConfig, StoredYamlReadsBackAsTheSameConfig) {
  const MapBuildConfig c = load_map_build_config(kShipped);
  const MapBuildConfig back = parse_map_build_config(c.yaml, "stored");
  EXPECT_EQ(back.robot, c.robot);
  EXPECT_EQ(back.yaml, c.yaml);
  EXPECT_EQ(map_config_difference(c, back, true), "");
}

TEST(MapBuildConfig, MapElitesYamlIsBuiltFromTheStructAndParsedByQd) {
  MapBuildConfig c = load_map_build_config(kShipped);
  for (auto kind :
       {qd::VariationKind::kGaussian, qd::VariationKind::kPolynomial, qd::VariationKind::kIsoLineDD}) {
    c.map_elites.variation.kind = kind;
    c.map_elites.variation.rate = 0.3;
    c.map_elites.variation.line_sigma = 0.123456789012345;
    c.map_elites.batch_size = 77;
    c.yaml = to_yaml(c);
    const MapBuildConfig back = parse_map_build_config(c.yaml, "stored");
    EXPECT_EQ(back.map_elites.variation.kind, kind);
    EXPECT_EQ(back.map_elites.batch_size, 77u);
    EXPECT_EQ(map_config_difference(c, back, true), "") << c.yaml;
  }
}

TEST(MapBuildConfig, DifferenceNamesWhatChangesTheMap) {
  const MapBuildConfig a = load_map_build_config(kShipped);
  MapBuildConfig b = a;
  b.threads = 7;
  b.checkpoint_every = 3;
  b.stats_every = 5;
  EXPECT_EQ(map_config_difference(a, b, true), "") << "threads and intervals do not change a map";
  b = a;
  b.seed = a.seed + 1;
  EXPECT_NE(map_config_difference(a, b, true).find("seed"), std::string::npos);
  b = a;
  b.evaluations = a.evaluations + 1;
  EXPECT_NE(map_config_difference(a, b, true).find("evaluations"), std::string::npos);
  EXPECT_EQ(map_config_difference(a, b, false), "") << "a continued checkpoint has a smaller budget";
  b = a;
  b.episode_duration = 2.5;
  EXPECT_NE(map_config_difference(a, b, true).find("episode_duration"), std::string::npos);
  b = a;
  b.archive.dimensions.at(0).bins += 1;
  EXPECT_NE(map_config_difference(a, b, true).find("archive"), std::string::npos);
  b = a;
  b.map_elites.variation.iso_sigma *= 2;
  EXPECT_NE(map_config_difference(a, b, true).find("map_elites"), std::string::npos);
  b = a;
  b.threshold.percentile = 10;
  EXPECT_NE(map_config_difference(a, b, true).find("safety_threshold"), std::string::npos);
}

TEST(MapBuildConfig, BadStoredConfigIsAConfigError) {
  EXPECT_THROW(parse_map_build_config("robot: r.yaml\nseed: -3\n", "stored"), ConfigError);
  EXPECT_THROW(parse_map_build_config("colour: red\n", "stored"), ConfigError);
}

}  // namespace
}  // namespace safeite::pipeline
