#pragma once
// A MAP-Elites archive: one elite per cell of the descriptor space. Its cells are either a regular
// grid (Mouret & Clune 2015 "Illuminating search spaces by mapping elites") or the Voronoi
// regions of K centroids, a CVT archive (Vassiliades et al. 2018, src/qd/cvt.hpp).
//
// Storage is dense and contiguous (one slot per cell for the solution, descriptor, measures,
// objective and eval index), so add() does no allocation. A grid computes the cell of a
// descriptor by arithmetic, its cells numbered row-major (the last dimension varies fastest); a
// CVT archive looks up the nearest centroid in a kd-tree, its cell i being centroid i.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "safeite/qd/archive_config.hpp"

namespace safeite::qd {

enum class AddStatus { kNotAdded = 0, kNew = 1, kImproved = 2 };
const char* add_status_name(AddStatus status);

struct AddResult {
  AddStatus status = AddStatus::kNotAdded;
  std::size_t cell = 0;
  // New cell: objective - qd_score_offset. Otherwise: objective - previous elite's objective
  // (so it can be negative, also for kImproved under the epsilon + centre rule).
  double delta = 0.0;
};

// An elite copied out of the archive.
struct Elite {
  std::size_t cell = 0;
  std::vector<double> solution;
  double objective = 0.0;
  std::vector<double> descriptor;
  std::vector<double> measures;
  std::uint64_t eval_index = 0;
};

struct ArchiveStats {
  std::size_t filled_cells = 0;
  std::size_t num_cells = 0;
  double coverage = 0.0;        // filled / num_cells, in [0, 1]
  double qd_score = 0.0;        // sum of (objective - qd_score_offset) over elites
  double best_objective = 0.0;  // meaningless (0) when filled_cells == 0
  std::size_t best_cell = 0;
};

class CentroidIndex;

class Archive {
 public:
  // Validates the config; solution_dim must be > 0. A CVT config needs its `centroids`
  // (num_cells() x descriptor_dim() values in descriptor units, row-major, finite and within the
  // bounds: cvt_centroids() computes them); a grid takes none.
  Archive(ArchiveConfig config, std::size_t solution_dim, std::vector<double> centroids = {});

  // Offers a candidate to its cell. A grid clips the descriptor into the grid (values below
  // `lower` go to the first bin, values at or above `upper` to the last); a CVT archive takes the
  // nearest centroid (distances in units of each dimension's range). The elite stores the
  // unclipped descriptor. Throws InvalidArgument if the objective, a descriptor value or a
  // measure is NaN or infinite, or a solution value is outside [0, 1] (the archive is unchanged then).
  // Pointers: solution_dim, descriptor_dim and measure_dim values.
  AddResult add(const double* solution, double objective, const double* descriptor, const double* measures,
                std::uint64_t eval_index);
  // Same, checking the vector sizes (InvalidArgument naming the argument).
  AddResult add(const std::vector<double>& solution, double objective, const std::vector<double>& descriptor,
                const std::vector<double>& measures, std::uint64_t eval_index);

  // Cell of a descriptor (grid: clipped into the grid; CVT: nearest centroid); descriptor must be finite.
  std::size_t cell_index(const double* descriptor) const;
  std::size_t cell_index(const std::vector<double>& descriptor) const;
  // Per-dimension bin indices of a grid cell, and back. A CVT cell has no coordinates: these
  // throw InvalidArgument for a CVT archive (use cell_centre, its centroid, instead).
  std::vector<int> cell_coords(std::size_t cell) const;
  std::size_t cell_from_coords(const std::vector<int>& coords) const;
  // Descriptor at the centre of a cell: a grid cell's centre, a CVT cell's centroid.
  std::vector<double> cell_centre(std::size_t cell) const;

  bool is_cvt() const { return config_.is_cvt(); }
  // A CVT archive's centroids, num_cells() x descriptor_dim() values in descriptor units,
  // row-major; empty for a grid.
  const std::vector<double>& centroids() const { return centroids_; }

  bool occupied(std::size_t cell) const { return occupied_.at(cell) != 0; }
  // Throws InvalidArgument if the cell is out of range or empty.
  Elite elite(std::size_t cell) const;
  // Raw views of an occupied cell's slots (no checks; for hot loops).
  const double* solution_data(std::size_t cell) const { return &solutions_[cell * solution_dim_]; }
  const double* descriptor_data(std::size_t cell) const { return &descriptors_[cell * descriptor_dim_]; }
  const double* measures_data(std::size_t cell) const { return &measures_[cell * measure_dim_]; }
  double objective(std::size_t cell) const { return objectives_[cell]; }
  std::uint64_t eval_index(std::size_t cell) const { return eval_indices_[cell]; }

  // Occupied cells in the order they were first filled (the order MAP-Elites selects from and
  // the order in which archive files store elites, so that a loaded archive selects identically).
  const std::vector<std::size_t>& filled_cells() const { return filled_; }
  std::size_t size() const { return filled_.size(); }
  bool empty() const { return filled_.empty(); }
  std::size_t num_cells() const { return num_cells_; }
  std::size_t solution_dim() const { return solution_dim_; }
  std::size_t descriptor_dim() const { return descriptor_dim_; }
  std::size_t measure_dim() const { return measure_dim_; }
  const ArchiveConfig& config() const { return config_; }

  // One pass over the elites, in filled order (deterministic for a given archive state).
  ArchiveStats stats() const;

  // Empties every cell.
  void clear();

  // Puts an elite into an empty cell as-is, without the replacement rule (archive loading).
  // Throws InvalidArgument if the cell is out of range or occupied, or a value is not finite.
  void insert_elite(const Elite& elite);

  // Same cells (and centroids), same elites (bit for bit), same filled order.
  bool operator==(const Archive& other) const;
  bool operator!=(const Archive& other) const { return !(*this == other); }

 private:
  void init_centroids();
  bool replaces(std::size_t cell, double objective, const double* descriptor) const;
  double centre_distance2(std::size_t cell, const double* descriptor) const;
  void store(std::size_t cell, const double* solution, double objective, const double* descriptor,
             const double* measures, std::uint64_t eval_index);

  ArchiveConfig config_;
  std::size_t solution_dim_;
  std::size_t descriptor_dim_;
  std::size_t measure_dim_;
  std::size_t num_cells_;
  // Per dimension: lower bound, bins / (upper - lower), bins, row-major stride.
  std::vector<double> lower_;
  std::vector<double> scale_;
  std::vector<int> bins_;
  std::vector<std::size_t> strides_;
  // CVT only: the centroids in descriptor units, and a kd-tree over them in unit-cube units
  // (shared by copies: it is immutable).
  std::vector<double> centroids_;
  std::shared_ptr<const CentroidIndex> cvt_;

  std::vector<double> solutions_;
  std::vector<double> descriptors_;
  std::vector<double> measures_;
  std::vector<double> objectives_;
  std::vector<std::uint64_t> eval_indices_;
  std::vector<std::uint8_t> occupied_;
  std::vector<std::size_t> filled_;
};

}  // namespace safeite::qd
