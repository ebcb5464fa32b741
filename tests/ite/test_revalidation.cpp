// Re-validation of the recommended gait (ite/revalidation.hpp): which gait, in which order the re-runs
// go to the robot, and what the summary and the `recovered` rule make of them.
#include <gtest/gtest.h>

#include <algorithm>

#include "safeite/core/error.hpp"
#include "safeite/ite/revalidation.hpp"
#include "safeite/ite/summary.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

TrialRecord trial(int t, double speed, bool safe, bool ok = true) {
  TrialRecord r;
  r.trial = t;
  r.cell = 10 * t;
  r.params = {0.1 * t};
  r.descriptor = {0.5};
  r.ok = ok;
  r.speed = ok ? speed : 0.0;
  if (ok) r.safety = {safe ? 1.0 : 2.0};
  r.safe = ok && safe;
  return r;
}

RerunRecord rerun(int k, int t, bool noise, double speed, bool safe, bool ok = true) {
  RerunRecord r;
  r.rerun = k;
  r.noise = noise;
  r.trial = t;
  r.cell = 10 * t;
  r.ok = ok;
  r.speed = ok ? speed : 0.0;
  if (ok) r.safety = {safe ? 1.0 : 2.0};
  r.safe = ok && safe;
  return r;
}

// Records every re-run it is asked for; re-run k is unsafe when k is in `unsafe`.
class RecordingRobot : public Robot {
 public:
  explicit RecordingRobot(std::vector<int> unsafe = {}) : unsafe_(std::move(unsafe)) {}
  Observation execute(const TrialRequest&) override { throw StateError("not a trial"); }
  Observation rerun(const RerunRequest& r) override {
    asked.push_back(r);
    const bool bad = std::find(unsafe_.begin(), unsafe_.end(), r.rerun) != unsafe_.end();
    return Observation{0.2 + 0.01 * r.rerun, {bad ? 2.0 : 1.0}, true, "", 0.5};
  }
  std::vector<RerunRequest> asked;

 private:
  std::vector<int> unsafe_;
};

}  // namespace

TEST(Revalidation, TheRecommendedGaitIsTheBestSafeTrial) {
  EXPECT_FALSE(recommended_gait({trial(1, 0.3, false), trial(2, 0.0, false, false)}));
  const std::vector<TrialRecord> trials = {trial(1, 0.3, false), trial(2, 0.2, true), trial(3, 0.25, true),
                                           trial(4, 0.25, true)};
  const auto gait = recommended_gait(trials);
  ASSERT_TRUE(gait);
  EXPECT_EQ(gait->trial, 3) << "the fastest safe trial, the earlier on a tie";
  EXPECT_EQ(gait->trial, summarize(trials, "").best_safe->trial);
  EXPECT_EQ(gait->cell, 30);
  EXPECT_EQ(gait->params, trials[2].params);
}

TEST(Revalidation, TheNoisyReRunsComeFirstAndADoneOneIsNotRepeated) {
  const RevalidationPlan plan{3, 2};
  const TrialRequest gait{4, 40, {0.5}, {0.5}};
  RecordingRobot robot({2});
  std::vector<int> logged;
  const auto records =
      revalidate(robot, plan, gait, {1.5}, 1, [&](const RerunRecord& r) { logged.push_back(r.rerun); });
  ASSERT_EQ(robot.asked.size(), 4u) << "re-run 1 was done before";
  EXPECT_EQ(logged, (std::vector<int>{2, 3, 4, 5}));
  for (const RerunRequest& r : robot.asked) {
    EXPECT_EQ(r.noise, r.rerun <= 3) << r.rerun;
    EXPECT_EQ(r.reruns, 5);
    EXPECT_EQ(r.gait.trial, 4);
  }
  EXPECT_FALSE(records[0].safe);
  EXPECT_TRUE(records[1].safe);
  EXPECT_EQ(records[3].cell, 40);
  EXPECT_DOUBLE_EQ(records[0].wall_time, 0.5);
  EXPECT_TRUE(revalidate(robot, RevalidationPlan::off(), gait, {1.5}, 0).empty());
  EXPECT_THROW(revalidate(robot, plan, gait, {1.5, 1.5}, 0), InvalidArgument)
      << "one safety value, two thresholds";
}

