// The hexapod (configs/hexapod.yaml, models/hexapod.xml): a second robot with the Nature square-wave
// controller, from files only. It loads, its controller follows the Nature code's signals, the
// reference tripod gait walks forward and every named damage changes that gait's outcome.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <regex>

#include "safeite/core/error.hpp"
#include "safeite/sim/controller.hpp"
#include "safeite/sim/threaded_evaluator.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

const RobotModel& hexapod() {
  static const RobotModel robot = RobotModel::load(testing::source_path("configs/hexapod.yaml"));
  return robot;
}

// The documented threshold (docs/robot.md): the tripod walks faster than this (it does ~0.27 m/s).
constexpr double kReferenceMinSpeed = 0.15;  // m/s

TEST(Hexapod, LoadsWithTheNatureLayout) {
  const RobotModel& r = hexapod();
  const RobotConfig& c = r.config();
  EXPECT_EQ(c.joints.size(), 18u);
  EXPECT_EQ(c.controller.kind, ControllerConfig::Kind::kSquareWave);
  EXPECT_EQ(c.controller.signals.size(), 12u);
  EXPECT_EQ(r.num_params(), 36u);
  EXPECT_EQ(r.num_contact_groups(), 6u);
  EXPECT_EQ(c.reference.size(), 36u);
  EXPECT_GE(r.damage_names().size(), 11u);
  // every lift signal drives the femur and the tibia with opposite scales
  for (std::size_t s = 1; s < c.controller.signals.size(); s += 2) {
    const auto& d = c.controller.signals[s].drives;
    ASSERT_EQ(d.size(), 2u) << c.controller.signals[s].name;
    EXPECT_DOUBLE_EQ(d[0].scale, -d[1].scale);
  }
  EXPECT_NEAR(r.body_weight() / 9.81, 2.4, 0.05);  // kg, docs/robot.md
}

TEST(SquareWave, FollowsTheNatureSignal) {
  // no smoothing: exactly +a for floor(N d) samples then -a, shifted by floor(N p)
  auto w = PeriodicController::square_wave(0.8, 0.0, 0.3, 100, 0.0);
  EXPECT_EQ(std::count(w.begin(), w.end(), 0.8), 30);
  EXPECT_EQ(w[0], 0.8);
  EXPECT_EQ(w[30], -0.8);
  const auto shifted = PeriodicController::square_wave(0.8, 0.25, 0.3, 100, 0.0);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(shifted[i], w[(i + 25) % 100]);
  // smoothing keeps the mean (a normalised circular kernel) and the bounds, and rounds the edges
  const auto s = PeriodicController::square_wave(0.8, 0.0, 0.3, 100, 0.1);
  EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0), std::accumulate(w.begin(), w.end(), 0.0), 1e-9);
  for (double v : s) EXPECT_LE(std::fabs(v), 0.8 + 1e-12);
  EXPECT_GT(s[29], -0.8 + 0.1);
  EXPECT_LT(s[29], 0.8 - 0.1);
  EXPECT_NEAR(s[15], 0.8, 1e-9);  // far from the edges the wave is flat
  // duty cycle 1: always +a
  for (double v : PeriodicController::square_wave(0.5, 0.7, 1.0, 100, 0.1)) EXPECT_NEAR(v, 0.5, 1e-12);
}

TEST(SquareWave, TargetsHoldEachSampleAndTheTibiaMirrorsTheFemur) {
  const RobotConfig& c = hexapod().config();
  const PeriodicController pc(c, c.reference);
  std::vector<double> ctrl(hexapod().model()->nu, 0.0), later(ctrl);
  const auto& lift = c.controller.signals[1].drives;  // left front femur and tibia
  const int femur = c.joints[lift[0].joint].actuator_id;
  const int tibia = c.joints[lift[1].joint].actuator_id;
  pc.targets(0.0, ctrl.data());
  EXPECT_EQ(ctrl[femur], 0.0);  // the ramp starts at the posture
  pc.targets(2.0, ctrl.data());
  pc.targets(2.0 + 0.009, later.data());  // same sample (100 per second)
  EXPECT_EQ(ctrl, later);
  EXPECT_NE(ctrl[femur], 0.0);
  EXPECT_DOUBLE_EQ(ctrl[femur], -ctrl[tibia]);
  const auto wave = PeriodicController::square_wave(c.reference[3], c.reference[4], c.reference[5], 100, 0.1);
  EXPECT_NEAR(ctrl[femur], lift[0].scale * wave[0], 1e-12);  // t = 2 s: sample 0 of the period
}

