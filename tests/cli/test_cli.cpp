// safe-ite map build and adapt, end to end through the binary: a small map, adaptations on the
// simulated robot and through the example bridge, resume equivalence.
#include <thread>

#include "cli_fixture.hpp"

using namespace cli;

TEST_F(Cli, MapBuildWritesMapConfigAndStats) {
  auto stem = map_;
  stem.replace_extension("");
  EXPECT_TRUE(fs::exists(stem.string() + ".config.yaml"));
  EXPECT_FALSE(read_lines(stem.string() + ".stats.jsonl").empty());
  const auto d = fresh("show");
  const auto r = run(kBin + " map show " + map_.string() + " --json", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The default threshold rule: the median of the elites' safety values.
  ASSERT_TRUE(j.contains("safety_threshold") && j["safety_threshold"].is_number()) << j.dump();
  EXPECT_DOUBLE_EQ(j["safety_threshold"].get<double>(), j["safety_distribution"]["median"].get<double>())
      << j.dump();
  // Refuses to clobber the map without --overwrite.
  const auto again = run(kBin + " map build --config " + map_config_.string() + " --out " + map_.string(), d);
  EXPECT_NE(again.code, 0);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
}

TEST_F(Cli, AdaptOnTheSimulatedRobotLogsEveryTrial) {
  const auto d = fresh("adapt_sim");
  const auto log = d / "run.jsonl";
  const auto r =
      run(kBin + " adapt --map " + map_.string() + " --algo site --damage locked_hip --trials 5 --seed 2" +
              " --log " + log.string() + " --json",
          d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trials"], 5);
  EXPECT_EQ(j["algorithm"], "site");
  const auto lines = read_lines(log);
  // header, 5 trials, summary, then (sim mode's default) 5 noisy and 1 noise-free re-run of the best
  // safe trial's gait, if there is one.
  const std::size_t reruns = j["best_safe"].is_null() ? 0 : 6;
  ASSERT_EQ(lines.size(), 7u + reruns);
  EXPECT_EQ(lines[0]["type"], "header");
  EXPECT_EQ(lines[0]["revalidation"], nlohmann::json({{"noisy", 5}, {"noise_free", 1}}));
  EXPECT_EQ(lines[6]["type"], "summary");
  for (std::size_t k = 1; k <= reruns; ++k) {
    EXPECT_EQ(lines[6 + k]["type"], "revalidation");
    EXPECT_EQ(lines[6 + k]["rerun"], k);
    EXPECT_EQ(lines[6 + k]["noise"], k <= 5);
    EXPECT_EQ(lines[6 + k]["trial"], j["best_safe"]["trial"]);
  }
  EXPECT_EQ(j["revalidation"]["noisy_reruns"], reruns == 0 ? 0 : 5);
  EXPECT_EQ(j["revalidation"]["plan"]["noise_free"], 1);
  for (int t = 1; t <= 5; ++t) {
    EXPECT_EQ(lines[t]["trial"], t);
    EXPECT_TRUE(lines[t]["predictions"].contains("speed"));
    EXPECT_TRUE(lines[t]["predictions"].contains("safety"));
  }
  // A second run never overwrites the log.
  const auto again =
      run(kBin + " adapt --map " + map_.string() + " --damage locked_hip --log " + log.string(), d);
  EXPECT_NE(again.code, 0);
  EXPECT_EQ(read_lines(log).size(), 7u + reruns);
}

// --revalidate N, --revalidate-noise-free M and --no-revalidate set the re-runs; ranges are checked,
// and a bridge or operator has no noise-free re-run. A run killed during its re-runs resumes them.
TEST_F(Cli, AdaptReValidationFlags) {
  const auto d = fresh("adapt_revalidate");
  const std::string common =
      kBin + " adapt --map " + map_.string() + " --algo site --damage locked_hip --trials 4 --seed 2 --json";
  auto lines_of = [&](const std::string& name, const std::string& flags) {
    const auto r = run(common + " --log " + (d / name).string() + " " + flags, d);
    EXPECT_EQ(r.code, 0) << flags << ": " << r.err;
    return read_lines(d / name);
  };
  const auto three = lines_of("three.jsonl", "--revalidate 3 --revalidate-noise-free 0");
  EXPECT_EQ(three[0]["revalidation"], nlohmann::json({{"noisy", 3}, {"noise_free", 0}}));
  const auto off = lines_of("off.jsonl", "--no-revalidate");
  EXPECT_EQ(off.size(), 6u) << "header, 4 trials, summary";
  EXPECT_EQ(off[0]["revalidation"], nlohmann::json({{"noisy", 0}, {"noise_free", 0}}));
  ASSERT_FALSE(three[5]["best_safe"].is_null()) << "the test needs a safe trial";
  ASSERT_EQ(three.size(), 9u);
  for (std::size_t i = 0; i < 6; ++i) {
    nlohmann::json a = three[i], b = off[i];
    for (auto* x : {&a, &b}) {
      for (const char* k : {"start_time", "wall_time", "wall_time_s", "revalidation"}) x->erase(k);
    }
    EXPECT_EQ(a, b) << "the trials do not depend on the re-validation; line " << i;
  }
  // Killed after its first re-run: --resume runs the other two, as the uninterrupted run did.
  const auto full = safeite::io::read_file((d / "three.jsonl").string());
  std::size_t pos = 0;
  for (int i = 0; i < 7; ++i) pos = full.find('\n', pos) + 1;
  std::ofstream(d / "cut.jsonl") << full.substr(0, pos) + full.substr(pos, 25);
  const auto resumed = run(
      common + " --log " + (d / "cut.jsonl").string() + " --revalidate 3 --revalidate-noise-free 0 --resume",
      d);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const auto cut = read_lines(d / "cut.jsonl");
  ASSERT_EQ(cut.size(), 9u);
  for (std::size_t i = 6; i < 9; ++i) EXPECT_EQ(cut[i]["speed"], three[i]["speed"]) << "re-run " << i - 5;
  const auto summary = nlohmann::json::parse(resumed.out)["revalidation"];
  EXPECT_EQ(summary["noisy_reruns"], 3) << "the summary counts the resumed log's re-run too";
  EXPECT_EQ(summary["trial"], three[5]["best_safe"]["trial"]);
  // Refusals: out of range, noise-free re-runs off the simulator, --no-revalidate with a count.
  auto refused = [&](const std::string& flags, const std::string& says) {
    const auto r = run(common + " --log " + (d / "refused.jsonl").string() + " " + flags, d);
    EXPECT_NE(r.code, 0) << flags;
    EXPECT_NE(r.err.find(says), std::string::npos) << flags << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "refused.jsonl")) << flags;
  };
  refused("--revalidate 101", "--revalidate");
  refused("--revalidate -1", "--revalidate");
  refused("--revalidate-noise-free 1 --robot-mode manual", "noise-free re-runs need the simulated robot");
  refused("--no-revalidate --revalidate 2", "excludes");
}

