// safeite::render at the library level: a headless render of a few frames is not blank, the robot
// is visible (the pixels differ from the empty scene where the torso projects), renders are
// byte-identical, and recordings follow the episode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/render/gait_video.hpp"
#include "safeite/render/gl_context.hpp"
#include "safeite/render/image.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/render/scene_renderer.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace safeite::render {
namespace {

const sim::RobotModel& icub() {
  static const sim::RobotModel robot =
      sim::RobotModel::load(std::string(SAFEITE_SOURCE_DIR) + "/configs/icub_crawler.yaml");
  return robot;
}

// Mean absolute difference of two images over the square of half-size r around the centre.
double centre_difference(const Image& a, const Image& b, int r) {
  double sum = 0;
  int n = 0;
  for (int y = a.height / 2 - r; y < a.height / 2 + r; ++y) {
    for (int x = a.width / 2 - r; x < a.width / 2 + r; ++x, ++n) {
      for (int c = 0; c < 3; ++c) sum += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
    }
  }
  return sum / (3.0 * n);
}

TEST(Recording, FramesFollowTheEpisode) {
  const Recording rec = record_gait(icub(), sim::Damage(), icub().config().reference, {1.0, 10.0});
  ASSERT_EQ(rec.frames(), 11u);  // t = 0, 0.1, ..., 1.0
  EXPECT_EQ(rec.live_frames, 11u);
  EXPECT_NEAR(rec.time(10), 1.0, 1e-9);
  EXPECT_NEAR(rec.time(5), 0.5, 1e-9);
  EXPECT_EQ(rec.trace.steps(), 200u);
  EXPECT_NEAR(rec.trace.speed_until(199), rec.result.speed, 1e-12);
  EXPECT_NE(rec.qpos[0], rec.qpos[10]);
  EXPECT_THROW(record_gait(icub(), sim::Damage(), icub().config().reference, {1.0, 0.0}), InvalidArgument);
  EXPECT_THROW(record_gait(icub(), sim::Damage(), icub().config().reference, {0.001, 10.0}), InvalidArgument);
  EXPECT_THROW(record_gait(icub(), sim::Damage(), {0.5}, {1.0, 10.0}), InvalidArgument);
}

// A recording across a gap profile runs on the gap's model with its latency, the title naming both.
TEST(Recording, AcrossAGapTheTitleNamesItAndTheEpisodeIsTheEvaluators) {
  const sim::GapProfile gap =
      sim::GapProfile::parse("name: slow\nlatency: {steps: 3}\nmass: {scale: 1.2}\n", "g");
  const sim::Damage damage = sim::Damage::named(icub(), "locked_hip").with_gap(gap);
  const Recording rec = record_gait(icub(), damage, icub().config().reference, {1.0, 10.0});
  EXPECT_EQ(rec.damage, "locked_hip + slow");
  sim::ThreadedEvaluator batch(icub(), damage, 1);
  batch.set_duration(1.0);
  EXPECT_EQ(rec.result.speed, batch.evaluate({icub().config().reference}).front().speed);
  EXPECT_DOUBLE_EQ(rec.model->body_mass[1],
                   1.2 * sim::Damage::named(icub(), "locked_hip").apply(icub())->body_mass[1]);
}

TEST(Render, RobotIsVisibleAndRendersAreIdentical) {
  const Recording rec = record_gait(icub(), sim::Damage(), icub().config().reference, {0.5, 10.0});
  const int w = 160, h = 120;
  HeadlessContext context;
  const sim::ModelPtr model = model_for_offscreen(*rec.model, w, h);
  SceneRenderer renderer(*model, font_scale_for(h));
  renderer.use_offscreen(true);
  Player player(rec, icub().speed_body_id());
  auto render = [&](std::size_t frame, bool empty) {
    player.pose(frame);
    if (empty) {  // the same camera, the robot moved 100 m away: the empty scene
      player.data()->qpos[0] += 100.0;
      mj_kinematics(rec.model.get(), player.data());
    }
    renderer.draw({0, 0, w, h}, *rec.model, player, Overlay{});
    return renderer.read({0, 0, w, h});
  };
  const Image robot = render(3, false);
  const Image empty = render(3, true);
  // Not blank: many distinct colours, not one flat fill.
  std::size_t differing = 0;
  for (std::size_t i = 3; i < robot.rgb.size(); i += 3) differing += robot.rgb[i] != robot.rgb[0];
  EXPECT_GT(differing, robot.rgb.size() / 3 / 4);
  // The camera looks at the torso, so the torso projects to the centre of the picture.
  EXPECT_GT(centre_difference(robot, empty, 10), 20.0);
  EXPECT_EQ(robot.rgb, render(3, false).rgb);
  EXPECT_NE(robot.rgb, render(5, false).rgb);  // the robot moves
  EXPECT_EQ(encode_png(robot), encode_png(render(3, false)));
}

TEST(Render, PngStillRoundTripsAndIsDeterministic) {
  const Recording rec = record_gait(icub(), sim::Damage(), icub().config().reference, {0.3, 10.0});
  VideoRequest request;
  request.views = {&rec};
  request.width = 96;
  request.height = 64;
  request.threshold = 1.5;
  const std::string dir = std::string(SAFEITE_BINARY_DIR) + "/test_render_tmp";
  io::make_directories(dir);
  const VideoStats stats = write_video(icub(), request, dir + "/a.png");
  write_video(icub(), request, dir + "/b.png");
  EXPECT_EQ(stats.frames, 1u);
  EXPECT_EQ(io::read_file(dir + "/a.png"), io::read_file(dir + "/b.png"));
  const Image image = read_png(dir + "/a.png");
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 64);
  EXPECT_THROW(write_video(icub(), request, dir + "/a.avi"), InvalidArgument);
  EXPECT_THROW(write_video(icub(), request, dir + "/no/such/dir/a.png"), IoError);
}

TEST(Render, SizeParsing) {
  int w = 0, h = 0;
  parse_size("640x480", "--size", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  for (const char* bad : {"640", "640x", "x480", "10x10", "640x480x2", "axb", "640x-4", "99999x480"})
    EXPECT_THROW(parse_size(bad, "--size", w, h), InvalidArgument) << bad;
}

}  // namespace
}  // namespace safeite::render
