// DdsRobot (the adapter's side) against serve() (the robot's side) and against peers that
// misbehave, on a private loopback domain: every failure a DDS robot can show ends in a result or
// a RobotError that names it, and nothing waits past its timeout.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <thread>

#include "dds_fixture.hpp"
#include "safeite/core/error.hpp"
#include "safeite/dds/dds_robot.hpp"
#include "safeite/dds/link.hpp"
#include "safeite/dds/serve.hpp"

using namespace safeite;
using namespace safeite::dds;

namespace {

// Speed = params[0], safety = {2 params[1]}; counts its runs; a re-run reports its number as speed.
class ScriptedRobot : public ite::Robot {
 public:
  ite::Observation execute(const ite::TrialRequest& r) override {
    ite::validate_request(r);
    ++runs;
    ite::Observation o;
    o.ok = true;
    o.speed = r.params.at(0);
    o.safety = {2 * r.params.at(1)};
    return o;
  }
  ite::Observation rerun(const ite::RerunRequest& r) override {
    ite::Observation o = execute(r.gait);
    o.speed = 100.0 * r.rerun / r.reruns / 10;  // 10 x k / reruns, to see which re-run ran
    return o;
  }
  std::string name() const override { return "scripted"; }
  std::atomic<int> runs{0};
};

ite::TrialRequest trial(int n, double speed, double safety) {
  ite::TrialRequest t;
  t.trial = n;
  t.cell = 10 + n;
  t.params = {speed, safety, 0.5};
  t.descriptor = {0.1, 0.2};
  return t;
}

class DdsRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dds_test::use_loopback();
    options_.domain = dds_test::private_domain();
    options_.timeout_s = 10;
    options_.connect_timeout_s = 10;
    options_.damage = "locked_left_shoulder";
  }
  void TearDown() override {
    stop_ = true;
    if (peer_.joinable()) peer_.join();
  }
  // serve() on `robot` in a thread until the test ends.
  void serve_in_background(ite::Robot& robot) {
    peer_ = std::thread([this, &robot] {
      ServeOptions s;
      s.domain = options_.domain;
      report_ = serve(robot, s, stop_);
    });
  }
  // A hand-written robot side: `answer` gets each request and the link to write results on.
  template <class Answer>
  void peer_in_background(Answer answer) {
    peer_ = std::thread([this, answer] {
      Link link(Link::Side::kRobot, options_.domain);
      while (!stop_) {
        for (const RequestMessage& m : link.take_requests(0.05)) answer(m, link);
      }
    });
  }
  ResultMessage result_for(const RequestMessage& m, double speed, std::vector<double> safety) {
    ResultMessage r;
    r.run_id = m.run_id;
    r.trial = m.trial;
    r.revalidation = m.revalidation;
    r.speed = speed;
    r.safety = std::move(safety);
    r.ok = true;
    return r;
  }

  DdsRobotOptions options_;
  std::atomic<bool> stop_{false};
  std::thread peer_;
  ServeReport report_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_F(DdsRobotTest, TrialsAndRerunsGoThroughServe) {
  ScriptedRobot robot;
  serve_in_background(robot);
  DdsRobot dds(options_);
  for (int n = 1; n <= 3; ++n) {
    const ite::Observation o = dds.execute(trial(n, 0.1 * n, 0.3));
    ASSERT_TRUE(o.ok) << o.message;
    EXPECT_DOUBLE_EQ(o.speed, 0.1 * n);
    ASSERT_EQ(o.safety.size(), 1u);
    EXPECT_DOUBLE_EQ(o.safety[0], 0.6);
    EXPECT_GT(o.wall_time, 0.0);
  }
  ite::RerunRequest rerun;
  rerun.rerun = 2;
  rerun.reruns = 4;
  rerun.gait = trial(3, 0.3, 0.3);
  const ite::Observation again = dds.rerun(rerun);
  ASSERT_TRUE(again.ok);
  EXPECT_DOUBLE_EQ(again.speed, 5.0);  // re-run 2 of 4 reached the robot as a re-run
  rerun.noise = false;
  EXPECT_THROW(dds.rerun(rerun), InvalidArgument);
  EXPECT_EQ(robot.runs, 4);
  EXPECT_EQ(dds.name(), "dds domain " + std::to_string(options_.domain) + " (robot scripted)");
  EXPECT_EQ(dds.skipped_results(), 0u);
}

