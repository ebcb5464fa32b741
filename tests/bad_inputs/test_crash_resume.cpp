// Crash tests (issue 7): kill -9 a running `safe-ite map build` and a running `safe-ite adapt` at
// random moments, several times, resume each time, and check that
//   - the files on disk are never corrupt (the map loads and `map show` works; the log reads),
//   - nothing accepted before the last checkpoint / logged trial is lost (the map's evaluation count
//     never goes down; the logged trials are always a prefix of an uninterrupted run's),
//   - the final result equals the uninterrupted run with the same seed (map: identical CSV export;
//     adaptation: identical trials).
// Labelled slow: about a minute on 2 busy cores.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "fixture.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/qd/archive_file.hpp"

namespace fs = std::filesystem;
using namespace safeite::testing;

namespace {

constexpr int kKills = 4;

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// Starts a command, kills it with SIGKILL after `delay_s` (if it is still running); true if killed.
bool run_and_kill(const fs::path& dir, const std::vector<std::string>& args, double delay_s) {
  const pid_t pid = spawn_safeite(dir, args, dir / "stdout.txt", dir / "stderr.txt");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(delay_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir / "stderr.txt");
      return false;
    }
    sleep_s(0.005);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return true;
}

std::vector<std::string> build_args(const std::string& out, bool resume) {
  std::vector<std::string> a = {"map", "build",   "--config",  "c.yaml", "--out",
                                out,   "--quiet", "--threads", "1"};
  if (resume) a.push_back("--resume");
  return a;
}

