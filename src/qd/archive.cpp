#include "safeite/qd/archive.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/qd/cvt.hpp"

namespace safeite::qd {

namespace {
std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

const char* add_status_name(AddStatus status) {
  switch (status) {
    case AddStatus::kNew:
      return "new";
    case AddStatus::kImproved:
      return "improved";
    default:
      return "not_added";
  }
}

Archive::Archive(ArchiveConfig config, std::size_t solution_dim, std::vector<double> centroids)
    : config_(std::move(config)), solution_dim_(solution_dim), centroids_(std::move(centroids)) {
  validate(config_);
  if (solution_dim_ == 0) throw InvalidArgument("Archive: solution_dim must be > 0");
  descriptor_dim_ = config_.descriptor_dim();
  measure_dim_ = config_.measure_dim();
  num_cells_ = config_.num_cells();
  // Dense storage: refuse grids whose slots would not fit in memory rather than dying in bad_alloc.
  const double bytes = static_cast<double>(num_cells_) *
                       static_cast<double>(solution_dim_ + descriptor_dim_ + measure_dim_ + 3) *
                       sizeof(double);
  if (bytes > kMaxArchiveBytes) {
    throw InvalidArgument("Archive: " + std::to_string(num_cells_) + " cells x " +
                          std::to_string(solution_dim_) + " solution values need " +
                          std::to_string(bytes / (1 << 30)) +
                          " GiB of dense storage; use fewer cells (bins or centroids) or a smaller solution");
  }
  strides_.assign(descriptor_dim_, 1);
  for (std::size_t i = descriptor_dim_; i-- > 1;) {
    strides_[i - 1] = strides_[i] * static_cast<std::size_t>(config_.dimensions[i].bins);
  }
  for (const auto& d : config_.dimensions) {
    lower_.push_back(d.lower);
    scale_.push_back(d.bins / (d.upper - d.lower));
    bins_.push_back(d.bins);
  }
  init_centroids();
  solutions_.assign(num_cells_ * solution_dim_, 0.0);
  descriptors_.assign(num_cells_ * descriptor_dim_, 0.0);
  measures_.assign(num_cells_ * measure_dim_, 0.0);
  objectives_.assign(num_cells_, 0.0);
  eval_indices_.assign(num_cells_, 0);
  occupied_.assign(num_cells_, 0);
}

void Archive::init_centroids() {
  if (!is_cvt()) {
    if (!centroids_.empty()) throw InvalidArgument("Archive: a grid archive takes no centroids");
    return;
  }
  const std::size_t expected = num_cells_ * descriptor_dim_;
  if (centroids_.size() != expected) {
    throw InvalidArgument("Archive: a cvt archive of " + std::to_string(num_cells_) + " cells in " +
                          std::to_string(descriptor_dim_) + " dimensions needs " + std::to_string(expected) +
                          " centroid values, got " + std::to_string(centroids_.size()));
  }
  // The kd-tree lives in the unit cube (scale_ is 1 / range for a CVT: its bins are 1).
  std::vector<double> unit(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    const std::size_t k = i % descriptor_dim_;
    const auto& d = config_.dimensions[k];
    if (!(centroids_[i] >= d.lower && centroids_[i] <= d.upper)) {
      throw InvalidArgument("Archive: centroid " + std::to_string(i / descriptor_dim_) + " has " + d.name +
                            " = " + number_text(centroids_[i]) + ", outside [" + number_text(d.lower) + ", " +
                            number_text(d.upper) + "]");
    }
    unit[i] = (centroids_[i] - lower_[k]) * scale_[k];
  }
  cvt_ = std::make_shared<const CentroidIndex>(std::move(unit), descriptor_dim_);
}

std::size_t Archive::cell_index(const double* descriptor) const {
  if (cvt_) {
    double unit[kMaxCvtDimensions];
    for (std::size_t i = 0; i < descriptor_dim_; ++i) unit[i] = (descriptor[i] - lower_[i]) * scale_[i];
    return cvt_->nearest(unit);
  }
  std::size_t cell = 0;
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    // Clip into [0, bins - 1]: out-of-bounds descriptors land in the edge cells.
    // (Compare before casting: a huge x does not fit an int.)
    const double x = (descriptor[i] - lower_[i]) * scale_[i];
    const int b = !(x > 0.0) ? 0 : (x >= bins_[i] ? bins_[i] - 1 : static_cast<int>(x));
    cell += static_cast<std::size_t>(b) * strides_[i];
  }
  return cell;
}

std::size_t Archive::cell_index(const std::vector<double>& descriptor) const {
  if (descriptor.size() != descriptor_dim_) {
    throw InvalidArgument("Archive::cell_index: descriptor has " + std::to_string(descriptor.size()) +
                          " values, expected " + std::to_string(descriptor_dim_));
  }
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    if (!std::isfinite(descriptor[i])) {
      throw InvalidArgument("Archive::cell_index: descriptor[" + std::to_string(i) + "] is not finite");
    }
  }
  return cell_index(descriptor.data());
}

