// config::Field: each kind read from YAML and from JSON, with the refusals naming the key.
#include <gtest/gtest.h>

#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/core/field.hpp"

namespace safeite::config {
namespace {

using nlohmann::json;

json read_yaml(const Field& f, const std::string& yaml) {
  const Node root = Node::parse(yaml, "test.yaml");
  const std::optional<Node> at = find_node(root, f.path());
  if (!at) throw ConfigError("test.yaml: no " + f.key);
  return f.read(*at);
}

std::string refusal(const Field& f, const std::string& yaml) {
  try {
    read_yaml(f, yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Field, NumbersAreCheckedAgainstTheirRange) {
  const Field f = Field::number("budget", 1.0, Range::closed(0, 30), "B");
  EXPECT_EQ(read_yaml(f, "budget: 2.5"), json(2.5));
  EXPECT_EQ(refusal(f, "budget: 31"), "test.yaml: budget: expected [0, 30], got 31");
  EXPECT_EQ(refusal(f, "budget: .nan"), "test.yaml: budget: expected [0, 30], got .nan");
  EXPECT_EQ(refusal(f, "budget: 1e400"), "test.yaml: budget: expected [0, 30], got 1e400");
  EXPECT_EQ(refusal(f, "budget: two"), "test.yaml: budget: expected [0, 30], got 'two'");
  EXPECT_NE(refusal(f, "budget: {a: 1}").find("got a mapping"), std::string::npos);
  EXPECT_THROW(f.check(true), InvalidArgument);  // a bool is no number
  EXPECT_THROW(f.check(std::nan("")), InvalidArgument);
}

TEST(Field, CountsAreWholeNumbers) {
  const Field f = Field::count("stopping.max_trials", 30, Range::count(1, 10000), "budget");
  EXPECT_EQ(read_yaml(f, "stopping: {max_trials: 12}"), json(12));
  EXPECT_TRUE(read_yaml(f, "stopping: {max_trials: 12}").is_number_integer());
  EXPECT_EQ(refusal(f, "stopping: {max_trials: 2.5}"),
            "test.yaml: stopping.max_trials: expected 1..10000, got 2.5");
  EXPECT_EQ(refusal(f, "stopping: {max_trials: 99999999999999999999}"),
            "test.yaml: stopping.max_trials: expected 1..10000, got 99999999999999999999");
}

TEST(Field, ChoicesFlagsListsAndOptionalNumbers) {
  const Field choice = Field::choice("acc", "observed", {"observed", "predicted"}, "");
  EXPECT_EQ(read_yaml(choice, "acc: predicted"), json("predicted"));
  EXPECT_EQ(refusal(choice, "acc: hoped"),
            "test.yaml: acc: expected one of observed, predicted, got 'hoped'");
  const Field flag = Field::flag("on", false, "");
  EXPECT_EQ(read_yaml(flag, "on: true"), json(true));
  EXPECT_NE(refusal(flag, "on: 1").find("expected true or false"), std::string::npos);
  const Field list = Field::numbers("scale", {0.25}, Range::positive(), 1, "");
  EXPECT_EQ(read_yaml(list, "scale: 0.5"), json::array({0.5}));  // a number is a list of one
  EXPECT_EQ(read_yaml(list, "scale: [0.5, 1]"), json::array({0.5, 1.0}));
  EXPECT_EQ(refusal(list, "scale: [0.5, -1]"), "test.yaml: scale[1]: expected a number > 0, got -1");
  EXPECT_NE(refusal(list, "scale: []").find("at least 1"), std::string::npos);
  const Field opt = Field::optional_number("reference.safety", "map_max", Range::any_finite(), "");
  EXPECT_EQ(read_yaml(opt, "reference: {safety: map_max}"), json(nullptr));
  EXPECT_EQ(read_yaml(opt, "reference: {safety: 2.5}"), json(2.5));
  EXPECT_EQ(opt.check(nullptr), json(nullptr));
  EXPECT_EQ(opt.text(nullptr), "map_max");
  EXPECT_EQ(opt.path(), (std::vector<std::string>{"reference", "safety"}));
}

TEST(Field, TextAsTypedOnACommandLine) {
  const Field f = Field::number("budget", 1.0, Range::at_least(0), "");
  EXPECT_EQ(f.parse_text("2"), json(2.0));
  EXPECT_THROW(f.parse_text("-2"), ConfigError);
  try {
    f.parse_text("lots");
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--param budget=lots"), std::string::npos) << e.what();
  }
  const Field list = Field::numbers("thresholds", {}, Range::any_finite(), 0, "");
  EXPECT_EQ(list.parse_text("[1.5, 2]"), json::array({1.5, 2.0}));
  EXPECT_EQ(list.text(json::array({1.5, 2.0})), "[1.5, 2]");
}

TEST(Field, FindNodeLeavesTheTreeAsItWas) {
  // Two reads from one tree: a YAML::Node assignment while descending would overwrite the first key.
  const Node root = Node::parse("a: {b: 1, c: 2}\nd: 3\n", "t");
  EXPECT_EQ(find_node(root, {"a", "b"})->as<double>(), 1.0);
  EXPECT_EQ(find_node(root, {"a", "c"})->as<double>(), 2.0);
  EXPECT_EQ(find_node(root, {"d"})->as<double>(), 3.0);
  EXPECT_FALSE(find_node(root, {"a", "x"}).has_value());
  EXPECT_FALSE(find_node(root, {"d", "x"}).has_value());
}

TEST(Field, NestedKeysAndPaths) {
  const Field a = Field::number("reference.speed", 0, Range::any_finite(), "");
  const Field b = Field::number("reference.safety", 0, Range::any_finite(), "");
  const Field c = Field::number("kappa", 0, Range::any_finite(), "");
  const std::vector<const Field*> all = {&a, &b, &c};
  EXPECT_EQ(top_level_keys(all), (std::vector<std::string>{"reference", "kappa"}));
  EXPECT_EQ(nested_keys(all, "reference"), (std::vector<std::string>{"speed", "safety"}));
  json j = json::object();
  set_path(j, a.path(), 1.5);
  ASSERT_NE(find_path(j, a.path()), nullptr);
  EXPECT_EQ(*find_path(j, a.path()), json(1.5));
  EXPECT_EQ(find_path(j, b.path()), nullptr);
  EXPECT_EQ(find_path(json(3), b.path()), nullptr);
}

}  // namespace
}  // namespace safeite::config
