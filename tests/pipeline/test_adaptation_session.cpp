#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error_of.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/pipeline/adaptation_session.hpp"
#include "safeite/pipeline/sim_robot.hpp"
#include "safeite/sim/physics_options.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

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

// Headers record the simulated robot's model hash; a log written before they did (no model_hash)
// resumes with its header as it was; a log of another model does not resume.
// The robot file's `physics:` overrides are in the header when set, and absent (as before) when not.
TEST(AdaptationSession, TheHeaderRecordsPhysicsOverridesOnlyWhenSet) {
  EXPECT_FALSE(sim_robot_json("r.yaml", "intact", false, 0.0, {}, "abc").contains("physics"));
  EXPECT_FALSE(sim_robot_json("r.yaml", "intact", false, 0.0, {}, "abc", sim::PhysicsOptions{}.to_json())
                   .contains("physics"));
  sim::PhysicsOptions p;
  p.solver = mjSOL_PGS;
  p.iterations = 10;
  const nlohmann::json j = sim_robot_json("r.yaml", "intact", false, 0.0, {}, "abc", p.to_json());
  EXPECT_EQ(j["physics"].dump(), R"({"iterations":10,"solver":"pgs"})");
}

TEST(AdaptationSession, ALogFromBeforeModelHashesResumesAndAnotherModelsDoesNot) {
  const std::string dir = scratch("model_hash");
  const nlohmann::json hashed = sim_robot_json("r.yaml", "intact", false, 0.0, {}, "abc");
  EXPECT_EQ(hashed["model_hash"], "abc");
  EXPECT_FALSE(sim_robot_json("r.yaml", "intact", false, 0.0).contains("model_hash"));
  nlohmann::json old = hashed;
  old.erase("model_hash");
  FakeRobot a;
  {  // a session holds its log's lock until it ends
    AdaptationSession before(ite::Adapter(synthetic_prior(), config(6)), a, old, 1);
    before.create(dir + "/old.jsonl");
  }
  const auto lines = lines_of(dir + "/old.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  FakeRobot b;
  AdaptationSession now(ite::Adapter(synthetic_prior(), config(6)), b, hashed, 1);
  EXPECT_EQ(now.open(dir + "/old.jsonl"), AdaptationSession::Start::kResumed);
  now.run();
  EXPECT_EQ(lines_of(dir + "/old.jsonl").front(), lines.front()) << "the old header is kept";
  EXPECT_FALSE(ite::read_trial_log(dir + "/old.jsonl").header.config["robot"].contains("model_hash"));

  FakeRobot c;
  {
    AdaptationSession first(ite::Adapter(synthetic_prior(), config(6)), c, hashed, 1);
    first.create(dir + "/new.jsonl");
  }
  nlohmann::json other = hashed;
  other["model_hash"] = "def";
  AdaptationSession another(ite::Adapter(synthetic_prior(), config(6)), c, other, 1);
  const std::string e = error_of([&] { another.resume(dir + "/new.jsonl"); });
  EXPECT_NE(e.find("config differs (robot.model_hash)"), std::string::npos) << e;
}

// The summary line without its wall time.
nlohmann::json summary_of(const std::string& path) {
  nlohmann::json j = ite::read_trial_log(path).summary.value_or(nullptr);
  if (j.is_object()) j.erase("wall_time_s");
  return j;
}

TEST(AdaptationSession, AKilledRunResumesToTheUninterruptedLogWhereverItWasCut) {
  const std::string dir = scratch("killed");
  FakeRobot a;
  AdaptationSession whole(ite::Adapter(synthetic_prior(), config(8)), a, kRobotJson, 1);
  whole.create(dir + "/whole.jsonl");
  whole.run();
  const std::string text = io::read_file(dir + "/whole.jsonl");
  // Killed after k trials, in the middle of writing the next line (or the summary).
  std::size_t line_end = text.find('\n') + 1;  // after the header
  for (int k = 0; k <= 8; ++k) {
    const std::string cut = dir + "/cut" + std::to_string(k) + ".jsonl";
    std::ofstream(cut, std::ios::binary) << text.substr(0, line_end + 25);
    FakeRobot b;
    AdaptationSession resumed(ite::Adapter(synthetic_prior(), config(8)), b, kRobotJson, 1);
    ASSERT_EQ(resumed.open(cut), AdaptationSession::Start::kResumed) << k;
    resumed.run();
    EXPECT_EQ(b.calls, 8 - k) << "the " << k << " logged trials are replayed, not run again";
    EXPECT_EQ(trials_of(cut), trials_of(dir + "/whole.jsonl")) << "cut after " << k << " trials";
    EXPECT_EQ(summary_of(cut), summary_of(dir + "/whole.jsonl")) << k;
    line_end = text.find('\n', line_end) + 1;
  }
}

// Fails on one trial, as a robot link that dies or a process killed while the trial runs.
class DyingRobot : public FakeRobot {
 public:
  explicit DyingRobot(int dies_on) : dies_on_(dies_on) {}
  ite::Observation execute(const ite::TrialRequest& r) override {
    if (r.trial == dies_on_) throw RobotError("the robot link died");
    return FakeRobot::execute(r);
  }

 private:
  int dies_on_;
};

TEST(AdaptationSession, ARunThatDiesMidwayLeavesALogThatResumesToTheSameRun) {
  const std::string dir = scratch("dies");
  FakeRobot a;
  AdaptationSession whole(ite::Adapter(synthetic_prior(), config(7)), a, kRobotJson, 3);
  whole.create(dir + "/whole.jsonl");
  whole.run();
  {
    DyingRobot dying(4);
    AdaptationSession first(ite::Adapter(synthetic_prior(), config(7)), dying, kRobotJson, 3);
    EXPECT_EQ(first.open(dir + "/log.jsonl"), AdaptationSession::Start::kCreated);
    EXPECT_THROW(first.run(), RobotError);
  }  // its process ends: the log's lock is released
  const auto partial = ite::read_trial_log(dir + "/log.jsonl");
  EXPECT_EQ(partial.trials.size(), 3u) << "every finished trial was logged before the next one";
  EXPECT_FALSE(partial.summary);
  FakeRobot b;
  AdaptationSession second(ite::Adapter(synthetic_prior(), config(7)), b, kRobotJson, 3);
  EXPECT_EQ(second.open(dir + "/log.jsonl"), AdaptationSession::Start::kResumed);
  second.run();
  EXPECT_EQ(b.calls, 4);
  EXPECT_EQ(trials_of(dir + "/log.jsonl"), trials_of(dir + "/whole.jsonl"));
  EXPECT_EQ(summary_of(dir + "/log.jsonl"), summary_of(dir + "/whole.jsonl"));
}

TEST(AdaptationSession, ErrorsNameTheLogAndWhatIsWrong) {
  const std::string dir = scratch("errors");
  const std::string log = dir + "/log.jsonl";
  FakeRobot robot;
  {
    AdaptationSession done(ite::Adapter(synthetic_prior(), config(3)), robot, kRobotJson, 1);
    done.create(log);
    done.run();
  }
  auto session = [&](std::uint64_t seed) {
    return AdaptationSession(ite::Adapter(synthetic_prior(), config(3)), robot, kRobotJson, seed);
  };
  std::string e = error_of([&] { session(1).resume(log); });
  EXPECT_EQ(e.rfind(log + ": cannot resume: the run is finished", 0), 0u) << e;

  auto lines = lines_of(log);
  lines.pop_back();  // an unfinished run
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  std::ofstream(log, std::ios::trunc) << text;
  e = error_of([&] { session(2).open(log); });
  EXPECT_EQ(e.rfind(log + ": cannot resume: the log belongs to another run", 0), 0u) << e;
  EXPECT_NE(e.find("seed 1 in the log, 2 for this run"), std::string::npos) << e;

  lines[2] = "{\"type\": \"trial\", \"trial\": ";
  text.clear();
  for (const auto& l : lines) text += l + "\n";
  std::ofstream(log, std::ios::trunc) << text;
  e = error_of([&] { session(1).open(log); });
  EXPECT_EQ(e.rfind(log + ": line 3: corrupt line (not JSON)", 0), 0u) << e;
}

// Re-runs the FakeRobot's gait: re-run k's speed depends on k and on the noise, every third noisy
// re-run is unsafe; counts trials and re-runs apart.
class RerunRobot : public FakeRobot {
 public:
  ite::Observation rerun(const ite::RerunRequest& r) override {
    ++reruns;
    asked.push_back(r);
    ite::Observation o = FakeRobot::execute(r.gait);
    --calls;  // not a trial
    o.speed *= r.noise ? 1.0 + 0.01 * r.rerun : 1.0;
    if (r.noise && r.rerun % 3 == 0) o.safety = {5.0};
    return o;
  }
  int reruns = 0;
  std::vector<ite::RerunRequest> asked;
};

// The re-run lines without their wall times.
std::vector<nlohmann::json> reruns_of(const std::string& path) {
  std::vector<nlohmann::json> out;
  for (const auto& record : ite::read_trial_log(path).reruns) {
    nlohmann::json j = ite::to_json(record);
    j.erase("wall_time");
    out.push_back(j);
  }
  return out;
}

const ite::RevalidationPlan kPlan{5, 1};

AdaptationSession revalidating(ite::Robot& robot, int trials, ite::RevalidationPlan plan = kPlan) {
  return AdaptationSession(ite::Adapter(synthetic_prior(), config(trials)), robot, kRobotJson, 1,
                           nlohmann::json::object(), plan);
}

TEST(AdaptationSession, TheBestSafeTrialsGaitIsReRunAfterTheTrialsAndIsNotATrial) {
  const std::string log = scratch("revalidation") + "/log.jsonl";
  RerunRobot robot;
  AdaptationSession session = revalidating(robot, 6);
  EXPECT_EQ(session.open(log), AdaptationSession::Start::kCreated);
  std::vector<int> seen;
  const ite::Summary summary = session.run({}, [&](const ite::RerunRecord& r) { seen.push_back(r.rerun); });
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(robot.calls, 6) << "six trials";
  EXPECT_EQ(robot.reruns, 6) << "5 noisy and 1 noise-free re-run";
  EXPECT_EQ(summary.trials, 6) << "re-runs are not trials";
  EXPECT_EQ(session.adapter().trials().size(), 6u) << "no model update";
  ASSERT_TRUE(summary.best_safe);
  for (const ite::RerunRequest& r : robot.asked) {
    EXPECT_EQ(r.gait.trial, summary.best_safe->trial) << "the recommended gait is the best safe trial";
    EXPECT_EQ(r.gait.cell, summary.best_safe->cell);
    EXPECT_EQ(r.gait.params, session.adapter().trials().at(summary.best_safe->trial - 1).params);
    EXPECT_EQ(r.noise, r.rerun <= 5);
    EXPECT_EQ(r.reruns, 6);
  }
  const ite::TrialLogContents c = ite::read_trial_log(log);
  EXPECT_EQ(c.header.revalidation, kPlan);
  EXPECT_EQ(c.reruns.size(), 6u);
  EXPECT_EQ(c.summary->value("trials", 0), 6);
  EXPECT_EQ(c.summary->value("unsafe_trials", -1), summary.unsafe_trials)
      << "re-run 3 was unsafe, not a trial";
  const ite::RevalidationSummary r = session.revalidation();
  EXPECT_EQ(r.noisy, 5);
  EXPECT_EQ(r.noisy_safe, 4) << "re-run 3 is unsafe";
  EXPECT_EQ(r.noise_free_safe, 1);
  EXPECT_TRUE(*r.recovered()) << "4 of 5 noisy and the noise-free one";
  EXPECT_EQ(session.open(log), AdaptationSession::Start::kFinished);
  // Off: no re-run, and the log is finished after its summary.
  RerunRobot off_robot;
  AdaptationSession off = revalidating(off_robot, 6, ite::RevalidationPlan::off());
  off.open(scratch("revalidation_off") + "/log.jsonl");
  off.run();
  EXPECT_EQ(off_robot.reruns, 0);
  EXPECT_FALSE(off.revalidation().recovered().has_value()) << "no verdict without re-runs";
}

TEST(AdaptationSession, ARunWithoutASafeTrialHasNothingToReRun) {
  const std::string log = scratch("revalidation_unsafe") + "/log.jsonl";
  RerunRobot robot;
  ite::AdaptConfig strict = config(3);
  strict.thresholds = {0.5};  // every trial of the FakeRobot is unsafe
  AdaptationSession session(ite::Adapter(synthetic_prior(), strict), robot, kRobotJson, 1,
                            nlohmann::json::object(), kPlan);
  session.open(log);
  session.run();
  EXPECT_FALSE(session.summary().best_safe);
  EXPECT_EQ(robot.reruns, 0);
  EXPECT_TRUE(ite::read_trial_log(log).reruns.empty());
  EXPECT_FALSE(*session.revalidation().recovered()) << "nothing to deploy: not recovered";
  EXPECT_EQ(session.open(log), AdaptationSession::Start::kFinished);
}

TEST(AdaptationSession, KilledDuringTheReValidationItResumesToTheUninterruptedLog) {
  const std::string dir = scratch("revalidation_killed");
  RerunRobot a;
  AdaptationSession whole = revalidating(a, 6);
  whole.create(dir + "/whole.jsonl");
  whole.run();
  const auto lines = lines_of(dir + "/whole.jsonl");
  ASSERT_EQ(lines.size(), 1u + 6 + 1 + 6);
  // Killed after the summary and k re-runs, in the middle of writing the next line (k < 6).
  for (std::size_t k = 0; k <= 6; ++k) {
    const std::string cut = dir + "/cut" + std::to_string(k) + ".jsonl";
    {
      std::ofstream out(cut, std::ios::binary);
      for (std::size_t i = 0; i < 8 + k; ++i) out << lines[i] << "\n";
      if (k < 6) out << lines[8 + k].substr(0, 30);
    }
    RerunRobot b;
    AdaptationSession resumed = revalidating(b, 6);
    if (k == 6) {
      EXPECT_EQ(resumed.open(cut), AdaptationSession::Start::kFinished);
      continue;
    }
    ASSERT_EQ(resumed.open(cut), AdaptationSession::Start::kRevalidating) << k;
    EXPECT_TRUE(resumed.resumed_after_trials());
    const ite::Summary summary = resumed.run();
    EXPECT_EQ(b.calls, 0) << "the trials are over: none is run or replayed";
    EXPECT_EQ(b.reruns, static_cast<int>(6 - k)) << "only the missing re-runs";
    EXPECT_EQ(summary.trials, 6);
    EXPECT_EQ(trials_of(cut), trials_of(dir + "/whole.jsonl")) << k;
    EXPECT_EQ(summary_of(cut), summary_of(dir + "/whole.jsonl")) << k;
    EXPECT_EQ(reruns_of(cut), reruns_of(dir + "/whole.jsonl")) << "killed after " << k << " re-runs";
    EXPECT_EQ(ite::to_json(resumed.revalidation()), ite::to_json(whole.revalidation())) << k;
  }
}

TEST(AdaptationSession, ALogFromBeforeReValidationGetsItsReRunsOnResume) {
  const std::string dir = scratch("revalidation_old");
  RerunRobot a;
  AdaptationSession whole = revalidating(a, 5);
  whole.create(dir + "/whole.jsonl");
  whole.run();
  // The same run as logged before re-validation existed: no plan in the header, no re-runs.
  const auto lines = lines_of(dir + "/whole.jsonl");
  nlohmann::json header = nlohmann::json::parse(lines[0]);
  header.erase("revalidation");
  {
    std::ofstream out(dir + "/old.jsonl", std::ios::binary);
    out << header.dump() << "\n";
    for (std::size_t i = 1; i <= 6; ++i) out << lines[i] << "\n";
  }
  RerunRobot b;
  AdaptationSession resumed = revalidating(b, 5);
  ASSERT_EQ(resumed.open(dir + "/old.jsonl"), AdaptationSession::Start::kRevalidating);
  resumed.run();
  EXPECT_EQ(b.calls, 0);
  EXPECT_EQ(b.reruns, 6);
  EXPECT_EQ(reruns_of(dir + "/old.jsonl"), reruns_of(dir + "/whole.jsonl"));
  EXPECT_FALSE(ite::read_trial_log(dir + "/old.jsonl").header.revalidation) << "the header is left as it was";
  RerunRobot c;
  AdaptationSession again = revalidating(c, 5);
  EXPECT_EQ(again.open(dir + "/old.jsonl"), AdaptationSession::Start::kFinished);
  // Another plan than the log's is another run.
  RerunRobot d;
  AdaptationSession other = revalidating(d, 5, {3, 0});
  EXPECT_THROW(other.resume(dir + "/whole.jsonl"), IoError);
}

TEST(SimRobot, AFallenRobotReportsTwiceEachThreshold) {
  EXPECT_EQ(fallen_robot_safety({1.5, 0.25}), (std::vector<double>{3.0, 0.5}));
  EXPECT_TRUE(fallen_robot_safety({}).empty());
}

}  // namespace
}  // namespace safeite::pipeline
