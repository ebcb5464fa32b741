#pragma once
// A small, real map (300 evaluations of the crawler on a 3x3x4 grid, built once by `safe-ite map build`
// and cached under the build dir), a finished and an interrupted trial log of it, and an empty map:
// the valid inputs that the bad-input catalogue and the crash tests corrupt.
#include <sys/file.h>
#include <sys/stat.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "cli.hpp"
#include "safeite/core/config.hpp"
#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/archive_file.hpp"

namespace safeite::testing {

// The tiny map config; `seed`, `evals` and the robot file can be changed per use.
inline std::string tiny_map_config(std::uint64_t seed = 3, std::uint64_t evals = 300,
                                   const std::string& robot = std::string(SAFEITE_SOURCE_DIR) +
                                                              "/configs/icub_crawler.yaml") {
  return "robot: " + robot + "\nseed: " + std::to_string(seed) + "\nevaluations: " + std::to_string(evals) +
         "\ncheckpoint_every: 100\nstats_every: 100\nthreads: 1\nepisode_duration: 1.0\n"
         "archive:\n"
         "  dimensions:\n"
         "    - {name: left_arm, bins: 3, lower: 0.0, upper: 1.0}\n"
         "    - {name: right_leg, bins: 3, lower: 0.0, upper: 1.0}\n"
         "    - {name: safety, bins: 4, lower: 1.0, upper: 2.2}\n"
         "  measures: [speed, safety]\n"
         "map_elites:\n"
         "  initial_batch: 50\n"
         "  batch_size: 25\n"
         "  variation: {operator: gaussian, sigma: 0.1, rate: 1.0}\n"
         "safety_threshold: {measure: safety, percentile: 50}\n";
}

inline void require_ok(const RunResult& r, const std::string& what) {
  if (r.exit_code != 0)
    throw std::runtime_error(what + " failed (exit " + std::to_string(r.exit_code) + "): " + r.err);
}

// Builds the fixture into <build>/tests/bad_inputs/fixture.<binary mtime>/ once (a file lock keeps
// parallel ctest processes from building it twice) and returns that directory. It holds:
//   tiny.yaml, map.h5 (+ map.config.yaml, map.stats.jsonl), full.jsonl (a finished 5-trial site run,
//   seed 0), partial.jsonl (its header and first 2 trials), empty_map.h5 (a plain archive, no elite).
inline std::filesystem::path fixture_dir() {
  namespace fs = std::filesystem;
  struct stat st {};
  if (stat(safeite_binary().c_str(), &st) != 0) throw std::runtime_error("no binary " + safeite_binary());
  const fs::path base = fs::path(SAFEITE_BINARY_DIR) / "tests" / "bad_inputs";
  fs::create_directories(base);
  const fs::path dir = base / ("fixture." + std::to_string(st.st_mtime));
  const fs::path lock_path = base / "fixture.lock";
  const int lock = open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
  if (lock < 0 || flock(lock, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + lock_path.string());
  if (!fs::exists(dir / "done")) {
    // Fixtures of older binaries are stale.
    for (const auto& e : fs::directory_iterator(base)) {
      if (e.is_directory() && e.path().filename().string().rfind("fixture.", 0) == 0)
        fs::remove_all(e.path());
    }
    fs::create_directories(dir);
    spit(dir / "tiny.yaml", tiny_map_config());
    require_ok(
        run_safeite(dir, {"map", "build", "--config", "tiny.yaml", "--out", "map.h5", "--quiet"}, base, 120),
        "fixture map build");
    require_ok(run_safeite(dir,
                           {"adapt", "--map", "map.h5", "--algo", "site", "--damage", "locked_hip",
                            "--trials", "5", "--log", "full.jsonl", "--quiet"},
                           base, 120),
               "fixture adapt");
    std::istringstream full(slurp(dir / "full.jsonl"));
    std::string line, partial;
    for (int i = 0; i < 3 && std::getline(full, line); ++i) partial += line + "\n";
    spit(dir / "partial.jsonl", partial);
    // A plain archive with the same grid and no elite.
    const auto node = config::Node::parse(slurp(dir / "tiny.yaml"), "tiny.yaml");
    qd::ArchiveMetadata meta;
    meta.config_yaml = slurp(dir / "tiny.yaml");
    meta.seed = 3;
    qd::save_archive((dir / "empty_map.h5").string(),
                     qd::Archive(qd::parse_archive_config(node.at("archive")), 37), meta);
    spit(dir / "done", "");
  }
  flock(lock, LOCK_UN);
  close(lock);
  return dir;
}

}  // namespace safeite::testing
