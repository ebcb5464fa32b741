// pipeline::run_experiment in-process on the quadruped test robot (MuJoCo: label sim): its plan is
// run once per (damage, algorithm, map, replicate), a rerun reuses what is finished, a killed
// experiment resumes to the uninterrupted runs, and its refusals name their input.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "common/error_of.hpp"
#include "pipeline_sim_fixture.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/revalidation.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_results.hpp"
#include "safeite/pipeline/experiment_runner.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/qd/archive_file.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

namespace fs = std::filesystem;
using testing::fields_of;
using testing::lines_of;
using testing::runs_without_times;
using testing::scratch;
using testing::tiny_experiment;
using testing::write_text;

nlohmann::json run(const ExperimentConfig& c, const std::string& out, bool resume, int threads = 2) {
  return run_experiment(c, ExperimentRequest{out, threads, resume, /*quiet=*/true, false, {}});
}

// Every file under `dir`, relative to it.
std::set<std::string> files_under(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

// A log's trial lines and summary without their wall times (the only fields that differ).
std::vector<nlohmann::json> outcome_of(const std::string& log) {
  const ite::TrialLogContents c = ite::read_trial_log(log);
  std::vector<nlohmann::json> out;
  for (const auto& t : c.trials) {
    nlohmann::json j = ite::to_json(t);
    j.erase("wall_time");
    out.push_back(j);
  }
  nlohmann::json summary = c.summary.value_or(nullptr);
  if (summary.is_object()) summary.erase("wall_time_s");
  out.push_back(summary);
  return out;
}

// A log's re-run lines without their wall times.
std::vector<nlohmann::json> reruns_of(const std::string& log) {
  std::vector<nlohmann::json> out;
  for (const auto& r : ite::read_trial_log(log).reruns) {
    nlohmann::json j = ite::to_json(r);
    j.erase("wall_time");
    out.push_back(j);
  }
  return out;
}

TEST(ExperimentRunner, RunsEveryPlannedRunOnceIntoItsOwnLog) {
  const std::string dir = scratch("runner_plan");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  const nlohmann::json j = run(c, out, false);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  ASSERT_EQ(plan.size(), 8u);
  EXPECT_EQ(j["runs"], 8);
  EXPECT_EQ(j["runs_run"], 8);
  EXPECT_EQ(j["runs_skipped"], 0);
  EXPECT_EQ(j["maps"][0]["action"], "built");
  // timing.json names the defaults of the algorithms the runs used (scripts/report.py: summary.json),
  // not those of every registered one.
  const nlohmann::json timing = nlohmann::json::parse(io::read_file(ExperimentLayout(out).timing_json()));
  EXPECT_EQ(timing["software"]["defaults_fingerprint"], ite::defaults_fingerprint(c.algorithms));
  EXPECT_NE(timing["software"]["defaults_fingerprint"], ite::defaults_fingerprint());

  std::set<std::string> logs;
  for (const RunSpec& r : plan) {
    ASSERT_TRUE(logs.insert(fs::relative(r.log, out).string()).second) << "two runs share " << r.log;
    const ite::TrialLogContents log = ite::read_trial_log(r.log);
    EXPECT_EQ(log.header.algorithm, r.algorithm) << r.log;
    EXPECT_EQ(log.header.seed, r.seed) << r.log;
    EXPECT_EQ(log.header.config["robot"]["damage"], r.damage) << r.log;
    EXPECT_EQ(log.header.extra["map"], r.map) << r.log;
    EXPECT_EQ(log.header.extra["replicate"], r.replicate) << r.log;
    EXPECT_EQ(log.trials.size(), 3u) << r.log;
    EXPECT_TRUE(log.summary) << r.log;
  }
  std::set<std::string> expected = logs;
  expected.insert({"experiment.yaml", "runs.csv", "curves.csv", "timing.json"});
  EXPECT_EQ(files_under(out), expected) << "one log per run, nothing else under logs/";

  // runs.csv: one row per run, in the plan's order.
  const auto rows = lines_of(ExperimentLayout(out).runs_csv());
  ASSERT_EQ(rows.size(), 1 + plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const RunSpec& r = plan[i];
    EXPECT_EQ(rows[i + 1].rfind(r.damage + "," + r.algorithm + "," + std::to_string(r.map) + "," +
                                    std::to_string(r.replicate) + "," + std::to_string(r.seed) + ",",
                                0),
              0u)
        << rows[i + 1];
  }
  EXPECT_EQ(lines_of(ExperimentLayout(out).curves_csv()).size(), 1 + 3 * plan.size());
}

// maps.threshold_percentile moves each map's threshold to that percentile of its elites' safety:
// 0 and 100 are the smallest and largest, and the map config's own percentile (50) is the stored one.
TEST(ExperimentRunner, ThresholdPercentileSetsEachMapsThresholdFromItsElites) {
  const std::string dir = scratch("runner_percentile");
  tiny_experiment(dir);  // writes map.yaml
  const auto threshold_at = [&](const std::string& percentile_line, const std::string& name) {
    write_text(dir + "/" + name + ".yaml", "maps:\n  config: map.yaml\n  seeds: [5]\n  paths: [map.h5]\n" +
                                               percentile_line +
                                               "damages: [intact]\nalgorithms: [site]\nreplicates: 1\n"
                                               "seed: 3\ntrials: 1\n");
    const ExperimentConfig c = load_experiment_config(dir + "/" + name + ".yaml");
    run(c, dir + "/" + name, false, 1);
    const ite::TrialLogContents log = ite::read_trial_log(plan_runs(c, dir + "/" + name).at(0).log);
    return log.header.config["thresholds"].at(0).get<double>();
  };
  const double stored = threshold_at("", "stored");
  const double median = threshold_at("  threshold_percentile: 50\n", "p50");
  const double lowest = threshold_at("  threshold_percentile: 0\n", "p0");
  const double highest = threshold_at("  threshold_percentile: 100\n", "p100");
  EXPECT_DOUBLE_EQ(median, stored);
  const MapForAdaptation map = load_map_for_adaptation(dir + "/map.h5");
  const ite::MapPrior prior = make_map_prior(map, {}, {});
  EXPECT_DOUBLE_EQ(lowest, prior.safety.col(0).minCoeff());
  EXPECT_DOUBLE_EQ(highest, prior.safety.col(0).maxCoeff());
  EXPECT_LT(lowest, highest);
  EXPECT_EQ(load_experiment_config(dir + "/p50/experiment.yaml").threshold_percentile, 50);

  write_text(dir + "/bad.yaml",
             "maps:\n  config: map.yaml\n  seeds: [5]\n  threshold_percentile: 101\n"
             "damages: [intact]\nalgorithms: [site]\n");
  EXPECT_NE(error_of([&] { load_experiment_config(dir + "/bad.yaml"); }).find("threshold_percentile"),
            std::string::npos);
}

// maps_only builds the maps and stops: no run, no runs.csv; the runs follow with resume, on that map.
TEST(ExperimentRunner, MapsOnlyBuildsTheMapsAndTheRunsFollowOnResume) {
  const std::string dir = scratch("runner_maps_only");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  const nlohmann::json first =
      run_experiment(c, ExperimentRequest{out, 2, false, true, /*maps_only=*/true, {}});
  EXPECT_EQ(first["maps_only"], true);
  EXPECT_EQ(first["maps"][0]["action"], "built");
  EXPECT_FALSE(first.contains("runs"));
  EXPECT_TRUE(fs::exists(dir + "/map.h5"));
  EXPECT_FALSE(fs::exists(ExperimentLayout(out).runs_csv()));
  for (const RunSpec& r : plan_runs(c, out)) EXPECT_FALSE(fs::exists(r.log)) << r.log;

  const nlohmann::json then = run(c, out, true);
  EXPECT_EQ(then["maps"][0]["action"], "reused");
  EXPECT_EQ(then["runs_run"], 8);
  EXPECT_EQ(lines_of(ExperimentLayout(out).runs_csv()).size(), 9u);
}

TEST(ExperimentRunner, ARerunReusesEveryFinishedLogAndTheMap) {
  const std::string dir = scratch("runner_rerun");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  run(c, out, false);
  std::map<std::string, std::string> before;
  for (const RunSpec& r : plan_runs(c, out)) before[r.log] = io::read_file(r.log);
  const std::string runs_csv = io::read_file(ExperimentLayout(out).runs_csv());
  const std::string map = io::read_file(dir + "/map.h5");

  const nlohmann::json j = run(c, out, true);
  EXPECT_EQ(j["runs_skipped"], 8);
  EXPECT_EQ(j["runs_run"], 0);
  EXPECT_EQ(j["maps"][0]["action"], "reused");
  for (const auto& [log, text] : before) EXPECT_EQ(io::read_file(log), text) << log << " was touched";
  EXPECT_EQ(io::read_file(ExperimentLayout(out).runs_csv()), runs_csv) << "the tables come from the logs";
  EXPECT_EQ(io::read_file(dir + "/map.h5"), map);
}

TEST(ExperimentRunner, AKilledExperimentResumesToTheUninterruptedRuns) {
  const std::string dir = scratch("runner_killed");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  run(c, out, false);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  std::vector<std::vector<nlohmann::json>> whole;
  std::vector<std::vector<nlohmann::json>> whole_reruns;
  for (const RunSpec& r : plan) {
    whole.push_back(outcome_of(r.log));
    whole_reruns.push_back(reruns_of(r.log));
  }
  const std::vector<std::string> rows = runs_without_times(out);

  // As a kill leaves it: run 0 cut inside its second trial, run 3 killed before its header (an
  // empty file), run 5 not started, and no tables yet.
  const std::string text = io::read_file(plan[0].log);
  std::size_t cut = 0;
  for (int line = 0; line < 2; ++line) cut = text.find('\n', cut) + 1;
  write_text(plan[0].log, text.substr(0, cut + 30));
  write_text(plan[3].log, "");
  fs::remove(plan[5].log);
  // A run killed during its re-validation: the summary and 2 of its 6 re-runs logged, the third cut.
  std::size_t in_revalidation = plan.size();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (i != 0 && i != 3 && i != 5 && whole_reruns[i].size() == 6 && in_revalidation == plan.size())
      in_revalidation = i;
  }
  ASSERT_LT(in_revalidation, plan.size()) << "some run has a safe trial and its 6 re-runs";
  const std::vector<std::string> lines = lines_of(plan[in_revalidation].log);
  std::string kept;
  for (std::size_t i = 0; i < lines.size() - 4; ++i) kept += lines[i] + "\n";
  write_text(plan[in_revalidation].log, kept + lines[lines.size() - 4].substr(0, 20));
  fs::remove(ExperimentLayout(out).runs_csv());

  const nlohmann::json j = run(c, out, true, 1);
  EXPECT_EQ(j["runs_skipped"], 4);
  EXPECT_EQ(j["runs_resumed"], 1);
  EXPECT_EQ(j["runs_revalidated"], 1);
  EXPECT_EQ(j["runs_run"], 4);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(outcome_of(plan[i].log), whole[i]) << plan[i].log;
    EXPECT_EQ(reruns_of(plan[i].log), whole_reruns[i]) << plan[i].log;
  }
  EXPECT_EQ(runs_without_times(out), rows);
}

