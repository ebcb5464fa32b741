#include "safeite/qd/map_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "safeite/core/error.hpp"
#include "safeite/core/stats.hpp"

namespace safeite::qd {

bool has_measure(const Archive& archive, const std::string& name) {
  const auto& names = archive.config().measure_names;
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t measure_index(const Archive& archive, const std::string& name) {
  const auto& names = archive.config().measure_names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    throw InvalidArgument("the map has no measure '" + name +
                          "' (its measures: " + (all.empty() ? "none" : all) + ")");
  }
  return static_cast<std::size_t>(it - names.begin());
}

std::vector<double> measure_values(const Archive& archive, const std::string& name) {
  const std::size_t k = measure_index(archive, name);
  std::vector<double> out;
  out.reserve(archive.size());
  for (const std::size_t c : archive.filled_cells()) out.push_back(archive.measures_data(c)[k]);
  return out;
}

std::vector<double> objective_values(const Archive& archive) {
  std::vector<double> out;
  out.reserve(archive.size());
  for (const std::size_t c : archive.filled_cells()) out.push_back(archive.objective(c));
  return out;
}

Distribution distribution(std::vector<double> v) {
  if (v.empty()) throw InvalidArgument("distribution: no values");
  std::sort(v.begin(), v.end());
  Distribution d;
  d.count = v.size();
  d.min = v.front();
  d.max = v.back();
  d.q1 = stats::quantile(v, 0.25);
  d.median = stats::median(v);
  d.q3 = stats::quantile(v, 0.75);
  d.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return d;
}

double unsafe_share_of_top(const std::vector<double>& rank_by, const std::vector<double>& safety,
                           double threshold, double fraction) {
  if (rank_by.size() != safety.size()) throw InvalidArgument("unsafe_share_of_top: sizes differ");
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw InvalidArgument("unsafe_share_of_top: fraction must be in (0, 1]");
  if (rank_by.empty()) return 0.0;
  std::vector<std::size_t> order(rank_by.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank_by[a] > rank_by[b]; });
  const auto top =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(fraction * rank_by.size() - 1e-9)));
  std::size_t unsafe = 0;
  for (std::size_t i = 0; i < top; ++i) unsafe += safety[order[i]] > threshold;
  return static_cast<double>(unsafe) / static_cast<double>(top);
}

std::string archive_to_csv(const Archive& archive) {
  const ArchiveConfig& cfg = archive.config();
  std::string out = "cell";
  // A grid cell's bins; a CVT cell has none, its centroid stands in their place.
  const std::string cell_columns = archive.is_cvt() ? ",centroid." : ",bin.";
  for (const auto& d : cfg.dimensions) out += cell_columns + d.name;
  for (const auto& d : cfg.dimensions) out += ",descriptor." + d.name;
  out += ",objective";
  for (const auto& m : cfg.measure_names) out += ",measure." + m;
  out += ",eval_index";
  for (std::size_t i = 0; i < archive.solution_dim(); ++i) out += ",solution." + std::to_string(i);
  out += "\n";
  char buf[40];
  auto number = [&](double x) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    out += ',';
    out += buf;
  };
  for (const std::size_t c : archive.filled_cells()) {
    out += std::to_string(c);
    if (archive.is_cvt()) {
      for (double x : archive.cell_centre(c)) number(x);
    } else {
      for (int b : archive.cell_coords(c)) out += "," + std::to_string(b);
    }
    for (std::size_t i = 0; i < archive.descriptor_dim(); ++i) number(archive.descriptor_data(c)[i]);
    number(archive.objective(c));
    for (std::size_t i = 0; i < archive.measure_dim(); ++i) number(archive.measures_data(c)[i]);
    out += "," + std::to_string(archive.eval_index(c));
    for (std::size_t i = 0; i < archive.solution_dim(); ++i) number(archive.solution_data(c)[i]);
    out += "\n";
  }
  return out;
}

}  // namespace safeite::qd
