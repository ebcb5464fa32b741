#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

// 2-D grid: x in [0, 1] with 4 bins, y in [-1, 1] with 2 bins; one measure.
ArchiveConfig small_config(ReplacementRule rule = ReplacementRule::kBetter, double epsilon = 0.0) {
  ArchiveConfig c;
  c.dimensions = {{"x", 4, 0.0, 1.0}, {"y", 2, -1.0, 1.0}};
  c.measure_names = {"safety"};
  c.rule = rule;
  c.epsilon = epsilon;
  c.qd_score_offset = -10.0;
  return c;
}

AddResult add(Archive& a, double objective, double x, double y, double safety = 0.5, std::uint64_t eval = 0,
              double gene = 0.5) {
  return a.add(std::vector<double>{gene, gene}, objective, std::vector<double>{x, y},
               std::vector<double>{safety}, eval);
}

}  // namespace

TEST(Archive, CellIndexIsRowMajorWithLastDimensionFastest) {
  Archive a(small_config(), 2);
  EXPECT_EQ(a.num_cells(), 8u);
  EXPECT_EQ(a.cell_index(std::vector<double>{0.1, -0.5}), 0u);
  EXPECT_EQ(a.cell_index(std::vector<double>{0.1, 0.5}), 1u);
  EXPECT_EQ(a.cell_index(std::vector<double>{0.3, -0.5}), 2u);
  EXPECT_EQ(a.cell_index(std::vector<double>{0.9, 0.5}), 7u);
  EXPECT_EQ(a.cell_coords(7), (std::vector<int>{3, 1}));
  EXPECT_EQ(a.cell_from_coords({2, 1}), 5u);
  const auto centre = a.cell_centre(5);
  EXPECT_DOUBLE_EQ(centre[0], 0.625);
  EXPECT_DOUBLE_EQ(centre[1], 0.5);
}

TEST(Archive, OutOfBoundsDescriptorsAreClippedIntoEdgeCells) {
  Archive a(small_config(), 2);
  EXPECT_EQ(a.cell_index(std::vector<double>{-5.0, -3.0}), 0u);
  EXPECT_EQ(a.cell_index(std::vector<double>{1.0, 1.0}), 7u);  // upper bound itself -> last bin
  EXPECT_EQ(a.cell_index(std::vector<double>{42.0, 0.0}), 7u);
  EXPECT_EQ(a.cell_index(std::vector<double>{1e300, -1e300}), 6u);  // far beyond: still an edge cell
  const AddResult r = add(a, 1.0, 2.0, -2.0);
  EXPECT_EQ(r.status, AddStatus::kNew);
  EXPECT_EQ(r.cell, 6u);
  // The elite keeps the unclipped descriptor.
  EXPECT_EQ(a.elite(6).descriptor, (std::vector<double>{2.0, -2.0}));
}

TEST(Archive, AddReportsNewImprovedAndNotAddedWithDeltas) {
  Archive a(small_config(), 2);
  AddResult r = add(a, 1.0, 0.1, -0.5, 0.5, 7);
  EXPECT_EQ(r.status, AddStatus::kNew);
  EXPECT_EQ(r.cell, 0u);
  EXPECT_DOUBLE_EQ(r.delta, 11.0);  // objective - qd_score_offset
  r = add(a, 0.5, 0.2, -0.6, 0.5, 8);
  EXPECT_EQ(r.status, AddStatus::kNotAdded);
  EXPECT_DOUBLE_EQ(r.delta, -0.5);
  r = add(a, 1.0, 0.2, -0.6, 0.5, 9);
  EXPECT_EQ(r.status, AddStatus::kNotAdded) << "equal objective does not replace under 'better'";
  r = add(a, 3.0, 0.2, -0.6, 0.25, 10, 0.9);
  EXPECT_EQ(r.status, AddStatus::kImproved);
  EXPECT_DOUBLE_EQ(r.delta, 2.0);
  const Elite e = a.elite(0);
  EXPECT_EQ(e.objective, 3.0);
  EXPECT_EQ(e.eval_index, 10u);
  EXPECT_EQ(e.measures, (std::vector<double>{0.25}));
  EXPECT_EQ(e.solution, (std::vector<double>{0.9, 0.9}));
  EXPECT_EQ(a.size(), 1u);
}

