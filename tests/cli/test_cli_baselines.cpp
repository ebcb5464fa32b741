// The baselines and ablations of issue 23 through `safe-ite adapt` on the suite's small map: each one
// logs its trials, and a run cut after trial 3 (with a torn 4th line) and continued with --resume
// gives the uninterrupted run's trials; `safe-ite algorithms` lists them with their options.
#include "cli_fixture.hpp"

using namespace cli;

namespace {

const std::vector<std::string> kBaselines = {
    "random-mapsafe",   "greedy-mapsafe",    "ucb-mapsafe", "site-flat",
    "site-speed-prior", "site-safety-prior", "site-stop-b", "cbo"};

}  // namespace

TEST_F(Cli, EveryBaselineAdaptsAndResumesAsItRan) {
  for (const std::string& algo : kBaselines) {
    const auto d = fresh("baseline_" + algo);
    const std::string common = kBin + " adapt --map " + map_.string() + " --algo " + algo +
                               " --damage combined --trials 6 --seed 5 --quiet";
    const auto r = run(common + " --log " + (d / "full.jsonl").string() + " --json", d);
    ASSERT_EQ(r.code, 0) << algo << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["algorithm"], algo);
    EXPECT_EQ(j["trials"], 6);
    const auto full = safeite::io::read_file((d / "full.jsonl").string());
    std::size_t pos = 0;
    for (int i = 0; i < 4; ++i) pos = full.find('\n', pos) + 1;
    std::ofstream(d / "cut.jsonl") << full.substr(0, pos) + full.substr(pos, 40);
    const auto resumed = run(common + " --log " + (d / "cut.jsonl").string() + " --resume", d);
    ASSERT_EQ(resumed.code, 0) << algo << ": " << resumed.err;
    const auto a = read_lines(d / "full.jsonl"), b = read_lines(d / "cut.jsonl");
    // header, 6 trials, summary, then the re-validation's re-runs of the best safe trial's gait
    ASSERT_GE(a.size(), 8u) << algo;
    ASSERT_EQ(a.size(), b.size()) << algo;
    EXPECT_EQ(a[0]["algorithm"], algo);
    EXPECT_EQ(a[0]["seed"], 5);
    for (std::size_t i = 1; i <= 6; ++i) {
      ASSERT_EQ(a[i]["type"], "trial") << algo << " line " << i;
      EXPECT_EQ(a[i]["cell"], b[i]["cell"]) << algo << " trial " << i;
      EXPECT_EQ(a[i]["params"], b[i]["params"]) << algo << " trial " << i;
      EXPECT_EQ(a[i]["speed"], b[i]["speed"]) << algo << " trial " << i;
      EXPECT_EQ(a[i]["safety"], b[i]["safety"]) << algo << " trial " << i;
      // cbo's trials are random controllers: no cell of the map, no descriptor.
      EXPECT_EQ(a[i]["descriptor"].empty(), algo == "cbo") << algo << " trial " << i;
    }
    EXPECT_EQ(a[7]["type"], "summary");
    EXPECT_EQ(a[7]["trials"], b[7]["trials"]) << algo;
    for (std::size_t i = 8; i < a.size(); ++i) {
      EXPECT_EQ(a[i]["type"], "revalidation") << algo << " line " << i;
      EXPECT_EQ(a[i]["speed"], b[i]["speed"]) << algo << " re-run line " << i;
      EXPECT_EQ(a[i]["safety"], b[i]["safety"]) << algo << " re-run line " << i;
    }
  }
  // Another seed is another run: a resume under it is refused.
  const auto d = fresh("baseline_seed");
  const std::string common = kBin + " adapt --map " + map_.string() +
                             " --algo random-mapsafe --damage combined --trials 3 --quiet --log " +
                             (d / "l.jsonl").string();
  ASSERT_EQ(run(common + " --seed 5", d).code, 0);
  EXPECT_NE(run(common + " --seed 6 --resume", d).code, 0);
}

TEST_F(Cli, AlgorithmsListsTheBaselinesWithTheirOptions) {
  const auto d = fresh("baseline_list");
  const auto r = run(kBin + " algorithms --json", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& a : j["algorithms"]) by_name[a["name"].get<std::string>()] = a;
  for (const auto& name : kBaselines) {
    ASSERT_TRUE(by_name.count(name)) << name;
    EXPECT_FALSE(by_name[name]["description"].get<std::string>().empty()) << name;
  }
  EXPECT_EQ(by_name["site-stop-b"]["options"]["stop_b"]["default"], 2);
  EXPECT_EQ(by_name["ucb-mapsafe"]["options"]["kappa"]["default"], 0.05);
  EXPECT_EQ(by_name["cbo"]["options"]["cbo_candidates"]["default"], 10000);
  EXPECT_TRUE(by_name["cbo"]["options"].contains("cbo_length_scale"));
  const auto text = run(kBin + " algorithms", d);
  ASSERT_EQ(text.code, 0) << text.err;
  for (const auto& name : kBaselines) EXPECT_NE(text.out.find(name), std::string::npos) << name;
}

