#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/sim/threaded_evaluator.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::icub;

std::vector<std::vector<double>> random_batch(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<double>> xs(n, std::vector<double>(icub().num_params()));
  for (auto& x : xs) {
    for (double& v : x) v = rng.uniform();
  }
  return xs;
}

void expect_same(const std::vector<EvaluationResult>& a, const std::vector<EvaluationResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].valid, b[i].valid) << i;
    EXPECT_EQ(a[i].steps, b[i].steps) << i;
    EXPECT_EQ(a[i].contacts, b[i].contacts) << i;
    if (a[i].valid) {
      EXPECT_EQ(a[i].speed, b[i].speed) << i;
      EXPECT_EQ(a[i].safety, b[i].safety) << i;
    }
  }
}

TEST(ThreadedEvaluator, ResultsDoNotDependOnThreadCount) {
  const auto xs = random_batch(10, 3);
  NoiseConfig noise = icub().config().noise;
  ASSERT_TRUE(noise.enabled());
  ThreadedEvaluator one(icub(), Damage::named(icub(), "locked_hip"), 1);
  ThreadedEvaluator two(icub(), Damage::named(icub(), "locked_hip"), 2);
  const auto r1 = one.evaluate(xs, 100, noise, 9);
  const auto r2 = two.evaluate(xs, 100, noise, 9);
  expect_same(r1, r2);
  // the evaluation index, not the position in the batch, seeds the noise
  const std::vector<std::vector<double>> tail(xs.begin() + 4, xs.end());
  const auto r3 = two.evaluate(tail, 104, noise, 9);
  expect_same(std::vector<EvaluationResult>(r1.begin() + 4, r1.end()), r3);
}

TEST(ThreadedEvaluator, MatchesTheSingleEvaluator) {
  const auto xs = random_batch(3, 11);
  ThreadedEvaluator batch(icub(), Damage(), 2);
  Evaluator single(icub());
  const auto rs = batch.evaluate(xs);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto r = single.evaluate(xs[i], {}, 0);
    EXPECT_EQ(r.valid, rs[i].valid);
    if (r.valid) {
      EXPECT_EQ(r.speed, rs[i].speed);
    }
  }
}

TEST(ThreadedEvaluator, BadInputs) {
  EXPECT_THROW(ThreadedEvaluator(icub(), Damage(), 0), InvalidArgument);
  ThreadedEvaluator batch(icub(), Damage(), 2);
  auto xs = random_batch(3, 1);
  xs[2].pop_back();
  try {
    batch.evaluate(xs);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("solution 2"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(batch.evaluate({}).empty());
  const Damage bad = Damage::parse("name: x\nchanges:\n  - {type: passive_joint, joint: nope}\n", "inline");
  EXPECT_THROW(ThreadedEvaluator(icub(), bad, 1), ConfigError);
}

// A gap's terrain of steps recompiles the MJCF: experiment runs do it on several threads at once, and
// every model comes out the same (label threads: also under ThreadSanitizer).
TEST(ThreadedEvaluator, GapStepsModelsAreMadeOnSeveralThreadsAlike) {
  const Damage damage = Damage().with_gap(
      GapProfile::parse("name: s\nterrain: {steps: {height: 0.01, width: 0.2, seed: 4}}\n", "s.yaml"));
  std::vector<ModelPtr> models(4);
  std::vector<std::thread> threads;
  for (auto& m : models) threads.emplace_back([&] { m = damage.apply(icub()); });
  for (auto& t : threads) t.join();
  for (const auto& m : models) {
    ASSERT_EQ(m->nhfielddata, models[0]->nhfielddata);
    EXPECT_TRUE(std::equal(m->hfield_data, m->hfield_data + m->nhfielddata, models[0]->hfield_data));
  }
}

}  // namespace
}  // namespace safeite::sim