TEST_F(Cli, ResumedAdaptationEqualsTheUninterruptedOne) {
  for (const std::string algo : {"ite", "moite", "site", "site-delta"}) {
    const auto d = fresh("resume_" + algo);
    const std::string common = kBin + " adapt --map " + map_.string() + " --algo " + algo +
                               " --damage combined --trials 8 --seed 5 --quiet";
    ASSERT_EQ(run(common + " --log " + (d / "full.jsonl").string(), d).code, 0);
    // A crash after trial 3: the log holds the header, 3 trials and half of the 4th line.
    const auto full = safeite::io::read_file((d / "full.jsonl").string());
    std::size_t pos = 0;
    for (int i = 0; i < 4; ++i) pos = full.find('\n', pos) + 1;
    const auto cut = full.substr(0, pos) + full.substr(pos, 40);
    std::ofstream(d / "cut.jsonl") << cut;
    const auto r = run(common + " --log " + (d / "cut.jsonl").string() + " --resume", d);
    ASSERT_EQ(r.code, 0) << algo << ": " << r.err;
    const auto a = read_lines(d / "full.jsonl"), b = read_lines(d / "cut.jsonl");
    ASSERT_EQ(a.size(), b.size()) << algo;
    for (std::size_t i = 1; i < a.size(); ++i) {  // the trials, then the re-runs after the summary
      EXPECT_EQ(a[i]["type"], b[i]["type"]) << algo << " line " << i;
      if (a[i]["type"] == "summary") continue;
      EXPECT_EQ(a[i]["cell"], b[i]["cell"]) << algo << " trial " << i;
      EXPECT_EQ(a[i]["speed"], b[i]["speed"]) << algo << " trial " << i;
      EXPECT_EQ(a[i]["safety"], b[i]["safety"]) << algo << " trial " << i;
    }
  }
}

