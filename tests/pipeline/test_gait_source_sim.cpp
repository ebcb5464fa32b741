// pipeline::best_safe_gait on the built-in crawler (it loads the robot: MuJoCo, label sim): which
// trial of a log `adapt --video` shows, with the log's robot, damage and threshold.
#include <gtest/gtest.h>

#include "safeite/pipeline/gait_source.hpp"
#include "safeite/sim/robot_model.hpp"
#include "trial_log_fixture.hpp"

namespace safeite::pipeline {
namespace {

TEST(BestSafeGait, TheFastestSafeTrialWithTheLogsRobotAndDamage) {
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  const nlohmann::json config = {{"robot", {{"robot", sim::default_robot_path()}, {"damage", "locked_hip"}}},
                                 {"thresholds", {1.5}}};
  // trial 2 is faster but unsafe, trial 4 did not run; trials 3 and 5 tie: the earlier stays
  const std::string log = testing::write_fixture_log("some_safe.jsonl", config,
                                                     {{0.10, true, true, 0.1},
                                                      {0.90, true, false, 0.2},
                                                      {0.30, true, true, 0.3},
                                                      {0.95, false, true, 0.4},
                                                      {0.30, true, true, 0.5}},
                                                     robot.num_params());
  const std::optional<Gait> gait = best_safe_gait(log);
  ASSERT_TRUE(gait);
  EXPECT_EQ(gait->params, std::vector<double>(robot.num_params(), 0.3));
  EXPECT_EQ(gait->damage, "locked_hip");
  ASSERT_TRUE(gait->threshold);
  EXPECT_DOUBLE_EQ(*gait->threshold, 1.5);
  EXPECT_NE(gait->label.find("trial 3"), std::string::npos) << gait->label;
}

}  // namespace
}  // namespace safeite::pipeline
