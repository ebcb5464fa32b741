#include <gtest/gtest.h>

#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluator.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::icub;

std::vector<double> random_solution(const RobotModel& robot, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(robot.num_params());
  for (double& v : x) v = rng.uniform();
  return x;
}

NoiseConfig some_noise() {
  NoiseConfig n;
  n.initial_joint_std = 0.02;
  n.initial_yaw_std = 0.02;
  n.friction_range = 0.1;
  n.speed_std = 0.05;
  n.safety_std = 0.02;
  return n;
}

TEST(Evaluator, ReferenceGaitCrawlsForward) {
  Evaluator ev(icub());
  const EvaluationResult r = ev.evaluate(icub().config().reference);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_GT(r.speed, 0.1);
  EXPECT_LT(std::fabs(r.lateral_speed), 0.5 * r.speed);
  EXPECT_TRUE(r.reason.empty());
  const double dt = icub().model()->opt.timestep;
  EXPECT_EQ(r.steps, std::llround((icub().config().episode.settle + icub().config().episode.duration) / dt));
  EXPECT_NEAR(r.sim_time, 5.5, 1e-9);
  EXPECT_GT(r.wall_time, 0.0);
  EXPECT_GT(r.physics_time, 0.0);
  EXPECT_LE(r.physics_time, r.wall_time);
  // the time-mean of the summed normal force is one body weight for any periodic gait
  EXPECT_NEAR(r.mean_force, 1.0, 0.05);
  EXPECT_GT(r.peak_force, r.safety);
}

TEST(Evaluator, SameSeedGivesBitIdenticalResultsAndOtherSeedsDiffer) {
  Evaluator a(icub());
  Evaluator b(icub());
  const auto x = icub().config().reference;
  const EvaluationResult r1 = a.evaluate(x, some_noise(), 42);
  a.evaluate(random_solution(icub(), 5), some_noise(), 7);  // reusing an evaluator must not leak state
  const EvaluationResult r2 = a.evaluate(x, some_noise(), 42);
  const EvaluationResult r3 = b.evaluate(x, some_noise(), 42);
  const EvaluationResult r4 = b.evaluate(x, some_noise(), 43);
  EXPECT_EQ(r1.speed, r2.speed);
  EXPECT_EQ(r1.safety, r2.safety);
  EXPECT_EQ(r1.contacts, r2.contacts);
  EXPECT_EQ(r1.speed, r3.speed);
  EXPECT_EQ(r1.safety, r3.safety);
  EXPECT_NE(r1.speed, r4.speed);
  // without noise the seed does not matter
  EXPECT_EQ(a.evaluate(x, {}, 1).speed, a.evaluate(x, {}, 2).speed);
}

// Noise-free episodes after the first copy the settled state (evaluator.hpp): they must equal a
// fresh evaluator's episode exactly, also after noisy episodes and on a damaged model.
TEST(Evaluator, CopiedSettledStateGivesBitIdenticalEpisodes) {
  const auto x = icub().config().reference;
  const ModelPtr damaged = Damage::named(icub(), "locked_hip").apply(icub());
  for (const ModelPtr& model : {ModelPtr(), damaged}) {
    Evaluator reused(icub(), model);
    reused.evaluate(random_solution(icub(), 3));                   // settles and keeps the state
    reused.evaluate(random_solution(icub(), 4), some_noise(), 9);  // noisy: settles on its own
    const EvaluationResult a = reused.evaluate(x);
    const EvaluationResult b = Evaluator(icub(), model).evaluate(x);
    EXPECT_EQ(a.speed, b.speed);
    EXPECT_EQ(a.safety, b.safety);
    EXPECT_EQ(a.peak_force, b.peak_force);
    EXPECT_EQ(a.mean_torque, b.mean_torque);
    EXPECT_EQ(a.lateral_speed, b.lateral_speed);
    EXPECT_EQ(a.contacts, b.contacts);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.valid, b.valid);
  }
}

TEST(Evaluator, ContactsAreFractionsInUnitInterval) {
  Evaluator ev(icub());
  for (std::uint64_t s = 0; s < 6; ++s) {
    const EvaluationResult r = ev.evaluate(random_solution(icub(), s));
    ASSERT_EQ(r.contacts.size(), 4u);
    for (double c : r.contacts) {
      EXPECT_GE(c, 0.0);
      EXPECT_LE(c, 1.0);
    }
  }
  const EvaluationResult still = ev.evaluate(testing::still_controller(icub()));
  for (double c : still.contacts) EXPECT_EQ(c, 1.0);  // all four limbs stay on the floor
}

