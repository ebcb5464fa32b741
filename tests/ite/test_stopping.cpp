#include <gtest/gtest.h>

#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/ite/stopping.hpp"

using namespace safeite;
using namespace safeite::ite;

TEST(Stopping, BudgetFiresAtMaxTrials) {
  const StoppingConfig config;  // the paper's protocol: 30 trials, alpha 0.9
  EXPECT_EQ(config.max_trials, 30);
  EXPECT_DOUBLE_EQ(config.alpha, 0.9);
  EXPECT_FALSE(should_stop(config, {29, 0.1, 1.0}).stop());
  const StopDecision d = should_stop(config, {30, 0.1, 1.0});
  EXPECT_EQ(d.kind, StopKind::kBudget);
  EXPECT_EQ(d.reason, "budget: 30 of 30 trials done");
  EXPECT_TRUE(should_stop(config, {30, std::nullopt, std::nullopt}).stop());
}

TEST(Stopping, RatioRuleFiresAtAlphaTimesMaxPredicted) {
  StoppingConfig config;
  EXPECT_FALSE(should_stop(config, {3, 0.89, 1.0}).stop());
  const StopDecision d = should_stop(config, {3, 0.9, 1.0});
  EXPECT_EQ(d.kind, StopKind::kRatio);
  EXPECT_NE(d.reason.find("0.9 >= 0.9 x max predicted 1"), std::string::npos) << d.reason;
  EXPECT_NE(d.reason.find("after 3 trials"), std::string::npos) << d.reason;
  // Nothing observed (or no safe trial) yet: the rule cannot fire.
  EXPECT_FALSE(should_stop(config, {3, std::nullopt, 1.0}).stop());
  EXPECT_FALSE(should_stop(config, {3, 2.0, std::nullopt}).stop());
  config.alpha = 0.5;
  EXPECT_TRUE(should_stop(config, {1, 0.5, 1.0}).stop());
  // The reason names what the maximum ran over.
  StopInput in{2, 0.95, 1.0};
  in.max_label = "max predicted safe";
  EXPECT_NE(should_stop(config, in).reason.find("0.5 x max predicted safe 1"), std::string::npos);
}

TEST(Stopping, MaxOverNamesAreOneList) {
  EXPECT_EQ(StoppingConfig{}.max_over, MaxOver::kPredictedSafe);
  for (MaxOver m : {MaxOver::kAll, MaxOver::kPredictedSafe}) EXPECT_EQ(parse_max_over(to_string(m)), m);
  EXPECT_THROW(parse_max_over("everything"), InvalidArgument);
}

TEST(Stopping, RatioRuleCanBeDisabled) {
  StoppingConfig config;
  config.ratio_rule = false;
  config.max_trials = 5;
  EXPECT_FALSE(should_stop(config, {4, 10.0, 1.0}).stop());
  EXPECT_EQ(should_stop(config, {5, 10.0, 1.0}).kind, StopKind::kBudget);
}

TEST(Stopping, BothFiringNamesTheRatioRule) {
  StoppingConfig config;
  EXPECT_EQ(should_stop(config, {30, 1.0, 1.0}).kind, StopKind::kRatio);
}

TEST(Stopping, InvalidInputsAreRejected) {
  StoppingConfig config;
  config.max_trials = 0;
  EXPECT_THROW(should_stop(config, {}), InvalidArgument);
  config = StoppingConfig{};
  config.alpha = 0.0;
  EXPECT_THROW(should_stop(config, {}), InvalidArgument);
  config = StoppingConfig{};
  EXPECT_THROW(should_stop(config, {1, std::nan(""), 1.0}), InvalidArgument);
  EXPECT_THROW(should_stop(config, {-1, std::nullopt, std::nullopt}), InvalidArgument);
}