TEST(ExperimentRunner, RunsCsvKeepsItsFirstColumnsAndAppendsTheReValidation) {
  const std::string dir = scratch("runner_columns");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  run(c, out, false);
  const auto rows = lines_of(ExperimentLayout(out).runs_csv());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], kRunsCsvHeader);
  // The 13 columns of every earlier version, in their order (the identity checks compare 1-12).
  EXPECT_EQ(rows[0].rfind("damage,algorithm,map,replicate,seed,best_safe_speed,unsafe_trials,trials,"
                          "failed_trials,first_safe_trial,best_cell,stop_reason,wall_time_s,",
                          0),
            0u);
  EXPECT_EQ(rows[0].substr(rows[0].find("wall_time_s,") + 12),
            "reval_speed,reval_noise_free_speed,reval_safe_share,reval_noisy_reruns,reval_noise_free_safe,"
            "recovered");
  const std::vector<RunSpec> plan = plan_runs(c, out);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const std::vector<std::string> f = fields_of(rows[i + 1]);
    ASSERT_EQ(f.size(), 19u) << rows[i + 1];
    const ite::TrialLogContents log = ite::read_trial_log(plan[i].log);
    EXPECT_EQ(log.header.revalidation, ite::RevalidationPlan::sim_default()) << "the experiment's default";
    if (f[5].empty()) {  // no safe trial: nothing re-run, not recovered
      EXPECT_TRUE(log.reruns.empty());
      EXPECT_EQ(f[13] + f[14] + f[15] + f[16] + f[17], "") << rows[i + 1];
      EXPECT_EQ(f[18], "0") << rows[i + 1];
      continue;
    }
    ASSERT_EQ(log.reruns.size(), 6u) << plan[i].log;
    const ite::RevalidationSummary r = ite::summarize_revalidation(log.trials, log.reruns);
    EXPECT_EQ(f[16], "5");
    EXPECT_EQ(f[17], *r.noise_free_is_safe() ? "1" : "0");
    EXPECT_EQ(f[18], *r.recovered() ? "1" : "0");
    EXPECT_NEAR(std::stod(f[13]), *r.speed, 5e-6 * *r.speed) << "6 significant digits, as best_safe_speed";
    EXPECT_NEAR(std::stod(f[15]), *r.safe_share(), 1e-6);
  }
}

