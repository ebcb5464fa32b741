// The pipeline's script steps (the experiment's report, a map's heatmap) with a fake ScriptRunner:
// the calls they make, and that the library itself runs nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/script_runner.hpp"
#include "safeite/pipeline/experiment_results.hpp"
#include "safeite/pipeline/map_description.hpp"

namespace safeite::pipeline {
namespace {

class FakeRunner : public ScriptRunner {
 public:
  std::string find(const std::string& script) const override { return "/scripts/" + script; }
  void run(const ScriptCall& call) const override { calls.push_back(call); }
  mutable std::vector<ScriptCall> calls;
};

TEST(ScriptSteps, TheReportRunsReportPyOnTheFolder) {
  const std::string dir = ::testing::TempDir() + "/safeite_report_step";
  std::filesystem::remove_all(dir);  // a fresh folder: no runs.csv from an earlier run
  std::filesystem::create_directories(dir);
  FakeRunner runner;
  EXPECT_THROW(run_report(runner, dir, false), IoError) << "no runs.csv yet";
  EXPECT_TRUE(runner.calls.empty());
  std::ofstream(dir + "/runs.csv") << "damage\n";
  run_report(runner, dir, true);
  ASSERT_EQ(runner.calls.size(), 1u);
  EXPECT_EQ(runner.calls[0].script, "report.py");
  EXPECT_EQ(runner.calls[0].args, (std::vector<std::string>{dir, "--quiet"}));
  EXPECT_EQ(runner.calls[0].modules, (std::vector<std::string>{"numpy", "scipy.stats", "matplotlib"}));
}

TEST(ScriptSteps, TheHeatmapRunsMapHeatmapPy) {
  FakeRunner runner;
  EXPECT_EQ(heatmap_script(runner), "/scripts/map_heatmap.py");
  draw_map_heatmap(runner, "m.h5", "m.png");
  draw_map_heatmap(runner, "c.h5", "c.png", "safety,speed");
  ASSERT_EQ(runner.calls.size(), 2u);
  EXPECT_EQ(runner.calls[0].script, "map_heatmap.py");
  EXPECT_EQ(runner.calls[0].args, (std::vector<std::string>{"m.h5", "m.png"}));
  EXPECT_EQ(runner.calls[1].args, (std::vector<std::string>{"c.h5", "c.png", "--dims", "safety,speed"}));
}

}  // namespace
}  // namespace safeite::pipeline
