#pragma once
// MuJoCo's renderer (mjv/mjr) for one or more views of robots, with the overlay of a gait: time,
// speed so far, and the safety measure so far against the map's threshold. Needs a current OpenGL
// context (HeadlessContext, or the viewer's window). The camera tracks the torso.

#include <mujoco/mujoco.h>

#include <optional>
#include <string>

#include "safeite/render/image.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/model_ptr.hpp"

namespace safeite::render {

// What the overlay says about one frame of a recording.
struct Overlay {
  std::string title;           // top right: which robot / gait
  std::string labels, values;  // top left, one line each
  std::string footer;          // bottom left (the gait's source), may be empty
  enum class Verdict { kNone, kSafe, kUnsafe, kInvalid } verdict = Verdict::kNone;
};

// The overlay of `frame`: time, speed and safety so far (safety against `threshold`, in body
// weights, when the map has one); "stopped: <reason>" once an invalid episode has ended.
Overlay frame_overlay(const Recording& rec, std::size_t frame, std::optional<double> threshold);

// A pose of a recording in its own mjData (kinematics only), and the torso-tracking camera.
class Player {
 public:
  Player(const Recording& rec, int track_body);
  // Sets the pose of `frame` and moves the camera's look-at point to the torso.
  void pose(std::size_t frame);
  const Recording& recording() const { return *rec_; }
  mjData* data() { return data_.get(); }
  mjvCamera& camera() { return camera_; }

 private:
  const Recording* rec_;
  int track_body_;
  sim::DataPtr data_;
  mjvCamera camera_;
};

class SceneRenderer {
 public:
  // `model` supplies the textures and materials (damaged copies share them); font scale 50..300.
  SceneRenderer(const mjModel& model, int font_scale);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders `player`'s current pose and `overlay` into `viewport` of the current framebuffer.
  void draw(const mjrRect& viewport, const mjModel& model, Player& player, const Overlay& overlay);
  // Reads the offscreen buffer's `rect` into an image (rows top to bottom).
  Image read(const mjrRect& rect);
  // Binds the offscreen buffer (mjFB_OFFSCREEN) or the window's (mjFB_WINDOW).
  void use_offscreen(bool offscreen);
  mjrContext& context() { return context_; }

 private:
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
};

// A model copy whose offscreen buffer holds at least width x height pixels (MuJoCo sizes it from
// the model's visual/global offwidth, offheight).
sim::ModelPtr model_for_offscreen(const mjModel& model, int width, int height);
// A font scale readable at this view height (MuJoCo's 50..300 steps).
int font_scale_for(int view_height);

}  // namespace safeite::render
