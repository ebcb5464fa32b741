#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/sim/robot_model.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::edited_icub;
using testing::expect_config_error;
using testing::icub;
using testing::write_temp;

TEST(RobotModel, IcubModelLoads) {
  const RobotModel& r = icub();
  EXPECT_EQ(r.name(), "icub_crawler");
  EXPECT_EQ(r.config().joints.size(), 12u);
  EXPECT_EQ(r.num_params(), 37u);
  EXPECT_EQ(r.num_contact_groups(), 4u);
  EXPECT_EQ(r.config().reference.size(), r.num_params());
  const double mass = r.body_weight() / 9.81;
  EXPECT_GT(mass, 22.0);
  EXPECT_LT(mass, 33.0);
  EXPECT_LE(r.model()->opt.timestep, 0.005);
  EXPECT_GE(r.keyframe_id(), 0);
  EXPECT_EQ(r.hash().size(), 16u);
  EXPECT_EQ(r.damage_names().size(), 4u);
}

TEST(RobotModel, AtLeastThreeJointsPerLimbWithTorqueLimits) {
  const RobotModel& r = icub();
  const mjModel& m = *r.model();
  for (const char* name :
       {"l_shoulder_pitch", "l_shoulder_roll", "l_elbow", "r_shoulder_pitch", "r_shoulder_roll", "r_elbow",
        "l_hip_pitch", "l_hip_roll", "l_knee", "r_hip_pitch", "r_hip_roll", "r_knee"}) {
    const int a = mj_name2id(&m, mjOBJ_ACTUATOR, name);
    ASSERT_GE(a, 0) << name;
    EXPECT_TRUE(m.actuator_forcelimited[a]) << name;
    EXPECT_GE(m.actuator_forcerange[2 * a + 1], 10.0) << name;
    EXPECT_LE(m.actuator_forcerange[2 * a + 1], 60.0) << name;
  }
}

TEST(RobotModel, StandingHeightIsIcubLike) {
  // Joint value 0 is the standing pose: stand the robot up and measure head top minus lowest foot point.
  const RobotModel& r = icub();
  const mjModel& m = *r.model();
  DataPtr d = make_data(m);
  for (int i = 0; i < m.nq; ++i) d->qpos[i] = 0;
  d->qpos[3] = 1;  // upright root quaternion
  mj_kinematics(&m, d.get());
  const int head = mj_name2id(&m, mjOBJ_GEOM, "head");
  const int foot = mj_name2id(&m, mjOBJ_GEOM, "l_foot");
  const double top = d->geom_xpos[3 * head + 2] + m.geom_size[3 * head];
  const double bottom = d->geom_xpos[3 * foot + 2] - m.geom_size[3 * foot] - m.geom_size[3 * foot + 1];
  EXPECT_GT(top - bottom, 0.9);
  EXPECT_LT(top - bottom, 1.05);
}

TEST(RobotModel, InitialPostureHasHandsAndKneesOnTheFloor) {
  const RobotModel& r = icub();
  const mjModel& m = *r.model();
  DataPtr d = make_data(m);
  mj_resetDataKeyframe(&m, d.get(), r.keyframe_id());
  for (int i = 0; i < 200; ++i) {
    for (const auto& j : r.config().joints) d->ctrl[j.actuator_id] = j.posture;
    mj_step(&m, d.get());
  }
  std::vector<int> touching(4, 0);
  for (int c = 0; c < d->ncon; ++c) {
    for (int g : {d->contact[c].geom1, d->contact[c].geom2}) {
      if (r.geom_group()[g] >= 0) touching[r.geom_group()[g]] = 1;
    }
  }
  EXPECT_EQ(touching, std::vector<int>({1, 1, 1, 1}));
}

TEST(RobotModel, MissingFileIsConfigError) {
  EXPECT_THROW(RobotModel::load("/nonexistent/robot.yaml"), ConfigError);
}

TEST(RobotModel, EditedCopyStillLoads) {
  EXPECT_NO_THROW(RobotModel::load(edited_icub("same.yaml", "name: icub_crawler", "name: icub_crawler")));
}

TEST(RobotModel, BadInputsNameFileAndProblem) {
  expect_config_error(edited_icub("bad_yaml.yaml", "joints:", "joints: [oops"), "malformed YAML");
  expect_config_error(edited_icub("bad_joint.yaml", "{name: l_elbow,", "{name: l_elbo,"),
                      "unknown joint 'l_elbo'");
  expect_config_error(edited_icub("bad_geom.yaml", "l_forearm, l_hand", "l_forearm, l_palm"),
                      "unknown geom 'l_palm'");
  expect_config_error(edited_icub("bad_body.yaml", "speed_body: torso", "speed_body: chassis"),
                      "unknown body 'chassis'");
  expect_config_error(edited_icub("bad_type.yaml", "amplitude: 0.45", "amplitude: big"),
                      "joints[0].amplitude: expected [0, 100], got 'big'");
  expect_config_error(edited_icub("bad_range.yaml", "frequency: [0.5, 1.5]", "frequency: [1.5, 0.5]"),
                      "frequency");
  expect_config_error(edited_icub("bad_neg.yaml", "amplitude: 0.45", "amplitude: -0.45"), "amplitude");
  expect_config_error(edited_icub("bad_key.yaml", "speed_body:", "sped_body: torso\nspeed_body:"),
                      "sped_body");
  expect_config_error(edited_icub("bad_model.yaml", "../models/icub_crawler.xml", "../models/nothing.xml"),
                      "not found");
  expect_config_error(edited_icub("bad_ref.yaml", "reference: [0.7,", "reference: ["), "expected 37 values");
}

TEST(RobotModel, EpisodeLengthsAreBoundedInSecondsAndInSteps) {
  expect_config_error(edited_icub("long.yaml", "duration: 5.0", "duration: 1e300"),
                      "episode.duration: expected (0, 3600], got 1e300");
  expect_config_error(edited_icub("settle.yaml", "settle: 0.5", "settle: 1e9"),
                      "episode.settle: expected [0, 3600], got 1e9");
  EXPECT_NO_THROW(check_episode_steps("x", 3600, 0.002));
  try {
    check_episode_steps("episode.duration", 3600, 1e-5);
    ADD_FAILURE() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "episode.duration: 3600 s at the model's timestep of 1e-05 s is 360000000 physics steps, "
                 "more than the 100000000 an episode may have");
  }
  // A model whose timestep makes the robot file's episode too many steps is refused at load.
  std::string mjcf = io::read_file(testing::source_path("models/icub_crawler.xml"));
  mjcf.replace(mjcf.find("timestep=\"0.005\""), 16, "timestep=\"1e-9\"");
  const std::string model = write_temp("tiny_step.xml", mjcf);
  expect_config_error(edited_icub("tiny_step.yaml", "../models/icub_crawler.xml", model),
                      "episode.duration: 5 s at the model's timestep of 1e-09 s is 5000000000 physics steps");
}

}  // namespace
}  // namespace safeite::sim
