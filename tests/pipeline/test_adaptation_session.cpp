#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/adaptation_session.hpp"
#include "safeite/pipeline/sim_robot.hpp"

namespace safeite::pipeline {
namespace {

namespace fs = std::filesystem;

// A 5 x 5 synthetic map over [0,1]^2 whose safety grows with x0 (threshold 1.75).
ite::MapPrior synthetic_prior() {
  ite::MapPrior p;
  const int side = 5, n = side * side;
  p.inputs.resize(n, 2);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {1.75};
  p.map_hash = "synthetic";
  for (int i = 0; i < n; ++i) {
    const double x0 = (i / side + 0.5) / side, x1 = (i % side + 0.5) / side;
    p.inputs.row(i) << x0, x1;
    p.speed(i) = 0.4 * std::exp(-((x0 - 0.7) * (x0 - 0.7) + (x1 - 0.6) * (x1 - 0.6)) / 0.08) + 0.02;
    p.safety(i, 0) = 1.0 + 1.5 * x0;
    p.solutions.push_back({x0, x1});
    p.descriptors.push_back({x0, x1});
    p.cells.push_back(1000 + i);
  }
  return p;
}

// A deterministic robot: the damage halves the speed of the right half of the map.
class FakeRobot : public ite::Robot {
 public:
  ite::Observation execute(const ite::TrialRequest& r) override {
    ++calls;
    ite::Observation o;
    o.ok = true;
    o.speed = (r.params[0] > 0.5 ? 0.5 : 1.0) * (0.3 - 0.2 * std::abs(r.params[1] - 0.5));
    o.safety = {1.0 + 1.4 * r.params[0]};
    return o;
  }
  std::string name() const override { return "fake"; }
  int calls = 0;
};

ite::AdaptConfig config(int trials) {
  ite::AdaptConfig c;
  c.algorithm = "site";
  c.stopping.max_trials = trials;
  return c;
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The trial lines without their wall times (the only field that differs between two runs).
std::vector<nlohmann::json> trials_of(const std::string& path) {
  std::vector<nlohmann::json> out;
  for (const auto& record : ite::read_trial_log(path).trials) {
    nlohmann::json j = ite::to_json(record);
    j.erase("wall_time");
    out.push_back(j);
  }
  return out;
}

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(SAFEITE_BINARY_DIR) / "test_pipeline" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

const nlohmann::json kRobotJson = {{"mode", "fake"}};

TEST(AdaptationSession, RunLogsEveryTrialAndTheSummary) {
  const std::string log = scratch("run") + "/log.jsonl";
  FakeRobot robot;
  AdaptationSession session(ite::Adapter(synthetic_prior(), config(6)), robot, kRobotJson, 5);
  EXPECT_EQ(session.open(log), AdaptationSession::Start::kCreated);
  int seen = 0;
  const ite::Summary summary = session.run([&](const ite::TrialRecord& r) { EXPECT_EQ(r.trial, ++seen); });
  EXPECT_EQ(summary.trials, 6);
  EXPECT_EQ(robot.calls, 6);
  const auto contents = ite::read_trial_log(log);
  EXPECT_EQ(contents.trials.size(), 6u);
  ASSERT_TRUE(contents.summary);
  EXPECT_TRUE(contents.summary->contains("wall_time_s"));
  EXPECT_EQ(contents.header.seed, 5u);
  EXPECT_EQ(contents.header.algorithm, "site");
  EXPECT_EQ(contents.header.robot, "fake");
  EXPECT_EQ(contents.header.config["robot"], kRobotJson);
  EXPECT_EQ(contents.header.config["thresholds"], nlohmann::json::array({1.75}));
}

TEST(AdaptationSession, AResumedRunEndsAsTheUninterruptedOne) {
  const std::string dir = scratch("resume");
  FakeRobot a;
  AdaptationSession whole(ite::Adapter(synthetic_prior(), config(8)), a, kRobotJson, 1);
  whole.create(dir + "/whole.jsonl");
  whole.run();
  // Cut the log after trial 3 (header + 3 trials), as a crash would.
  const auto lines = lines_of(dir + "/whole.jsonl");
  std::ofstream(dir + "/cut.jsonl") << lines[0] << "\n"
                                    << lines[1] << "\n"
                                    << lines[2] << "\n"
                                    << lines[3] << "\n";
  FakeRobot b;
  AdaptationSession resumed(ite::Adapter(synthetic_prior(), config(8)), b, kRobotJson, 1);
  EXPECT_EQ(resumed.open(dir + "/cut.jsonl"), AdaptationSession::Start::kResumed);
  resumed.run();
  EXPECT_EQ(b.calls, 5) << "the 3 logged trials are replayed, not run again";
  EXPECT_EQ(trials_of(dir + "/cut.jsonl"), trials_of(dir + "/whole.jsonl"));
  // A finished log is left alone.
  FakeRobot c;
  AdaptationSession again(ite::Adapter(synthetic_prior(), config(8)), c, kRobotJson, 1);
  EXPECT_EQ(again.open(dir + "/cut.jsonl"), AdaptationSession::Start::kFinished);
  EXPECT_EQ(c.calls, 0);
}

TEST(AdaptationSession, RefusesToResumeAnotherRun) {
  const std::string dir = scratch("other");
  FakeRobot robot;
  AdaptationSession first(ite::Adapter(synthetic_prior(), config(4)), robot, kRobotJson, 1);
  first.create(dir + "/log.jsonl");
  const auto lines_before = lines_of(dir + "/log.jsonl");
  AdaptationSession other_seed(ite::Adapter(synthetic_prior(), config(4)), robot, kRobotJson, 2);
  EXPECT_THROW(other_seed.resume(dir + "/log.jsonl"), IoError);
  AdaptationSession same(ite::Adapter(synthetic_prior(), config(4)), robot, kRobotJson, 1);
  EXPECT_THROW(same.create(dir + "/log.jsonl"), Error) << "a new log never clobbers an existing one";
  EXPECT_THROW(same.run(), StateError) << "no log opened";
}

TEST(SimRobot, AFallenRobotReportsTwiceEachThreshold) {
  EXPECT_EQ(fallen_robot_safety({1.5, 0.25}), (std::vector<double>{3.0, 0.5}));
  EXPECT_TRUE(fallen_robot_safety({}).empty());
}

}  // namespace
}  // namespace safeite::pipeline
