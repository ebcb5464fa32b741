#pragma once
// Shared by the pipeline's simulating tests (label sim): a fresh folder per test and a map config
// on the small quadruped test robot (tests/data/robots/quadruped.yaml) that builds in about a second.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "safeite/core/io.hpp"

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

}  // namespace safeite::pipeline::testing