TEST(Archive, EpsilonCentreRuleFollowsTheNatureCode) {
  Archive a(small_config(ReplacementRule::kEpsilonCentre, 0.1), 2);
  // Cell 0 spans x in [0, 0.25), y in [-1, 0): centre (0.125, -0.5).
  ASSERT_EQ(add(a, 1.0, 0.20, -0.9).status, AddStatus::kNew);
  // Better by more than epsilon: replaces whatever the position.
  EXPECT_EQ(add(a, 1.2, 0.24, -0.99).status, AddStatus::kImproved);
  // Within epsilon and farther from the centre: kept out.
  EXPECT_EQ(add(a, 1.25, 0.0, -0.01).status, AddStatus::kNotAdded);
  // Within epsilon (even slightly worse) and closer to the centre: replaces.
  const AddResult r = add(a, 1.15, 0.13, -0.5);
  EXPECT_EQ(r.status, AddStatus::kImproved);
  EXPECT_NEAR(r.delta, -0.05, 1e-12);
  EXPECT_EQ(a.objective(0), 1.15);
  // Worse by more than epsilon: never, even at the exact centre.
  EXPECT_EQ(add(a, 1.0, 0.125, -0.5).status, AddStatus::kNotAdded);
}

TEST(Archive, RejectsNonFiniteValuesAndWrongSizesWithoutChange) {
  Archive a(small_config(), 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  try {
    add(a, nan, 0.1, 0.1);
    FAIL() << "NaN objective accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("objective"), std::string::npos) << e.what();
  }
  try {
    add(a, 1.0, 0.1, inf);
    FAIL() << "infinite descriptor accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("descriptor[1] ('y')"), std::string::npos) << e.what();
  }
  EXPECT_THROW(add(a, 1.0, 0.1, 0.1, nan), InvalidArgument);
  EXPECT_THROW(add(a, 1.0, 0.1, 0.1, 0.5, 0, 1.5), InvalidArgument);  // solution outside [0, 1]
  EXPECT_THROW(add(a, 1.0, 0.1, 0.1, 0.5, 0, nan), InvalidArgument);
  EXPECT_THROW(
      a.add(std::vector<double>{0.5}, 1.0, std::vector<double>{0.1, 0.1}, std::vector<double>{0.0}, 0),
      InvalidArgument);
  EXPECT_THROW(
      a.add(std::vector<double>{0.5, 0.5}, 1.0, std::vector<double>{0.1}, std::vector<double>{0.0}, 0),
      InvalidArgument);
  EXPECT_TRUE(a.empty());
}

TEST(Archive, StatsCountCoverageQdScoreAndBest) {
  Archive a(small_config(), 2);
  EXPECT_EQ(a.stats().filled_cells, 0u);
  add(a, 1.0, 0.1, -0.5);
  add(a, -2.0, 0.9, 0.5);
  add(a, 4.0, 0.6, 0.5);
  const ArchiveStats s = a.stats();
  EXPECT_EQ(s.filled_cells, 3u);
  EXPECT_DOUBLE_EQ(s.coverage, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.qd_score, (1.0 + 10) + (-2.0 + 10) + (4.0 + 10));
  EXPECT_DOUBLE_EQ(s.best_objective, 4.0);
  EXPECT_EQ(s.best_cell, a.cell_index(std::vector<double>{0.6, 0.5}));
  EXPECT_EQ(a.filled_cells(), (std::vector<std::size_t>{0, 7, 5}));
  a.clear();
  EXPECT_TRUE(a.empty());
  EXPECT_FALSE(a.occupied(0));
}

TEST(Archive, ConfigValidationNamesTheProblem) {
  ArchiveConfig c = small_config();
  c.dimensions[1].bins = 0;
  EXPECT_THROW(Archive(c, 2), InvalidArgument);
  c = small_config();
  c.dimensions[0].upper = c.dimensions[0].lower;
  EXPECT_THROW(Archive(c, 2), InvalidArgument);
  c = small_config();
  c.dimensions[1].name = "x";
  EXPECT_THROW(Archive(c, 2), InvalidArgument);
  c = small_config();
  c.dimensions = {{"a", 1 << 14, 0, 1}, {"b", 1 << 14, 0, 1}};
  EXPECT_THROW(Archive(c, 2), InvalidArgument);
  EXPECT_THROW(Archive(small_config(), 0), InvalidArgument);
  c.dimensions = {{"a", 1 << 13, 0, 1}, {"b", 1 << 13, 0, 1}};  // 2^26 cells x 1000 genes
  EXPECT_THROW(Archive(c, 1000), InvalidArgument);
}

TEST(ArchiveConfig, ParsesYamlAndRoundTripsThroughToYaml) {
  const auto node = config::Node::parse(
      "dimensions:\n"
      "  - {name: contact_left_arm, bins: 5, lower: 0, upper: 1}\n"
      "  - {name: safety, bins: 10, lower: 1.0, upper: 2.5}\n"
      "measures: [speed, safety]\n"
      "replacement: {rule: epsilon_centre, epsilon: 0.05}\n"
      "qd_score_offset: -1\n",
      "test.yaml");
  const ArchiveConfig c = parse_archive_config(node);
  ASSERT_EQ(c.dimensions.size(), 2u);
  EXPECT_EQ(c.dimensions[1].name, "safety");
  EXPECT_EQ(c.dimensions[1].bins, 10);
  EXPECT_EQ(c.num_cells(), 50u);
  EXPECT_EQ(c.rule, ReplacementRule::kEpsilonCentre);
  EXPECT_DOUBLE_EQ(c.epsilon, 0.05);
  EXPECT_EQ(c.measure_names, (std::vector<std::string>{"speed", "safety"}));
  const ArchiveConfig back = parse_archive_config(config::Node::parse(to_yaml(c), "roundtrip"));
  EXPECT_EQ(to_yaml(back), to_yaml(c));
}

// Names are free text: quotes, backslashes and control characters must survive to_yaml (a fuzz
// finding, fuzz/regressions/map_config/), and plain names keep their old spelling because
// to_yaml's text is part of every archive's content checksum.
TEST(ArchiveConfig, AnyNameRoundTripsThroughYaml) {
  ArchiveConfig c;
  c.dimensions = {{"say \"hi\"", 2, 0.0, 1.0}, {"back\\slash\ttab", 3, 0.0, 1.0}, {"plain", 2, 0.0, 1.0}};
  c.measure_names = {"m\"1", "line\nbreak", "speed"};
  const std::string yaml = to_yaml(c);
  EXPECT_NE(yaml.find("{name: \"plain\", bins: 2"), std::string::npos) << yaml;
  const ArchiveConfig back = parse_archive_config(config::Node::parse(yaml, "roundtrip"));
  ASSERT_EQ(back.dimensions.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.dimensions[i].name, c.dimensions[i].name);
  EXPECT_EQ(back.measure_names, c.measure_names);
  EXPECT_EQ(to_yaml(back), yaml);
}

// A bound of -0.0 is the bound 0, and yaml-cpp reads the text "-0" back as +0: the canonical text
// must not depend on the sign of zero (a fuzz finding, fuzz/regressions/map_config/).
TEST(ArchiveConfig, NegativeZeroRoundTripsThroughYaml) {
  const ArchiveConfig c = parse_archive_config(
      config::Node::parse("dimensions:\n  - {name: a, bins: 2, lower: -0.0, upper: 1}\n"
                          "replacement: {rule: epsilon_centre, epsilon: -0.0}\nqd_score_offset: -0.0\n",
                          "negzero.yaml"));
  const std::string yaml = to_yaml(c);
  EXPECT_EQ(yaml.find("-0"), std::string::npos) << yaml;
  EXPECT_EQ(to_yaml(parse_archive_config(config::Node::parse(yaml, "roundtrip"))), yaml);
}

TEST(ArchiveConfig, ParseErrorsNameTheKey) {
  auto expect_error = [](const std::string& yaml, const std::string& fragment) {
    try {
      parse_archive_config(config::Node::parse(yaml, "bad.yaml"));
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("dimensions: [{name: x, bins: 0, lower: 0, upper: 1}]\n", "bins");
  expect_error("dimensions: [{name: x, bins: 3, lower: 1, upper: 0}]\n", "lower < upper");
  expect_error("dimensions: [{name: x, bins: 3, lower: 0, upper: 1, extra: 2}]\n", "extra");
  expect_error("dimensions: [{name: x, bins: 3, lower: 0, upper: 1}]\nreplacement: {rule: best}\n", "rule");
  expect_error("dimensions: []\n", "dimensions");
  expect_error("dimensions: [{name: x, bins: 3, lower: 0, upper: 1}]\nmeasure: [a]\n", "measure");
}
