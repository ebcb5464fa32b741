// The damaged simulated robot behind ite::Robot, on the built-in crawler (MuJoCo: label sim).
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/measures.hpp"
#include "safeite/pipeline/sim_robot.hpp"

namespace safeite::pipeline {
namespace {

TEST(SimRobotOnTheCrawler, ATrialIsOneEpisodeOfTheDamagedModelWithTheTrialsNoise) {
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  const sim::Damage damage = sim::Damage::named(robot, "locked_hip");
  const std::vector<double> params(robot.num_params(), 0.5);
  SimRobot sim_robot(robot, damage, {"safety", "peak_force"}, {1.5, 3.0}, robot.config().noise, 11, 1.0);
  EXPECT_EQ(sim_robot.name(), "sim " + robot.name() + " (" + damage.name() + ")");
  const ite::Observation o = sim_robot.execute({2, 7, params, {}});

  // The same episode straight from the simulator: trial 2's noise, 1 s.
  sim::ThreadedEvaluator batch(robot, damage, 1);
  batch.set_duration(1.0);
  const sim::EvaluationResult r = batch.evaluate({params}, 2, robot.config().noise, 11).front();
  ASSERT_TRUE(o.ok);
  if (r.valid) {
    EXPECT_EQ(o.speed, r.speed);
    EXPECT_EQ(o.safety, (std::vector<double>{r.safety, measure_of(r, robot, "peak_force")}));
  } else {
    EXPECT_EQ(o.safety, (std::vector<double>{3.0, 6.0})) << "a fallen robot reports 2 x each threshold";
  }
  EXPECT_THROW(sim_robot.execute({0, 7, params, {}}), InvalidArgument) << "trials count from 1";
  EXPECT_THROW(SimRobot(robot, damage, {"safety"}, {1.5, 3.0}, {}, 0), InvalidArgument)
      << "one threshold each";
}

TEST(SimRobotOnTheCrawler, AReRunDrawsItsOwnNoiseOrNone) {
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  const sim::Damage damage = sim::Damage::named(robot, "locked_hip");
  const std::vector<double> params(robot.num_params(), 0.5);
  SimRobot sim_robot(robot, damage, {"safety"}, {1.5}, robot.config().noise, 11, 1.0);
  const ite::TrialRequest gait{2, 7, params, {}};
  const ite::Observation trial = sim_robot.execute(gait);
  const ite::Observation noisy1 = sim_robot.rerun({1, 3, true, gait});
  const ite::Observation noisy2 = sim_robot.rerun({2, 3, true, gait});
  const ite::Observation clean = sim_robot.rerun({3, 3, false, gait});

  sim::ThreadedEvaluator batch(robot, damage, 1);
  batch.set_duration(1.0);
  auto speed_of = [&](std::uint64_t index, const sim::NoiseConfig& noise) {
    const sim::EvaluationResult r = batch.evaluate({params}, index, noise, 11).front();
    return r.valid ? r.speed : 0.0;
  };
  EXPECT_EQ(noisy1.speed, speed_of(rerun_evaluation_index(1), robot.config().noise))
      << "mix_seed(seed, 2^32 + 1)";
  EXPECT_EQ(noisy2.speed, speed_of(rerun_evaluation_index(2), robot.config().noise));
  EXPECT_EQ(clean.speed, speed_of(0, sim::NoiseConfig{})) << "no noise at all";
  EXPECT_NE(noisy1.speed, trial.speed) << "a re-run does not repeat the trial's noise";
  EXPECT_NE(noisy1.speed, noisy2.speed);
  EXPECT_EQ(sim_robot.rerun({1, 3, true, gait}).speed, noisy1.speed)
      << "re-run k is the same on every resume";
  EXPECT_EQ(sim_robot.rerun({3, 3, false, gait}).speed, clean.speed);
  EXPECT_THROW(sim_robot.rerun({4, 3, true, gait}), InvalidArgument) << "beyond the plan";
}

}  // namespace
}  // namespace safeite::pipeline