// site-multi through `safe-ite adapt --extra-map`: a second map of the same descriptor space (another
// seed: other elites), the header names it, every trial logs the maps' weights and its map, a resume
// gives the same trials; one-map algorithms and a map of another descriptor space are refused.
TEST_F(Cli, SiteMultiAdaptsOnTwoMapsAndResumes) {
  const auto d = fresh("site_multi");
  const std::string second = (d / "second.h5").string();
  auto r = run(
      kBin + " map build --config " + map_config_.string() + " --out " + second + " --seed 4 --quiet --json",
      d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string common = kBin + " adapt --map " + map_.string() + " --extra-map " + second +
                             " --algo site-multi --damage combined --trials 6 --seed 5 --quiet";
  r = run(common + " --log " + (d / "full.jsonl").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = read_lines(d / "full.jsonl");
  ASSERT_GE(a.size(), 8u);
  ASSERT_EQ(a[0]["extra"]["extra_maps"].size(), 1u);
  EXPECT_EQ(a[0]["extra"]["extra_maps"][0]["path"], second);
  EXPECT_EQ(a[0]["extra"]["extra_maps"][0]["hash"].get<std::string>().size(), 16u);
  for (std::size_t i = 1; i <= 6; ++i) {
    ASSERT_EQ(a[i]["type"], "trial") << "line " << i;
    const auto& w = a[i]["map_weights"];
    ASSERT_EQ(w.size(), 2u) << "trial " << i;
    EXPECT_NEAR(w[0].get<double>() + w[1].get<double>(), 1.0, 1e-9) << "trial " << i;
    const int map = a[i]["extra"]["map"].get<int>();
    EXPECT_TRUE(map == 0 || map == 1) << "trial " << i;
  }
  // Cut after trial 3, resumed: the same trials.
  const auto full = safeite::io::read_file((d / "full.jsonl").string());
  std::size_t pos = 0;
  for (int i = 0; i < 4; ++i) pos = full.find('\n', pos) + 1;
  std::ofstream(d / "cut.jsonl") << full.substr(0, pos);
  r = run(common + " --log " + (d / "cut.jsonl").string() + " --resume", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto b = read_lines(d / "cut.jsonl");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 1; i <= 6; ++i) {
    EXPECT_EQ(a[i]["params"], b[i]["params"]) << "trial " << i;
    EXPECT_EQ(a[i]["map_weights"], b[i]["map_weights"]) << "trial " << i;
  }
  // A one-map algorithm with --extra-map.
  r = run(kBin + " adapt --map " + map_.string() + " --extra-map " + second +
              " --algo site --damage combined --trials 2 --quiet --log " + (d / "site.jsonl").string(),
          d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("site adapts on one map"), std::string::npos) << r.err;
  // A map of another descriptor space (other safety bounds).
  std::string yaml = safeite::io::read_file(map_config_.string());
  const auto at = yaml.find("lower: 1.0, upper: 2.2");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 22, "lower: 1.0, upper: 2.6");
  std::ofstream(d / "other.yaml") << yaml;
  const std::string other = (d / "other.h5").string();
  r = run(kBin + " map build --config " + (d / "other.yaml").string() + " --out " + other +
              " --evals 200 --quiet",
          d);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(kBin + " adapt --map " + map_.string() + " --extra-map " + other +
              " --algo site-multi --damage combined --trials 2 --quiet --log " + (d / "other.jsonl").string(),
          d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("not in the descriptor space of"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "other.jsonl")) << "refused before the log is made";
}

// `algorithms --json --fingerprint-of`: the fingerprint of some algorithms' defaults (what an experiment
// running them records), whatever their order; unknown names and a missing --json are refused.
TEST_F(Cli, AlgorithmsFingerprintOfSomeAlgorithms) {
  const auto d = fresh("fingerprint_of");
  auto fingerprint = [&](const std::string& args) {
    const auto r = run(kBin + " algorithms --json" + args, d);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? nlohmann::json::parse(r.out)["defaults_fingerprint"].get<std::string>() : "";
  };
  const std::string all = fingerprint("");
  const std::string two = fingerprint(" --fingerprint-of site,ite");
  EXPECT_NE(two, all);
  EXPECT_EQ(fingerprint(" --fingerprint-of ite,site"), two);
  EXPECT_NE(fingerprint(" --fingerprint-of ite"), two);
  auto r = run(kBin + " algorithms --json --fingerprint-of ite,safe-opt", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("unknown algorithm 'safe-opt'"), std::string::npos) << r.err;
  r = run(kBin + " algorithms --fingerprint-of ite", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("needs --json"), std::string::npos) << r.err;
}
