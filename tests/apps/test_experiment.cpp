// `safe-ite experiment` end to end on a tiny preset: the CSV, figures and table exist and agree;
// --resume does not redo finished runs and completes cut ones with the same outcome; the outcome
// does not depend on the thread count; shards merge to the one-process run.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "experiment_test_util.hpp"
#include "safeite/core/stats.hpp"

namespace safeite::test {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kRuns = 2 * 4 * 1 * 2;  // damages x algorithms x maps x replicates
constexpr int kTrials = 5;

CommandResult experiment(const std::string& preset, const std::string& out, const std::string& extra) {
  return run_safe_ite("experiment --config " + preset + " --out " + out + " --quiet " + extra);
}

// runs.csv without the wall time (the only column allowed to differ between equal runs).
std::vector<CsvRow> outcomes(const std::string& dir) {
  auto rows = read_csv(dir + "/runs.csv");
  for (auto& r : rows) r.erase("wall_time_s");
  return rows;
}

std::vector<std::string> log_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/logs")) {
    if (e.is_regular_file() && e.path().extension() == ".jsonl") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Experiment, EndToEndCsvFigureAndTableAgree) {
  const std::string dir = scratch_dir("end_to_end");
  write_text(dir + "/preset.yaml", tiny_preset());
  const CommandResult r =
      run_safe_ite("experiment --config " + dir + "/preset.yaml --out " + dir + "/out --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = dir + "/out";
  for (const char* f : {"experiment.yaml", "runs.csv", "curves.csv", "fig_comparison.png", "fig_curves.png",
                        "summary.md", "summary.json", "maps/map1.h5"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  EXPECT_NE(r.out.find("figure: " + out + "/fig_comparison.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Mann-Whitney"), std::string::npos) << "the table is printed";

  const auto rows = read_csv(out + "/runs.csv");
  ASSERT_EQ(rows.size(), kRuns);
  EXPECT_EQ(read_csv(out + "/curves.csv").size(), kRuns * kTrials);
  EXPECT_EQ(log_files(out).size(), kRuns);
  EXPECT_TRUE(fs::exists(out + "/logs/combined/site-delta/map1_rep2.jsonl"));
  std::map<std::pair<std::string, std::string>, std::vector<const CsvRow*>> groups;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("trials"), std::to_string(kTrials));
    const int unsafe = std::stoi(row.at("unsafe_trials"));
    EXPECT_GE(unsafe, 0);
    EXPECT_LE(unsafe, kTrials);
    // a run has a best safe speed exactly when it had a safe trial
    EXPECT_EQ(row.at("best_safe_speed").empty(), row.at("first_safe_trial").empty());
    groups[{row.at("damage"), row.at("algorithm")}].push_back(&row);
  }
  EXPECT_EQ(groups.size(), 8u);

  // summary.json's medians are the CSV's.
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  ASSERT_EQ(summary["cells"].size(), groups.size());
  for (const auto& cell : summary["cells"]) {
    const auto& g = groups.at({cell["damage"].get<std::string>(), cell["algorithm"].get<std::string>()});
    EXPECT_EQ(cell["runs"].get<std::size_t>(), g.size());
    std::vector<double> unsafe, speed;
    for (const auto* row : g) {
      unsafe.push_back(std::stod(row->at("unsafe_trials")));
      if (!row->at("best_safe_speed").empty()) speed.push_back(std::stod(row->at("best_safe_speed")));
    }
    EXPECT_DOUBLE_EQ(cell["unsafe_trials"][1].get<double>(), stats::median(unsafe));
    if (!speed.empty()) {
      EXPECT_NEAR(cell["best_safe_speed"][1].get<double>(), stats::median(speed), 1e-12);
    }
    EXPECT_EQ(cell["runs_without_safe_trial"].get<std::size_t>(), g.size() - speed.size());
  }
  // 2 damages x 6 pairs of algorithms
  EXPECT_EQ(summary["tests"].size(), 12u);
  const std::string table = read_text(out + "/summary.md");
  EXPECT_NE(table.find("| locked_shoulder | sIT&E | 2 |"), std::string::npos) << table;

  // `safe-ite report` on the folder again gives the same table.
  const CommandResult rep = run_safe_ite("report " + out + " --quiet");
  EXPECT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_EQ(read_text(out + "/summary.md"), table);

  // The "why" section: map transfer ground truth + scripts/prior_diagnostics.py through results_md.py.
  fs::create_directories(dir + "/transfer");
  const CommandResult tr = run_safe_ite("map transfer " + out + "/maps/map1.h5 --damage all --quiet --csv " +
                                        dir + "/transfer/map1.csv");
  ASSERT_EQ(tr.exit_code, 0) << tr.err;
  const std::string page = dir + "/results.md";
  const std::string cmd = std::string(SAFEITE_PYTHON) + " " + SAFEITE_SOURCE_DIR + "/scripts/results_md.py " +
                          out + " --out " + page + " --transfer " + dir +
                          "/transfer --commit test > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string md = read_text(page);
  EXPECT_NE(md.find("## Why: what the maps predicted"), std::string::npos);
  for (const char* row : {"| locked_shoulder | IT&E |", "| combined | sIT&E (P(safe) >= 1 - delta) |"}) {
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  }
}

TEST(Experiment, ResumeSkipsFinishedRunsAndCompletesCutOnes) {
  const std::string dir = scratch_dir("resume");
  write_text(dir + "/preset.yaml", tiny_preset());
  const std::string out = dir + "/out";
  const CommandResult first = experiment(dir + "/preset.yaml", out, "--threads 2 --no-report");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto before = outcomes(out);
  const auto files = log_files(out);
  ASSERT_EQ(files.size(), kRuns);
  std::map<std::string, std::pair<std::string, fs::file_time_type>> snapshot;
  for (const auto& f : files) snapshot[f] = {read_text(f), fs::last_write_time(f)};

  // Interrupt two runs: one cut after its header and two trials, one log gone entirely.
  const std::string cut = out + "/logs/locked_shoulder/site/map1_rep1.jsonl";
  const std::string gone = out + "/logs/combined/ite/map1_rep2.jsonl";
  {
    std::istringstream in(snapshot.at(cut).first);
    std::string line, kept;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) kept += line + "\n";
    write_text(cut, kept + "{\"type\": \"trial\", \"tri");  // and a partial line, as a crash leaves it
  }
  fs::remove(gone);
  fs::remove(out + "/runs.csv");

  // Without --resume the folder is refused.
  EXPECT_EQ(experiment(dir + "/preset.yaml", out, "--threads 2 --no-report").exit_code, 1);

  const CommandResult second =
      experiment(dir + "/preset.yaml", out, "--resume --threads 2 --no-report --json");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto result = nlohmann::json::parse(second.out);
  EXPECT_EQ(result["runs_skipped"].get<std::size_t>(), kRuns - 2);
  EXPECT_EQ(result["runs_resumed"].get<std::size_t>(), 1u);
  EXPECT_EQ(result["maps"][0]["action"], "reused");
  for (const auto& f : files) {
    if (f == cut || f == gone) continue;
    EXPECT_EQ(read_text(f), snapshot.at(f).first) << f << " was rewritten";
    EXPECT_EQ(fs::last_write_time(f), snapshot.at(f).second) << f << " was touched";
  }
  EXPECT_TRUE(fs::exists(gone));
  // The resumed and the redone runs reach the outcome of the uninterrupted ones.
  EXPECT_EQ(outcomes(out), before);
}

