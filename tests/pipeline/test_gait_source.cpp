// pipeline::resolve_gait's checks of a gait source, made before anything is loaded; a log without
// a safe trial has no best safe gait (test_gait_source_sim.cpp: the one it has, on the crawler).
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/gait_source.hpp"
#include "trial_log_fixture.hpp"

namespace safeite::pipeline {
namespace {

TEST(GaitSource, ExactlyOneSourceWithItsSelector) {
  GaitSourceOptions o;
  EXPECT_THROW(resolve_gait(o), InvalidArgument);  // none
  o.map = "m.h5";
  EXPECT_THROW(resolve_gait(o), InvalidArgument);  // --map without --cell / --best
  o.best = true;
  o.log = "l.jsonl";
  EXPECT_THROW(resolve_gait(o), InvalidArgument);  // two sources
  o = {};
  o.log = "l.jsonl";
  EXPECT_THROW(resolve_gait(o), InvalidArgument);  // --log without --trial / --best-safe
  o = {};
  o.reference = true;
  o.threshold = -1.0;
  EXPECT_THROW(resolve_gait(o), InvalidArgument);
}

TEST(BestSafeGait, NoSafeTrialIsNoGaitNotAnError) {
  // unsafe and failed trials only: nothing to show, found without loading a robot
  const std::string log = testing::write_fixture_log("none_safe.jsonl", nlohmann::json::object(),
                                                     {{0.5, true, false, 0.5}, {0.9, false, true, 0.5}}, 3);
  EXPECT_FALSE(best_safe_gait(log));
  EXPECT_FALSE(
      best_safe_gait(testing::write_fixture_log("no_trials.jsonl", nlohmann::json::object(), {}, 3)));
  EXPECT_THROW(best_safe_gait(log + ".missing"), IoError);
}

}  // namespace
}  // namespace safeite::pipeline
