#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::ite;
using nlohmann::json;

namespace {

class TrialLog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("safeite_log_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "trials.jsonl").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static LogHeader header() {
    LogHeader h =
        make_header("0123456789abcdef", "site", json{{"trials", 30}, {"gp", {{"length_scale", 0.1}}}}, 7);
    h.robot = "bridge 'python3 scripts/example_bridge.py'";
    return h;
  }

  static TrialRecord record(int trial, bool safe = true) {
    TrialRecord r;
    r.trial = trial;
    r.cell = 100 + trial;
    r.params = {0.1 * trial, 0.5};
    r.descriptor = {0.25, 0.5, 0.75, 1.0, 0.3};
    r.predictions["speed"] = {0.2 + 0.01 * trial, 0.05};
    r.predictions["safety"] = {1.1, 0.2};
    r.acquisition = 0.03 * trial;
    r.ok = true;
    r.speed = 0.15 + 0.01 * trial;
    r.safety = {safe ? 1.2 : 2.4};
    r.safe = safe;
    r.wall_time = 5.5;
    r.extra = {{"p_feasible", 0.8}};
    return r;
  }

  void write_log(int trials) { write_log(trials, path_); }
  void write_log(int trials, const std::string& path) {
    auto log = TrialLogWriter::create(path, header());
    for (int t = 1; t <= trials; ++t) log.append_trial(record(t));
  }

  void append_raw(const std::string& text) {
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    out << text;
  }

  std::vector<std::string> lines() {
    std::vector<std::string> out;
    std::ifstream in(path_);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }

  void write_lines(const std::vector<std::string>& ls) {
    std::ofstream out(path_, std::ios::trunc | std::ios::binary);
    for (const auto& l : ls) out << l << '\n';
  }

