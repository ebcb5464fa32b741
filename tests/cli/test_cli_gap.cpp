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

}  // namespace
}  // namespace cli
