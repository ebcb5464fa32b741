#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluator.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::icub;

EvaluationResult run(const Damage& damage, const std::vector<double>& x, Evaluator::StepObserver obs = {}) {
  Evaluator ev(icub(), damage.apply(icub()));
  if (obs) ev.set_step_observer(obs);
  return ev.evaluate(x);
}

TEST(Damage, EveryNamedDamageChangesTheReferenceGait) {
  const auto x = icub().config().reference;
  const EvaluationResult intact = run(Damage(), x);
  ASSERT_TRUE(intact.valid);
  for (const auto& name : {"locked_shoulder", "locked_hip", "locked_shoulder_angled_elbow", "combined"}) {
    const Damage d = Damage::named(icub(), name);
    EXPECT_EQ(d.name(), name);
    const EvaluationResult r = run(d, x);
    ASSERT_TRUE(r.valid) << name << ": " << r.reason;
    // a clear change of outcome: speed drops by at least 0.05 m/s
    EXPECT_LT(r.speed, intact.speed - 0.05) << name;
    EXPECT_NE(r.safety, intact.safety) << name;
  }
}

TEST(Damage, IntactModelIsNeverModified) {
  const mjModel& m = *icub().model();
  const std::vector<mjtNum> range(m.jnt_range, m.jnt_range + 2 * m.njnt);
  const std::vector<mjtNum> gain(m.actuator_gainprm, m.actuator_gainprm + mjNGAIN * m.nu);
  const std::vector<mjtNum> mass(m.body_mass, m.body_mass + m.nbody);
  for (const auto& name : icub().damage_names()) {
    const ModelPtr damaged = Damage::named(icub(), name).apply(icub());
    EXPECT_NE(damaged.get(), icub().model().get());
  }
  const Damage all = Damage::parse(R"(
name: everything
changes:
  - {type: passive_joint, joint: l_elbow}
  - {type: scale_torque, actuator: l_knee, factor: 0.3}
  - {type: remove_segment, body: r_forearm}
  - {type: shorten_segment, body: l_shank, factor: 0.5}
  - {type: lock_joint, joint: r_hip_roll, angle: 0.2}
)",
                                   "inline");
  all.apply(icub());
  EXPECT_EQ(range, std::vector<mjtNum>(m.jnt_range, m.jnt_range + 2 * m.njnt));
  EXPECT_EQ(gain, std::vector<mjtNum>(m.actuator_gainprm, m.actuator_gainprm + mjNGAIN * m.nu));
  EXPECT_EQ(mass, std::vector<mjtNum>(m.body_mass, m.body_mass + m.nbody));
  EXPECT_TRUE(Damage().apply(icub()) == icub().model());
}

TEST(Damage, LockedJointStaysAtItsAngle) {
  const auto x = icub().config().reference;
  for (const auto& [joint, angle] : std::vector<std::pair<std::string, double>>{
           {"r_shoulder_pitch", -1.4}, {"r_elbow", 1.2}, {"l_hip_pitch", 1.0}, {"l_knee", -1.2}}) {
    const Damage d = Damage::parse("name: lock\nchanges:\n  - {type: lock_joint, joint: " + joint +
                                       ", angle: " + std::to_string(angle) + "}\n",
                                   "inline");
    const ModelPtr m = d.apply(icub());
    const int q = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, joint.c_str())];
    double worst = 0.0;
    int steps = 0;
    const EvaluationResult r = run(d, x, [&](const mjModel&, const mjData& data) {
      worst = std::max(worst, std::fabs(data.qpos[q] - angle));
      ++steps;
    });
    EXPECT_GT(steps, 500) << joint << ": " << r.reason;
    EXPECT_LT(worst, 0.02) << joint;  // rad
  }
}

TEST(Damage, EachKindOfChangeAltersTheGait) {
  const auto x = icub().config().reference;
  const EvaluationResult intact = run(Damage(), x);
  for (const std::string change :
       {"{type: passive_joint, joint: l_knee}",
        "{type: scale_torque, actuator: l_shoulder_pitch, factor: 0.1}",
        "{type: remove_segment, body: l_forearm}", "{type: shorten_segment, body: r_shank, factor: 0.4}"}) {
    const Damage d = Damage::parse("name: x\nchanges:\n  - " + change + "\n", "inline");
    const EvaluationResult r = run(d, x);
    EXPECT_TRUE(r.speed != intact.speed || r.safety != intact.safety || !r.valid) << change;
  }
}

TEST(Damage, RemovedSegmentNoLongerTouchesTheGround) {
  const Damage d =
      Damage::parse("name: x\nchanges:\n  - {type: remove_segment, body: l_forearm}\n", "inline");
  const ModelPtr m = d.apply(icub());
  const int hand = mj_name2id(m.get(), mjOBJ_GEOM, "l_hand");
  EXPECT_EQ(m->geom_contype[hand], 0);
  EXPECT_LT(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "l_forearm")], 0.01);
  const EvaluationResult r = run(d, testing::still_controller(icub()));
  EXPECT_LT(r.contacts[0], 1.0);  // left arm group: upper arm may still touch, forearm/hand cannot
}

TEST(Damage, BadSpecsAreConfigErrors) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    try {
      Damage::parse(text, "spec.yaml").apply(icub());
      ADD_FAILURE() << "expected an error for: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("spec.yaml"), std::string::npos) << e.what();
    }
  };
  expect_error("name: x\nchanges:\n  - {type: lock_joint, joint: l_wing, angle: 0}\n",
               "unknown joint 'l_wing'");
  expect_error("name: x\nchanges:\n  - {type: melt, joint: l_elbow}\n", "unknown damage type 'melt'");
  expect_error("name: x\nchanges:\n  - {type: lock_joint, joint: l_elbow, angle: 3.0}\n", "outside joint");
  expect_error("name: x\nchanges:\n  - {type: scale_torque, actuator: l_elbow, factor: -1}\n", "factor");
  expect_error("name: x\nchanges:\n  - {type: remove_segment, body: l_tail}\n", "unknown body 'l_tail'");
  expect_error("name: x\nchanges:\n  - {type: lock_joint, joint: l_elbow, angel: 0.5}\n", "angel");
  expect_error("name: x\nchanges: []\n", "at least one change");
  expect_error("name: x\nchanges: [\n", "malformed YAML");
  EXPECT_THROW(Damage::named(icub(), "broken_wing"), ConfigError);
  EXPECT_THROW(Damage::load_file("/nonexistent/damage.yaml"), ConfigError);
  EXPECT_TRUE(Damage::named(icub(), "intact").empty());
}

TEST(Damage, LoadsFromAFilePath) {
  const Damage d = Damage::named(icub(), testing::source_path("configs/damages/locked_hip.yaml"));
  EXPECT_EQ(d.name(), "locked_hip");
  ASSERT_EQ(d.changes().size(), 1u);
  EXPECT_EQ(d.changes()[0].kind, Damage::Kind::kLockJoint);
  EXPECT_EQ(d.changes()[0].target, "l_hip_pitch");
}

}  // namespace
}  // namespace safeite::sim
