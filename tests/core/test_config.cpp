#include <gtest/gtest.h>

#include "safeite/core/config.hpp"

using safeite::ConfigError;
using safeite::config::Node;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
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
