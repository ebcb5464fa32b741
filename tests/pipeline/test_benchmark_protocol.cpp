// The benchmark's protocol (docs/benchmark.md) as checks on its two configs: the held-out half is the
// development half with other maps, its map seeds are frozen, disjoint from every seed a design choice
// looked at, and enough for a map-level test; each sensitivity config changes one value of the
// development half.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "safeite/pipeline/experiment_config.hpp"

namespace safeite::pipeline {
namespace {

ExperimentConfig load(const std::string& name) {
  return load_experiment_config(std::string(SAFEITE_SOURCE_DIR) + "/experiments/" + name + ".yaml");
}

// The resolved config without what may differ between the halves: the maps, and the file itself.
std::string without_maps(ExperimentConfig c) {
  c.map_seeds.clear();
  c.map_paths.clear();
  c.file = "benchmark.yaml";
  return to_yaml(c, "out");
}

TEST(BenchmarkProtocol, TheHeldOutHalfIsTheDevelopmentHalfWithOtherMaps) {
  const ExperimentConfig dev = load("benchmark-dev");
  const ExperimentConfig held_out = load("benchmark");
  EXPECT_EQ(without_maps(dev), without_maps(held_out));
}

TEST(BenchmarkProtocol, HeldOutSeedsAreFrozenAndNeverSeenByADesignChoice) {
  const ExperimentConfig held_out = load("benchmark");
  std::vector<std::uint64_t> frozen;
  for (std::uint64_t s = 1001; s <= 1016; ++s) frozen.push_back(s);
  EXPECT_EQ(held_out.map_seeds, frozen) << "docs/benchmark.md names these 16 seeds";
  // Seeds any choice looked at: the presets' maps (1-4), the floor's tuning maps (11-12), the
  // development half's.
  std::set<std::uint64_t> seen = {1, 2, 3, 4, 11, 12};
  for (const char* preset : {"paper", "safe-ite", "quick", "perf", "benchmark-dev"})
    for (std::uint64_t s : load(preset).map_seeds) seen.insert(s);
  for (std::uint64_t s : held_out.map_seeds) EXPECT_EQ(seen.count(s), 0u) << "seed " << s << " was seen";
  const std::set<std::string> paths(held_out.map_paths.begin(), held_out.map_paths.end());
  EXPECT_EQ(paths.size(), held_out.map_seeds.size()) << "one map file per held-out seed";
  EXPECT_TRUE(std::none_of(held_out.map_paths.begin(), held_out.map_paths.end(),
                           [](const std::string& p) { return p.find("/dev/") != std::string::npos; }));
}

// MO-IT&E at the paper's 20 BW reference runs on the held-out maps with only the reference (and the
// algorithms) changed.
TEST(BenchmarkProtocol, TheMoiteReferenceRunIsTheHeldOutRunWithThePapersReference) {
  const ExperimentConfig held_out = load("benchmark");
  ExperimentConfig c = load("benchmark-moite-20bw");
  EXPECT_EQ(c.adapt.get<std::optional<double>>("reference.safety"), std::optional<double>(20.0));
  EXPECT_EQ(held_out.adapt.get<std::optional<double>>("reference.safety"), std::nullopt) << "map_max";
  EXPECT_EQ(c.algorithms, (std::vector<std::string>{"moite", "site"}));
  c.adapt.set("reference.safety", nullptr);
  c.algorithms = held_out.algorithms;
  c.file = held_out.file;
  EXPECT_EQ(to_yaml(c, "out"), to_yaml(held_out, "out"));
}

// Each sensitivity config, with its one value set back and the development half's algorithms, is
// the development half.
TEST(BenchmarkProtocol, EachSensitivityConfigChangesOneValueOfTheDevelopmentHalf) {
  const ExperimentConfig dev = load("benchmark-dev");
  const std::vector<std::pair<std::string, std::function<void(ExperimentConfig&)>>> variants = {
      {"threshold-p30", [](ExperimentConfig& c) { c.threshold_percentile = -1; }},
      {"threshold-p70", [](ExperimentConfig& c) { c.threshold_percentile = -1; }},
      {"constraint-scale-0.1",
       [&](ExperimentConfig& c) { c.adapt.constraint_scale = dev.adapt.constraint_scale; }},
      {"constraint-scale-1",
       [&](ExperimentConfig& c) { c.adapt.constraint_scale = dev.adapt.constraint_scale; }},
      {"length-scale-0.05", [&](ExperimentConfig& c) { c.adapt.length_scale = dev.adapt.length_scale; }},
      {"length-scale-0.2", [&](ExperimentConfig& c) { c.adapt.length_scale = dev.adapt.length_scale; }},
  };
  for (const auto& [name, set_back] : variants) {
    ExperimentConfig c = load("sensitivity/" + name);
    EXPECT_NE(to_yaml(c, "out"), to_yaml(dev, "out")) << name << " changes nothing";
    EXPECT_EQ(c.map_seeds, dev.map_seeds) << name;
    EXPECT_EQ(c.map_paths, dev.map_paths) << name;
    set_back(c);
    c.algorithms = dev.algorithms;
    EXPECT_EQ(without_maps(c), without_maps(dev)) << name;
  }
}

}  // namespace
}  // namespace safeite::pipeline
