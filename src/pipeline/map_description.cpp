#include "safeite/pipeline/map_description.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <variant>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/qd/map_summary.hpp"

namespace safeite::pipeline {

namespace {

using nlohmann::json;

// The measures a description is made of.
struct MapMeasures {
  std::vector<double> speed, safety;  // over elites; empty when the map lacks the measure
  double unsafe_share = 0.0;
};

__attribute__((format(printf, 2, 3))) void appendf(std::string& s, const char* format, ...) {
  va_list args, copy;
  va_start(args, format);
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> buf(static_cast<std::size_t>(n) + 1);
  std::vsnprintf(buf.data(), buf.size(), format, args);
  va_end(args);
  s += buf.data();
}

json distribution_json(const qd::Distribution& d) {
  return {{"count", d.count}, {"min", d.min}, {"q1", d.q1},    {"median", d.median},
          {"q3", d.q3},       {"max", d.max}, {"mean", d.mean}};
}

json metadata_json(const std::string& path, const qd::ArchiveFile& file) {
  const qd::Archive& archive = file.archive;
  const qd::ArchiveStats stats = archive.stats();
  json j;
  j["map"] = path;
  // "grid" lists the dimensions of either archive type (a CVT dimension has no bins).
  j["archive_type"] = qd::archive_type_name(archive.config().type);
  j["grid"] = json::array();
  for (const auto& d : archive.config().dimensions) {
    json dim = {{"name", d.name}, {"lower", d.lower}, {"upper", d.upper}};
    if (!archive.is_cvt()) dim["bins"] = d.bins;
    j["grid"].push_back(dim);
  }
  j["cells"] = stats.num_cells;
  j["filled_cells"] = stats.filled_cells;
  j["coverage"] = stats.coverage;
  j["qd_score"] = stats.qd_score;
  j["qd_score_offset"] = archive.config().qd_score_offset;
  j["evaluations"] = file.metadata.evaluations;
  j["invalid_evaluations"] = file.metadata.invalid_evaluations;
  j["seed"] = file.metadata.seed;
  j["software_version"] = file.metadata.software_version;
  j["created_utc"] = file.metadata.created_utc;
  j["robot_model_hash"] = file.metadata.robot_model_hash;
  j["checkpoint"] = file.is_checkpoint();
  j["best_objective"] = stats.filled_cells > 0 ? json(stats.best_objective) : json(nullptr);
  return j;
}

// Adds the measures' keys to `j` and returns the measures for the text.
MapMeasures add_measures(json& j, const qd::ArchiveFile& file, const MapDescriptionOptions& o) {
  const qd::Archive& archive = file.archive;
  const bool has_speed = qd::has_measure(archive, o.speed_measure);
  const bool has_safety = qd::has_measure(archive, o.safety_measure);
  MapMeasures m;
  if (has_speed && !archive.empty()) {
    m.speed = qd::measure_values(archive, o.speed_measure);
    j["best_" + o.speed_measure] = qd::distribution(m.speed).max;
  }
  if (has_safety && !archive.empty()) {
    m.safety = qd::measure_values(archive, o.safety_measure);
    j[o.safety_measure + "_distribution"] = distribution_json(qd::distribution(m.safety));
  }
  if (file.metadata.has_number("safety_threshold")) {
    const double threshold = file.metadata.number("safety_threshold");
    j["safety_threshold"] = threshold;
    if (has_safety && !archive.empty()) {
      // Fastest by the speed measure, or by the objective if the map has no speed measure.
      m.unsafe_share =
          qd::unsafe_share_of_top(has_speed ? m.speed : qd::objective_values(archive), m.safety, threshold);
      j["fastest_10pct_unsafe_share"] = m.unsafe_share;
    }
  }
  json extra = json::object();
  for (const auto& [key, value] : file.metadata.extra) {
    if (const double* d = std::get_if<double>(&value)) {
      extra[key] = *d;
    } else {
      extra[key] = std::get<std::string>(value);
    }
  }
  j["extra"] = extra;
  return m;
}

std::string grid_text(const qd::Archive& archive) {
  std::string grid;
  for (const auto& d : archive.config().dimensions) {
    if (archive.is_cvt()) {
      appendf(grid, "%s%s in [%g, %g]", grid.empty() ? "" : "; ", d.name.c_str(), d.lower, d.upper);
    } else {
      appendf(grid, "%s%s: %d bins in [%g, %g]", grid.empty() ? "" : "; ", d.name.c_str(), d.bins, d.lower,
              d.upper);
    }
  }
  return grid;
}

std::string safety_text(const qd::ArchiveFile& file, const MapDescriptionOptions& o, const MapMeasures& m) {
  std::string s;
  if (!m.safety.empty()) {
    const qd::Distribution d = qd::distribution(m.safety);
    appendf(s, "%s over elites: min %.4g, q1 %.4g, median %.4g, q3 %.4g, max %.4g\n",
            o.safety_measure.c_str(), d.min, d.q1, d.median, d.q3, d.max);
  } else if (!qd::has_measure(file.archive, o.safety_measure)) {
    appendf(s, "(no '%s' measure in this map)\n", o.safety_measure.c_str());
  }
  if (file.metadata.has_number("safety_threshold")) {
    appendf(s, "safety threshold: %.6g\n", file.metadata.number("safety_threshold"));
    if (!m.safety.empty()) {
      appendf(s, "fastest 10%% of elites unsafe (%s > threshold): %s%%\n", o.safety_measure.c_str(),
              format_fixed(100.0 * m.unsafe_share, 1).c_str());
    }
  }
  return s;
}

std::string description_text(const std::string& path, const qd::ArchiveFile& file,
                             const MapDescriptionOptions& o, const MapMeasures& m) {
  const qd::Archive& archive = file.archive;
  const qd::ArchiveStats stats = archive.stats();
  std::string s;
  appendf(s, "map:              %s%s\n", path.c_str(), file.is_checkpoint() ? " (checkpoint)" : "");
  if (archive.is_cvt()) {
    appendf(s, "cvt:              %zu centroids over %s\n", archive.num_cells(), grid_text(archive).c_str());
  } else {
    appendf(s, "grid:             %s\n", grid_text(archive).c_str());
  }
  appendf(s, "filled cells:     %zu of %zu (coverage %s%%)\n", stats.filled_cells, stats.num_cells,
          format_fixed(100.0 * stats.coverage, 1).c_str());
  appendf(s, "QD-score:         %.6g (sum of objective - %g)\n", stats.qd_score,
          archive.config().qd_score_offset);
  appendf(s, "evaluations:      %llu (%llu invalid), seed %llu\n",
          static_cast<unsigned long long>(file.metadata.evaluations),
          static_cast<unsigned long long>(file.metadata.invalid_evaluations),
          static_cast<unsigned long long>(file.metadata.seed));
  // map build's `physics:` (extra "physics"): the elites' measures are of these settings, not the robot
  // file's
  const auto physics = file.metadata.extra.find("physics");
  if (physics != file.metadata.extra.end() && std::holds_alternative<std::string>(physics->second)) {
    appendf(s, "physics:          built with overrides %s (adapts on the robot file's own)\n",
            std::get<std::string>(physics->second).c_str());
  }
  if (stats.filled_cells > 0) appendf(s, "best objective:   %.6g\n", stats.best_objective);
  if (!m.speed.empty())
    appendf(s, "best %s:%*s%.6g\n", o.speed_measure.c_str(),
            static_cast<int>(std::max<std::size_t>(1, 12 - o.speed_measure.size())), "",
            qd::distribution(m.speed).max);
  s += safety_text(file, o, m);
  appendf(s, "software:         safe-ite %s, created %s\n", file.metadata.software_version.c_str(),
          file.metadata.created_utc.c_str());
  return s;
}

}  // namespace

MapDescription describe_map(const std::string& path, const qd::ArchiveFile& file,
                            const MapDescriptionOptions& options) {
  if (options.explicit_measures) {
    qd::measure_index(file.archive, options.speed_measure);  // InvalidArgument listing the map's measures
    qd::measure_index(file.archive, options.safety_measure);
  }
  MapDescription d;
  d.json = metadata_json(path, file);
  const MapMeasures m = add_measures(d.json, file, options);
  d.text = description_text(path, file, options, m);
  return d;
}

std::string heatmap_script(const ScriptRunner& scripts) { return scripts.find("map_heatmap.py"); }

void draw_map_heatmap(const ScriptRunner& scripts, const std::string& map, const std::string& png,
                      const std::string& dims) {
  ScriptCall call{"map_heatmap.py", {map, png}, {}, {"python3-h5py", "python3-matplotlib"}};
  if (!dims.empty()) call.args.insert(call.args.end(), {"--dims", dims});
  scripts.run(call);
}

}  // namespace safeite::pipeline
