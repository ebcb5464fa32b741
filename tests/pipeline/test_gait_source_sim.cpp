// pipeline::best_safe_gait on the built-in crawler (it loads the robot: MuJoCo, label sim): which
// trial of a log `adapt --video` shows, with the log's robot, damage and threshold.
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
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

// A log's recorded robot: its model hash (headers since it was recorded) must be the replaying
// robot's; a recorded robot file that is missing is refused, not replaced by the built-in robot.
TEST(LogGait, ReplaysOnTheRecordedRobotModelOnly) {
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  const auto log_with = [&](const std::string& name, const nlohmann::json& robot_json) {
    return testing::write_fixture_log(name, {{"robot", robot_json}}, {{0.2, true, true, 0.3}},
                                      robot.num_params());
  };
  GaitSourceOptions o;
  o.trial = 1;
  o.log = log_with("hashed.jsonl", {{"robot", sim::default_robot_path()}, {"model_hash", robot.hash()}});
  EXPECT_EQ(resolve_gait(o).robot.hash(), robot.hash());

  o.log = log_with("other_model.jsonl",
                   {{"robot", sim::default_robot_path()}, {"model_hash", "0123456789abcdef"}});
  std::string e;
  try {
    resolve_gait(o);
  } catch (const InvalidArgument& x) {
    e = x.what();
  }
  EXPECT_EQ(e, o.log + ": the log was recorded on another robot model (hash 0123456789abcdef) than " +
                   sim::default_robot_path() + " (hash " + robot.hash() + ")");

  o.log = log_with("missing_robot.jsonl", {{"robot", "/no/such/robot.yaml"}, {"model_hash", robot.hash()}});
  e.clear();
  try {
    resolve_gait(o);
  } catch (const InvalidArgument& x) {
    e = x.what();
  }
  EXPECT_EQ(e, o.log +
                   ": the log's robot file /no/such/robot.yaml (header: robot.robot) is missing; name the "
                   "robot with --robot FILE");
  o.robot = sim::default_robot_path();  // named: the recorded file is not needed
  EXPECT_EQ(resolve_gait(o).robot.hash(), robot.hash());
}

}  // namespace
}  // namespace safeite::pipeline