  std::string read_error() {
    try {
      read_trial_log(path_);
    } catch (const IoError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_;
  std::string path_;
};

}  // namespace

TEST_F(TrialLog, WritesAndReadsBack) {
  {
    auto log = TrialLogWriter::create(path_, header());
    log.append_trial(record(1, false));
    TrialRecord aborted;
    aborted.trial = 2;
    aborted.cell = 5;
    aborted.params = {0.5};
    aborted.ok = false;
    aborted.message = "operator abort";
    log.append_trial(aborted);
    log.append_trial(record(3));
    EXPECT_EQ(log.next_trial(), 4);
    std::vector<TrialRecord> recorded = {record(1, false), aborted, record(3)};
    log.append_summary(to_json(summarize(recorded, "budget: 3 of 3 trials done")));
    EXPECT_THROW(log.append_trial(record(4)), StateError);
  }
  const TrialLogContents c = read_trial_log(path_);
  EXPECT_FALSE(c.truncated_last_line);
  EXPECT_EQ(c.header.algorithm, "site");
  EXPECT_EQ(c.header.map_hash, "0123456789abcdef");
  EXPECT_EQ(c.header.seed, 7u);
  EXPECT_EQ(c.header.config["gp"]["length_scale"], 0.1);
  EXPECT_FALSE(c.header.start_time.empty());
  EXPECT_FALSE(c.header.software_version.empty());
  ASSERT_EQ(c.trials.size(), 3u);
  const TrialRecord& r = c.trials[0];
  const TrialRecord e = record(1, false);
  EXPECT_EQ(r.trial, 1);
  EXPECT_EQ(r.cell, e.cell);
  EXPECT_EQ(r.params, e.params);  // doubles round-trip exactly
  EXPECT_EQ(r.descriptor, e.descriptor);
  EXPECT_DOUBLE_EQ(r.predictions.at("speed").mean, e.predictions.at("speed").mean);
  EXPECT_DOUBLE_EQ(r.predictions.at("safety").sigma, 0.2);
  EXPECT_DOUBLE_EQ(r.acquisition, e.acquisition);
  EXPECT_EQ(r.speed, e.speed);
  EXPECT_EQ(r.safety, e.safety);
  EXPECT_FALSE(r.safe);
  EXPECT_TRUE(r.ok);
  EXPECT_DOUBLE_EQ(r.wall_time, 5.5);
  EXPECT_EQ(r.extra["p_feasible"], 0.8);
  EXPECT_FALSE(c.trials[1].ok);
  EXPECT_EQ(c.trials[1].message, "operator abort");
  ASSERT_TRUE(c.summary.has_value());
  EXPECT_EQ((*c.summary)["unsafe_trials"], 1);
  EXPECT_EQ((*c.summary)["best_safe"]["trial"], 3);
  // One JSON object per line, each ending in a newline.
  for (const auto& l : lines()) EXPECT_TRUE(json::parse(l).is_object());
}

TEST_F(TrialLog, RefusesToClobberAnExistingLog) {
  write_log(1);
  EXPECT_THROW(TrialLogWriter::create(path_, header()), IoError);
  auto log = TrialLogWriter::create(path_, header(), /*overwrite=*/true);
  log.close();
  EXPECT_TRUE(read_trial_log(path_).trials.empty());
}

TEST_F(TrialLog, RejectsBadRecordsWhenWriting) {
  auto log = TrialLogWriter::create(path_, header());
  EXPECT_THROW(log.append_trial(record(2)), InvalidArgument);  // trial 1 is next
  TrialRecord r = record(1);
  r.speed = std::nan("");
  EXPECT_THROW(log.append_trial(r), InvalidArgument);
  r = record(1);
  r.predictions["speed"].sigma = -1.0;
  EXPECT_THROW(log.append_trial(r), InvalidArgument);
  r = record(1);
  r.ok = false;  // did not run, so it cannot be safe
  EXPECT_THROW(log.append_trial(r), InvalidArgument);
  log.append_trial(record(1));
  EXPECT_EQ(read_trial_log(path_).trials.size(), 1u);
  LogHeader bad = header();
  bad.config = json::array();
  EXPECT_THROW(TrialLogWriter::create((dir_ / "other.jsonl").string(), bad), InvalidArgument);
}

TEST_F(TrialLog, TruncatedLastLineIsIgnoredWithAWarning) {
  write_log(2);
  append_raw(R"({"type":"trial","trial":3,"cell":1)");
  const TrialLogContents c = read_trial_log(path_);
  EXPECT_EQ(c.trials.size(), 2u);
  EXPECT_TRUE(c.truncated_last_line);
  EXPECT_NE(c.warning.find("line 4 is incomplete"), std::string::npos) << c.warning;
  EXPECT_LT(c.valid_bytes, fs::file_size(path_));
}

TEST_F(TrialLog, CorruptMiddleLineIsAnIoErrorNamingTheLine) {
  write_log(3);
  auto ls = lines();
  ls[2] = ls[2].substr(0, ls[2].size() / 2);  // cut trial 2 in the middle, newline kept
  write_lines(ls);
  const std::string what = read_error();
  EXPECT_NE(what.find("line 3: corrupt line (not JSON)"), std::string::npos) << what;
}

TEST_F(TrialLog, ValidationNamesTheLineAndTheProblem) {
  write_log(3);
  const auto good = lines();
  auto ls = good;
  std::swap(ls[2], ls[3]);
  write_lines(ls);
  EXPECT_NE(read_error().find("line 3: trial 3 where trial 2 was expected"), std::string::npos)
      << read_error();

  ls = good;
  ls.erase(ls.begin());
  write_lines(ls);
  EXPECT_NE(read_error().find("line 1: the first line must be the header"), std::string::npos)
      << read_error();

  ls = good;
  auto j = json::parse(ls[1]);
  j["speed"] = "fast";
  ls[1] = j.dump();
  write_lines(ls);
  EXPECT_NE(read_error().find("line 2: \"speed\" must be a number"), std::string::npos) << read_error();

  ls = good;
  j = json::parse(ls[1]);
  j.erase("safety");
  ls[1] = j.dump();
  write_lines(ls);
  EXPECT_NE(read_error().find("line 2: missing key \"safety\""), std::string::npos) << read_error();

  ls = good;
  ls.insert(ls.begin() + 2, "");
  write_lines(ls);
  EXPECT_NE(read_error().find("line 3: corrupt line"), std::string::npos) << read_error();

  ls = good;
  ls.insert(ls.begin() + 2, R"({"type":"summary","trials":1})");
  write_lines(ls);
  EXPECT_NE(read_error().find("line 4: a \"trial\" line after the summary"), std::string::npos)
      << read_error();

  ls = good;
  j = json::parse(ls[0]);
  j["format"] = "something-else";
  ls[0] = j.dump();
  write_lines(ls);
  EXPECT_NE(read_error().find("not a trial log"), std::string::npos) << read_error();

  write_lines({});
  EXPECT_NE(read_error().find("no complete header"), std::string::npos) << read_error();
}

TEST_F(TrialLog, ResumeRejectsAnotherRun) {
  write_log(2);
  auto expect_mismatch = [&](const LogHeader& other, const std::string& expected) {
    try {
      TrialLogWriter::resume(path_, other);
      FAIL() << "expected a header mismatch";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot resume"), std::string::npos) << e.what();
    }
  };
  LogHeader other = header();
  other.map_hash = "ffffffffffffffff";
  expect_mismatch(other, "map hash 0123456789abcdef in the log, ffffffffffffffff for this run");
  other = header();
  other.algorithm = "ite";
  expect_mismatch(other, "algorithm 'site' in the log, 'ite' for this run");
  other = header();
  other.seed = 8;
  expect_mismatch(other, "seed 7 in the log, 8 for this run");
  other = header();
  other.config["gp"]["length_scale"] = 0.2;
  expect_mismatch(other, "config differs (gp.length_scale)");
  other = header();
  other.config = "trials: 30\n";
  expect_mismatch(other, "config differs");
  // Start time, robot name and extra are informative: they may differ.
  other = header();
  other.start_time = "2030-01-01T00:00:00Z";
  other.robot = "manual";
  EXPECT_NO_THROW(TrialLogWriter::resume(path_, other));
  EXPECT_THROW(TrialLogWriter::resume((dir_ / "missing.jsonl").string(), header()), IoError);
}

TEST_F(TrialLog, YamlConfigMismatchNamesTheLine) {
  LogHeader h = header();
  h.config = "gp:\n  length_scale: 0.1\ntrials: 30\n";
  TrialLogWriter::create(path_, h).close();
  h.config = "gp:\n  length_scale: 0.1\ntrials: 20\n";
  try {
    TrialLogWriter::resume(path_, h);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: log has 'trials: 30', this run has 'trials: 20'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TrialLog, ResumeCutsThePartialLineAndAppends) {
  write_log(2);
  append_raw(R"({"type":"trial","tri)");
  {
    auto resumed = TrialLogWriter::resume(path_, header());
    EXPECT_EQ(resumed.contents.trials.size(), 2u);
    EXPECT_TRUE(resumed.contents.truncated_last_line);
    EXPECT_EQ(resumed.writer.next_trial(), 3);
    EXPECT_THROW(resumed.writer.append_trial(record(2)), InvalidArgument);
    resumed.writer.append_trial(record(3));
    resumed.writer.append_trial(record(4));
  }
  const TrialLogContents c = read_trial_log(path_);
  EXPECT_FALSE(c.truncated_last_line);
  ASSERT_EQ(c.trials.size(), 4u);
  EXPECT_EQ(c.trials[2].cell, record(3).cell);
  EXPECT_EQ(c.valid_bytes, fs::file_size(path_));
  EXPECT_EQ(lines().size(), 5u);
  // The same file as an uninterrupted run (but for the header's start time).
  const std::string resumed = io::read_file(path_);
  const std::string other = (dir_ / "uninterrupted.jsonl").string();
  write_log(4, other);
  const std::string uninterrupted = io::read_file(other);
  EXPECT_EQ(uninterrupted.substr(uninterrupted.find('\n')), resumed.substr(resumed.find('\n')));
}

TEST_F(TrialLog, ResumeOfAFinishedRunIsAStateError) {
  {
    auto log = TrialLogWriter::create(path_, header());
    log.append_trial(record(1));
    log.append_summary(json{{"trials", 1}});
  }
  EXPECT_THROW(TrialLogWriter::resume(path_, header()), StateError);
}

TEST_F(TrialLog, OneWriterAtATime) {
  auto log = TrialLogWriter::create(path_, header());
  try {
    TrialLogWriter::resume(path_, header());
    FAIL() << "expected the log to be locked";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another process"), std::string::npos) << e.what();
  }
  log.close();
  EXPECT_NO_THROW(TrialLogWriter::resume(path_, header()));
}

TEST(TrialLogFormat, ReadsTheVersion1Example) {
  const TrialLogContents c = read_trial_log(std::string(SAFEITE_ITE_DATA_DIR) + "/trial_log_v1.jsonl");
  EXPECT_EQ(c.header.algorithm, "site");
  EXPECT_EQ(c.header.seed, 42u);
  ASSERT_EQ(c.trials.size(), 3u);
  EXPECT_FALSE(c.trials[0].safe);
  EXPECT_TRUE(c.trials[1].safe);
  EXPECT_FALSE(c.trials[2].ok);
  EXPECT_TRUE(c.summary.has_value());
  const Summary s = summarize(c.trials, "");
  ASSERT_TRUE(s.best_safe.has_value());
  EXPECT_EQ(s.best_safe->cell, 88);
}

namespace {

LogHeader planned(int noisy, int noise_free) {
  LogHeader h = make_header("0123456789abcdef", "site", json{{"trials", 30}}, 7);
  h.revalidation = RevalidationPlan{noisy, noise_free};
  return h;
}

RerunRecord rerun_of(int k, int trial, bool noise = true, bool safe = true) {
  RerunRecord r;
  r.rerun = k;
  r.noise = noise;
  r.trial = trial;
  r.cell = 100 + trial;
  r.speed = 0.2 + 0.001 * k;
  r.safety = {safe ? 1.1 : 2.5};
  r.safe = safe;
  r.wall_time = 1.5;
  return r;
}

}  // namespace

TEST_F(TrialLog, ReRunsFollowTheSummaryAndReadBack) {
  {
    auto log = TrialLogWriter::create(path_, planned(2, 1));
    log.append_trial(record(1, false));
    log.append_trial(record(2));
    EXPECT_THROW(log.append_rerun(rerun_of(1, 2)), StateError) << "re-runs come after the trials' summary";
    log.append_summary(json{{"trials", 2}});
    EXPECT_THROW(log.append_rerun(rerun_of(2, 2)), InvalidArgument) << "re-run 1 is next";
    log.append_rerun(rerun_of(1, 2));
    log.append_rerun(rerun_of(2, 2, true, false));
    EXPECT_EQ(log.next_rerun(), 3);
    log.append_rerun(rerun_of(3, 2, false));
    EXPECT_THROW(log.append_trial(record(3)), StateError);
  }
  const TrialLogContents c = read_trial_log(path_);
  ASSERT_TRUE(c.header.revalidation.has_value());
  EXPECT_EQ(*c.header.revalidation, (RevalidationPlan{2, 1}));
  ASSERT_EQ(c.reruns.size(), 3u);
  EXPECT_EQ(c.reruns[1].rerun, 2);
  EXPECT_FALSE(c.reruns[1].safe);
  EXPECT_FALSE(c.reruns[2].noise);
  EXPECT_EQ(c.reruns[2].cell, 102);
  EXPECT_EQ(c.reruns[0].speed, rerun_of(1, 2).speed);
  EXPECT_EQ(json::parse(lines()[4])["type"], "revalidation");
  EXPECT_TRUE(log_is_finished(c, RevalidationPlan::off()));
}

TEST_F(TrialLog, ReRunLinesAreCheckedLikeTrials) {
  {
    auto log = TrialLogWriter::create(path_, planned(2, 1));
    log.append_trial(record(1, false));
    log.append_trial(record(2));
    log.append_summary(json{{"trials", 2}});
    log.append_rerun(rerun_of(1, 2));
  }
  const auto good = lines();
  auto with = [&](std::vector<std::string> ls, const std::string& line, std::size_t at) {
    ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(at), line);
    write_lines(ls);
    return read_error();
  };
  const std::string again = to_json(rerun_of(1, 2)).dump();
  EXPECT_NE(
      with(good, to_json(rerun_of(3, 2)).dump(), 5).find("line 6: re-run 3 where re-run 2 was expected"),
      std::string::npos)
      << read_error();
  EXPECT_NE(with(good, again, 3).find("line 4: a \"revalidation\" line before the summary"),
            std::string::npos)
      << read_error();
  EXPECT_NE(with(good, to_json(rerun_of(2, 1)).dump(), 5).find("not a safe trial of this log"),
            std::string::npos)
      << read_error();
  EXPECT_NE(with(good, to_json(rerun_of(2, 2, false)).dump(), 5).find("the header's plan"), std::string::npos)
      << read_error();
  std::vector<std::string> three = good;
  three.push_back(to_json(rerun_of(2, 2)).dump());
  three.push_back(to_json(rerun_of(3, 2, false)).dump());
  EXPECT_NE(with(three, to_json(rerun_of(4, 2, false)).dump(), 7).find("beyond the header's plan"),
            std::string::npos)
      << read_error();
  EXPECT_NE(with(good, R"({"type":"trial","trial":3})", 5).find("line 6: a \"trial\" line after the summary"),
            std::string::npos)
      << read_error();
  // The tolerant reader (the dashboard's) skips such a line and keeps the rest.
  TrialLogReader tolerant(path_, TrialLogReader::OnBadLine::kSkip);
  write_lines(good);
  tolerant.feed(io::read_file(path_) + to_json(rerun_of(3, 2)).dump() + "\n" +
                to_json(rerun_of(2, 2)).dump() + "\n");
  tolerant.finish();
  EXPECT_EQ(tolerant.contents().reruns.size(), 2u);
  EXPECT_EQ(tolerant.rerun_lines().size(), 2u);
  ASSERT_EQ(tolerant.problems().size(), 1u);
  EXPECT_NE(tolerant.problems()[0].find("line 6: re-run 3"), std::string::npos) << tolerant.problems()[0];
}

TEST_F(TrialLog, AResumeContinuesTheReRunsOfALogWhoseTrialsAreOver) {
  {
    auto log = TrialLogWriter::create(path_, planned(2, 1));
    log.append_trial(record(1));
    log.append_summary(json{{"trials", 1}});
    log.append_rerun(rerun_of(1, 1));
  }
  append_raw(R"({"type":"revalidation","rerun":2,"no)");  // killed while writing re-run 2
  {
    auto resumed = TrialLogWriter::resume(path_, planned(2, 1));
    EXPECT_TRUE(resumed.writer.has_summary());
    EXPECT_EQ(resumed.writer.next_rerun(), 2);
    EXPECT_EQ(resumed.contents.reruns.size(), 1u);
    EXPECT_THROW(resumed.writer.append_trial(record(2)), StateError);
    resumed.writer.append_rerun(rerun_of(2, 1));
    resumed.writer.append_rerun(rerun_of(3, 1, false));
  }
  EXPECT_EQ(read_trial_log(path_).reruns.size(), 3u);
  try {
    TrialLogWriter::resume(path_, planned(2, 1));
    FAIL() << "the log is finished";
  } catch (const StateError& e) {
    EXPECT_NE(
        std::string(e.what()).find("the run is finished (the log ends with its summary and its 3 re-runs)"),
        std::string::npos)
        << e.what();
  }
  try {
    TrialLogWriter::resume(path_, planned(5, 1));
    FAIL() << "another plan";
  } catch (const IoError& e) {
    EXPECT_NE(
        std::string(e.what()).find("re-validation 2 noisy and 1 noise-free re-runs in the log, 5 noisy and "
                                   "1 noise-free re-runs for this run"),
        std::string::npos)
        << e.what();
  }
}

TEST_F(TrialLog, ALogFromBeforeReValidationTakesThePlanOfTheRunThatResumesIt) {
  {
    auto log = TrialLogWriter::create(path_, header());  // no plan: as written before re-validation
    log.append_trial(record(1));
    log.append_summary(json{{"trials", 1}});
  }
  EXPECT_FALSE(read_trial_log(path_).header.revalidation.has_value());
  EXPECT_THROW(TrialLogWriter::resume(path_, header()), StateError) << "no plan, nothing missing";
  LogHeader with_plan = header();
  with_plan.revalidation = RevalidationPlan{1, 1};
  {
    auto resumed = TrialLogWriter::resume(path_, with_plan);
    resumed.writer.append_rerun(rerun_of(1, 1));
  }
  with_plan.revalidation = RevalidationPlan{0, 2};
  EXPECT_THROW(TrialLogWriter::resume(path_, with_plan), IoError) << "re-run 1 was noisy, this plan's is not";
  // No safe trial: nothing to re-run, the log is finished whatever the plan.
  const std::string unsafe = (dir_ / "unsafe.jsonl").string();
  {
    auto log = TrialLogWriter::create(unsafe, planned(5, 1));
    log.append_trial(record(1, false));
    log.append_summary(json{{"trials", 1}});
  }
  EXPECT_TRUE(log_is_finished(read_trial_log(unsafe), RevalidationPlan::off()));
  EXPECT_THROW(TrialLogWriter::resume(unsafe, planned(5, 1)), StateError);
}

TEST(TrialLogFormat, ReadsTheRevalidationExample) {
  const TrialLogContents c =
      read_trial_log(std::string(SAFEITE_ITE_DATA_DIR) + "/trial_log_v1_revalidation.jsonl");
  EXPECT_EQ(c.trials.size(), 3u);
  ASSERT_EQ(c.reruns.size(), 3u);
  EXPECT_EQ(c.header.revalidation, (RevalidationPlan{2, 1}));
  EXPECT_EQ(c.reruns[0].trial, 2);
  EXPECT_TRUE(log_is_finished(c, RevalidationPlan::off()));
  // The example without its re-runs and the header's plan is a log of before, which reads as before.
  const TrialLogContents old = read_trial_log(std::string(SAFEITE_ITE_DATA_DIR) + "/trial_log_v1.jsonl");
  EXPECT_FALSE(old.header.revalidation.has_value());
  EXPECT_TRUE(old.reruns.empty());
  EXPECT_FALSE(log_is_finished(old, RevalidationPlan::sim_default())) << "it gets its re-runs on resume";
}