TEST(ExperimentRunner, AFolderFromBeforeReValidationResumesAndGetsItsReRuns) {
  const std::string dir = scratch("runner_old_folder");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  run(c, out, false);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  std::vector<std::vector<nlohmann::json>> whole, whole_reruns;
  std::size_t with_safe = 0;
  for (const RunSpec& r : plan) {
    whole.push_back(outcome_of(r.log));
    whole_reruns.push_back(reruns_of(r.log));
    with_safe += whole_reruns.back().empty() ? 0 : 1;
  }
  const std::vector<std::string> rows = runs_without_times(out);
  // As the previous version left the folder: no `revalidation` key, logs without plan or re-runs.
  write_text(ExperimentLayout(out).resolved_config(), to_yaml_before_revalidation(c, out));
  for (const RunSpec& r : plan) {
    const std::vector<std::string> lines = lines_of(r.log);
    nlohmann::json header = nlohmann::json::parse(lines[0]);
    header.erase("revalidation");
    std::string text = header.dump() + "\n";
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (nlohmann::json::parse(lines[i])["type"] != "revalidation") text += lines[i] + "\n";
    }
    write_text(r.log, text);
  }
  fs::remove(ExperimentLayout(out).runs_csv());

  const nlohmann::json j = run(c, out, true);
  EXPECT_EQ(j["runs_revalidated"], with_safe);
  EXPECT_EQ(j["runs_skipped"], plan.size() - with_safe) << "a run without a safe trial has nothing to re-run";
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(outcome_of(plan[i].log), whole[i]) << plan[i].log;
    EXPECT_EQ(reruns_of(plan[i].log), whole_reruns[i]) << plan[i].log;
  }
  EXPECT_EQ(runs_without_times(out), rows);
  EXPECT_EQ(io::read_file(ExperimentLayout(out).resolved_config()), to_yaml(c, out)) << "it gets the key";
}

