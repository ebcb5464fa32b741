// sim::StepTrace: the optional per-step record of an episode agrees with the evaluator's measures,
// and recording it changes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "safeite/sim/evaluator.hpp"
#include "safeite/sim/step_trace.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

TEST(StepTrace, AgreesWithTheMeasuresAndChangesNothing) {
  const RobotModel& robot = testing::icub();
  Evaluator plain(robot);
  const EvaluationResult without = plain.evaluate(robot.config().reference);

  Evaluator traced(robot);
  StepTrace trace;
  traced.set_trace(&trace);
  const EvaluationResult with = traced.evaluate(robot.config().reference);
  ASSERT_TRUE(with.valid);
  EXPECT_EQ(with.speed, without.speed);
  EXPECT_EQ(with.safety, without.safety);
  EXPECT_EQ(with.contacts, without.contacts);

  const std::size_t n = trace.steps();
  ASSERT_EQ(n, 1000u);  // 5 s at dt = 0.005
  EXPECT_EQ(trace.groups.size(), robot.num_contact_groups());
  EXPECT_EQ(trace.touching.size(), n * trace.groups.size());
  EXPECT_NEAR(trace.speed_until(n - 1), with.speed, 1e-12);
  EXPECT_NEAR(trace.safety_until(n - 1), with.safety, 1e-12);
  for (std::size_t g = 0; g < trace.groups.size(); ++g) {
    double touching = 0;
    for (std::size_t k = 0; k < n; ++k) touching += trace.touching[k * trace.groups.size() + g];
    EXPECT_NEAR(touching / static_cast<double>(n), with.contacts[g], 1e-12) << trace.groups[g];
  }
  // The time-mean of the summed normal force is about one body weight (docs/robot.md).
  double mean = 0;
  for (double f : trace.force) mean += f / trace.body_weight;
  EXPECT_NEAR(mean / static_cast<double>(n), with.mean_force, 1e-9);

  const nlohmann::json j = trace.to_json();
  EXPECT_EQ(j["force_bw"].size(), n);
  EXPECT_EQ(j["contacts"]["left_arm"].get<std::string>().size(), n);

  // A second episode starts a fresh trace; switching it off stops recording.
  traced.evaluate(testing::still_controller(robot));
  ASSERT_EQ(trace.steps(), n);
  const double still_speed = trace.speed_until(n - 1);
  EXPECT_LT(std::fabs(still_speed), 0.02);
  traced.set_trace(nullptr);
  traced.evaluate(robot.config().reference);
  EXPECT_EQ(trace.speed_until(n - 1), still_speed);
}

}  // namespace
}  // namespace safeite::sim