TEST_F(DdsRobotTest, NoPeerIsAnErrorAfterTheConnectTimeout) {
  options_.connect_timeout_s = 0.5;
  DdsRobot dds(options_);
  const auto start = std::chrono::steady_clock::now();
  const std::string e = error_of([&] { dds.execute(trial(1, 0.1, 0.1)); });
  EXPECT_NE(e.find("trial 1: no robot on DDS domain " + std::to_string(options_.domain)), std::string::npos)
      << e;
  EXPECT_NE(e.find("rt/safe_ite/trial_request"), std::string::npos) << e;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST_F(DdsRobotTest, APeerThatNeverAnswersIsATimeout) {
  peer_in_background([](const RequestMessage&, Link&) {});
  options_.timeout_s = 0.5;
  DdsRobot dds(options_);
  const std::string e = error_of([&] { dds.execute(trial(1, 0.1, 0.1)); });
  EXPECT_NE(e.find("trial 1: no result within 0.5 s"), std::string::npos) << e;
}

TEST_F(DdsRobotTest, StrayLateAndDuplicateResultsAreSkipped) {
  peer_in_background([this](const RequestMessage& m, Link& link) {
    ResultMessage other = result_for(m, 9.0, {9.0});
    other.run_id = "someone-else";
    link.write(other);
    if (m.trial > 1) {
      ResultMessage late = result_for(m, 8.0, {8.0});
      late.trial = m.trial - 1;
      link.write(late);
    }
    link.write(result_for(m, 0.1 * m.trial, {1.0}));
    link.write(result_for(m, 7.0, {7.0}));  // a duplicate, seen while the next trial waits
  });
  DdsRobot dds(options_);
  for (int n = 1; n <= 3; ++n) {
    const ite::Observation o = dds.execute(trial(n, 0.5, 0.5));
    ASSERT_TRUE(o.ok);
    EXPECT_DOUBLE_EQ(o.speed, 0.1 * n) << n;
  }
  EXPECT_GE(dds.skipped_results(), 5u);
}

TEST_F(DdsRobotTest, AbsurdOrNonFiniteValuesAreAFailedTrialKeepingThem) {
  peer_in_background([this](const RequestMessage& m, Link& link) {
    const double speed = m.trial == 1 ? 1e300 : 0.1;
    const double safety = m.trial == 2 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    link.write(result_for(m, speed, {safety}));
  });
  DdsRobot dds(options_);
  const ite::Observation a = dds.execute(trial(1, 0.5, 0.5));
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("result refused"), std::string::npos) << a.message;
  EXPECT_NE(a.message.find("1.0000000000000001e+300"), std::string::npos) << a.message;
  const ite::Observation b = dds.execute(trial(2, 0.5, 0.5));
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.message.find("nan"), std::string::npos) << b.message;
  EXPECT_TRUE(dds.execute(trial(3, 0.5, 0.5)).ok);
}

TEST_F(DdsRobotTest, TheWrongNumberOfSafetyValuesIsAnError) {
  peer_in_background([this](const RequestMessage& m, Link& link) {
    link.write(result_for(m, 0.1, {1.0, 2.0}));
  });
  DdsRobot dds(options_);
  const std::string e = error_of([&] { dds.execute(trial(1, 0.5, 0.5)); });
  EXPECT_NE(e.find("trial 1: the result has 2 safety values, the map has 1"), std::string::npos) << e;
}