TEST(Hexapod, ReferenceTripodWalksForward) {
  Evaluator ev(hexapod());
  const EvaluationResult r = ev.evaluate(hexapod().config().reference);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_GT(r.speed, kReferenceMinSpeed);
  EXPECT_LT(std::fabs(r.lateral_speed), 0.5 * r.speed);
  for (double duty : r.contacts) {  // every leg both steps and stands
    EXPECT_GT(duty, 0.05);
    EXPECT_LT(duty, 0.95);
  }
  // standing still: every foot on the floor all the time, no motion
  std::vector<double> still(36, 0.0);
  for (std::size_t s = 0; s < 12; ++s) still[3 * s + 2] = 0.5;
  const EvaluationResult st = ev.evaluate(still);
  ASSERT_TRUE(st.valid) << st.reason;
  EXPECT_LT(std::fabs(st.speed), 0.005);
  for (double duty : st.contacts) EXPECT_EQ(duty, 1.0);
}

TEST(Hexapod, EveryDamageChangesTheReferenceGait) {
  const RobotModel& robot = hexapod();
  ThreadedEvaluator intact_batch(robot, Damage(), 1);
  const EvaluationResult intact = intact_batch.evaluate({robot.config().reference})[0];
  for (const auto& name : robot.damage_names()) {
    ThreadedEvaluator batch(robot, Damage::named(robot, name), 2);
    const EvaluationResult r = batch.evaluate({robot.config().reference})[0];
    const bool differs = !r.valid || r.speed != intact.speed || r.contacts != intact.contacts;
    EXPECT_TRUE(differs) << name;
    if (name.rfind("removed_", 0) == 0) {
      // the removed leg never touches the floor, whatever happens to the rest
      const std::string leg = name.substr(8);
      const auto& g = robot.config().contact_groups;
      const auto it = std::find_if(g.begin(), g.end(), [&](const ContactGroup& c) { return c.name == leg; });
      ASSERT_NE(it, g.end()) << name;
      EXPECT_EQ(r.contacts[it - g.begin()], 0.0) << name;
    }
  }
}

// The hexapod YAML with one edit, written where its relative paths still resolve.
std::string edited_hexapod(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = io::read_file(testing::source_path("configs/hexapod.yaml"));
  const auto pos = text.find(from);
  if (pos == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not in the YAML");
  text.replace(pos, from.size(), to);
  text = std::regex_replace(text, std::regex("\\.\\./models/"), testing::source_path("models/"));
  text = std::regex_replace(text, std::regex("damages/hexapod/"),
                            testing::source_path("configs/damages/hexapod/"));
  return testing::write_temp(name, text);
}

void expect_config_error(const std::string& path, const std::string& fragment) {
  try {
    RobotModel::load(path);
    ADD_FAILURE() << "expected ConfigError mentioning '" << fragment << "'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Hexapod, BadControllerSectionsNameTheProblem) {
  expect_config_error(edited_hexapod("hx_type.yaml", "type: square_wave", "type: triangle"),
                      "unknown controller type 'triangle'");
  expect_config_error(edited_hexapod("hx_joint.yaml", "{lf_coxa: 0.3927}", "{lf_coax: 0.3927}"),
                      "joint 'lf_coax' is not in `joints`");
  expect_config_error(
      edited_hexapod("hx_undriven.yaml", "{lf_femur: 0.7854, lf_tibia: -0.7854}", "{lf_femur: 0.7854}"),
      "joint 'lf_tibia' is driven by no signal");
  expect_config_error(edited_hexapod("hx_twice.yaml", "{lm_coxa: 0.3927}", "{lf_coxa: 0.3927}"),
                      "driven by two signals");
  expect_config_error(edited_hexapod("hx_freq.yaml", "frequency: 1.0", "frequency: -1"),
                      "controller.frequency: expected (0, 100], got -1");
  expect_config_error(edited_hexapod("hx_top.yaml", "ground_geoms:", "frequency: [0.5, 1.5]\nground_geoms:"),
                      "controller.frequency");
  expect_config_error(edited_hexapod("hx_smooth.yaml", "smoothing: 0.1", "smoothing: 0.7"), "smoothing");
  expect_config_error(edited_hexapod("hx_ref.yaml", "reference: [1.0,", "reference: ["),
                      "expected 36 values (amplitude, phase, duty cycle for each of 12 signals)");
  try {
    PeriodicController(hexapod().config(), std::vector<double>(37, 0.5));
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("expected 36 values"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safeite::sim
