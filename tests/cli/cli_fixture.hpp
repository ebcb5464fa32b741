#pragma once
// Shared by the CLI tests: running the safe-ite binary, and a small map built once per suite.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "safeite/core/io.hpp"
#include "safeite/core/version.hpp"
#include "safeite/qd/archive_file.hpp"

namespace fs = std::filesystem;

namespace cli {

inline const std::string kBin = std::string(SAFEITE_BINARY_DIR) + "/apps/safe-ite";
inline const std::string kSrc = SAFEITE_SOURCE_DIR;

struct Result {
  int code;
  std::string out;
  std::string err;
};

inline Result run(const std::string& args, const fs::path& dir, const std::string& env = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = env + " " + args + " > " + out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, safeite::io::read_file(out.string()),
          safeite::io::read_file(err.string())};
}

// The binary's size and modification time (ns), part of the map cache key: a rebuilt safe-ite gets a
// map built by its own code, never one left by an older build.
inline std::string binary_stamp() {
  struct stat st {};
  if (::stat(kBin.c_str(), &st) != 0) return "no binary";
  return std::to_string(st.st_size) + "@" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

inline std::vector<nlohmann::json> read_lines(const fs::path& p) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

class Cli : public ::testing::Test {
 protected:
  static inline fs::path dir_;
  static inline fs::path map_;
  static inline fs::path map_config_;

  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("safeite_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ostringstream yaml;
    yaml << "robot: " << kSrc << "/configs/icub_crawler.yaml\n"
         << "seed: 3\nevaluations: 400\ncheckpoint_every: 200\nthreads: 2\n"
         << "episode_duration: 2.0\n"
         << "archive:\n  dimensions:\n"
         << "    - {name: left_arm, bins: 3, lower: 0, upper: 1}\n    - {name: right_arm, bins: 3, lower: 0, "
            "upper: 1}\n"
         << "    - {name: left_leg, bins: 3, lower: 0, upper: 1}\n    - {name: right_leg, bins: 3, lower: 0, "
            "upper: 1}\n"
         << "    - {name: safety, bins: 4, lower: 1.0, upper: 2.2}\n"
         << "  measures: [speed, safety, peak_force]\n"
         << "map_elites: {initial_batch: 200, batch_size: 100}\n";
    // One map per content of (this config, robot file, model, version, archive format, binary): built
    // by the first test process that needs it (under a lock, as ctest runs tests in parallel) and
    // reused by the others and by later runs of the same binary in the same build folder.
    const std::string key = safeite::io::hex64(safeite::io::fnv1a64(
        yaml.str() + safeite::kVersion + std::to_string(safeite::qd::kArchiveFormatVersion) + binary_stamp() +
        safeite::io::read_file(kSrc + "/configs/icub_crawler.yaml") +
        safeite::io::read_file(kSrc + "/models/icub_crawler.xml")));
    const fs::path cache = fs::path(SAFEITE_BINARY_DIR) / "tests" / "cli";
    fs::create_directories(cache);
    const fs::path config = cache / ("map_" + key + ".yaml");
    map_ = cache / ("map_" + key + ".h5");
    const int lock = ::open((cache / "map.lock").c_str(), O_CREAT | O_RDWR, 0644);
    ASSERT_GE(lock, 0);
    ::flock(lock, LOCK_EX);
    if (!fs::exists(map_)) {
      // Maps of other keys are stale (an older binary or config): no test process uses them now.
      for (const auto& e : fs::directory_iterator(cache)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("map_", 0) == 0 && name.rfind("map_" + key, 0) != 0) fs::remove_all(e.path());
      }
      std::ofstream(config) << yaml.str();
      const auto r = run(kBin + " map build --config " + config.string() + " --out " + map_.string() +
                             " --overwrite --quiet --json",
                         dir_);
      if (r.code != 0) fs::remove(map_);
      ::flock(lock, LOCK_UN);
      ::close(lock);
      ASSERT_EQ(r.code, 0) << r.err;
    } else {
      ::flock(lock, LOCK_UN);
      ::close(lock);
    }
    map_config_ = config;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  fs::path fresh(const std::string& name) {
    const auto p = dir_ / name;
    fs::create_directories(p);
    return p;
  }
};

}  // namespace cli
