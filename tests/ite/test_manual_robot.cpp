#include <gtest/gtest.h>

#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/ite/manual_robot.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {
TrialRequest request() { return TrialRequest{7, 1234, {0.125, 0.5}, {0.25, 0.75, 0.5, 0.5, 0.3}}; }
}  // namespace

TEST(ManualRobot, AsksForSpeedAndSafetyAndShowsTheTrial) {
  std::istringstream in("0.21\n1.4\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 1);
  const Observation obs = robot.execute(request());
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.21);
  ASSERT_EQ(obs.safety.size(), 1u);
  EXPECT_DOUBLE_EQ(obs.safety[0], 1.4);
  const std::string shown = out.str();
  EXPECT_NE(shown.find("trial 7: cell 1234"), std::string::npos) << shown;
  EXPECT_NE(shown.find("descriptor: [0.25, 0.75, 0.5, 0.5, 0.3]"), std::string::npos) << shown;
  EXPECT_NE(shown.find("params: [0.125, 0.5]"), std::string::npos) << shown;
  EXPECT_NE(shown.find("speed (m/s)"), std::string::npos);
  EXPECT_NE(shown.find("safety 1"), std::string::npos);
  EXPECT_EQ(robot.name(), "manual");
}

TEST(ManualRobot, ReasksOnInvalidInput) {
  std::istringstream in("fast\n\n0.3 m/s\n nan\n1e308\n 0.3 \ninf\n1e400\n-1e308\n1.5\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 1);
  const Observation obs = robot.execute(request());
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.3);
  EXPECT_DOUBLE_EQ(obs.safety.at(0), 1.5);
  std::size_t complaints = 0;
  const std::string complaint = "; enter one measured value (or 'abort')";
  for (std::size_t p = out.str().find(complaint); p != std::string::npos;
       p = out.str().find(complaint, p + 1)) {
    ++complaints;
  }
  EXPECT_EQ(complaints, 8u) << out.str();
  EXPECT_NE(out.str().find("speed (m/s): expected [-100, 100], got 1e308"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("safety 1: expected [-1000000000, 1000000000], got -1e308"), std::string::npos)
      << out.str();
}

TEST(ManualRobot, SeveralNamedSafetyValues) {
  std::istringstream in("0.1\n1.2\n3.4\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 2, {"p95 force (BW)", "peak torque (Nm)"});
  const Observation obs = robot.execute(request());
  ASSERT_EQ(obs.safety.size(), 2u);
  EXPECT_DOUBLE_EQ(obs.safety[1], 3.4);
  EXPECT_NE(out.str().find("peak torque (Nm): "), std::string::npos);
  EXPECT_THROW(ManualRobot(in, out, 2, {"only one"}), InvalidArgument);
  EXPECT_THROW(ManualRobot(in, out, 0), InvalidArgument);
}

TEST(ManualRobot, AbortIsOkFalse) {
  std::istringstream in("0.1\nabort\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 1);
  const Observation obs = robot.execute(request());
  EXPECT_FALSE(obs.ok);
  EXPECT_TRUE(obs.safety.empty());
  EXPECT_NE(obs.message.find("operator aborted"), std::string::npos);
}

TEST(ManualRobot, EndOfInputIsARobotError) {
  std::istringstream in("0.1\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 1);
  try {
    robot.execute(request());
    FAIL() << "expected a RobotError";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("trial 7: end of input while asking for safety 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(ManualRobot, ARerunSaysWhichGaitAndAsksTheSame) {
  std::istringstream in("0.19\n1.3\nabort\n");
  std::ostringstream out;
  ManualRobot robot(in, out, 1);
  const Observation obs = robot.rerun(RerunRequest{2, 5, true, request()});
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.19);
  EXPECT_DOUBLE_EQ(obs.safety.at(0), 1.3);
  const std::string shown = out.str();
  EXPECT_NE(shown.find("re-validation 2 of 5: trial 7's gait again, cell 1234"), std::string::npos) << shown;
  EXPECT_NE(shown.find("params: [0.125, 0.5]"), std::string::npos) << shown;
  EXPECT_NE(shown.find("not a trial"), std::string::npos) << shown;
  const Observation aborted = robot.rerun(RerunRequest{3, 5, true, request()});
  EXPECT_FALSE(aborted.ok);
  EXPECT_EQ(aborted.message, "operator aborted the re-run");
  EXPECT_THROW(robot.rerun(RerunRequest{4, 5, false, request()}), InvalidArgument) << "no noise-free run";
  try {
    robot.rerun(RerunRequest{4, 5, true, request()});
    FAIL() << "end of input";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("re-run 4 (trial 7's gait): end of input"), std::string::npos)
        << e.what();
  }
}
