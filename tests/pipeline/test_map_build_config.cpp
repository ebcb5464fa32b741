#include <gtest/gtest.h>

#include "common/error_of.hpp"
#include "safeite/core/error.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/qd/map_elites.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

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

TEST(MapBuildConfig, NoOverrideKeepsTheFileAndItsYaml) {
  const MapBuildConfig file = load_map_build_config(kShipped);
  const MapBuildConfig c = apply_overrides(file, {});
  EXPECT_EQ(c.evaluations, file.evaluations);
  EXPECT_EQ(c.threads, file.threads);
  EXPECT_EQ(c.seed, file.seed);
  EXPECT_EQ(c.checkpoint_every, file.checkpoint_every);
  EXPECT_EQ(c.yaml, to_yaml(file));
  EXPECT_EQ(map_config_difference(file, c, true), "");
}

TEST(MapBuildConfig, OverridesReplaceTheFileValuesAndTheStoredYaml) {
  const MapBuildConfig file = load_map_build_config(kShipped);
  MapBuildOverrides o;
  o.evaluations = file.evaluations + 123;
  o.threads = 3;
  o.seed = file.seed + 7;
  o.checkpoint_every = 456;
  const MapBuildConfig c = apply_overrides(file, o);
  EXPECT_EQ(c.evaluations, file.evaluations + 123);
  EXPECT_EQ(c.threads, 3);
  EXPECT_EQ(c.seed, file.seed + 7);
  EXPECT_EQ(c.checkpoint_every, 456u);
  EXPECT_EQ(c.robot, file.robot);
  // the map stores the config that built it: the overridden values, read back as such
  const MapBuildConfig stored = parse_map_build_config(c.yaml, "stored");
  EXPECT_EQ(stored.evaluations, c.evaluations);
  EXPECT_EQ(stored.threads, 3);
  EXPECT_EQ(stored.seed, c.seed);
  EXPECT_EQ(stored.checkpoint_every, 456u);
  EXPECT_EQ(map_config_difference(c, stored, true), "");
}

TEST(MapBuildConfig, OneOverrideLeavesTheOthers) {
  MapBuildConfig file = load_map_build_config(kShipped);
  file.threads = 4;
  MapBuildOverrides o;
  o.threads = 0;  // every core: a set 0 is a value, not "unset"
  const MapBuildConfig c = apply_overrides(file, o);
  EXPECT_EQ(c.threads, 0);
  EXPECT_EQ(c.evaluations, file.evaluations);
  EXPECT_EQ(c.seed, file.seed);
}

TEST(MapBuildConfig, BadStoredConfigIsAConfigError) {
  EXPECT_THROW(parse_map_build_config("robot: r.yaml\nseed: -3\n", "stored"), ConfigError);
  EXPECT_THROW(parse_map_build_config("colour: red\n", "stored"), ConfigError);
}

// `gap:` (map build --gap): a built-in name stays a name, a file is taken relative to the config, "nominal"
// is no gap; it round-trips through the stored YAML, changes the map, and a config without it keeps
// the YAML of maps made before gaps existed.
TEST(MapBuildConfig, GapNamesTheConditionsTheMapIsBuiltUnder) {
  const MapBuildConfig plain = load_map_build_config(kShipped);
  EXPECT_EQ(plain.gap, "");
  EXPECT_EQ(plain.yaml.find("gap"), std::string::npos);
  MapBuildOverrides o;
  o.gap = "gap-medium";
  const MapBuildConfig medium = apply_overrides(plain, o);
  EXPECT_EQ(medium.gap, "gap-medium");
  const MapBuildConfig back = parse_map_build_config(medium.yaml, "stored");
  EXPECT_EQ(back.gap, "gap-medium");
  EXPECT_EQ(map_config_difference(medium, back, true), "");
  EXPECT_EQ(map_config_difference(plain, medium, true), "gap: nominal vs gap-medium");
  o.gap = "nominal";
  EXPECT_EQ(apply_overrides(medium, o).gap, "");
  const MapBuildConfig file =
      parse_map_build_config(plain.yaml + "gap: profiles/g.yaml\n", "stored");  // stored: as written
  EXPECT_EQ(file.gap, "profiles/g.yaml");
}