namespace {
[[noreturn]] void no_cvt_coords(const char* what) {
  throw InvalidArgument(std::string("Archive::") + what +
                        ": a cvt archive's cells have no grid coordinates (a cell is its index; its "
                        "centroid is cell_centre)");
}
}  // namespace

std::vector<int> Archive::cell_coords(std::size_t cell) const {
  if (is_cvt()) no_cvt_coords("cell_coords");
  if (cell >= num_cells_) throw InvalidArgument("Archive: cell " + std::to_string(cell) + " out of range");
  std::vector<int> coords(descriptor_dim_);
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    coords[i] = static_cast<int>(cell / strides_[i]);
    cell %= strides_[i];
  }
  return coords;
}

std::size_t Archive::cell_from_coords(const std::vector<int>& coords) const {
  if (is_cvt()) no_cvt_coords("cell_from_coords");
  if (coords.size() != descriptor_dim_)
    throw InvalidArgument("Archive::cell_from_coords: wrong number of coords");
  std::size_t cell = 0;
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    if (coords[i] < 0 || coords[i] >= bins_[i]) {
      throw InvalidArgument("Archive::cell_from_coords: coords[" + std::to_string(i) + "] = " +
                            std::to_string(coords[i]) + " outside [0, " + std::to_string(bins_[i]) + ")");
    }
    cell += static_cast<std::size_t>(coords[i]) * strides_[i];
  }
  return cell;
}

std::vector<double> Archive::cell_centre(std::size_t cell) const {
  if (is_cvt()) {
    if (cell >= num_cells_) throw InvalidArgument("Archive: cell " + std::to_string(cell) + " out of range");
    return {centroids_.begin() + static_cast<std::ptrdiff_t>(cell * descriptor_dim_),
            centroids_.begin() + static_cast<std::ptrdiff_t>((cell + 1) * descriptor_dim_)};
  }
  const auto coords = cell_coords(cell);
  std::vector<double> centre(descriptor_dim_);
  for (std::size_t i = 0; i < descriptor_dim_; ++i) centre[i] = lower_[i] + (coords[i] + 0.5) / scale_[i];
  return centre;
}

double Archive::centre_distance2(std::size_t cell, const double* descriptor) const {
  // Squared distance in units of each dimension's range, after clipping into the bounds.
  double d2 = 0.0;
  if (cvt_) {
    const double* c = cvt_->point(cell);
    for (std::size_t i = 0; i < descriptor_dim_; ++i) {
      const double diff = std::clamp((descriptor[i] - lower_[i]) * scale_[i], 0.0, 1.0) - c[i];
      d2 += diff * diff;
    }
    return d2;
  }
  std::size_t rest = cell;
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    const auto b = static_cast<double>(rest / strides_[i]);
    rest %= strides_[i];
    const double x = std::clamp((descriptor[i] - lower_[i]) * scale_[i], 0.0, static_cast<double>(bins_[i]));
    const double diff = (x - (b + 0.5)) / bins_[i];
    d2 += diff * diff;
  }
  return d2;
}

