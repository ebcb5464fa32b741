#pragma once
// The state of `safe-ite view`, apart from its window: which cell of the map plays, along which
// descriptor dimension the arrows move, damaged or intact, paused or not, which frame, and the
// camera offsets; recordings are made on demand and cached per (cell, damaged). The window (GLFW,
// in the CLI) turns keys and mouse moves into these calls and draws what draw() renders.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "safeite/qd/archive.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/render/scene_renderer.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::render {

// What the viewer shows of a map (from pipeline::MapForAdaptation).
struct ViewedMap {
  std::string name;                      // for messages
  const qd::Archive* archive = nullptr;  // outlives the viewer
  double episode_duration = 0.0;         // s; 0: the robot file's
  std::optional<double> threshold;       // BW
  std::string threshold_measure = "safety";
};

enum class ViewerKey {
  kPlayPause,
  kFrameForward,  // pauses
  kFrameBack,     // pauses
  kRestart,
  kNextDimension,
  kPreviousDimension,
  kNextCell,  // the next filled cell along the dimension
  kPreviousCell,
  kToggleDamage,
  kBestCell,
};

class MapViewer {
 public:
  // `first_cell` < 0: the best cell. InvalidArgument if the cell is empty or not in the map. A gap of
  // `damage` (Damage::with_gap) stays on when the damage is toggled off: the intact robot across it.
  MapViewer(ViewedMap map, const sim::RobotModel& robot, sim::Damage damage, std::int64_t first_cell = -1,
            double seconds = 0.0);

  void key(ViewerKey key);
  // Advances playback by one display frame (60 fps playback).
  void tick();
  void draw(SceneRenderer& renderer, const mjrRect& viewport);
  void rotate(double dx, double dy);
  void zoom(double factor);

  std::size_t cell() const { return cell_; }
  std::size_t best_cell() const { return best_; }
  int dimension() const { return dim_; }
  bool damaged() const { return damaged_; }
  // What the robot is shown as, damaged or not: "intact" or the damage's name, and " + <gap profile>"
  // with a gap ("locked_hip + gap-hard", as Recording::damage).
  std::string condition(bool damaged) const;
  bool paused() const { return paused_; }
  std::size_t frame() const { return frame_; }
  // Bottom left of the view: the cell, its coordinates and map measures, the dimension.
  std::string footer() const;
  // The gait shown now (the cell, damaged or not), recorded on first use and cached.
  const Recording& recording();

 private:
  void step_cell(int direction);
  void step_cvt_cell(int direction);

  ViewedMap map_;
  const sim::RobotModel& robot_;
  sim::Damage damage_;
  sim::Damage undamaged_;  // intact, across damage_'s gap
  double seconds_;
  std::map<std::pair<std::size_t, bool>, std::unique_ptr<Recording>> cache_;
  std::unique_ptr<Player> player_;
  std::size_t best_ = 0, cell_ = 0, frame_ = 0;
  int dim_ = 0;
  bool damaged_ = false, paused_ = false;
  double azimuth_ = 0, elevation_ = 0, zoom_ = 1;
};

}  // namespace safeite::render