TEST(Experiment, OutcomeDoesNotDependOnTheThreadCount) {
  const std::string dir = scratch_dir("threads");
  write_text(dir + "/one.yaml", tiny_preset());
  const CommandResult one = experiment(dir + "/one.yaml", dir + "/one", "--threads 1 --no-report");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // The second experiment reuses the first one's map (named by path).
  write_text(dir + "/two.yaml", tiny_preset(dir + "/one/maps/map1.h5"));
  const CommandResult two = experiment(dir + "/two.yaml", dir + "/two", "--threads 2 --no-report --json");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(nlohmann::json::parse(two.out)["maps"][0]["action"], "reused");
  EXPECT_FALSE(fs::exists(dir + "/two/maps"));
  EXPECT_EQ(outcomes(dir + "/one"), outcomes(dir + "/two"));
  EXPECT_EQ(read_text(dir + "/one/curves.csv"), read_text(dir + "/two/curves.csv"));
}

// `--shard I/N` then `experiment merge`: the merged tables are the one-process run's, and the
// report runs on them; bad shards and merges exit non-zero with the input named.
TEST(Experiment, ShardsThenMergeGiveTheOneProcessRunAndItsReport) {
  const std::string dir = scratch_dir("shards_cli");
  write_text(dir + "/one.yaml", tiny_preset());
  ASSERT_EQ(experiment(dir + "/one.yaml", dir + "/one", "--no-report").exit_code, 0);
  write_text(dir + "/two.yaml", tiny_preset(dir + "/one/maps/map1.h5"));
  const std::string two = dir + "/two";
  for (const char* bad : {"0/2", "3/2", "2", "x/2"}) {
    const CommandResult r = experiment(dir + "/two.yaml", two, std::string("--shard ") + bad);
    EXPECT_EQ(r.exit_code, 1) << bad;
    EXPECT_NE(r.err.find("--shard '" + std::string(bad) + "'"), std::string::npos) << r.err;
  }
  EXPECT_NE(experiment(dir + "/two.yaml", two, "--shard 1/2 --maps-only").err.find("not both"),
            std::string::npos);
  const CommandResult first =
      run_safe_ite("experiment --config " + dir + "/two.yaml --out " + two + " --shard 1/2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("shard 1/2: 8 runs"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("safe-ite experiment merge " + two), std::string::npos) << first.out;
  const CommandResult early = run_safe_ite("experiment merge " + two);
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_NE(early.err.find("missing shard 2/2"), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(two + "/runs.csv"));
  ASSERT_EQ(experiment(dir + "/two.yaml", two, "--shard 2/2").exit_code, 0);
  const CommandResult merged = run_safe_ite("experiment merge " + two + " --quiet");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(outcomes(dir + "/one"), outcomes(two));
  EXPECT_EQ(read_text(dir + "/one/curves.csv"), read_text(two + "/curves.csv"));
  EXPECT_TRUE(fs::exists(two + "/summary.json")) << "the merge runs the report";
  EXPECT_EQ(run_safe_ite("experiment merge").exit_code, 2) << "DIR is required";
  EXPECT_EQ(run_safe_ite("experiment --out " + two).exit_code, 2) << "--config is still required";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// maps.threshold: pooled gives every map one threshold, between the maps' own (each its elites' median).
TEST(Experiment, PooledThresholdIsSharedByEveryMap) {
  const std::string dir = scratch_dir("pooled");
  std::string yaml = replaced(tiny_preset(), "  seeds: [7]\n", "  seeds: [7, 8]\n  threshold: pooled\n");
  yaml =
      replaced(replaced(yaml, "[ite, moite, site, site-delta]", "[site]"), "replicates: 2", "replicates: 1");
  write_text(dir + "/preset.yaml", replaced(yaml, "trials: 5", "trials: 2"));
  const CommandResult r = experiment(dir + "/preset.yaml", dir + "/out", "--threads 2 --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<double> own, used;
  for (int k = 1; k <= 2; ++k) {
    const CommandResult show =
        run_safe_ite("map show --json " + dir + "/out/maps/map" + std::to_string(k) + ".h5");
    ASSERT_EQ(show.exit_code, 0) << show.err;
    own.push_back(nlohmann::json::parse(show.out).at("safety_threshold").get<double>());
  }
  for (const auto& f : log_files(dir + "/out")) {
    std::istringstream in(read_text(f));
    std::string header;
    std::getline(in, header);
    used.push_back(nlohmann::json::parse(header).at("config").at("thresholds").at(0).get<double>());
  }
  ASSERT_EQ(used.size(), 4u);  // 2 maps x 2 damages
  for (double t : used) EXPECT_DOUBLE_EQ(t, used[0]);
  EXPECT_GE(used[0], std::min(own[0], own[1]));
  EXPECT_LE(used[0], std::max(own[0], own[1]));
  EXPECT_NE(own[0], own[1]);
}

}  // namespace
}  // namespace safeite::test