bool Archive::replaces(std::size_t cell, double objective, const double* descriptor) const {
  const double old = objectives_[cell];
  if (config_.rule == ReplacementRule::kBetter) return objective > old;
  const double delta = objective - old;
  if (delta > config_.epsilon) return true;
  if (std::abs(delta) <= config_.epsilon) {
    return centre_distance2(cell, descriptor) < centre_distance2(cell, descriptor_data(cell));
  }
  return false;
}

void Archive::store(std::size_t cell, const double* solution, double objective, const double* descriptor,
                    const double* measures, std::uint64_t eval_index) {
  std::memcpy(&solutions_[cell * solution_dim_], solution, solution_dim_ * sizeof(double));
  if (descriptor_dim_ > 0) {
    std::memcpy(&descriptors_[cell * descriptor_dim_], descriptor, descriptor_dim_ * sizeof(double));
  }
  if (measure_dim_ > 0) std::memcpy(&measures_[cell * measure_dim_], measures, measure_dim_ * sizeof(double));
  objectives_[cell] = objective;
  eval_indices_[cell] = eval_index;
}

AddResult Archive::add(const double* solution, double objective, const double* descriptor,
                       const double* measures, std::uint64_t eval_index) {
  if (!std::isfinite(objective)) {
    throw InvalidArgument("Archive::add: objective is " + number_text(objective) + " (eval " +
                          std::to_string(eval_index) + "), expected a finite number");
  }
  for (std::size_t i = 0; i < descriptor_dim_; ++i) {
    if (!std::isfinite(descriptor[i])) {
      throw InvalidArgument("Archive::add: descriptor[" + std::to_string(i) + "] ('" +
                            config_.dimensions[i].name + "') is " + number_text(descriptor[i]) + " (eval " +
                            std::to_string(eval_index) + "), expected a finite number");
    }
  }
  for (std::size_t i = 0; i < measure_dim_; ++i) {
    if (!std::isfinite(measures[i])) {
      throw InvalidArgument("Archive::add: measure '" + config_.measure_names[i] + "' is " +
                            number_text(measures[i]) + " (eval " + std::to_string(eval_index) +
                            "), expected a finite number");
    }
  }
  for (std::size_t i = 0; i < solution_dim_; ++i) {
    if (!(solution[i] >= 0.0 && solution[i] <= 1.0)) {
      throw InvalidArgument("Archive::add: solution[" + std::to_string(i) + "] is " +
                            number_text(solution[i]) + " (eval " + std::to_string(eval_index) +
                            "), expected a value in [0, 1]");
    }
  }
  AddResult result;
  const std::size_t cell = cell_index(descriptor);
  result.cell = cell;
  if (!occupied_[cell]) {
    store(cell, solution, objective, descriptor, measures, eval_index);
    occupied_[cell] = 1;
    filled_.push_back(cell);
    result.status = AddStatus::kNew;
    result.delta = objective - config_.qd_score_offset;
    return result;
  }
  result.delta = objective - objectives_[cell];
  if (replaces(cell, objective, descriptor)) {
    store(cell, solution, objective, descriptor, measures, eval_index);
    result.status = AddStatus::kImproved;
  }
  return result;
}

AddResult Archive::add(const std::vector<double>& solution, double objective,
                       const std::vector<double>& descriptor, const std::vector<double>& measures,
                       std::uint64_t eval_index) {
  auto check = [](const char* what, std::size_t got, std::size_t expected) {
    if (got != expected) {
      throw InvalidArgument(std::string("Archive::add: ") + what + " has " + std::to_string(got) +
                            " values, expected " + std::to_string(expected));
    }
  };
  check("solution", solution.size(), solution_dim_);
  check("descriptor", descriptor.size(), descriptor_dim_);
  check("measures", measures.size(), measure_dim_);
  return add(solution.data(), objective, descriptor.data(), measures.data(), eval_index);
}

