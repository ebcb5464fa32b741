// pipeline::load_map_for_adaptation: the numbers a map stores (its calibrated safety threshold, its
// config's episode length) are checked with their declared ranges where the map is loaded.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error_of.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

// A one-elite map at SAFEITE_BINARY_DIR/test_pipeline/maps/<name> storing `threshold` and `config`.
std::string saved_map(const std::string& name, double threshold, const std::string& config) {
  const std::filesystem::path dir = std::filesystem::path(SAFEITE_BINARY_DIR) / "test_pipeline" / "maps";
  std::filesystem::create_directories(dir);
  qd::ArchiveConfig c;
  c.dimensions = {{"contact", 2, 0, 1}, {"safety", 2, 0, 2}};
  c.measure_names = {"speed", "safety"};
  qd::Archive archive(c, 2);
  archive.add(std::vector<double>{0.25, 0.75}, 1.5, std::vector<double>{0.1, 1.5},
              std::vector<double>{0.3, 1.5}, 4);
  qd::ArchiveMetadata meta;
  meta.config_yaml = config;
  meta.extra["safety_threshold"] = threshold;
  const std::string path = (dir / name).string();
  qd::save_archive(path, archive, meta);
  return path;
}

TEST(MapForAdaptation, StoredNumbersAreCheckedWithTheirRanges) {
  const std::string good = saved_map("good.h5", 1.25, "robot: r.yaml\nepisode_duration: 2.5\n");
  const MapForAdaptation m = load_map_for_adaptation(good);
  ASSERT_TRUE(m.threshold);
  EXPECT_EQ(*m.threshold, 1.25);
  EXPECT_EQ(m.episode_duration, 2.5);
  EXPECT_EQ(m.robot_path, "r.yaml");

  const std::string huge = saved_map("huge_threshold.h5", 1e300, "robot: r.yaml\n");
  EXPECT_EQ(error_of([&] { load_map_for_adaptation(huge); }),
            huge + ": stored safety_threshold: expected [-1000000000, 1000000000], got 1e+300");
  const std::string long_episode =
      saved_map("long_episode.h5", 1.0, "robot: r.yaml\nepisode_duration: 1e6\n");
  EXPECT_EQ(error_of([&] { load_map_for_adaptation(long_episode); }),
            long_episode + " (stored config): episode_duration: expected [0, 3600], got 1e6");
}

}  // namespace
}  // namespace safeite::pipeline
