#include <gtest/gtest.h>

#include "common/error_of.hpp"
#include "safeite/core/config.hpp"

using safeite::ConfigError;
using safeite::config::Node;

namespace {
template <class F>
std::string message_of(F&& f) {
  return safeite::testing::error_of<ConfigError>(f);
}
}  // namespace

TEST(Config, ReadsTypedValuesWithDefaults) {
  const Node n = Node::parse("a: 1.5\nb: 3\nc: [1, 2]\nname: x\nflag: true\n", "t.yaml");
  EXPECT_DOUBLE_EQ(n.get<double>("a"), 1.5);
  EXPECT_EQ(n.get<int>("b"), 3);
  EXPECT_EQ(n.get<std::vector<double>>("c").size(), 2u);
  EXPECT_EQ(n.get<std::string>("name"), "x");
  EXPECT_TRUE(n.get<bool>("flag"));
  EXPECT_EQ(n.get<int>("missing", 7), 7);
}

TEST(Config, ErrorsNameFileAndKeyPath) {
  const Node n = Node::parse("episode:\n  duration: abc\n  list: [1, x]\n", "robot.yaml");
  const auto m1 = message_of([&] { n.at("episode").get<double>("duration"); });
  EXPECT_NE(m1.find("robot.yaml"), std::string::npos);
  EXPECT_NE(m1.find("episode.duration"), std::string::npos);
  EXPECT_NE(m1.find("'abc'"), std::string::npos);
  const auto m2 = message_of([&] { n.at("episode").get<std::vector<double>>("list"); });
  EXPECT_NE(m2.find("episode.list[1]"), std::string::npos);
  const auto m3 = message_of([&] { n.at("nope"); });
  EXPECT_NE(m3.find("missing required key 'nope'"), std::string::npos);
}

TEST(Config, RejectsUnknownKeysMalformedYamlAndNaN) {
  const Node n = Node::parse("duraton: 5\n", "r.yaml");
  EXPECT_NE(message_of([&] { n.expect_keys({"duration"}); }).find("unknown key 'duraton'"),
            std::string::npos);
  EXPECT_NE(message_of([] { Node::parse("a: [1, 2\n", "bad.yaml"); }).find("malformed YAML"),
            std::string::npos);
  EXPECT_THROW(Node::parse("x: .nan\n", "n.yaml").get<double>("x"), ConfigError);
  EXPECT_THROW(Node::parse("x: -3\n", "n.yaml").get<std::uint64_t>("x"), ConfigError);
  EXPECT_THROW(Node::parse("- 1\n- 2\n", "seq.yaml"), ConfigError);
  EXPECT_THROW(Node::load_file("/nonexistent/file.yaml"), ConfigError);
}

TEST(Config, NonScalarKeysAreAConfigErrorNotACrash) {
  // Found by fuzz_config: a complex key used to escape as a YAML exception.
  const Node n = Node::parse("? [a, b]\n: 1\n", "k.yaml");
  EXPECT_NE(message_of([&] { n.keys(); }).find("keys must be plain strings"), std::string::npos);
  EXPECT_THROW(n.expect_keys({"a"}), ConfigError);
}

TEST(Config, DoubleQuotedScalarsReadBackUnchanged) {
  using safeite::config::yaml_double_quoted;
  EXPECT_EQ(yaml_double_quoted("speed"), "\"speed\"");
  for (const std::string& s : {std::string("a\"b"), std::string("c:\\d"), std::string("tab\there"),
                               std::string("nl\n#x"), std::string("nul\0z", 5), std::string("")}) {
    const Node n = Node::parse("v: " + yaml_double_quoted(s) + "\n", "quoted");
    EXPECT_EQ(n.at("v").as<std::string>(), s) << yaml_double_quoted(s);
  }
}

TEST(Config, GetInReadsANumberWithItsDeclaredRange) {
  using safeite::Range;
  const Node n = Node::parse(
      "evaluations: 1e12\nseed: 99999999999999999999\nneg: -1\nbins: 2.5\nrate: 1e400\nok: 30000\n"
      "list: [0.5, 2]\nword: four\nmap: {a: 1}\nquoted: '12'\nsigma: .nan\n",
      "c.yaml");
  const Range evals = safeite::limits::evaluations();
  EXPECT_EQ(message_of([&] { n.get_in<std::uint64_t>("evaluations", evals); }),
            "c.yaml: evaluations: expected 1..1000000000, got 1e12");
  EXPECT_EQ(message_of([&] { n.get_in<std::uint64_t>("seed", safeite::limits::seed()); }),
            "c.yaml: seed: expected 0..18446744073709551615, got 99999999999999999999");
  EXPECT_EQ(message_of([&] { n.get_in<std::uint64_t>("neg", safeite::limits::seed()); }),
            "c.yaml: neg: expected 0..18446744073709551615, got -1");
  EXPECT_EQ(message_of([&] { n.get_in<int>("bins", Range::count(1, 100)); }),
            "c.yaml: bins: expected 1..100, got 2.5");
  EXPECT_EQ(message_of([&] { n.get_in<double>("rate", Range::probability()); }),
            "c.yaml: rate: expected [0, 1], got 1e400");
  EXPECT_EQ(message_of([&] { n.get_in<double>("sigma", Range::positive()); }),
            "c.yaml: sigma: expected a number > 0, got .nan");
  EXPECT_EQ(message_of([&] { n.get_in<int>("word", Range::count(1, 100)); }),
            "c.yaml: word: expected 1..100, got 'four'");
  EXPECT_EQ(message_of([&] { n.get_in<int>("map", Range::count(1, 100)); }),
            "c.yaml: map: expected 1..100, got a mapping");
  EXPECT_EQ(message_of([&] { n.get_in<std::vector<double>>("list", Range::probability()); }),
            "c.yaml: list[1]: expected [0, 1], got 2");
  EXPECT_EQ(message_of([&] { n.get_in<long>("missing", Range::count(1, 100)); }),
            "c.yaml: missing required key 'missing'");
  EXPECT_EQ(n.get_in<std::uint64_t>("ok", evals), 30000u);
  EXPECT_EQ(n.get_in<int>("quoted", Range::count(1, 100)), 12);
  EXPECT_EQ(n.get_in<int>("absent", Range::count(1, 100), 7), 7);
  EXPECT_EQ(n.get_in<std::vector<double>>("absent", Range::probability(), {0.25}).size(), 1u);
}