// gaps: [nominal, gap-test] (the test robot's profile, tests/data/robots/gaps/quadruped/): every run
// adapts on gap + damage in logs/<damage>+<gap>/, its header records the drawn profile, runs.csv and
// curves.csv end with a gap column; the nominal runs are the runs of the config without `gaps:`.
ExperimentConfig gap_experiment(const std::string& dir, const std::string& gaps_line) {
  write_text(dir + "/map.yaml", testing::map_config_yaml(40, 20));
  write_text(dir + "/experiment.yaml",
             "maps:\n  config: map.yaml\n  seeds: [5]\n  paths: [map.h5]\n"
             "damages: [intact]\nalgorithms: [site]\nreplicates: 2\nseed: 3\ntrials: 3\nnoise: true\n" +
                 gaps_line);
  return load_experiment_config(dir + "/experiment.yaml");
}

TEST(ExperimentRunner, GapsGiveEachRunItsDrawnProfileAndAGapColumn) {
  const std::string dir = scratch("runner_gaps");
  const ExperimentConfig c = gap_experiment(dir, "gaps: [nominal, gap-test]\n");
  const std::string out = dir + "/out";
  run(c, out, false);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  ASSERT_EQ(plan.size(), 4u);
  std::vector<nlohmann::json> draws;
  for (const RunSpec& r : plan) {
    EXPECT_EQ(fs::relative(r.log, out).string(),
              "logs/intact+" + r.gap + "/site/map1_rep" + std::to_string(r.replicate) + ".jsonl");
    const ite::TrialLogContents log = ite::read_trial_log(r.log);
    const nlohmann::json& robot = log.header.config["robot"];
    EXPECT_EQ(robot["damage"], "intact");
    if (r.gap == "nominal") {
      EXPECT_FALSE(robot.contains("gap")) << "a nominal run records no gap";
      continue;
    }
    ASSERT_TRUE(robot.contains("gap")) << r.log;
    EXPECT_EQ(robot["gap"]["name"], "gap-test");
    EXPECT_TRUE(robot["gap"]["mass"]["scale"].is_number()) << "the resolved draw, not the range";
    draws.push_back(robot["gap"]);
  }
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_NE(draws[0], draws[1]) << "replicates have different seeds, so different draws";
  const auto rows = lines_of(ExperimentLayout(out).runs_csv());
  EXPECT_EQ(rows[0], std::string(kRunsCsvHeader) + ",gap");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(fields_of(rows[i + 1]).front(), "intact");
    EXPECT_EQ(fields_of(rows[i + 1]).back(), plan[i].gap);
  }
  const auto curves = lines_of(ExperimentLayout(out).curves_csv());
  EXPECT_EQ(curves[0], "damage,algorithm,map,replicate,trial,best_safe_speed,gap");
  EXPECT_EQ(fields_of(curves.back()).back(), "gap-test");
  EXPECT_NE(io::read_file(ExperimentLayout(out).resolved_config()).find("gaps: [nominal, gap-test]"),
            std::string::npos);

  // Without `gaps:` nothing of this: no gap column, logs under logs/<damage>/, no `gaps` key; and the
  // nominal runs above are these runs, trial for trial.
  const std::string plain_dir = scratch("runner_no_gaps");
  const ExperimentConfig plain = gap_experiment(plain_dir, "");
  run(plain, plain_dir + "/out", false);
  EXPECT_EQ(lines_of(ExperimentLayout(plain_dir + "/out").runs_csv())[0], kRunsCsvHeader);
  EXPECT_EQ(io::read_file(ExperimentLayout(plain_dir + "/out").resolved_config()).find("\ngaps:"),
            std::string::npos);
  const std::vector<RunSpec> plain_plan = plan_runs(plain, plain_dir + "/out");
  ASSERT_EQ(plain_plan.size(), 2u);
  for (std::size_t i = 0; i < plain_plan.size(); ++i) {
    EXPECT_EQ(fs::relative(plain_plan[i].log, plain_dir + "/out").string(),
              "logs/intact/site/map1_rep" + std::to_string(i + 1) + ".jsonl");
    EXPECT_EQ(outcome_of(plain_plan[i].log), outcome_of(plan[i].log)) << "nominal is no gap";
  }
}

