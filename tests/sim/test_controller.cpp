#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safeite/core/error.hpp"
#include "safeite/sim/controller.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::icub;

TEST(PeriodicController, RejectsWrongSizeAndOutOfRange) {
  const RobotConfig& c = icub().config();
  EXPECT_THROW(PeriodicController(c, std::vector<double>(36, 0.5)), InvalidArgument);
  std::vector<double> x(37, 0.5);
  x[4] = 1.01;
  EXPECT_THROW(PeriodicController(c, x), InvalidArgument);
  x[4] = -0.01;
  EXPECT_THROW(PeriodicController(c, x), InvalidArgument);
  x[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PeriodicController(c, x), InvalidArgument);
  try {
    x[4] = 2.0;
    PeriodicController(c, x);
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 4"), std::string::npos) << e.what();
  }
}

TEST(PeriodicController, CornersOfTheCubeGiveTargetsInsideTheControlRange) {
  const RobotConfig& c = icub().config();
  std::vector<double> ctrl(icub().model()->nu, 0.0);
  for (double v : {0.0, 1.0}) {
    const PeriodicController pc(c, std::vector<double>(37, v));
    for (double t = 0; t < 3; t += 0.01) {
      pc.targets(t, ctrl.data());
      for (const auto& j : c.joints) {
        EXPECT_GE(ctrl[j.actuator_id], j.ctrl_min);
        EXPECT_LE(ctrl[j.actuator_id], j.ctrl_max);
      }
    }
  }
}

TEST(PeriodicController, StartsAtThePostureAndFollowsTheFormula) {
  const RobotConfig& c = icub().config();
  std::vector<double> x(37, 0.0);
  x[0] = 1.0;   // full amplitude on the first joint
  x[1] = 0.25;  // phase: quarter period
  x[2] = 0.5;   // no offset
  x[36] = 0.5;  // frequency midpoint
  const PeriodicController pc(c, x);
  EXPECT_DOUBLE_EQ(pc.frequency(), 0.5 * (c.frequency_min + c.frequency_max));
  std::vector<double> ctrl(icub().model()->nu, 0.0);
  const ControlledJoint& j0 = c.joints[0];
  pc.targets(0.0, ctrl.data());
  EXPECT_DOUBLE_EQ(ctrl[j0.actuator_id], j0.posture);  // ramp starts at zero
  const double t = 2.0;                                // after the ramp
  pc.targets(t, ctrl.data());
  const double expected = j0.posture + j0.amplitude_max * std::sin(2 * M_PI * (pc.frequency() * t + 0.25));
  EXPECT_NEAR(ctrl[j0.actuator_id], std::clamp(expected, j0.ctrl_min, j0.ctrl_max), 1e-12);
  // offset 0 -> posture - offset_max on the second joint (amplitude 0)
  const ControlledJoint& j1 = c.joints[1];
  EXPECT_NEAR(ctrl[j1.actuator_id], std::clamp(j1.posture - j1.offset_max, j1.ctrl_min, j1.ctrl_max), 1e-12);
}

}  // namespace
}  // namespace safeite::sim
