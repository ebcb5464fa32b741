#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/ite/summary.hpp"

using namespace safeite::ite;

namespace {
TrialRecord record(int trial, std::int64_t cell, double speed, bool safe, bool ok = true) {
  TrialRecord r;
  r.trial = trial;
  r.cell = cell;
  r.speed = speed;
  r.safety = {safe ? 1.0 : 3.0};
  r.safe = safe;
  r.ok = ok;
  return r;
}
}  // namespace

TEST(Summary, BestIsTheFastestSafeTrialNeverAnUnsafeOne) {
  const std::vector<TrialRecord> trials = {record(1, 5, 0.40, false), record(2, 6, 0.10, true),
                                           record(3, 7, 0.90, false), record(4, 8, 0.25, true),
                                           record(5, 9, 0.25, true),  record(6, 3, 0.99, true, false)};
  const Summary s = summarize(trials, "budget: 6 of 6 trials done");
  EXPECT_EQ(s.trials, 6);
  EXPECT_EQ(s.unsafe_trials, 2);
  EXPECT_EQ(s.failed_trials, 1);
  ASSERT_TRUE(s.best_safe.has_value());
  EXPECT_EQ(s.best_safe->trial, 4);  // the earlier of two equal speeds
  EXPECT_EQ(s.best_safe->cell, 8);
  EXPECT_DOUBLE_EQ(s.best_safe->speed, 0.25);
  EXPECT_EQ(s.first_safe_trial, 2);
  const std::string text = to_text(s);
  EXPECT_NE(text.find("best safe speed: 0.2500 m/s (cell 8, trial 4)"), std::string::npos) << text;
  EXPECT_NE(text.find("unsafe: 2"), std::string::npos) << text;
  EXPECT_NE(text.find("stop reason: budget"), std::string::npos) << text;
  const auto j = to_json(s);
  EXPECT_EQ(j["best_safe"]["cell"], 8);
  EXPECT_DOUBLE_EQ(j["best_safe"]["speed_m_per_s"].get<double>(), 0.25);
  EXPECT_EQ(j["unsafe_trials"], 2);
  EXPECT_EQ(j["first_safe_trial"], 2);
}

TEST(Summary, NoSafeTrialMeansNoBest) {
  const std::vector<TrialRecord> trials = {record(1, 5, 0.40, false), record(2, 6, 0.80, false)};
  const Summary s = summarize(trials, "budget: 2 of 2 trials done");
  EXPECT_FALSE(s.best_safe.has_value());
  EXPECT_FALSE(s.first_safe_trial.has_value());
  EXPECT_EQ(s.unsafe_trials, 2);
  EXPECT_NE(to_text(s).find("best safe speed: none (no safe trial in 2)"), std::string::npos) << to_text(s);
  EXPECT_TRUE(to_json(s)["best_safe"].is_null());
  EXPECT_TRUE(to_json(s)["first_safe_trial"].is_null());
}

TEST(Summary, Empty) {
  const Summary s = summarize({}, "");
  EXPECT_EQ(s.trials, 0);
  EXPECT_FALSE(s.best_safe.has_value());
  EXPECT_NE(to_text(s).find("stop reason: (none)"), std::string::npos);
}

TEST(TrialRecordFromObservation, SafeComesFromTheThresholds) {
  const TrialRequest request{4, 77, {0.5}, {0.1, 0.2}};
  Observation obs;
  obs.ok = true;
  obs.speed = 0.3;
  obs.safety = {1.2, 0.5};
  obs.wall_time = 2.0;
  TrialRecord r = make_trial_record(request, obs, {1.5, 0.5});
  EXPECT_TRUE(r.safe);  // equal to the threshold is still safe
  EXPECT_EQ(r.trial, 4);
  EXPECT_EQ(r.cell, 77);
  EXPECT_DOUBLE_EQ(r.wall_time, 2.0);
  r = make_trial_record(request, obs, {1.1, 0.5});
  EXPECT_FALSE(r.safe);
  EXPECT_THROW(make_trial_record(request, obs, {1.5}), safeite::InvalidArgument);
  obs.ok = false;
  obs.message = "abort";
  r = make_trial_record(request, obs, {1.5});  // not run: thresholds unused
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.safe);
  EXPECT_TRUE(r.safety.empty());
  EXPECT_EQ(r.message, "abort");
}
