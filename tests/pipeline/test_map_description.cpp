// pipeline::describe_map on a small in-memory map: the JSON keys of `map show --json` and its text.
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/map_description.hpp"

namespace safeite::pipeline {
namespace {

qd::ArchiveFile two_elite_map(bool with_threshold) {
  qd::ArchiveConfig c;
  c.dimensions = {{"contact", 2, 0, 1}, {"safety", 2, 0, 2}};
  c.measure_names = {"speed", "safety"};
  qd::ArchiveFile f{qd::Archive(c, 2), {}, std::nullopt, std::nullopt};
  f.archive.add(std::vector<double>{0.25, 0.75}, 1.5, std::vector<double>{0.1, 1.5},
                std::vector<double>{0.3, 1.5}, 4);
  f.archive.add(std::vector<double>{0.5, 0.5}, 0.5, std::vector<double>{0.9, 0.2},
                std::vector<double>{0.1, 0.2}, 9);
  f.metadata.seed = 7;
  f.metadata.evaluations = 10;
  f.metadata.invalid_evaluations = 1;
  f.metadata.software_version = "0.0.0";
  f.metadata.created_utc = "2026-01-01T00:00:00Z";
  if (with_threshold) f.metadata.extra["safety_threshold"] = 1.0;
  f.metadata.extra["note"] = std::string("test");
  return f;
}

TEST(MapDescription, JsonHasTheMapsNumbers) {
  const MapDescription d = describe_map("m.h5", two_elite_map(true), {});
  const nlohmann::json& j = d.json;
  EXPECT_EQ(j["map"], "m.h5");
  EXPECT_EQ(j["cells"], 4);
  EXPECT_EQ(j["filled_cells"], 2);
  EXPECT_DOUBLE_EQ(j["coverage"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["best_objective"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["best_speed"].get<double>(), 0.3);
  EXPECT_EQ(j["safety_distribution"]["count"], 2);
  EXPECT_DOUBLE_EQ(j["safety_distribution"]["max"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["safety_threshold"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["fastest_10pct_unsafe_share"].get<double>(), 1.0);  // the fastest has safety 1.5
  EXPECT_EQ(j["extra"]["note"], "test");
  EXPECT_EQ(j["grid"][1]["name"], "safety");
  EXPECT_EQ(j["checkpoint"], false);
}

TEST(MapDescription, TextSaysTheSameForAPerson) {
  const std::string text = describe_map("m.h5", two_elite_map(true), {}).text;
  EXPECT_EQ(text.rfind("map:              m.h5\n"
                       "grid:             contact: 2 bins in [0, 1]; safety: 2 bins in [0, 2]\n"
                       "filled cells:     2 of 4 (coverage 50.0%)\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("best speed:       0.3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("safety over elites: min 0.2, q1 0.525, median 0.85, q3 1.175, max 1.5\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("fastest 10% of elites unsafe (safety > threshold): 100.0%\n"), std::string::npos)
      << text;
  EXPECT_EQ(describe_map("m.h5", two_elite_map(false), {}).text.find("threshold"), std::string::npos);
}

// A map built with physics overrides (map build's `physics:`) says so and which; other maps say nothing.
TEST(MapDescription, PhysicsOverridesAreNamed) {
  qd::ArchiveFile f = two_elite_map(true);
  EXPECT_EQ(describe_map("m.h5", f, {}).text.find("physics"), std::string::npos);
  f.metadata.extra["physics"] = std::string(R"({"iterations":10,"solver":"pgs"})");
  const MapDescription d = describe_map("m.h5", f, {});
  EXPECT_NE(
      d.text.find("physics:          built with overrides {\"iterations\":10,\"solver\":\"pgs\"} (adapts on "
                  "the robot file's own)\n"),
      std::string::npos)
      << d.text;
  EXPECT_EQ(d.json["extra"]["physics"], R"({"iterations":10,"solver":"pgs"})");
}

TEST(MapDescription, AMissingMeasureIsAnErrorOnlyWhenNamed) {
  MapDescriptionOptions o;
  o.safety_measure = "torque";
  const MapDescription d = describe_map("m.h5", two_elite_map(true), o);
  EXPECT_FALSE(d.json.contains("torque_distribution"));
  EXPECT_NE(d.text.find("(no 'torque' measure in this map)\n"), std::string::npos) << d.text;
  o.explicit_measures = true;
  EXPECT_THROW(describe_map("m.h5", two_elite_map(true), o), InvalidArgument);
}

}  // namespace
}  // namespace safeite::pipeline
