#include "safeite/render/map_viewer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/qd/map_summary.hpp"

namespace safeite::render {

MapViewer::MapViewer(ViewedMap map, const sim::RobotModel& robot, sim::Damage damage, std::int64_t first_cell,
                     double seconds)
    : map_(std::move(map)),
      robot_(robot),
      damage_(std::move(damage)),
      undamaged_(damage_.gap().empty() ? sim::Damage() : sim::Damage().with_gap(damage_.gap())),
      seconds_(seconds) {
  const qd::Archive& a = *map_.archive;
  if (a.empty()) throw InvalidArgument(map_.name + ": the map has no filled cell");
  best_ = a.filled_cells().front();
  for (std::size_t c : a.filled_cells()) {
    if (a.objective(c) > a.objective(best_)) best_ = c;
  }
  cell_ = first_cell >= 0 ? static_cast<std::size_t>(first_cell) : best_;
  if (cell_ >= a.num_cells() || !a.occupied(cell_))
    throw InvalidArgument(map_.name + ": cell " + std::to_string(cell_) + " is empty or not in the map");
}

const Recording& MapViewer::recording() {
  auto key = std::make_pair(cell_, damaged_);
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    const qd::Archive& a = *map_.archive;
    std::vector<double> params(a.solution_data(cell_), a.solution_data(cell_) + a.solution_dim());
    RecordOptions ro{seconds_ > 0 ? seconds_ : map_.episode_duration, 60.0};
    it = cache_
             .emplace(key, std::make_unique<Recording>(
                               record_gait(robot_, damaged_ ? damage_ : undamaged_, params, ro)))
             .first;
    player_ = std::make_unique<Player>(*it->second, robot_.speed_body_id());
  } else if (&player_->recording() != it->second.get()) {
    player_ = std::make_unique<Player>(*it->second, robot_.speed_body_id());
  }
  return *it->second;
}

void MapViewer::key(ViewerKey key) {
  const int dims = static_cast<int>(map_.archive->descriptor_dim());
  switch (key) {
    case ViewerKey::kPlayPause:
      paused_ = !paused_;
      break;
    case ViewerKey::kFrameForward:
      paused_ = true;
      ++frame_;
      break;
    case ViewerKey::kFrameBack:
      paused_ = true;
      frame_ = frame_ > 0 ? frame_ - 1 : 0;
      break;
    case ViewerKey::kRestart:
      frame_ = 0;
      break;
    case ViewerKey::kNextDimension:
      dim_ = (dim_ + 1) % dims;
      break;
    case ViewerKey::kPreviousDimension:
      dim_ = (dim_ + dims - 1) % dims;
      break;
    case ViewerKey::kNextCell:
      step_cell(+1);
      break;
    case ViewerKey::kPreviousCell:
      step_cell(-1);
      break;
    case ViewerKey::kToggleDamage:
      damaged_ = !damaged_ && !damage_.changes().empty();
      frame_ = 0;
      break;
    case ViewerKey::kBestCell:
      cell_ = best_;
      frame_ = 0;
      break;
  }
}

void MapViewer::tick() {
  const Recording& rec = recording();
  if (!paused_) ++frame_;
  if (frame_ >= rec.frames()) frame_ = paused_ ? rec.frames() - 1 : 0;
}

void MapViewer::draw(SceneRenderer& renderer, const mjrRect& viewport) {
  const Recording& rec = recording();
  player_->pose(frame_);
  player_->camera().azimuth += azimuth_;
  player_->camera().elevation = std::clamp(player_->camera().elevation + elevation_, -89.0, 0.0);
  player_->camera().distance *= zoom_;
  Overlay overlay = frame_overlay(rec, frame_, map_.threshold);
  overlay.title = condition(damaged_);
  overlay.footer = footer();
  renderer.draw(viewport, *rec.model, *player_, overlay);
  player_->camera().azimuth -= azimuth_;
  player_->camera().elevation -= elevation_;
  player_->camera().distance /= zoom_;
}

std::string MapViewer::condition(bool damaged) const {
  const std::string robot = damaged && !damage_.changes().empty() ? damage_.name() : std::string("intact");
  return damage_.gap().empty() ? robot : robot + " + " + damage_.gap().name();
}

void MapViewer::rotate(double dx, double dy) {
  azimuth_ -= dx * 0.3;
  elevation_ -= dy * 0.3;
}

void MapViewer::zoom(double factor) { zoom_ = std::clamp(zoom_ * factor, 0.2, 8.0); }

// A CVT cell has no grid neighbours: step to the filled cell whose centroid is the next one along
// the dimension (the closest in the whole descriptor on a tie).
void MapViewer::step_cvt_cell(int direction) {
  const qd::Archive& a = *map_.archive;
  const std::vector<double> here = a.cell_centre(cell_);
  double best_step = std::numeric_limits<double>::infinity(), best_d2 = best_step;
  for (const std::size_t cell : a.filled_cells()) {
    const std::vector<double> c = a.cell_centre(cell);
    const double step = direction * (c[dim_] - here[dim_]);
    if (!(step > 0.0)) continue;
    double d2 = 0.0;
    for (std::size_t k = 0; k < c.size(); ++k) d2 += (c[k] - here[k]) * (c[k] - here[k]);
    if (step < best_step || (step == best_step && d2 < best_d2)) {
      best_step = step;
      best_d2 = d2;
      cell_ = cell;
      frame_ = 0;
    }
  }
}

void MapViewer::step_cell(int direction) {
  const qd::Archive& a = *map_.archive;
  if (a.is_cvt()) return step_cvt_cell(direction);
  std::vector<int> c = a.cell_coords(cell_);
  const int bins = a.config().dimensions[dim_].bins;
  for (c[dim_] += direction; c[dim_] >= 0 && c[dim_] < bins; c[dim_] += direction) {
    const std::size_t next = a.cell_from_coords(c);
    if (a.occupied(next)) {
      cell_ = next;
      frame_ = 0;
      return;
    }
  }
}

std::string MapViewer::footer() const {
  const qd::Archive& a = *map_.archive;
  std::string s = "cell " + std::to_string(cell_) + " (";
  if (a.is_cvt()) {  // its centroid: a CVT cell has no bins
    const std::vector<double> c = a.cell_centre(cell_);
    for (std::size_t d = 0; d < c.size(); ++d) s += (d ? "," : "") + format_fixed(c[d], 2);
  } else {
    const std::vector<int> c = a.cell_coords(cell_);
    for (std::size_t d = 0; d < c.size(); ++d) s += (d ? "," : "") + std::to_string(c[d]);
  }
  const std::string& m = map_.threshold_measure;
  const double speed = qd::has_measure(a, "speed") ? a.measures_data(cell_)[qd::measure_index(a, "speed")]
                                                   : a.objective(cell_);
  const double safety =
      qd::has_measure(a, m) ? a.measures_data(cell_)[qd::measure_index(a, m)] : std::nan("");
  s += ")  map: speed " + format_fixed(speed, 3) + " m/s, " + m + " " + format_fixed(safety, 2);
  s += "\ndimension " + a.config().dimensions[dim_].name + " (up/down, left/right)" +
       (paused_ ? "  PAUSED" : "");
  return s;
}

}  // namespace safeite::render