TEST(Evaluator, StillControllerHasNearZeroSpeed) {
  Evaluator ev(icub());
  const EvaluationResult r = ev.evaluate(testing::still_controller(icub()));
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_LT(std::fabs(r.speed), 0.005);
  EXPECT_NEAR(r.safety, 1.0, 0.05);  // standing still: the force is the weight
}

TEST(Evaluator, SafetySeparatesGentleFromViolentGaits) {
  Evaluator ev(icub());
  // gentle: small amplitudes at the lowest frequency; violent: full amplitudes at the highest.
  std::vector<double> gentle = icub().config().reference;
  std::vector<double> violent = icub().config().reference;
  for (std::size_t j = 0; j < icub().config().joints.size(); ++j) {
    gentle[3 * j] *= 0.3;
    violent[3 * j] = violent[3 * j] > 0 ? 1.0 : 0.0;
  }
  gentle.back() = 0.0;
  violent.back() = 1.0;
  const EvaluationResult g = ev.evaluate(gentle);
  const EvaluationResult v = ev.evaluate(violent);
  ASSERT_TRUE(g.valid) << g.reason;
  ASSERT_TRUE(v.valid) << v.reason;
  EXPECT_LT(g.safety, 1.25);
  EXPECT_GT(v.safety, g.safety + 0.4);
  // and the measure spreads over a range across random gaits (unlike the mean force)
  double lo = 1e9, hi = -1e9;
  for (std::uint64_t s = 0; s < 12; ++s) {
    const EvaluationResult r = ev.evaluate(random_solution(icub(), 100 + s));
    if (!r.valid) continue;
    lo = std::min(lo, r.safety);
    hi = std::max(hi, r.safety);
    EXPECT_NEAR(r.mean_force, 1.0, 0.1);
  }
  EXPECT_GT(hi - lo, 0.3);
}

TEST(Evaluator, DivergingPhysicsIsInvalidAndNeverLooksGood) {
  const RobotModel unstable = RobotModel::load(testing::test_robot_path("quadruped_unstable.yaml"));
  Evaluator ev(unstable);
  std::vector<double> x(unstable.num_params(), 0.8);
  const EvaluationResult r = ev.evaluate(x);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_TRUE(std::isnan(r.speed));
  EXPECT_TRUE(std::isnan(r.safety));
  EXPECT_TRUE(r.to_json()["speed"].is_null());
  EXPECT_LT(r.steps, std::llround(2.3 / unstable.model()->opt.timestep));
}

TEST(Evaluator, FlippedRobotIsInvalidWithAReason) {
  // about 15% of random controllers flip the crawler over; the seeds are fixed, so this is deterministic
  Evaluator ev(icub());
  int flipped = 0;
  for (std::uint64_t s = 0; s < 40 && flipped == 0; ++s) {
    const EvaluationResult r = ev.evaluate(random_solution(icub(), 1000 + s));
    if (r.valid) continue;
    EXPECT_EQ(r.reason.rfind("flipped at t=", 0), 0u) << r.reason;
    EXPECT_TRUE(std::isnan(r.speed));
    EXPECT_TRUE(std::isnan(r.safety));
    EXPECT_FALSE(r.speed > -1e9);  // NaN never compares as good
    for (double c : r.contacts) {
      EXPECT_GE(c, 0.0);
      EXPECT_LE(c, 1.0);
    }
    ++flipped;
  }
  EXPECT_EQ(flipped, 1);
}

TEST(Evaluator, JsonHasTheDocumentedKeys) {
  Evaluator ev(icub());
  const auto j = ev.evaluate(testing::still_controller(icub())).to_json();
  for (const char* key :
       {"speed", "contacts", "safety", "valid", "reason", "steps", "sim_time", "wall_time"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["contacts"].size(), 4u);
}

TEST(Evaluator, DurationOverride) {
  Evaluator ev(icub());
  ev.set_duration(1.0);
  const EvaluationResult r = ev.evaluate(testing::still_controller(icub()));
  EXPECT_NEAR(r.sim_time, 1.5, 1e-9);
  EXPECT_THROW(ev.set_duration(std::nan("")), InvalidArgument);
}

TEST(Evaluator, BadNoiseIsRejected) {
  Evaluator ev(icub());
  NoiseConfig n;
  n.friction_range = 1.5;
  EXPECT_THROW(ev.evaluate(testing::still_controller(icub()), n), InvalidArgument);
  n = NoiseConfig{};
  n.speed_std = -1;
  EXPECT_THROW(ev.evaluate(testing::still_controller(icub()), n), InvalidArgument);
}

}  // namespace
}  // namespace safeite::sim