TEST_F(Cli, ExampleBridgeRunsEndToEnd) {
  const auto d = fresh("bridge");
  const std::string python = std::string(SAFEITE_PYTHON).empty() ? "python3" : SAFEITE_PYTHON;
  const auto r = run(kBin + " adapt --map " + map_.string() +
                         " --algo site --trials 4 --robot-mode bridge --robot-cmd '" + python + " " + kSrc +
                         "/scripts/example_bridge.py' --log " + (d / "b.jsonl").string() + " --json",
                     d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["trials"], 4);
  EXPECT_EQ(read_lines(d / "b.jsonl").size(), 6u) << "no re-validation on a bridge unless asked";
  // Asked: 2 re-runs of the best safe trial's gait, each a request with "revalidation": k.
  const auto v =
      run(kBin + " adapt --map " + map_.string() +
              " --algo site --trials 4 --robot-mode bridge --robot-cmd '" + python + " " + kSrc +
              "/scripts/example_bridge.py' --revalidate 2 --log " + (d / "v.jsonl").string() + " --json",
          d);
  ASSERT_EQ(v.code, 0) << v.err;
  const auto j = nlohmann::json::parse(v.out);
  const auto lines = read_lines(d / "v.jsonl");
  EXPECT_EQ(lines[0]["revalidation"], nlohmann::json({{"noisy", 2}, {"noise_free", 0}}));
  if (j["best_safe"].is_null()) {
    EXPECT_EQ(lines.size(), 6u);
  } else {
    ASSERT_EQ(lines.size(), 8u);
    EXPECT_EQ(lines[6]["type"], "revalidation");
    EXPECT_EQ(lines[7]["rerun"], 2);
    EXPECT_EQ(lines[7]["trial"], j["best_safe"]["trial"]);
    EXPECT_NE(lines[6]["speed"], lines[7]["speed"]) << "the example bridge draws fresh noise per re-run";
    EXPECT_EQ(j["revalidation"]["noisy_reruns"], 2);
  }
}

TEST_F(Cli, ADeadBridgeIsAClearErrorAndTheLogStaysValid) {
  const auto d = fresh("dead_bridge");
  std::ofstream(d / "dies.sh")
      << "read line; echo '{\"speed\": 0.1, \"safety\": [1.2], \"ok\": true}'; read line; exit 3\n";
  const auto r = run(kBin + " adapt --map " + map_.string() +
                         " --algo ite --trials 5 --robot-mode bridge --robot-cmd 'sh " +
                         (d / "dies.sh").string() + "' --timeout 5 --log " + (d / "l.jsonl").string(),
                     d);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("trial 2"), std::string::npos) << r.err;
  const auto lines = read_lines(d / "l.jsonl");  // parses: nothing torn
  ASSERT_EQ(lines.size(), 2u);                   // header + trial 1
  EXPECT_EQ(lines[1]["trial"], 1);
}

// `map transfer`: on the intact robot every elite reproduces its map values exactly (the map's
// evaluations are deterministic); under a damage the JSON summary agrees with the per-cell CSV.
TEST_F(Cli, MapTransferReproducesTheMapIntactAndAgreesWithItsCsv) {
  const auto d = fresh("transfer");
  const auto read_csv = [](const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "damage,cell,map_speed,map_safety,valid,speed,safety");
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      rows.push_back(f);
    }
    return rows;
  };
  auto r = run(
      kBin + " map transfer " + map_.string() + " --damage intact --json --csv " + (d / "i.csv").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out)["damages"]["intact"];
  EXPECT_DOUBLE_EQ(j["speed_rank_correlation"].get<double>(), 1.0);
  EXPECT_EQ(j["map_unsafe_now_safe"].get<double>(), 0.0);
  for (const auto& row : read_csv(d / "i.csv")) {
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[2], row[5]) << "speed of cell " << row[1];
    EXPECT_EQ(row[3], row[6]) << "safety of cell " << row[1];
  }

  r = run(kBin + " map transfer " + map_.string() + " --damage locked_hip --top 5 --json --csv " +
              (d / "h.csv").string(),
          d);
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out)["damages"]["locked_hip"];
  const double threshold = j["threshold"].get<double>();
  const auto rows = read_csv(d / "h.csv");
  ASSERT_EQ(rows.size(), j["cells"].get<std::size_t>());
  std::size_t safe = 0, valid = 0;
  double best = -1;
  for (const auto& row : rows) {
    if (row[4] != "1") continue;
    ++valid;
    if (std::stod(row[6]) <= threshold) {
      ++safe;
      best = std::max(best, std::stod(row[5]));
    }
  }
  EXPECT_EQ(valid, j["valid"].get<std::size_t>());
  EXPECT_EQ(safe, j["safe_cells"].get<std::size_t>());
  ASSERT_FALSE(j["best_safe"].is_null());
  EXPECT_DOUBLE_EQ(j["best_safe"]["speed"].get<double>(), best);
  EXPECT_LE(j["top_safe"].get<std::size_t>(), 5u);
}