// maps.gap_profiles builds each map again across each profile (map.<profile>.h5, its stored config naming
// the profile); site-multi weighs the map and those, an oracle run adapts on the map of its run's gap:
// under the nominal gap that is the map itself, so site-oracle is site there, trial for trial.
TEST(ExperimentRunner, GapProfileMapsFeedSiteMultiAndTheOracleRuns) {
  const std::string dir = scratch("runner_multi");
  write_text(dir + "/map.yaml", testing::map_config_yaml(40, 20));
  write_text(dir + "/experiment.yaml",
             "maps:\n  config: map.yaml\n  seeds: [5]\n  paths: [map.h5]\n  gap_profiles: [gap-test]\n"
             "damages: [intact]\ngaps: [nominal, gap-test]\nalgorithms: [site, site-multi]\noracle: [site]\n"
             "replicates: 1\nseed: 3\ntrials: 3\nnoise: true\n");
  const ExperimentConfig c = load_experiment_config(dir + "/experiment.yaml");
  const std::string out = dir + "/out";
  const nlohmann::json j = run(c, out, false);
  ASSERT_EQ(j["maps"].size(), 2u);
  EXPECT_EQ(j["maps"][1]["gap_profile"], "gap-test");
  const auto stored = qd::load_archive(dir + "/map.gap-test.h5");
  EXPECT_NE(stored.metadata.config_yaml.find("gap: gap-test"), std::string::npos);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  ASSERT_EQ(plan.size(), 6u);  // 2 gaps x (site, site-multi, site-oracle)
  std::map<std::string, std::string> logs;
  for (const RunSpec& r : plan) {
    logs[r.gap + "/" + r.algorithm] = r.log;
    const ite::TrialLogContents log = ite::read_trial_log(r.log);
    ASSERT_EQ(log.trials.size(), 3u) << r.log;
    if (r.algorithm == "site-multi") {
      EXPECT_EQ(log.header.extra["map_profiles"], nlohmann::json::array({"gap-test"}));
      for (const auto& t : log.trials) EXPECT_EQ(t.fields.at("map_weights").size(), 2u) << r.log;
    }
    if (r.algorithm == "site-oracle" && r.gap == "gap-test") {
      EXPECT_EQ(log.header.extra["map_profile"], "gap-test");
      EXPECT_EQ(log.header.map_hash, load_map_for_adaptation(dir + "/map.gap-test.h5").hash);
    }
  }
  EXPECT_EQ(outcome_of(logs["nominal/site-oracle"]), outcome_of(logs["nominal/site"]))
      << "under the nominal gap the oracle map is the map";
  EXPECT_NE(ite::read_trial_log(logs["gap-test/site-oracle"]).header.map_hash,
            ite::read_trial_log(logs["gap-test/site"]).header.map_hash);
  const auto rows = lines_of(ExperimentLayout(out).runs_csv());
  std::set<std::string> algorithms;
  for (std::size_t i = 1; i < rows.size(); ++i) algorithms.insert(fields_of(rows[i])[1]);
  EXPECT_EQ(algorithms, (std::set<std::string>{"site", "site-multi", "site-oracle"}));
  // A rerun reuses the profile maps and every run.
  const nlohmann::json again = run(c, out, true);
  EXPECT_EQ(again["maps"][1]["action"], "reused");
  EXPECT_EQ(again["runs_skipped"], 6);
}