TEST_F(DdsRobotTest, ARobotThatLeavesIsAnErrorUnlessItComesBack) {
  // The robot answers trial 1, then leaves while trial 2 is pending, then a new one comes back and
  // runs the still-published request.
  std::atomic<int> phase{0};
  peer_ = std::thread([this, &phase] {
    {
      Link link(Link::Side::kRobot, options_.domain);
      for (bool answered = false; !answered && !stop_;) {
        for (const RequestMessage& m : link.take_requests(0.05)) {
          link.write(result_for(m, 0.1, {1.0}));
          answered = true;
        }
      }
      while (phase == 0 && !stop_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }  // the robot leaves
    Link back(Link::Side::kRobot, options_.domain);
    while (!stop_) {
      for (const RequestMessage& m : back.take_requests(0.05))
        back.write(result_for(m, 0.2 * m.trial, {1.0}));
    }
  });
  options_.connect_timeout_s = 5;
  DdsRobot dds(options_);
  EXPECT_TRUE(dds.execute(trial(1, 0.5, 0.5)).ok);
  phase = 1;
  const ite::Observation o = dds.execute(trial(2, 0.5, 0.5));
  ASSERT_TRUE(o.ok);
  EXPECT_DOUBLE_EQ(o.speed, 0.4);  // run by the robot that came back
}

TEST_F(DdsRobotTest, ARobotThatLeavesForGoodIsAnError) {
  peer_ = std::thread([this] {
    Link link(Link::Side::kRobot, options_.domain);
    for (bool answered = false; !answered && !stop_;) {
      for (const RequestMessage& m : link.take_requests(0.05)) {
        (void)m;
        answered = true;  // takes the request, then leaves without answering
      }
    }
  });
  options_.connect_timeout_s = 0.5;
  DdsRobot dds(options_);
  const std::string e = error_of([&] { dds.execute(trial(1, 0.5, 0.5)); });
  EXPECT_NE(e.find("trial 1: the robot left DDS domain"), std::string::npos) << e;
}

TEST_F(DdsRobotTest, ServeAnswersARepeatedRequestWithoutASecondRun) {
  ScriptedRobot robot;
  serve_in_background(robot);
  Link adapter(Link::Side::kAdapter, options_.domain);
  while (adapter.peers() == 0) adapter.take_results(0.05);
  RequestMessage m;
  m.run_id = "r1";
  m.trial = 1;
  m.cell = 3;
  m.params = {0.25, 0.5, 0.5};
  std::vector<ResultMessage> got;
  for (int sent = 0; sent < 2; ++sent) {
    adapter.write(m);
    for (int i = 0; i < 100 && got.size() < static_cast<std::size_t>(sent + 1); ++i) {
      for (ResultMessage& r : adapter.take_results(0.05)) got.push_back(r);
    }
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(robot.runs, 1);
  EXPECT_DOUBLE_EQ(got[1].speed, 0.25);
  // A request the robot refuses (a parameter beyond [0, 1]) is a failed result with the reason.
  m.trial = 2;
  m.params = {1.5, 0.5, 0.5};
  adapter.write(m);
  std::vector<ResultMessage> refused;
  for (int i = 0; i < 100 && refused.empty(); ++i) refused = adapter.take_results(0.05);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_FALSE(refused[0].ok);
  EXPECT_NE(refused[0].message.find("request refused"), std::string::npos) << refused[0].message;
  EXPECT_EQ(refused[0].robot, "scripted");
}

TEST(DdsRobotOptions, OutOfRangeValuesAreRefused) {
  DdsRobotOptions o;
  o.domain = 233;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.domain = 0;
  o.timeout_s = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.timeout_s = 1;
  o.safety_count = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

// In a fresh process (the library is opened once per process): the error names the package.
TEST(DdsLibrary, AMissingCycloneDdsNamesThePackage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        ::setenv("SAFEITE_DDS_LIBRARY", "/nonexistent/libddsc.so.0", 1);
        const std::string e = error_of([] { Link link(Link::Side::kAdapter, 0); });
        const bool named = e.find("apt-get install libddsc0debian") != std::string::npos &&
                           e.find("SAFEITE_DDS_LIBRARY") != std::string::npos;
        std::fprintf(stderr, "%s\n", e.c_str());
        std::exit(named ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "cannot be loaded");
}
