#pragma once
// Shared by the pipeline's simulating tests (label sim): a fresh folder per test and a map config
// on the small quadruped test robot (tests/data/robots/quadruped.yaml) that builds in about a second,
// a tiny experiment on it, and runs.csv without its wall times.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/pipeline/experiment_config.hpp"

namespace safeite::pipeline::testing {

// A fresh, empty folder named after `name`.
inline std::string scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SAFEITE_BINARY_DIR) / "test_pipeline_sim" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// A map config: batches of 20 evaluations of 0.5 s episodes on a 3 x 3 x 4 grid.
inline std::string map_config_yaml(std::uint64_t evaluations, std::uint64_t checkpoint_every,
                                   std::uint64_t seed = 5) {
  return std::string("robot: ") + SAFEITE_SOURCE_DIR + "/tests/data/robots/quadruped.yaml\n" +
         "seed: " + std::to_string(seed) + "\nevaluations: " + std::to_string(evaluations) +
         "\ncheckpoint_every: " + std::to_string(checkpoint_every) +
         "\nstats_every: 20\nthreads: 2\nepisode_duration: 0.5\n"
         "archive:\n  dimensions:\n"
         "    - {name: front_left, bins: 3, lower: 0, upper: 1}\n"
         "    - {name: hind_right, bins: 3, lower: 0, upper: 1}\n"
         "    - {name: safety, bins: 4, lower: 0.5, upper: 2.5}\n"
         "  measures: [speed, safety]\n"
         "map_elites: {initial_batch: 20, batch_size: 20}\n";
}

// The lines of a text file.
inline std::vector<std::string> lines_of(const std::string& path) {
  std::vector<std::string> lines;
  const std::string text = io::read_file(path);
  for (std::size_t at = 0, eol; (eol = text.find('\n', at)) != std::string::npos; at = eol + 1)
    lines.push_back(text.substr(at, eol - at));
  return lines;
}

// 2 damages x 2 algorithms x 1 map x 2 replicates = 8 runs of 3 trials; the map (40 evaluations)
// is built at <dir>/map.h5 on the first run.
inline ExperimentConfig tiny_experiment(const std::string& dir, int trials = 3) {
  write_text(dir + "/map.yaml", testing::map_config_yaml(40, 20));
  write_text(dir + "/experiment.yaml",
             "maps:\n  config: map.yaml\n  seeds: [5]\n  paths: [map.h5]\n"
             "damages: [intact, locked_front_left]\n"
             "algorithms: [ite, site]\n"
             "replicates: 2\nseed: 3\ntrials: " +
                 std::to_string(trials) + "\nnoise: true\n");
  return load_experiment_config(dir + "/experiment.yaml");
}

// The fields of one CSV line (no quoted commas in these tables but stop_reason's, which has none here).
inline std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    out.push_back(line.substr(start, comma - start));
  out.push_back(line.substr(start));
  return out;
}

// runs.csv without its wall_time_s column (the 13th), the only one that differs between equal runs.
inline std::vector<std::string> runs_without_times(const std::string& out) {
  std::vector<std::string> rows;
  for (const auto& line : lines_of(ExperimentLayout(out).runs_csv())) {
    std::vector<std::string> f = fields_of(line);
    f.erase(f.begin() + 12);
    std::string row;
    for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace safeite::pipeline::testing