// Flags with one meaning in every command: `eval --threads 0` is every core (as in map build,
// map transfer and experiment), and eval takes the `--noise/--no-noise` pair of adapt.
TEST(CliFlags, EvalThreadsZeroIsEveryCoreAndNoiseIsAPair) {
  const fs::path d = fs::path(SAFEITE_BINARY_DIR) / "test_cli_flags";
  fs::create_directories(d);
  const std::string eval = kBin + " eval --duration 0.5 --json";
  const auto r = run(eval + " --random --count 2 --threads 0 --summary", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["threads"].get<unsigned>(),
            std::max(1u, std::thread::hardware_concurrency()));
  const auto speed = [&](const std::string& flags) {
    const auto e = run(eval + " --reference --seed 4" + flags, d);
    EXPECT_EQ(e.code, 0) << flags << ": " << e.err;
    return e.code == 0 ? nlohmann::json::parse(e.out)["speed"].get<double>() : 0.0;
  };
  const double plain = speed("");
  EXPECT_EQ(speed(" --no-noise"), plain);  // eval's default stays noise-free
  EXPECT_NE(speed(" --noise"), plain);
}

// A CVT archive end to end (docs/qd.md): a tiny crawler map of 40 centroids, shown, exported,
// drawn as a Voronoi heatmap, and adapted on.
TEST(CliCvt, BuildsATinyCvtCrawlerMapAndAdaptsOnIt) {
  const fs::path d = fs::temp_directory_path() / ("safeite_cli_cvt_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const fs::path config = d / "map_cvt.yaml", map = d / "map_cvt.h5";
  std::ofstream(config)
      << "robot: " << kSrc << "/configs/icub_crawler.yaml\n"
      << "seed: 4\nevaluations: 300\nthreads: 2\nepisode_duration: 2.0\n"
      << "archive:\n  type: cvt\n  centroids: 40\n  samples: 800\n  dimensions:\n"
      << "    - {name: left_arm, lower: 0, upper: 1}\n    - {name: right_arm, lower: 0, upper: 1}\n"
      << "    - {name: left_leg, lower: 0, upper: 1}\n    - {name: right_leg, lower: 0, upper: 1}\n"
      << "    - {name: safety, lower: 1.0, upper: 2.2}\n"
      << "  measures: [speed, safety, peak_force]\n"
      << "map_elites: {initial_batch: 200, batch_size: 100}\n";
  auto r = run(kBin + " map build --config " + config.string() + " --out " + map.string() + " --quiet", d);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(kBin + " map show " + map.string() + " --json --heatmap " + (d / "cvt.png").string() +
              " --heatmap-dims safety,left_leg",
          d, "SAFEITE_PYTHON=" SAFEITE_PYTHON);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(j["archive_type"], "cvt");
  EXPECT_EQ(j["cells"], 40);
  EXPECT_GT(j["filled_cells"].get<int>(), 3);
  EXPECT_FALSE(j["grid"][0].contains("bins"));
  EXPECT_GT(fs::file_size(d / "cvt.png"), 1000u);
  r = run(kBin + " map export " + map.string() + " --csv " + (d / "cvt.csv").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(safeite::io::read_file((d / "cvt.csv").string()).rfind("cell,centroid.left_arm,", 0), 0u);
  r = run(kBin + " adapt --map " + map.string() +
              " --algo site --damage locked_hip --trials 3 --seed 2 --json" + " --log " +
              (d / "run.jsonl").string(),
          d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["trials"], 3);
  // A malformed CVT config is refused naming the key, before anything runs.
  std::ofstream(d / "bad.yaml") << "robot: " << kSrc << "/configs/icub_crawler.yaml\nevaluations: 10\n"
                                << "archive:\n  type: cvt\n  centroids: 40\n  samples: 20\n"
                                << "  dimensions: [{name: left_arm, lower: 0, upper: 1}]\n";
  r = run(kBin + " map build --config " + (d / "bad.yaml").string() + " --out " + (d / "bad.h5").string(), d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("archive.samples"), std::string::npos) << r.err;
  fs::remove_all(d);
}
