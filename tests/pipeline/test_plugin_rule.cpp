// Adding an algorithm is one registration: a selection rule declared in this file alone (with an
// option and a log field of its own, and state that only replay can restore) runs through the
// adaptation session's log, is killed with SIGKILL in the middle of a trial, and resumes to the
// same trials as an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/pipeline/adaptation_session.hpp"

namespace safeite::pipeline {
namespace {

namespace fs = std::filesystem;

// Walks the map's candidates with a stride, skipping tried ones: its position is state that a
// resumed run recovers only by replaying every logged choice.
class StrideRule final : public ite::SelectionRule {
 public:
  explicit StrideRule(int stride) : stride_(stride) {}
  ite::Choice choose(const ite::ChoiceInput& in) override {
    const Eigen::Index n = in.prior.size();
    for (Eigen::Index k = 0; k < n; ++k) {
      position_ = (position_ + stride_) % n;
      if (in.excluded.empty() || !in.excluded[static_cast<std::size_t>(position_)]) break;
    }
    ite::Choice c;
    c.selection.index = position_;
    c.selection.score = static_cast<double>(position_);
    return c;
  }
  void observe(const ite::Choice& c, double, ite::TrialRecord& r) override {
    r.fields["stride"] = {{"position", c.selection.index}};
  }

 private:
  int stride_;
  Eigen::Index position_ = 0;
};

const bool kRegistered = [] {
  ite::OptionSection s;
  s.name = "stride";
  s.fields = {
      config::Field::count("stride", 7, Range::count(1, 1000), "stride: candidates stepped per trial")};
  ite::AlgorithmInfo a;
  a.name = "test-stride";
  a.title = "stride (test)";
  a.description = "every stride-th untried candidate";
  a.sections = {s};
  a.make = [](const ite::RuleSetup& setup) {
    return std::make_unique<StrideRule>(setup.config.get<int>("stride"));
  };
  ite::register_algorithm(a);
  return true;
}();

ite::MapPrior prior_of(int n) {
  ite::MapPrior p;
  p.inputs.resize(n, 1);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {1.5};
  p.map_hash = "stride-map";
  for (int i = 0; i < n; ++i) {
    p.inputs(i, 0) = (i + 0.5) / n;
    p.speed(i) = 0.2 + 0.1 * std::sin(i);
    p.safety(i, 0) = 1.0 + (i % 5) * 0.2;
    p.solutions.push_back({p.inputs(i, 0)});
    p.descriptors.push_back({p.inputs(i, 0)});
    p.cells.push_back(i);
  }
  return p;
}

// Measures what the map predicts, slowed; kills its own process at trial `kill_at` (0: never).
class Robot final : public ite::Robot {
 public:
  explicit Robot(int kill_at) : kill_at_(kill_at) {}
  ite::Observation execute(const ite::TrialRequest& r) override {
    if (r.trial == kill_at_) ::raise(SIGKILL);
    ite::Observation o;
    o.speed = 0.8 * (0.2 + 0.1 * std::sin(static_cast<double>(r.cell)));
    o.safety = {1.1 + (r.cell % 5) * 0.2};
    o.wall_time = 1.0;
    return o;
  }
  std::string name() const override { return "stride-robot"; }

 private:
  int kill_at_;
};

ite::AdaptConfig stride_config() {
  ite::AdaptConfig c;
  c.algorithm = "test-stride";
  c.stopping.max_trials = 12;
  c.set("stride", 5);
  return c;
}

void run_session(const std::string& log, int kill_at) {
  Robot robot(kill_at);
  AdaptationSession session(ite::Adapter(prior_of(40), stride_config()), robot, {{"mode", "test"}}, 9);
  session.open(log);
  session.run();
}

std::vector<nlohmann::json> trial_lines(const std::string& log) {
  std::vector<nlohmann::json> out;
  for (const auto& t : ite::read_trial_log(log).trials) out.push_back(ite::to_json(t));
  return out;
}

TEST(PluginRule, RunsThroughTheLogAndResumesAfterAKill) {
  ASSERT_TRUE(kRegistered);
  const fs::path dir = fs::path(SAFEITE_BINARY_DIR) / "test_pipeline" / "plugin_rule";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string whole = (dir / "whole.jsonl").string(), killed = (dir / "killed.jsonl").string();
  run_session(whole, 0);

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run_session(killed, 7);
    } catch (...) {
    }
    ::_exit(3);  // reached only if the kill did not happen
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  const ite::TrialLogContents cut = ite::read_trial_log(killed);
  ASSERT_EQ(cut.trials.size(), 6u);  // trials 1-6 were durable before trial 7 started
  EXPECT_FALSE(cut.summary.has_value());

  run_session(killed, 0);  // open() resumes the log
  const auto expected = trial_lines(whole), resumed = trial_lines(killed);
  ASSERT_EQ(resumed.size(), 12u);
  EXPECT_EQ(resumed, expected);
  EXPECT_EQ(resumed[6].at("stride").at("position"), expected[6].at("stride").at("position"));
  EXPECT_TRUE(ite::read_trial_log(killed).summary.has_value());
  // The header records the rule's option, so a resume with another stride is refused.
  EXPECT_EQ(ite::read_trial_log(killed).header.config.at("adapt").at("stride"), 5);
}

}  // namespace
}  // namespace safeite::pipeline
