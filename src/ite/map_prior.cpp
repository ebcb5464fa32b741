#include "safeite/ite/map_prior.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::ite {

Eigen::Index MapPrior::candidate_of_cell(std::int64_t cell) const {
  const auto it = std::find(cells.begin(), cells.end(), cell);
  return it == cells.end() ? -1 : static_cast<Eigen::Index>(it - cells.begin());
}

void MapPrior::validate() const {
  const Eigen::Index n = speed.size();
  const auto un = static_cast<std::size_t>(n);
  if (n == 0) throw InvalidArgument("map prior: the map has no elite to try");
  if (inputs.rows() != n || safety.rows() != n || solutions.size() != un || descriptors.size() != un ||
      cells.size() != un) {
    throw InvalidArgument("map prior: inputs, safety, solutions, descriptors and cells must all have " +
                          std::to_string(n) + " rows");
  }
  if (safety_names.empty()) throw InvalidArgument("map prior: at least one safety measure is needed");
  if (safety.cols() != num_constraints() || thresholds.size() != safety_names.size()) {
    throw InvalidArgument("map prior: " + std::to_string(safety_names.size()) + " safety measures but " +
                          std::to_string(safety.cols()) + " safety columns and " +
                          std::to_string(thresholds.size()) + " thresholds");
  }
  if (!inputs.allFinite() || !speed.allFinite() || !safety.allFinite()) {
    throw InvalidArgument("map prior: the map holds a non-finite descriptor, speed or safety value");
  }
  for (double t : thresholds) {
    if (!std::isfinite(t)) throw InvalidArgument("map prior: a safety threshold is not finite");
  }
}

MapPrior map_prior_from_archive(const qd::Archive& archive, const std::vector<std::string>& safety_measures,
                                const std::vector<double>& thresholds, std::string map_hash) {
  if (archive.empty()) throw InvalidArgument("map prior: the map is empty (no elite)");
  if (safety_measures.size() != thresholds.size()) {
    throw InvalidArgument("map prior: " + std::to_string(safety_measures.size()) + " safety measures but " +
                          std::to_string(thresholds.size()) + " thresholds");
  }
  const auto& names = archive.config().measure_names;
  std::vector<std::size_t> columns;
  for (const auto& measure : safety_measures) {
    const auto it = std::find(names.begin(), names.end(), measure);
    if (it == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InvalidArgument("map prior: the map has no measure '" + measure + "' (it has: " + known + ")");
    }
    columns.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  const auto& dims = archive.config().dimensions;
  const std::size_t d = archive.descriptor_dim();
  const auto n = static_cast<Eigen::Index>(archive.size());

  MapPrior prior;
  prior.inputs.resize(n, static_cast<Eigen::Index>(d));
  prior.speed.resize(n);
  prior.safety.resize(n, static_cast<Eigen::Index>(columns.size()));
  prior.safety_names = safety_measures;
  prior.thresholds = thresholds;
  prior.map_hash = std::move(map_hash);
  Eigen::Index row = 0;
  for (const std::size_t cell : archive.filled_cells()) {
    const double* desc = archive.descriptor_data(cell);
    for (std::size_t k = 0; k < d; ++k) {
      const double scaled = (desc[k] - dims[k].lower) / (dims[k].upper - dims[k].lower);
      prior.inputs(row, static_cast<Eigen::Index>(k)) = std::clamp(scaled, 0.0, 1.0);
    }
    prior.speed(row) = archive.objective(cell);
    const double* measures = archive.measures_data(cell);
    for (std::size_t j = 0; j < columns.size(); ++j) {
      prior.safety(row, static_cast<Eigen::Index>(j)) = measures[columns[j]];
    }
    prior.solutions.emplace_back(archive.solution_data(cell),
                                 archive.solution_data(cell) + archive.solution_dim());
    prior.descriptors.emplace_back(desc, desc + d);
    prior.cells.push_back(static_cast<std::int64_t>(cell));
    ++row;
  }
  std::string layout =
      std::string(qd::archive_type_name(archive.config().type)) + ";" + std::to_string(archive.num_cells());
  for (const qd::GridDimension& g : dims) {
    layout += ";" + g.name + ":" + std::to_string(g.bins) + ":" +
              io::hex64(io::fnv1a64(std::string_view(reinterpret_cast<const char*>(&g.lower), 8))) + ":" +
              io::hex64(io::fnv1a64(std::string_view(reinterpret_cast<const char*>(&g.upper), 8)));
  }
  const std::vector<double>& c = archive.centroids();
  layout += ";" + io::hex64(io::fnv1a64(
                      std::string_view(reinterpret_cast<const char*>(c.data()), c.size() * sizeof(double))));
  prior.grid_id = io::hex64(io::fnv1a64(layout));
  prior.validate();
  return prior;
}

}  // namespace safeite::ite