// A run with a gap killed after its first trial resumes with the same draw (the header check would
// refuse another) to the uninterrupted run.
TEST(ExperimentRunner, AKilledRunWithAGapResumesWithTheSameDraw) {
  const std::string dir = scratch("runner_gap_resume");
  const ExperimentConfig c = gap_experiment(dir, "gaps: [gap-test]\n");
  const std::string out = dir + "/out";
  run(c, out, false);
  const std::vector<RunSpec> plan = plan_runs(c, out);
  const std::vector<nlohmann::json> whole = outcome_of(plan[1].log);
  const nlohmann::json header = ite::read_trial_log(plan[1].log).header.config;
  const std::vector<std::string> lines = lines_of(plan[1].log);
  write_text(plan[1].log, lines[0] + "\n" + lines[1] + "\n");
  const nlohmann::json j = run(c, out, true, 1);
  EXPECT_EQ(j["runs_resumed"], 1);
  EXPECT_EQ(outcome_of(plan[1].log), whole);
  EXPECT_EQ(ite::read_trial_log(plan[1].log).header.config, header);
}

// maps.config with `physics:` (issue 27): the maps are built with the overrides, stay the robot file's
// and the runs adapt on the robot file; the resolved config says so in a comment (merge_runs.py pairs
// folders that differ only in maps.config); an experiment without the block refuses that map.
TEST(ExperimentRunner, MapsBuiltWithPhysicsOverridesAdaptOnTheRobotFile) {
  const std::string dir = scratch("runner_physics");
  (void)tiny_experiment(dir);
  write_text(dir + "/map.yaml",
             testing::map_config_yaml(40, 20) + "physics: {solver: pgs, iterations: 10}\n");
  const ExperimentConfig c = load_experiment_config(dir + "/experiment.yaml");
  const std::string out = dir + "/out";
  EXPECT_NE(to_yaml(c, out).find("\n# maps.config's physics overrides for the map builds: "
                                 R"({"iterations":10,"solver":"pgs"} (the runs adapt on the robot file's )"
                                 "own settings)\n"),
            std::string::npos)
      << to_yaml(c, out);
  const nlohmann::json j = run(c, out, false);
  EXPECT_EQ(j["maps"][0]["build"]["physics"].dump(), R"({"iterations":10,"solver":"pgs"})");
  EXPECT_EQ(j["runs_run"], 8);
  const qd::ArchiveFile map = qd::load_archive(dir + "/map.h5");
  EXPECT_EQ(map.metadata.robot_model_hash, sim::RobotModel::load(c.map_build.robot).hash());

  write_text(dir + "/map.yaml", testing::map_config_yaml(40, 20));
  const ExperimentConfig plain = load_experiment_config(dir + "/experiment.yaml");
  EXPECT_EQ(to_yaml(plain, out).find("physics overrides"), std::string::npos);
  const std::string e = error_of([&] { run(plain, dir + "/plain", false); });
  EXPECT_NE(
      e.find(
          R"(was built with another map config than map 1's (physics: {"iterations":10,"solver":"pgs"} vs none)"),
      std::string::npos)
      << e;
}

