// A second robot built from files only (tests/data/robots/quadruped.{yaml,xml}): no C++ is
// specific to the iCub.
#include <gtest/gtest.h>

#include "safeite/sim/threaded_evaluator.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

TEST(SecondRobot, QuadrupedFromFilesOnly) {
  const RobotModel robot = RobotModel::load(testing::test_robot_path("quadruped.yaml"));
  EXPECT_EQ(robot.name(), "quadruped");
  EXPECT_EQ(robot.config().joints.size(), 8u);
  EXPECT_EQ(robot.num_params(), 25u);
  EXPECT_EQ(robot.num_contact_groups(), 4u);
  EXPECT_EQ(robot.keyframe_id(), -1);  // starts from qpos0

  std::vector<double> still(robot.num_params(), 0.5);
  for (std::size_t j = 0; j < 8; ++j) still[3 * j] = 0.0;
  std::vector<double> trot(robot.num_params(), 0.5);
  for (std::size_t j = 0; j < 8; ++j) trot[3 * j] = 0.8;
  ThreadedEvaluator batch(robot, Damage(), 2);
  const auto rs = batch.evaluate({still, trot});
  ASSERT_TRUE(rs[0].valid) << rs[0].reason;
  EXPECT_LT(std::fabs(rs[0].speed), 0.01);
  for (double c : rs[0].contacts) EXPECT_EQ(c, 1.0);
  EXPECT_NEAR(rs[0].safety, 1.0, 0.05);
  ASSERT_TRUE(rs[1].valid) << rs[1].reason;
  EXPECT_NE(rs[1].safety, rs[0].safety);

  // its own named damage, from its own YAML
  ASSERT_EQ(robot.damage_names(), std::vector<std::string>({"locked_front_left"}));
  ThreadedEvaluator damaged(robot, Damage::named(robot, "locked_front_left"), 1);
  const auto rd = damaged.evaluate({trot});
  EXPECT_NE(rd[0].speed, rs[1].speed);
}

}  // namespace
}  // namespace safeite::sim
