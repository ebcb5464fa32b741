// What `safe-ite adapt` prints, on a tiny synthetic map prior (no simulation).
#include <gtest/gtest.h>

#include "safeite/pipeline/adaptation_report.hpp"

namespace safeite::pipeline {
namespace {

ite::Adapter tiny_adapter() {
  ite::MapPrior p;
  p.inputs.resize(3, 1);
  p.inputs << 0.1, 0.5, 0.9;
  p.speed.resize(3);
  p.speed << 0.1, 0.2, 0.3;
  p.safety.resize(3, 1);
  p.safety << 1.0, 1.2, 1.4;
  p.safety_names = {"safety"};
  p.thresholds = {1.25};
  p.map_hash = "tiny";
  for (int i = 0; i < 3; ++i) {
    p.solutions.push_back({0.1 * i});
    p.descriptors.push_back({0.1 * i});
    p.cells.push_back(10 + i);
  }
  ite::AdaptConfig c;
  c.algorithm = "site";
  return ite::Adapter(std::move(p), c);
}

ite::TrialRecord record(bool ok, bool safe, const std::string& message) {
  ite::TrialRecord r;
  r.trial = 2;
  r.cell = 42;
  r.predictions = {{"speed", {0.25, 0.1}}, {"safety", {1.125, 0.1}}};
  r.ok = ok;
  r.speed = 0.2;
  r.safety = {1.5};
  r.safe = safe;
  r.message = message;
  return r;
}

TEST(AdaptationReport, HeaderNamesAlgorithmRobotCellsAndThresholds) {
  EXPECT_EQ(adaptation_header_text(tiny_adapter(), "fake"),
            "site on fake, 3 candidate cells, threshold 1.250\n"
            "trial     cell   pred_m/s  speed_m/s  pred_safe     safety   safe\n");
}

TEST(AdaptationReport, OneRowPerTrialWithDashesForATrialThatDidNotRun) {
  EXPECT_EQ(trial_row_text(record(true, false, ""), "safety"),
            "    2       42      0.250      0.200      1.125      1.500     NO\n");
  EXPECT_EQ(trial_row_text(record(false, false, "robot fell"), "safety"),
            "    2       42      0.250          -      1.125          -     NO  robot fell\n");
}

TEST(AdaptationReport, JsonIsTheSummaryWithTheRunsSettings) {
  ite::Summary s;
  s.trials = 4;
  const nlohmann::json j = adaptation_summary_json(s, tiny_adapter(), "run.jsonl", "m.h5");
  EXPECT_EQ(j["algorithm"], "site");
  EXPECT_EQ(j["log"], "run.jsonl");
  EXPECT_EQ(j["map"], "m.h5");
  EXPECT_EQ(j["thresholds"], nlohmann::json::array({1.25}));
  EXPECT_EQ(j["trials"], 4);
}

}  // namespace
}  // namespace safeite::pipeline
