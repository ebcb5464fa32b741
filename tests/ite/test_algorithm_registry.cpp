// The algorithm registry and the adapt config's field tables: built-ins and their headers as safe-ite
// 0.2 wrote them, a rule registered from this file alone, and declarations the registry refuses.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/adapter.hpp"
#include "safeite/ite/algorithm_registry.hpp"

using namespace safeite;
using namespace safeite::ite;
using nlohmann::json;

namespace {

// A toy rule: the untried cell of the `offset`-th highest map speed. It has an option of its own,
// reads site-delta's section, and logs a field of its own.
class MapOrderRule final : public SelectionRule {
 public:
  explicit MapOrderRule(long long offset) : offset_(offset) {}
  Choice choose(const ChoiceInput& in) override {
    std::vector<Eigen::Index> order;
    for (Eigen::Index i = 0; i < in.prior.size(); ++i) {
      const bool tried = !in.excluded.empty() && in.excluded[static_cast<std::size_t>(i)];
      if (!tried) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return in.prior.speed(a) > in.prior.speed(b); });
    Choice c;
    c.selection.index = order.at(static_cast<std::size_t>(std::min<long long>(offset_, order.size() - 1)));
    c.selection.score = in.prior.speed(c.selection.index);
    c.extra["map_rank"] = offset_;
    ++chosen_;
    return c;
  }
  void observe(const Choice&, double, TrialRecord& r) override { r.fields["toy"] = {{"chosen", chosen_}}; }

 private:
  long long offset_;
  int chosen_ = 0;
};

const bool kToyRegistered = [] {
  OptionSection section;
  section.name = "toy";
  section.fields = {config::Field::count("toy_offset", 0, Range::count(0, 1000), "toy: cells skipped")};
  AlgorithmInfo a;
  a.name = "toy-map-order";
  a.title = "map order (test)";
  a.description = "the fastest untried cell of the map, in map order";
  a.sections = {section};
  a.uses = {"delta"};
  a.make = [](const RuleSetup& s) { return std::make_unique<MapOrderRule>(s.config.get<int>("toy_offset")); };
  register_algorithm(a);
  return true;
}();

MapPrior line_map(int n) {
  MapPrior p;
  p.inputs.resize(n, 1);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {1.5};
  p.map_hash = "line";
  for (int i = 0; i < n; ++i) {
    p.inputs(i, 0) = (i + 0.5) / n;
    p.speed(i) = 0.1 + 0.01 * i;
    p.safety(i, 0) = 1.0 + 0.02 * i;
    p.solutions.push_back({p.inputs(i, 0)});
    p.descriptors.push_back({p.inputs(i, 0)});
    p.cells.push_back(100 + i);
  }
  return p;
}

}  // namespace

TEST(AlgorithmRegistry, BuiltinsComeFirstInTheirOrder) {
  ASSERT_TRUE(kToyRegistered);
  const std::vector<std::string> names = algorithm_names();
  const std::vector<std::string> builtin = {"ite",
                                            "moite",
                                            "site",
                                            "site-delta",
                                            "site-budget",
                                            "safeopt",
                                            "random-mapsafe",
                                            "greedy-mapsafe",
                                            "ucb-mapsafe",
                                            "site-flat",
                                            "site-speed-prior",
                                            "site-safety-prior",
                                            "site-stop-b",
                                            "cbo"};
  ASSERT_GE(names.size(), builtin.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 14), builtin);
  EXPECT_FALSE(find_algorithm("ite").safety_aware);
  EXPECT_TRUE(find_algorithm("site").safety_aware);
  for (const auto& a : describe_algorithms()) {
    EXPECT_FALSE(a.at("description").get<std::string>().empty()) << a.at("name");
    EXPECT_FALSE(a.at("title").get<std::string>().empty()) << a.at("name");
  }
}

TEST(AlgorithmRegistry, HeadersAreTheOnesSafeIte02Wrote) {
  // Each line: an adapt: mapping, an algorithm and the header safe-ite 0.2 (e0753c6) wrote for them.
  std::ifstream in(std::string(SAFEITE_ITE_DATA_DIR) + "/adapt_headers_0.2.jsonl");
  ASSERT_TRUE(in.good());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const json entry = json::parse(line);
    const json& header = entry.at("header");
    const std::string what =
        entry.at("config").get<std::string>() + " " + entry.at("algorithm").get<std::string>();
    json yaml = entry.at("adapt_yaml");
    yaml["algorithm"] = entry.at("algorithm");
    AdaptConfig parsed = parse_adapt_config(config::Node::parse(yaml.dump(), what));
    parsed.stopping.max_trials = entry.at("trials").get<int>();
    EXPECT_EQ(to_json(parsed), header) << what;
    EXPECT_EQ(to_json(adapt_config_from_json(header)), header) << what;
    ++n;
  }
  EXPECT_EQ(n, 72);
}