TEST(CrashResume, KilledMapBuildResumesToTheUninterruptedMap) {
  const fs::path dir = fresh_dir("crash_map");
  spit(dir / "c.yaml", tiny_map_config(11, 600));
  // The uninterrupted run.
  const auto start = std::chrono::steady_clock::now();
  auto r = run_safeite(dir, build_args("ref.h5", false), dir, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Kill times are fractions of the uninterrupted run's wall time, so that the test kills
  // mid-run on fast and slow machines alike.
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r = run_safeite(dir, {"map", "export", "ref.h5", "--csv", "ref.csv"}, dir, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  safeite::Rng rng(20261213);
  std::uint64_t last_evaluations = 0;
  int kills = 0;
  bool finished = false;
  for (int attempt = 0; attempt < 3 * kKills && kills < kKills; ++attempt) {
    const bool resume = fs::exists(dir / "map.h5");
    const double delay = wall * (0.15 + 0.45 * rng.uniform());
    if (!run_and_kill(dir, build_args("map.h5", resume), delay)) {  // finished before the kill
      finished = true;
      break;
    }
    ++kills;
    if (!fs::exists(dir / "map.h5")) continue;  // killed before the first checkpoint
    // The checkpoint on disk is complete: it loads, `map show` reads it, and it never goes back.
    std::optional<safeite::qd::ArchiveFile> loaded;
    ASSERT_NO_THROW(loaded.emplace(safeite::qd::load_archive((dir / "map.h5").string())))
        << "after kill " << kills;
    const auto& file = *loaded;
    EXPECT_TRUE(file.is_checkpoint());
    EXPECT_GE(file.metadata.evaluations, last_evaluations) << "evaluations went down after kill " << kills;
    last_evaluations = file.metadata.evaluations;
    std::cout << "map build killed after " << delay << " s: checkpoint at " << last_evaluations
              << " evaluations\n";
    const auto show = run_safeite(dir, {"map", "show", "map.h5", "--json"}, dir, 60);
    EXPECT_EQ(show.exit_code, 0) << show.err;
    const auto j = nlohmann::json::parse(show.out);
    EXPECT_EQ(j["evaluations"].get<std::uint64_t>(), file.metadata.evaluations);
    if (file.metadata.evaluations >= 600) {  // killed after its final checkpoint: the build is done
      finished = true;
      break;
    }
  }
  EXPECT_GE(kills, 2) << "the build finished too fast to be killed; raise the budget";
  // A kill during a checkpoint write may leave its temp file (never read, safe to delete).
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) {
      std::cout << "left by a kill: " << e.path().filename() << "\n";
    }
  }
  // Finish, then compare with the uninterrupted map.
  if (!finished) {
    r = run_safeite(dir, build_args("map.h5", fs::exists(dir / "map.h5")), dir, 300);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = run_safeite(dir, {"map", "export", "map.h5", "--csv", "map.csv"}, dir, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto resumed = safeite::qd::load_archive((dir / "map.h5").string());
  EXPECT_EQ(resumed.metadata.evaluations, 600u);
  EXPECT_FALSE(slurp(dir / "ref.csv").empty());
  EXPECT_TRUE(slurp(dir / "map.csv") == slurp(dir / "ref.csv"))
      << "the resumed map differs from the uninterrupted one";
  if (!HasFailure()) fs::remove_all(dir);
}

std::vector<std::string> adapt_args(const std::string& log, bool resume) {
  std::vector<std::string> a = {"adapt",    "--map", "map.h5", "--algo", "site",  "--damage", "locked_hip",
                                "--trials", "15",    "--seed", "5",      "--log", log,        "--quiet"};
  if (resume) a.push_back("--resume");
  return a;
}

void expect_same_trial(const safeite::ite::TrialRecord& a, const safeite::ite::TrialRecord& b) {
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.cell, b.cell) << "trial " << a.trial;
  EXPECT_EQ(a.params, b.params) << "trial " << a.trial;
  EXPECT_EQ(a.ok, b.ok) << "trial " << a.trial;
  EXPECT_EQ(a.speed, b.speed) << "trial " << a.trial;
  EXPECT_EQ(a.safety, b.safety) << "trial " << a.trial;
  EXPECT_EQ(a.safe, b.safe) << "trial " << a.trial;
  EXPECT_NEAR(a.acquisition, b.acquisition, 1e-9 * (1.0 + std::abs(b.acquisition))) << "trial " << a.trial;
  for (const auto& [model, p] : b.predictions) {
    ASSERT_TRUE(a.predictions.count(model)) << model;
    EXPECT_NEAR(a.predictions.at(model).mean, p.mean, 1e-9) << "trial " << a.trial << " " << model;
    EXPECT_NEAR(a.predictions.at(model).sigma, p.sigma, 1e-9) << "trial " << a.trial << " " << model;
  }
}

TEST(CrashResume, KilledAdaptationResumesToTheUninterruptedTrials) {
  const fs::path fixture = fixture_dir();
  const fs::path dir = fresh_dir("crash_adapt");
  fs::copy_file(fixture / "map.h5", dir / "map.h5");
  const auto start = std::chrono::steady_clock::now();
  auto r = run_safeite(dir, adapt_args("ref.jsonl", false), dir, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto ref = safeite::ite::read_trial_log((dir / "ref.jsonl").string());
  ASSERT_EQ(ref.trials.size(), 15u);
  ASSERT_TRUE(ref.summary.has_value());

  safeite::Rng rng(5);
  std::size_t last_trials = 0;
  int kills = 0;
  bool finished = false;
  for (int attempt = 0; attempt < 3 * kKills && kills < kKills; ++attempt) {
    const bool resume = fs::exists(dir / "log.jsonl");
    const double delay = wall * (0.1 + 0.45 * rng.uniform());
    if (!run_and_kill(dir, adapt_args("log.jsonl", resume), delay)) {
      finished = true;
      break;
    }
    ++kills;
    if (!fs::exists(dir / "log.jsonl")) continue;
    if (safeite::io::read_file((dir / "log.jsonl").string()).find('\n') == std::string::npos) {
      // Killed between creating the log and writing its header line (on a loaded machine the
      // creation's fsync can take a while): the run had not started; start it again.
      fs::remove(dir / "log.jsonl");
      continue;
    }
    safeite::ite::TrialLogContents log;
    ASSERT_NO_THROW(log = safeite::ite::read_trial_log((dir / "log.jsonl").string()))
        << "after kill " << kills;
    EXPECT_GE(log.trials.size(), last_trials) << "logged trials were lost after kill " << kills;
    ASSERT_LE(log.trials.size(), ref.trials.size());
    for (std::size_t i = 0; i < log.trials.size(); ++i) expect_same_trial(log.trials[i], ref.trials[i]);
    last_trials = log.trials.size();
    std::cout << "adapt killed after " << delay << " s: " << last_trials << " trials logged"
              << (log.truncated_last_line ? " (+ a torn last line)" : "") << "\n";
    // Killed after the summary line and every re-run of the recommended gait: the run is done.
    // Killed between them (during the re-validation), --resume runs the missing re-runs.
    if (safeite::ite::log_is_finished(log, safeite::ite::RevalidationPlan::off())) {
      finished = true;
      break;
    }
  }
  EXPECT_GE(kills, 2) << "the adaptation finished too fast to be killed; raise the budget";
  if (!finished) {
    r = run_safeite(dir, adapt_args("log.jsonl", fs::exists(dir / "log.jsonl")), dir, 300);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto done = safeite::ite::read_trial_log((dir / "log.jsonl").string());
  ASSERT_EQ(done.trials.size(), ref.trials.size());
  for (std::size_t i = 0; i < done.trials.size(); ++i) expect_same_trial(done.trials[i], ref.trials[i]);
  ASSERT_TRUE(done.summary.has_value());
  EXPECT_EQ(done.summary->value("best_cell", -1), ref.summary->value("best_cell", -1));
  // The re-runs of the recommended gait (sim mode's 5 noisy and 1 noise-free) as the uninterrupted run's.
  ASSERT_EQ(done.reruns.size(), ref.reruns.size());
  for (std::size_t i = 0; i < done.reruns.size(); ++i) {
    EXPECT_EQ(done.reruns[i].trial, ref.reruns[i].trial) << "re-run " << i + 1;
    EXPECT_EQ(done.reruns[i].noise, ref.reruns[i].noise) << "re-run " << i + 1;
    EXPECT_EQ(done.reruns[i].speed, ref.reruns[i].speed) << "re-run " << i + 1;
    EXPECT_EQ(done.reruns[i].safety, ref.reruns[i].safety) << "re-run " << i + 1;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