Elite Archive::elite(std::size_t cell) const {
  if (cell >= num_cells_)
    throw InvalidArgument("Archive::elite: cell " + std::to_string(cell) + " out of range");
  if (!occupied_[cell]) throw InvalidArgument("Archive::elite: cell " + std::to_string(cell) + " is empty");
  Elite e;
  e.cell = cell;
  e.solution.assign(solution_data(cell), solution_data(cell) + solution_dim_);
  e.objective = objectives_[cell];
  e.descriptor.assign(descriptor_data(cell), descriptor_data(cell) + descriptor_dim_);
  e.measures.assign(measures_data(cell), measures_data(cell) + measure_dim_);
  e.eval_index = eval_indices_[cell];
  return e;
}

ArchiveStats Archive::stats() const {
  ArchiveStats s;
  s.num_cells = num_cells_;
  s.filled_cells = filled_.size();
  s.coverage = static_cast<double>(filled_.size()) / static_cast<double>(num_cells_);
  bool first = true;
  for (const std::size_t cell : filled_) {
    const double f = objectives_[cell];
    s.qd_score += f - config_.qd_score_offset;
    if (first || f > s.best_objective) {
      s.best_objective = f;
      s.best_cell = cell;
      first = false;
    }
  }
  return s;
}

void Archive::clear() {
  std::fill(occupied_.begin(), occupied_.end(), 0);
  filled_.clear();
}

void Archive::insert_elite(const Elite& e) {
  if (e.cell >= num_cells_) {
    throw InvalidArgument("Archive::insert_elite: cell " + std::to_string(e.cell) + " out of range [0, " +
                          std::to_string(num_cells_) + ")");
  }
  if (occupied_[e.cell])
    throw InvalidArgument("Archive::insert_elite: cell " + std::to_string(e.cell) + " twice");
  if (e.solution.size() != solution_dim_ || e.descriptor.size() != descriptor_dim_ ||
      e.measures.size() != measure_dim_) {
    throw InvalidArgument("Archive::insert_elite: wrong solution, descriptor or measure size");
  }
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  if (!std::isfinite(e.objective) || !finite(e.solution) || !finite(e.descriptor) || !finite(e.measures)) {
    throw InvalidArgument("Archive::insert_elite: cell " + std::to_string(e.cell) +
                          " has a non-finite value");
  }
  store(e.cell, e.solution.data(), e.objective, e.descriptor.data(), e.measures.data(), e.eval_index);
  occupied_[e.cell] = 1;
  filled_.push_back(e.cell);
}

bool Archive::operator==(const Archive& o) const {
  if (solution_dim_ != o.solution_dim_ || descriptor_dim_ != o.descriptor_dim_ ||
      measure_dim_ != o.measure_dim_ || num_cells_ != o.num_cells_ || filled_ != o.filled_ ||
      is_cvt() != o.is_cvt() || centroids_.size() != o.centroids_.size() ||
      (!centroids_.empty() &&
       std::memcmp(centroids_.data(), o.centroids_.data(), centroids_.size() * sizeof(double)) != 0)) {
    return false;
  }
  for (const std::size_t c : filled_) {
    if (std::memcmp(&objectives_[c], &o.objectives_[c], sizeof(double)) != 0 ||
        eval_indices_[c] != o.eval_indices_[c] ||
        std::memcmp(solution_data(c), o.solution_data(c), solution_dim_ * sizeof(double)) != 0 ||
        (descriptor_dim_ > 0 &&
         std::memcmp(descriptor_data(c), o.descriptor_data(c), descriptor_dim_ * sizeof(double)) != 0) ||
        (measure_dim_ > 0 &&
         std::memcmp(measures_data(c), o.measures_data(c), measure_dim_ * sizeof(double)) != 0)) {
      return false;
    }
  }
  return true;
}

}  // namespace safeite::qd
