// `--gap PROFILE` through the binary (docs/reality-gap.md): eval prints the drawn profile and its
// result moves with it, adapt records the draw in the log header and resumes to the same run,
// map transfer takes it, and a bad profile is refused (tests/bad_inputs has the catalogue).
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace cli {
namespace {

TEST_F(Cli, EvalAcceptsAGapAndPrintsItsDraw) {
  const auto d = fresh("gap_eval");
  const std::string eval = kBin + " eval --reference --duration 1 --json";
  const auto result = [&](const std::string& flags) {
    const auto r = run(eval + flags, d);
    EXPECT_EQ(r.code, 0) << flags << ": " << r.err;
    nlohmann::json j = r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
    j.erase("wall_time");
    return j;
  };
  const auto plain = result("");
  const auto hard = result(" --gap gap-hard --seed 4");
  EXPECT_FALSE(plain.contains("gap"));
  ASSERT_TRUE(hard.contains("gap"));
  EXPECT_EQ(hard["gap"]["name"], "gap-hard");
  EXPECT_TRUE(hard["gap"]["friction"]["scale"].is_number());
  EXPECT_NE(hard["speed"], plain["speed"]);
  EXPECT_EQ(result(" --gap gap-hard --seed 4"), hard) << "the same seed, the same draw";
  EXPECT_NE(result(" --gap gap-hard --seed 5")["gap"], hard["gap"]);
  EXPECT_EQ(result(" --gap nominal")["speed"], plain["speed"]);
  // a profile file; text output starts with the drawn profile
  std::ofstream(d / "g.yaml") << "name: mine\nmass: {scale: 1.2}\n";
  const auto text = run(kBin + " eval --reference --duration 1 --gap " + (d / "g.yaml").string(), d);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(text.out.rfind("gap:         {\"mass\":{\"scale\":1.2},\"name\":\"mine\"", 0), 0u) << text.out;
  const auto bad = run(kBin + " eval --reference --gap gap-impossible", d);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("unknown gap profile 'gap-impossible'"), std::string::npos) << bad.err;
}

TEST_F(Cli, AdaptWithAGapRecordsTheDrawAndResumesToTheSameRun) {
  const auto d = fresh("gap_adapt");
  const std::string common = kBin + " adapt --map " + map_.string() +
                             " --algo site --damage locked_hip --gap gap-medium --trials 5 --seed 7 --quiet";
  auto r = run(common + " --log " + (d / "full.jsonl").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto full = read_lines(d / "full.jsonl");
  const auto& robot = full[0]["config"]["robot"];
  ASSERT_TRUE(robot.contains("gap")) << robot.dump();
  EXPECT_EQ(robot["gap"]["name"], "gap-medium");
  EXPECT_TRUE(robot["gap"]["latency"]["steps"].is_number_integer());
  EXPECT_EQ(robot["damage"], "locked_hip");
  // cut after trial 2, resume: the same draw (the header matches) and the same trials
  const auto text = safeite::io::read_file((d / "full.jsonl").string());
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) pos = text.find('\n', pos) + 1;
  std::ofstream(d / "cut.jsonl") << text.substr(0, pos);
  r = run(common + " --log " + (d / "cut.jsonl").string() + " --resume", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto resumed = read_lines(d / "cut.jsonl");
  ASSERT_EQ(resumed.size(), full.size());
  for (std::size_t i = 1; i < full.size(); ++i) {
    if (full[i]["type"] == "summary") continue;
    EXPECT_EQ(resumed[i]["speed"], full[i]["speed"]) << "line " << i;
    EXPECT_EQ(resumed[i]["safety"], full[i]["safety"]) << "line " << i;
  }
  // a log whose recorded draw is not this run's (the profile was edited since) is refused
  nlohmann::json header = full[0];
  header["config"]["robot"]["gap"]["mass"]["scale"] = 2.0;
  std::ofstream(d / "cut2.jsonl") << header.dump() << "\n"
                                  << text.substr(text.find('\n') + 1, pos - text.find('\n') - 1);
  r = run(common + " --log " + (d / "cut2.jsonl").string() + " --resume", d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cut2.jsonl"), std::string::npos) << r.err;
}

TEST_F(Cli, MapTransferTakesAGap) {
  const auto d = fresh("gap_transfer");
  const auto r =
      run(kBin + " map transfer " + map_.string() + " --damage intact --gap gap-hard --seed 3 --json", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gap"]["name"], "gap-hard");
  // intact with no gap reproduces the map (correlation 1); across a hard gap it does not
  EXPECT_LT(j["damages"]["intact"]["speed_rank_correlation"].get<double>(), 1.0);
  const auto plain = run(kBin + " map transfer " + map_.string() + " --damage intact --json", d);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("gap"));
}

// `map build --gap-profiles`: one map per profile at maps/m.<profile>.h5, each built across its profile
// (the stored config names it, the metadata holds the profile at its mean without sensor noise), the
// nominal one equal to a plain build; an unknown profile is refused before any map is written; the
// maps are site-multi's.
TEST_F(Cli, MapBuildMakesOneMapPerGapProfile) {
  const auto d = fresh("gap_profiles");
  const std::string out = (d / "m.h5").string();
  const std::string build =
      kBin + " map build --config " + map_config_.string() + " --evals 200 --quiet --out ";
  auto r = run(build + out + " --gap-profiles nominal,gap-medium --json", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["maps"].size(), 2u);
  EXPECT_EQ(j["maps"][0]["map"], (d / "m.nominal.h5").string());
  EXPECT_EQ(j["maps"][1]["map"], (d / "m.gap-medium.h5").string());
  const auto nominal = safeite::qd::load_archive((d / "m.nominal.h5").string());
  const auto medium = safeite::qd::load_archive((d / "m.gap-medium.h5").string());
  EXPECT_EQ(nominal.metadata.config_yaml.find("gap:"), std::string::npos);
  EXPECT_NE(medium.metadata.config_yaml.find("gap: gap-medium"), std::string::npos);
  EXPECT_EQ(nominal.metadata.extra.count("gap_profile"), 0u);
  ASSERT_EQ(medium.metadata.extra.count("gap_profile"), 1u);
  const auto profile = nlohmann::json::parse(std::get<std::string>(medium.metadata.extra.at("gap_profile")));
  EXPECT_EQ(profile["name"], "gap-medium");
  EXPECT_FALSE(profile.contains("sensor_noise")) << profile.dump();
  EXPECT_TRUE(profile["mass"]["scale"].is_number()) << "at its mean: " << profile.dump();
  // The same seed and budget on another robot: other elites.
  EXPECT_NE(nominal.archive.filled_cells(), medium.archive.filled_cells());
  // The nominal map is the plain build's.
  r = run(build + (d / "plain.h5").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(safeite::qd::load_archive((d / "plain.h5").string()).archive.filled_cells(),
            nominal.archive.filled_cells());
  // site-multi on the two.
  r = run(kBin + " adapt --map " + (d / "m.nominal.h5").string() + " --extra-map " +
              (d / "m.gap-medium.h5").string() +
              " --algo site-multi --damage combined --gap gap-medium --trials 3 --quiet --log " +
              (d / "l.jsonl").string(),
          d);
  EXPECT_EQ(r.code, 0) << r.err;
  // Refusals: an unknown profile (nothing written), --gap with --gap-profiles, a profile named twice.
  r = run(build + (d / "x.h5").string() + " --gap-profiles nominal,gap-extreme", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--gap-profiles: gap profile gap-extreme: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.nominal.h5"));
  r = run(build + (d / "x.h5").string() + " --gap gap-easy --gap-profiles nominal", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  r = run(build + (d / "x.h5").string() + " --gap-profiles gap-easy,gap-easy", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("twice"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.gap-easy.h5"));
}

}  // namespace
}  // namespace cli