TEST(ExperimentRunner, RefusalsNameTheFolderTheConfigOrTheRun) {
  const std::string dir = scratch("runner_refusals");
  const ExperimentConfig c = tiny_experiment(dir);
  const std::string out = dir + "/out";
  run(c, out, false);

  std::string e = error_of([&] { run(c, out, false); });
  EXPECT_EQ(e.rfind(out + ": the folder exists and is not empty; pass --resume", 0), 0u) << e;
  const ExperimentConfig longer = tiny_experiment(dir, 4);
  e = error_of([&] { run(longer, out, true); });
  EXPECT_EQ(e.rfind(ExperimentLayout(out).resolved_config() + ": this folder was started with another", 0),
            0u)
      << e;

  // A log that belongs to another run (another replicate's seed) in a run's place.
  const std::vector<RunSpec> plan = plan_runs(c, out);
  std::vector<std::string> other = lines_of(plan[1].log);
  other.pop_back();  // not finished: it would be resumed
  std::string text;
  for (const auto& line : other) text += line + "\n";
  write_text(plan[0].log, text);
  e = error_of([&] { run(c, out, true); });
  EXPECT_EQ(e.rfind(plan[0].log + ": ", 0), 0u) << e;
  EXPECT_NE(e.find("belongs to another run"), std::string::npos) << e;
  EXPECT_NE(e.find("seed 4 in the log, 3 for this run"), std::string::npos) << e;

  // Whatever a run fails on, its error names the run's log first.
  fs::remove(plan[0].log);
  fs::create_directories(plan[0].log);
  e = error_of([&] { run(c, out, true); });
  EXPECT_EQ(e.rfind(plan[0].log + ": ", 0), 0u) << e;
}

}  // namespace
}  // namespace safeite::pipeline