TEST(AlgorithmRegistry, ARuleFromATestFileRunsWithItsOptionsAndLogFields) {
  AdaptConfig c;
  c.algorithm = "toy-map-order";
  c.stopping.max_trials = 4;
  c.set("toy_offset", 2);
  // Its section is written for it (and only for it, unless set), with the section it uses.
  const json j = to_json(c);
  EXPECT_EQ(j.at("toy_offset"), 2);
  EXPECT_EQ(j.at("delta"), 0.1);
  AdaptConfig site;
  EXPECT_FALSE(to_json(site).contains("toy_offset"));
  EXPECT_EQ(to_json(adapt_config_from_json(j)), j);
  Adapter a(line_map(10), c);
  std::vector<std::int64_t> cells;
  while (!a.done()) {
    const Proposal& p = a.ask();
    EXPECT_EQ(p.extra.at("map_rank"), 2);
    cells.push_back(p.cell);
    Observation o;
    o.speed = 0.2;
    o.safety = {1.0};
    const TrialRecord r = a.tell(o);
    EXPECT_EQ(r.fields.at("toy").at("chosen"), static_cast<int>(cells.size()));
    EXPECT_EQ(trial_from_json(to_json(r)).fields, r.fields);
  }
  // The third fastest untried cell each time.
  EXPECT_EQ(cells, (std::vector<std::int64_t>{107, 106, 105, 104}));
  const auto yaml = config::Node::parse("algorithm: toy-map-order\ntoy_offset: 3\n", "t");
  EXPECT_EQ(parse_adapt_config(yaml).get<int>("toy_offset"), 3);
  EXPECT_THROW(parse_adapt_config(config::Node::parse("toy_offset: 3000\n", "t")), ConfigError);
}

TEST(AlgorithmRegistry, RefusesDeclarationsThatClash) {
  const auto make = [](const RuleSetup&) -> std::unique_ptr<SelectionRule> { return nullptr; };
  AlgorithmInfo a;
  a.name = "site";  // taken
  a.make = make;
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  a.name = "clash";
  OptionSection s;
  s.name = "clash";
  s.fields = {config::Field::number("kappa", 1.0, Range::any_finite(), "")};  // ite's key
  a.sections = {s};
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  s.fields = {config::Field::number("stopping.patience", 1.0, Range::any_finite(), "")};  // a model group
  a.sections = {s};
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  s.fields = {config::Field::number("reference", 1.0, Range::any_finite(), "")};  // over moite's group
  a.sections = {s};
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  s.fields = {config::Field::number("fine", 5.0, Range::closed(0, 1), "")};  // its default is outside
  a.sections = {s};
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  a.sections = {};
  a.uses = {"no-such-section"};
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  a.uses = {};
  a.make = nullptr;
  EXPECT_THROW(register_algorithm(a), InvalidArgument);
  EXPECT_FALSE(has_algorithm("clash"));  // nothing of a refused declaration stays
  EXPECT_FALSE(find_option("fine").field);
}

TEST(AlgorithmRegistry, OptionsAreTypedAndChecked) {
  AdaptConfig c;
  EXPECT_DOUBLE_EQ(c.get<double>("kappa"), 0.05);
  EXPECT_THROW(c.get<double>("no_such"), InvalidArgument);
  EXPECT_THROW(c.get<std::string>("kappa"), InvalidArgument);
  c.set("kappa", 0.05);  // the default: the same as unset
  EXPECT_TRUE(c.options.empty());
  c.set_text("budget", "2");
  c.set_text("stopping.alpha", "0.8");
  c.set_text("reference.safety", "map_max");
  c.set_text("algorithm", "site-budget");
  EXPECT_DOUBLE_EQ(c.get<double>("budget"), 2.0);
  EXPECT_DOUBLE_EQ(c.stopping.alpha, 0.8);
  EXPECT_EQ(c.algorithm, "site-budget");
  EXPECT_THROW(c.set_text("stopping.max_trials", "99999"), ConfigError);
  EXPECT_THROW(c.set_text("algorithm", "sitee"), InvalidArgument);
  EXPECT_THROW(c.set_text("colour", "red"), InvalidArgument);
  // The fingerprint follows the resolved config.
  AdaptConfig d = c;
  EXPECT_EQ(config_fingerprint(c), config_fingerprint(d));
  d.set("budget", 3.0);
  EXPECT_NE(config_fingerprint(c), config_fingerprint(d));
  EXPECT_EQ(defaults_fingerprint(), defaults_fingerprint());
  EXPECT_EQ(defaults_fingerprint().size(), 16u);
}

TEST(AlgorithmRegistry, KeysAreListedOnceWithTheirDefaults) {
  std::set<std::string> keys;
  for (const auto& k : describe_adapt_keys()) {
    EXPECT_TRUE(keys.insert(k.at("key").get<std::string>()).second) << k.at("key");
    EXPECT_FALSE(k.at("doc").get<std::string>().empty()) << k.at("key");
  }
  for (const char* k :
       {"kernel", "stopping.max_trials", "kappa", "delta", "budget", "reference.safety", "beta"}) {
    EXPECT_TRUE(keys.count(k)) << k;
  }
  const std::string text = algorithms_text();
  for (const auto& name : algorithm_names()) EXPECT_NE(text.find(name + " - "), std::string::npos) << name;
  EXPECT_NE(text.find("budget = 1"), std::string::npos);
}

// A cross-check of an option section (stop_b, budget <= the trials) binds the algorithms that use
// the section and values set explicitly, not another algorithm's default: a 1-trial sIT&E run is
// fine although site-stop-b's default B is 2.
TEST(AlgorithmRegistry, CrossChecksBindTheirAlgorithmsAndExplicitValues) {
  const auto error_of = [](const AdaptConfig& c) -> std::string {
    try {
      c.validate();
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "";
  };
  AdaptConfig c;
  c.stopping.max_trials = 1;
  for (const char* name : {"site", "ite", "site-budget", "cbo"}) {
    c.algorithm = name;
    EXPECT_EQ(error_of(c), "") << name;
  }
  c.algorithm = "site-stop-b";
  EXPECT_NE(error_of(c).find("stop_b"), std::string::npos) << "its own B above the trials";
  c.algorithm = "site";
  c.set("stop_b", json(5));
  EXPECT_NE(error_of(c).find("stop_b"), std::string::npos) << "an explicit value is checked";
}
