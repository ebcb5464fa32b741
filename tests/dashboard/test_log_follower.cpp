// LogFollower: reads a growing trial log without its lock, and survives truncation and replacement.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fixture.hpp"
#include "safeite/dashboard/experiment_view.hpp"
#include "safeite/dashboard/log_follower.hpp"

using namespace safeite;
using namespace safeite::dashboard;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("safeite_dash_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void append(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::app | std::ios::binary) << text;
}

std::string read(const fs::path& p) { return io::read_file(p.string()); }

const fs::path& map_file() {
  static const fs::path p = [] {
    const fs::path m = temp_dir("map") / "map.h5";
    fixture::make_map(m.string());
    return m;
  }();
  return p;
}

}  // namespace

TEST(LogFollower, ReadsTheLogWhileTheWriterHoldsItsLock) {
  const fs::path log = temp_dir("lock") / "run.jsonl";
  fixture::write_log(map_file().string(), log.string(), 3);
  // The writer's flock is exclusive; the follower reads anyway, and a writer can still lock it.
  const std::string header_line = read(log).substr(0, read(log).find('\n') + 1);
  ite::LogHeader header = ite::header_from_json(nlohmann::json::parse(header_line));
  auto resumed = ite::TrialLogWriter::resume(log.string(), header);
  LogFollower f(log.string());
  EXPECT_TRUE(f.poll());
  EXPECT_TRUE(f.state().exists);
  EXPECT_FALSE(f.state().log.header_line().is_null());
  EXPECT_EQ(f.state().log.trial_lines().size(), 3u);
  EXPECT_FALSE(f.poll());  // nothing new
}

TEST(LogFollower, TakesOnlyCompleteLinesAndContinuesWhereItStopped) {
  const fs::path dir = temp_dir("partial");
  const fs::path log = dir / "run.jsonl";
  fixture::write_log(map_file().string(), log.string(), 4);
  const std::string text = read(log);
  const std::size_t cut = text.rfind('\n', text.size() - 2) + 20;  // inside the last trial line
  std::ofstream(log, std::ios::binary | std::ios::trunc) << text.substr(0, cut);
  LogFollower f(log.string());
  f.poll();
  EXPECT_EQ(f.state().log.trial_lines().size(), 3u);
  const auto generation = f.state().generation;
  append(log, text.substr(cut));
  EXPECT_TRUE(f.poll());
  EXPECT_EQ(f.state().log.trial_lines().size(), 4u);
  EXPECT_EQ(f.state().generation, generation);
  EXPECT_TRUE(f.state().log.problems().empty());
}

TEST(LogFollower, StartsAgainWhenTheLogIsTruncatedReplacedOrRewritten) {
  const fs::path dir = temp_dir("replace");
  const fs::path log = dir / "run.jsonl";
  fixture::write_log(map_file().string(), log.string(), 5);
  LogFollower f(log.string());
  f.poll();
  ASSERT_EQ(f.state().log.trial_lines().size(), 5u);
  auto g = f.state().generation;

  const std::string text = read(log);
  std::ofstream(log, std::ios::binary | std::ios::trunc) << text.substr(0, text.find('\n') + 1);  // truncated
  EXPECT_TRUE(f.poll());
  EXPECT_GT(f.state().generation, g);
  EXPECT_EQ(f.state().log.trial_lines().size(), 0u);
  g = f.state().generation;

  const fs::path other = dir / "other.jsonl";  // replaced by rename: another inode
  fixture::write_log(map_file().string(), other.string(), 2);
  fs::rename(other, log);
  EXPECT_TRUE(f.poll());
  EXPECT_GT(f.state().generation, g);
  EXPECT_EQ(f.state().log.trial_lines().size(), 2u);
  g = f.state().generation;

  std::string rewritten = read(log);  // rewritten in place, same size, another first line
  const std::size_t at = rewritten.find("\"algorithm\":\"site\"");
  ASSERT_LT(at, 64u);
  rewritten.replace(at, 18, "\"algorithm\":\"SITE\"");
  {
    std::fstream(log, std::ios::in | std::ios::out | std::ios::binary)
        .write(rewritten.data(), static_cast<std::streamsize>(rewritten.size()));
  }
  EXPECT_TRUE(f.poll());
  EXPECT_GT(f.state().generation, g);
  EXPECT_EQ(f.state().log.header_line().value("algorithm", ""), "SITE");

  fs::remove(log);  // vanished
  EXPECT_TRUE(f.poll());
  EXPECT_FALSE(f.state().exists);
  EXPECT_FALSE(f.poll());
}

TEST(LogFollower, SkipsBadLinesAndSaysWhich) {
  const fs::path log = temp_dir("bad") / "run.jsonl";
  fixture::write_log(map_file().string(), log.string(), 2);
  append(log,
         "not json\n{\"type\": \"trial\", \"trial\": 3}\n[1, 2]\n{\"type\": \"proposal\", \"cell\": 1}\n");
  LogFollower f(log.string());
  f.poll();
  EXPECT_EQ(f.state().log.trial_lines().size(), 2u);
  ASSERT_EQ(f.state().log.problems().size(), 3u);
  EXPECT_NE(f.state().log.problems()[0].find("line 4: corrupt line (not JSON)"), std::string::npos);
  EXPECT_NE(f.state().log.problems()[1].find("line 5"), std::string::npos);
}

TEST(LogFollower, WaitsForALogThatDoesNotExistYet) {
  const fs::path log = temp_dir("later") / "run.jsonl";
  LogFollower f(log.string());
  f.poll();
  EXPECT_FALSE(f.state().exists);
  fixture::write_log(map_file().string(), log.string(), 1);
  EXPECT_TRUE(f.poll());
  EXPECT_TRUE(f.state().exists);
  EXPECT_EQ(f.state().log.trial_lines().size(), 1u);
}

TEST(ExperimentScanner, CountsRunsAgainstThePlanAndReadsTheirLogs) {
  const fs::path dir = temp_dir("experiment");
  fs::create_directories(dir / "logs" / "locked_hip" / "site");
  fs::create_directories(dir / "logs" / "locked_hip" / "ite");
  fixture::write_log(map_file().string(), (dir / "logs/locked_hip/site/map1_rep1.jsonl").string(), 4);
  fixture::write_log(map_file().string(), (dir / "logs/locked_hip/ite/map1_rep1.jsonl").string(), 2);
  append(dir / "logs/locked_hip/ite/notes.jsonl", "not a run\n");  // not a run's name: ignored
  fs::create_symlink(dir / "logs/locked_hip/site/map1_rep1.jsonl",
                     dir / "logs/locked_hip/site/map1_rep2.jsonl");
  std::ofstream(dir / "experiment.yaml")
      << "maps: {seeds: [1, 2]}\ndamages: [locked_hip]\nalgorithms: [ite, site]\nreplicates: 2\n";
  std::ofstream(dir / "summary.json") << "{not json";
  ExperimentScanner s(dir.string());
  const auto j = s.scan();
  ASSERT_EQ(j["runs"].size(), 2u);  // the symlink is not followed
  EXPECT_EQ(j["progress"]["total"], 8);
  EXPECT_EQ(j["progress"]["started"], 2);
  EXPECT_EQ(j["progress"]["finished"], 0);
  const auto& site = j["runs"][1]["algorithm"] == "site" ? j["runs"][1] : j["runs"][0];
  EXPECT_EQ(site["trials"], 4);
  EXPECT_EQ(site["curve"].size(), 4u);
  EXPECT_TRUE(s.summary().contains("error"));
  EXPECT_THROW(ExperimentScanner((dir / "missing").string()), IoError);
}
