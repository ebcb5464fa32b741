// ite::TrialLogReader: the one reader of trial logs, fed a whole file (read_trial_log, resume) or
// piece by piece (the dashboard's follower); both modes apply the same rules to every line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/ite/trial_log_reader.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::ite;
using nlohmann::json;

namespace {

using Mode = TrialLogReader::OnBadLine;

TrialRecord record(int trial) {
  TrialRecord r;
  r.trial = trial;
  r.cell = 10 + trial;
  r.params = {0.1 * trial, 0.5};
  r.descriptor = {0.25, 0.75};
  r.predictions["speed"] = {0.2, 0.05};
  r.ok = trial != 2;  // trial 2 failed on the robot
  r.speed = r.ok ? 0.1 * trial : 0.0;
  r.safety = r.ok ? std::vector<double>{1.0 + 0.1 * trial} : std::vector<double>{};
  r.safe = r.ok && trial % 2 == 1;
  r.wall_time = 1.5;
  return r;
}

// The text of a finished log of `trials` trials, written by the writer.
std::string finished_log(const std::string& dir, int trials) {
  const std::string path = dir + "/whole.jsonl";
  {
    TrialLogWriter log = TrialLogWriter::create(path, make_header("abc", "site", json{{"k", 1}}, 3), true);
    for (int t = 1; t <= trials; ++t) log.append_trial(record(t));
    log.append_summary({{"stop_reason", "budget"}});
  }
  return io::read_file(path);
}

std::string scratch() {
  const fs::path d =
      fs::temp_directory_path() / ("safeite_reader_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::vector<json> trial_jsons(const std::vector<TrialRecord>& trials) {
  std::vector<json> out;
  for (const auto& t : trials) out.push_back(to_json(t));
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t at = 0, eol; (eol = text.find('\n', at)) != std::string::npos; at = eol + 1)
    lines.push_back(text.substr(at, eol - at));
  return lines;
}

// What a reader in kThrow mode says about `text`, or "" if it reads.
std::string strict_error(const std::string& text) {
  try {
    TrialLogReader r("log.jsonl", Mode::kThrow);
    r.feed(text);
    r.finish();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(TrialLogReader, PiecesOfAnySizeReadAsTheWholeFile) {
  const std::string dir = scratch();
  const std::string text = finished_log(dir, 4);
  const TrialLogContents whole = read_trial_log(dir + "/whole.jsonl");
  ASSERT_EQ(whole.trials.size(), 4u);
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t piece : {1u, 2u, 7u, 64u, 1000u}) {
    for (Mode mode : {Mode::kThrow, Mode::kSkip}) {
      TrialLogReader r("log.jsonl", mode);
      for (std::size_t at = 0; at < text.size(); at += piece)
        r.feed(std::string_view(text).substr(at, piece));
      r.finish();
      const TrialLogContents& c = r.contents();
      EXPECT_EQ(trial_jsons(c.trials), trial_jsons(whole.trials)) << "pieces of " << piece;
      EXPECT_EQ(to_json(c.header), to_json(whole.header));
      ASSERT_TRUE(c.summary);
      EXPECT_EQ(*c.summary, *whole.summary);
      EXPECT_EQ(c.valid_bytes, text.size());
      EXPECT_TRUE(r.problems().empty());
      EXPECT_EQ(r.lines(), 6);
      // The lines as logged, beside their records.
      EXPECT_EQ(r.header_line(), json::parse(lines.at(0)));
      ASSERT_EQ(r.trial_lines().size(), 4u);
      for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(r.trial_lines()[i], json::parse(lines.at(i + 1)));
    }
  }
}

TEST(TrialLogReader, KeepsAPartialLineUntilItsNewlineArrives) {
  const std::string dir = scratch();
  const std::string text = finished_log(dir, 3);
  const std::size_t third = text.find("\"trial\":3");
  ASSERT_NE(third, std::string::npos);
  const std::size_t cut = third + 10;  // inside trial 3's line
  TrialLogReader r("log.jsonl", Mode::kSkip);
  r.feed(text.substr(0, cut));
  EXPECT_EQ(r.contents().trials.size(), 2u);
  EXPECT_GT(r.partial_bytes(), 0u);
  EXPECT_LT(r.contents().valid_bytes, cut);
  r.feed(text.substr(cut));
  EXPECT_EQ(r.contents().trials.size(), 3u);
  EXPECT_EQ(r.partial_bytes(), 0u);
  EXPECT_TRUE(r.problems().empty());

  // At the end of the file a partial line is a crash mid-write: ignored, and said so.
  TrialLogReader cut_log("log.jsonl", Mode::kThrow);
  cut_log.feed(text.substr(0, cut));
  cut_log.finish();
  EXPECT_TRUE(cut_log.contents().truncated_last_line);
  EXPECT_NE(cut_log.contents().warning.find("log.jsonl: line 4 is incomplete"), std::string::npos)
      << cut_log.contents().warning;
  EXPECT_EQ(cut_log.contents().valid_bytes, text.rfind('\n', cut) + 1);
}

// Each bad log, read strictly, fails with the problem that the tolerant reader records and skips.
TEST(TrialLogReader, BothModesFindTheSameProblemOnTheSameLine) {
  const std::string dir = scratch();
  const std::string text = finished_log(dir, 3);
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_EQ(lines.size(), 5u);  // header, 3 trials, summary
  auto join = [](const std::vector<std::string>& ls) {
    std::string s;
    for (const auto& l : ls) s += l + "\n";
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {join({lines[0], "not json", lines[1]}), "line 2: corrupt line (not JSON)"},
      {join({lines[0], "[1, 2]"}), "line 2: a log line must be a JSON object with a string \"type\""},
      {join({lines[1], lines[0]}), "line 1: the first line must be the header, got a \"trial\" line"},
      {join({lines[0], lines[2]}), "line 2: trial 2 where trial 1 was expected"},
      {join({lines[0], lines[1], lines[1]}), "line 3: trial 1 where trial 2 was expected"},
      {join({lines[0], lines[0]}), "line 2: a second header line"},
      {join({lines[0], lines[1], lines[4], lines[2]}), "line 4: a \"trial\" line after the summary"},
      {join({lines[0], R"({"type": "trial", "trial": 1})"}), "line 2: missing key \"cell\""},
      {join({lines[0], ""}), "line 2: corrupt line (not JSON)"},
  };
  for (const auto& [log, problem] : cases) {
    const std::string strict = strict_error(log);
    EXPECT_EQ(strict.rfind("log.jsonl: " + problem, 0), 0u) << strict << "\nexpected: " << problem;
    TrialLogReader tolerant("log.jsonl", Mode::kSkip);
    tolerant.feed(log);
    tolerant.finish();
    ASSERT_EQ(tolerant.problems().size(), 1u) << problem;
    EXPECT_EQ("log.jsonl: " + tolerant.problems()[0], strict);
  }
}

TEST(TrialLogReader, TheTolerantModeSkipsBadLinesAndKeepsReading) {
  const std::string dir = scratch();
  const std::string text = finished_log(dir, 3);
  const std::size_t second = text.find('\n', text.find('\n') + 1) + 1;  // after header and trial 1
  std::string log = text.substr(0, second) + "garbage\n" + R"({"type": "proposal", "cell": 4})" + "\n" +
                    text.substr(second);
  TrialLogReader r("log.jsonl", Mode::kSkip);
  r.feed(log);
  r.finish();
  EXPECT_EQ(r.contents().trials.size(), 3u) << "the lines after a bad one are read";
  ASSERT_EQ(r.problems().size(), 1u) << "a line of an unknown type is a newer writer's: ignored";
  EXPECT_EQ(r.problems()[0].rfind("line 3: corrupt line", 0), 0u) << r.problems()[0];
  EXPECT_TRUE(r.contents().summary);
  EXPECT_NE(strict_error(log).find("line 3: corrupt line"), std::string::npos);
  const std::string unknown = text.substr(0, second) + R"({"type": "proposal", "cell": 4})" + "\n";
  EXPECT_NE(strict_error(unknown).find("line 3: unknown line type \"proposal\""), std::string::npos)
      << "a log to resume may hold nothing this version does not know";

  TrialLogReader many("log.jsonl", Mode::kSkip);
  many.feed(text.substr(0, second));
  for (int i = 0; i < 50; ++i) many.feed("nope\n");
  EXPECT_EQ(many.problems().size(), TrialLogReader::kMaxProblems);
  EXPECT_EQ(many.lines(), 52);
  many.feed("an over-long line without its end");
  many.drop_partial_line("dropped");
  EXPECT_EQ(many.partial_bytes(), 0u);
}

TEST(TrialLogReader, AFileWithoutAHeaderIsNoLog) {
  EXPECT_NE(strict_error("").find("log.jsonl: not a trial log: it has no complete header line"),
            std::string::npos);
  EXPECT_NE(strict_error("{\"type\": \"hea").find("no complete header line"), std::string::npos);
  TrialLogReader tolerant("log.jsonl", Mode::kSkip);
  tolerant.feed("");
  EXPECT_NO_THROW(tolerant.finish()) << "a follower waits for the header";
  EXPECT_FALSE(tolerant.has_header());
  EXPECT_TRUE(tolerant.header_line().is_null());
}

}  // namespace
