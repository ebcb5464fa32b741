#pragma once
// `safe-ite map show` below its flags: what a stored map holds (grid, coverage, QD-score, best
// speed, the safety measure's distribution over elites, the share of unsafe elites among the
// fastest 10%), as JSON and as text, and its heatmap drawn by scripts/map_heatmap.py.

#include <nlohmann/json.hpp>
#include <string>

#include "safeite/core/script_runner.hpp"
#include "safeite/qd/archive_file.hpp"

namespace safeite::pipeline {

struct MapDescriptionOptions {
  std::string speed_measure = "speed";    // ranks elites by speed
  std::string safety_measure = "safety";  // compared with the map's safety threshold
  bool explicit_measures = false;         // the measures were named by the user: they must exist
};

struct MapDescription {
  nlohmann::json json;  // `map show --json` (keys in docs/archive-format.md)
  std::string text;     // the same for a person
};

// `path` is the file's name as shown. InvalidArgument listing the map's measures when an explicit
// measure is missing.
MapDescription describe_map(const std::string& path, const qd::ArchiveFile& file,
                            const MapDescriptionOptions& options);

// The path of scripts/map_heatmap.py; IoError if `scripts` cannot find it.
std::string heatmap_script(const ScriptRunner& scripts);

// Draws the map's heatmap into `png` with scripts/map_heatmap.py, run by `scripts` (the CLI's:
// apps/python_scripts.hpp); IoError if it cannot start or fails. `dims`: for a CVT map, "X,Y", the
// two dimensions of its Voronoi projection by name ("" = the first two).
void draw_map_heatmap(const ScriptRunner& scripts, const std::string& map, const std::string& png,
                      const std::string& dims = "");

}  // namespace safeite::pipeline