// `physics:` (issue 27): the robot file's block and parser, stored in the resolved YAML (absent when
// empty, so older maps' YAML stays as it was), read back by stored_physics, and a map difference.
TEST(MapBuildConfig, PhysicsOverridesAreParsedStoredAndCompared) {
  const MapBuildConfig plain = load_map_build_config(kShipped);
  EXPECT_TRUE(plain.physics.empty());
  EXPECT_EQ(plain.yaml.find("\nphysics:"), std::string::npos);
  EXPECT_TRUE(stored_physics(plain.yaml, "stored").empty());
  EXPECT_TRUE(stored_physics("", "stored").empty()) << "a map with no stored config";
  const MapBuildConfig pgs = parse_map_build_config(
      plain.yaml + "physics: {solver: PGS, iterations: 10, tolerance: 1e-6}\n", "m.yaml");
  EXPECT_EQ(pgs.physics.solver, mjSOL_PGS);
  EXPECT_EQ(pgs.physics.iterations, 10);
  EXPECT_EQ(pgs.physics.tolerance, 1e-6);
  EXPECT_FALSE(pgs.physics.cone.has_value()) << "a key left out keeps the robot file's";
  EXPECT_NE(pgs.yaml.find("physics: {iterations: 10, solver: pgs, tolerance: 1e-06}\n"), std::string::npos)
      << pgs.yaml;
  const MapBuildConfig back = parse_map_build_config(pgs.yaml, "stored");
  EXPECT_EQ(back.physics.to_json(), pgs.physics.to_json());
  EXPECT_EQ(back.yaml, pgs.yaml);
  EXPECT_EQ(stored_physics(pgs.yaml, "stored").to_json(), pgs.physics.to_json());
  EXPECT_EQ(map_config_difference(pgs, back, true), "");
  EXPECT_EQ(map_config_difference(plain, pgs, true),
            R"(physics: none vs {"iterations":10,"solver":"pgs","tolerance":1e-06})");
  EXPECT_EQ(apply_overrides(pgs, {}).yaml, pgs.yaml) << "the flags leave the block";
  const MapBuildConfig empty = parse_map_build_config(plain.yaml + "physics: {}\n", "m.yaml");
  EXPECT_EQ(empty.yaml, plain.yaml) << "an empty block is no block";
}

TEST(MapBuildConfig, BadPhysicsValuesAreRefusedNamingTheKey) {
  const std::string plain = load_map_build_config(kShipped).yaml;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{iterations: 0}", "m.yaml: physics.iterations: expected 1..1000, got 0"},
      {"{iterations: 2.5}", "m.yaml: physics.iterations: expected 1..1000, got 2.5"},
      {"{tolerance: -1}", "m.yaml: physics.tolerance: expected [0, 1], got -1"},
      {"{noslip_iterations: 1001}", "m.yaml: physics.noslip_iterations: expected 0..1000, got 1001"},
      {"{noslip_tolerance: .nan}", "m.yaml: physics.noslip_tolerance: expected [0, 1], got .nan"},
      {"{solver: dantzig}",
       "m.yaml: physics.solver: unknown solver 'dantzig' (expected one of pgs, cg, newton)"},
      {"{cone: round}", "m.yaml: physics.cone: unknown cone 'round' (expected one of pyramidal, elliptic)"},
      {"{timestep: 0.002}", "unknown key 'physics.timestep'"},
      {"fast", "m.yaml: physics: expected a mapping"},
  };
  for (const auto& [block, message] : cases) {
    SCOPED_TRACE(block);
    const std::string e =
        error_of<ConfigError>([&] { parse_map_build_config(plain + "physics: " + block + "\n", "m.yaml"); });
    EXPECT_NE(e.find(message), std::string::npos) << e;
  }
  EXPECT_NE(error_of<ConfigError>([&] {
              stored_physics("physics: {iterations: 0}\n", "m.h5 (stored config)");
            }).find("m.h5 (stored config): physics.iterations"),
            std::string::npos);
}

}  // namespace
}  // namespace safeite::pipeline
