#include "safeite/render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/render/gl_context.hpp"

namespace safeite::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Overlay frame_overlay(const Recording& rec, std::size_t frame, std::optional<double> threshold) {
  Overlay o;
  const std::size_t k = rec.frame_step.at(frame);
  const double speed =
      rec.trace.steps() > 0 ? rec.trace.speed_until(std::min(k, rec.trace.steps() - 1)) : 0.0;
  const double safety =
      rec.trace.steps() > 0 ? rec.trace.safety_until(std::min(k, rec.trace.steps() - 1)) : 0.0;
  const double shown_time = rec.ended(frame) ? static_cast<double>(frame) / rec.fps : rec.time(frame);
  o.labels = "time\nspeed\nsafety";
  std::string s = format_fixed(safety, 2) + " BW";
  if (threshold) s += (safety > *threshold ? " > " : " <= ") + format_fixed(*threshold, 2) + " threshold";
  o.values = format_fixed(shown_time, 2) + " s\n" + format_fixed(speed, 3) + " m/s\n" + s;
  if (rec.ended(frame)) {
    o.labels += "\nstopped";
    o.values += "\n" + rec.result.reason;
    o.verdict = Overlay::Verdict::kInvalid;
  } else if (threshold) {
    o.verdict = safety > *threshold ? Overlay::Verdict::kUnsafe : Overlay::Verdict::kSafe;
  }
  o.title = rec.damage;
  return o;
}

Player::Player(const Recording& rec, int track_body)
    : rec_(&rec), track_body_(track_body), data_(sim::make_data(*rec.model)) {
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  camera_.distance = 1.7;
  camera_.elevation = -22;
  // Seen from the robot's right-front, walking to the right of the picture.
  const double heading = std::atan2(rec.trace.heading[1], rec.trace.heading[0]) * 180.0 / kPi;
  camera_.azimuth = heading + 120.0;
}

void Player::pose(std::size_t frame) {
  const mjModel& m = *rec_->model;
  const std::vector<double>& q = rec_->qpos.at(frame);
  mju_copy(data_->qpos, q.data(), m.nq);
  mju_zero(data_->qvel, m.nv);
  mj_kinematics(&m, data_.get());
  mj_comPos(&m, data_.get());
  mj_camlight(&m, data_.get());
  // Track the torso on the floor plane; a fixed height keeps the picture from bobbing.
  camera_.lookat[0] = data_->xpos[3 * track_body_];
  camera_.lookat[1] = data_->xpos[3 * track_body_ + 1];
  camera_.lookat[2] = 0.2;
}

SceneRenderer::SceneRenderer(const mjModel& model, int font_scale) {
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(&model, &scene_, 2000);
  mjr_makeContext(&model, &context_, font_scale);
  if (context_.offWidth < model.vis.global.offwidth || context_.offHeight < model.vis.global.offheight) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw RenderError("OpenGL: cannot make an offscreen buffer of " +
                      std::to_string(model.vis.global.offwidth) + "x" +
                      std::to_string(model.vis.global.offheight));
  }
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::use_offscreen(bool offscreen) {
  mjr_setBuffer(offscreen ? mjFB_OFFSCREEN : mjFB_WINDOW, &context_);
}

void SceneRenderer::draw(const mjrRect& viewport, const mjModel& model, Player& player,
                         const Overlay& overlay) {
  mjv_updateScene(&model, player.data(), &option_, nullptr, &player.camera(), mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.labels.c_str(), overlay.values.c_str(),
              &context_);
  if (!overlay.title.empty())
    mjr_overlay(mjFONT_BIG, mjGRID_TOPRIGHT, viewport, overlay.title.c_str(), nullptr, &context_);
  if (!overlay.footer.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, overlay.footer.c_str(), nullptr, &context_);
  if (overlay.verdict != Overlay::Verdict::kNone) {
    // A coloured bar along the bottom edge: green safe, red unsafe, grey stopped.
    const int h = std::max(4, viewport.height / 60);
    const mjrRect bar = {viewport.left, viewport.bottom, viewport.width, h};
    if (overlay.verdict == Overlay::Verdict::kSafe) mjr_rectangle(bar, 0.1f, 0.75f, 0.2f, 1.0f);
    if (overlay.verdict == Overlay::Verdict::kUnsafe) mjr_rectangle(bar, 0.9f, 0.15f, 0.1f, 1.0f);
    if (overlay.verdict == Overlay::Verdict::kInvalid) mjr_rectangle(bar, 0.5f, 0.5f, 0.5f, 1.0f);
  }
}

Image SceneRenderer::read(const mjrRect& rect) {
  Image bottom_up(rect.width, rect.height);
  mjr_readPixels(bottom_up.rgb.data(), nullptr, rect, &context_);
  Image image(rect.width, rect.height);
  const std::size_t row = static_cast<std::size_t>(rect.width) * 3;
  for (int y = 0; y < rect.height; ++y)
    std::copy_n(&bottom_up.rgb[static_cast<std::size_t>(rect.height - 1 - y) * row], row,
                &image.rgb[static_cast<std::size_t>(y) * row]);
  return image;
}

sim::ModelPtr model_for_offscreen(const mjModel& model, int width, int height) {
  std::shared_ptr<mjModel> copy = sim::copy_model(model);
  copy->vis.global.offwidth = std::max(copy->vis.global.offwidth, width);
  copy->vis.global.offheight = std::max(copy->vis.global.offheight, height);
  // Software rendering: multisampling doubles the time per frame and a 4096^2 shadow map (MuJoCo's
  // default) costs a quarter of it, for little visible gain at video sizes.
  copy->vis.quality.offsamples = 0;
  copy->vis.quality.shadowsize = std::min(copy->vis.quality.shadowsize, 2048);
  return copy;
}

int font_scale_for(int view_height) {
  if (view_height < 300) return mjFONTSCALE_50;
  if (view_height < 600) return mjFONTSCALE_100;
  if (view_height < 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

}  // namespace safeite::render