TEST(Revalidation, RecoveredNeedsTheNoiseFreeReRunSafeAndFourOfFiveNoisyOnes) {
  const std::vector<TrialRecord> trials = {trial(1, 0.3, false), trial(2, 0.2, true)};
  std::vector<RerunRecord> reruns = {rerun(1, 2, true, 0.21, true), rerun(2, 2, true, 0.19, false),
                                     rerun(3, 2, true, 0.20, true), rerun(4, 2, true, 0.0, false, false),
                                     rerun(5, 2, true, 0.22, true), rerun(6, 2, false, 0.205, true)};
  RevalidationSummary s = summarize_revalidation(trials, reruns);
  EXPECT_EQ(s.trial, 2);
  EXPECT_EQ(s.noisy, 5);
  EXPECT_EQ(s.noisy_safe, 3);
  EXPECT_DOUBLE_EQ(*s.safe_share(), 0.6) << "a re-run that did not run is not safe";
  EXPECT_DOUBLE_EQ(*s.speed, (0.21 + 0.19 + 0.20 + 0.22) / 4) << "the mean over the re-runs that ran";
  EXPECT_DOUBLE_EQ(*s.noise_free_speed, 0.205);
  EXPECT_TRUE(*s.noise_free_is_safe());
  EXPECT_FALSE(*s.recovered()) << "3 of 5 noisy re-runs safe";
  reruns[3] = rerun(4, 2, true, 0.2, true);
  s = summarize_revalidation(trials, reruns);
  EXPECT_DOUBLE_EQ(*s.safe_share(), 0.8);
  EXPECT_TRUE(*s.recovered()) << "4 of 5 and the noise-free one";
  reruns[5] = rerun(6, 2, false, 0.205, false);
  EXPECT_FALSE(*summarize_revalidation(trials, reruns).recovered()) << "the noise-free re-run is unsafe";
  // Off: unknown; no safe trial: nothing deployed, not recovered; one kind only: that kind decides.
  s = summarize_revalidation(trials, {});
  EXPECT_FALSE(s.recovered().has_value());
  EXPECT_FALSE(s.safe_share().has_value());
  EXPECT_FALSE(s.speed.has_value());
  s = summarize_revalidation({trial(1, 0.3, false)}, {});
  EXPECT_FALSE(s.trial.has_value());
  EXPECT_FALSE(*s.recovered());
  EXPECT_TRUE(*summarize_revalidation(trials, {rerun(1, 2, false, 0.2, true)}).recovered());
  EXPECT_THROW(summarize_revalidation(trials, {rerun(1, 1, true, 0.2, true)}), InvalidArgument)
      << "a re-run of another trial than the best safe one";
  const auto j = to_json(summarize_revalidation(trials, reruns));
  EXPECT_EQ(j["trial"], 2);
  EXPECT_EQ(j["recovered"], false);
  EXPECT_EQ(j["noise_free_safe"], 0);
  EXPECT_TRUE(to_json(summarize_revalidation(trials, {}))["recovered"].is_null());
}

TEST(Revalidation, PlansAreCheckedAndReadBack) {
  EXPECT_EQ(RevalidationPlan::sim_default(), (RevalidationPlan{5, 1}));
  EXPECT_EQ(RevalidationPlan::sim_default().text(), "5 noisy and 1 noise-free re-runs");
  EXPECT_EQ(RevalidationPlan::off().text(), "none");
  EXPECT_EQ(RevalidationPlan({0, 1}).text(), "1 noise-free re-run");
  EXPECT_THROW((RevalidationPlan{-1, 0}).validate(), InvalidArgument);
  EXPECT_THROW((RevalidationPlan{0, 101}).validate(), InvalidArgument);
  EXPECT_EQ(revalidation_plan_from_json(to_json(RevalidationPlan{3, 2})), (RevalidationPlan{3, 2}));
  EXPECT_THROW(revalidation_plan_from_json(nlohmann::json{{"noisy", 3}}), InvalidArgument);
  EXPECT_THROW(revalidation_plan_from_json(nlohmann::json{{"noisy", -3}, {"noise_free", 0}}),
               InvalidArgument);
  EXPECT_THROW(make_rerun_record(RerunRequest{1, 1, true, {1, 0, {0.5}, {}}},
                                 Observation{0.1, {1.0}, true, "", 0}, {1.5, 1.5}),
               InvalidArgument);
}

TEST(Revalidation, TheRecoveredShareIsCountedNotRounded) {
  const std::vector<TrialRecord> trials = {trial(1, 0.2, true)};
  auto noisy = [&](int n, int safe) {
    std::vector<RerunRecord> reruns;
    for (int k = 1; k <= n; ++k) reruns.push_back(rerun(k, 1, true, 0.2, k <= safe));
    return summarize_revalidation(trials, reruns);
  };
  EXPECT_GE(kRecoveredSafeShare, 0.8);
  EXPECT_TRUE(*noisy(5, 4).recovered()) << "4 of 5";
  EXPECT_FALSE(*noisy(5, 3).recovered()) << "3 of 5";
  EXPECT_TRUE(*noisy(10, 8).recovered()) << "8 of 10";
  EXPECT_FALSE(*noisy(9, 7).recovered()) << "7 of 9 is below 0.8";
  EXPECT_TRUE(*noisy(1, 1).recovered());
  EXPECT_FALSE(*noisy(1, 0).recovered());
  EXPECT_FALSE(noisy(3, 3).noise_free_is_safe().has_value())
      << "no noise-free re-run: no verdict of that kind";
  // A noise-free re-run that did not run is not safe.
  const RevalidationSummary s = summarize_revalidation(trials, {rerun(1, 1, false, 0.0, false, false)});
  EXPECT_FALSE(*s.noise_free_is_safe());
  EXPECT_FALSE(*s.recovered());
  EXPECT_FALSE(s.noise_free_speed.has_value()) << "it has no speed";
  EXPECT_EQ(to_text(summarize_revalidation({trial(1, 0.2, false)}, {})),
            "re-validation: none (no safe trial to deploy)\n");
  EXPECT_EQ(to_text(summarize_revalidation(trials, {})), "re-validation: off\n");
}
