#include <gtest/gtest.h>

#include <cmath>

#include "common/error_of.hpp"
#include "safeite/core/config.hpp"
#include "safeite/qd/cma_emitter.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/qd/scheduler.hpp"
#include "safeite/qd/threshold_archive.hpp"

using namespace safeite;
using namespace safeite::qd;
using safeite::testing::error_of;

namespace {

MapElitesConfig parse(const std::string& yaml) {
  return parse_map_elites_config(config::Node::parse(yaml, "map.yaml"));
}

MapElites arm_run(const MapElitesConfig& c, std::uint64_t seed, std::uint64_t evaluations, int bins = 32) {
  const PlanarArm arm;
  MapElites me(c, Archive(arm.archive_config(bins), arm.solution_dim()), Rng(seed));
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = evaluations;
  run_map_elites(me, evaluator, options);
  return me;
}

}  // namespace

// The default config is one variation emitter; spelling it out changes no draw.
TEST(Emitters, AnExplicitVariationEmitterIsTodaysMapElites) {
  MapElitesConfig implicit;
  implicit.initial_batch = 100;
  implicit.batch_size = 64;
  const MapElitesConfig explicit_ = parse(
      "{initial_batch: 100, emitters: [{type: variation, batch_size: 64, variation: {operator: iso_line_dd, "
      "iso_sigma: 0.01, line_sigma: 0.2}}]}");
  const MapElites a = arm_run(implicit, 5, 3000), b = arm_run(explicit_, 5, 3000);
  EXPECT_EQ(a.evaluations(), b.evaluations());
  EXPECT_TRUE(a.archive() == b.archive());
  EXPECT_FALSE(implicit.has_emitters());
  // The default writes what it always wrote: no emitter keys.
  EXPECT_FALSE(to_yaml_node(implicit)["emitters"]);
}

TEST(EmitterConfig, ParsesRoundTripsAndExpandsCounts) {
  const MapElitesConfig c = parse(
      "{initial_batch: 50, emitters: [{type: cma_me, count: 3, batch_size: 12, sigma0: 0.2, x0: 0.5},"
      " {type: cma_mae, count: 2, restart: 40}, {type: variation}],"
      " scheduler: {type: bandit, active: 2, zeta: 0.1, reselect: all},"
      " thresholds: {learning_rate: 0.05, threshold_min: -10}}");
  ASSERT_EQ(c.emitters.size(), 3u);
  EXPECT_EQ(c.emitter_pool().size(), 6u);
  EXPECT_EQ(c.emitters[0].cma.ranking, Ranking::kTwoStageImprovement);
  EXPECT_EQ(c.emitters[0].cma.selection, Selection::kFilter);
  EXPECT_FALSE(c.emitters[0].cma.x0_elite);
  EXPECT_EQ(c.emitters[1].cma.ranking, Ranking::kImprovement);
  EXPECT_EQ(c.emitters[1].cma.selection, Selection::kMu);
  EXPECT_EQ(c.emitters[1].cma.restart, RestartRule::kIterations);
  EXPECT_EQ(c.emitters[1].batch_size, 36u);
  EXPECT_EQ(c.scheduler.type, SchedulerType::kBandit);
  EXPECT_TRUE(c.scheduler.reselect_all);
  EXPECT_DOUBLE_EQ(*c.thresholds.threshold_min, -10.0);
  const MapElitesConfig again = parse(YAML::Dump(to_yaml_node(c)));
  EXPECT_EQ(YAML::Dump(to_yaml_node(again)), YAML::Dump(to_yaml_node(c)));
}

TEST(EmitterConfig, BadKeysAreNamed) {
  auto message = [](const std::string& yaml) { return error_of<ConfigError>([&] { parse(yaml); }); };
  EXPECT_NE(
      message("{batch_size: 64, emitters: [{type: cma_me}]}").find("batch_size: belongs to each emitter"),
      std::string::npos);
  EXPECT_NE(message("{scheduler: {type: bandit, active: 1}}").find("scheduler: needs 'emitters'"),
            std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me}], thresholds: {learning_rate: 0.1}}").find("only cma_mae"),
            std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_es}]}").find("emitters[0].type"), std::string::npos)
      << message("{emitters: [{type: cma_es}]}");
  EXPECT_NE(message("{emitters: [{type: cma_me, sigma0: -1}]}").find("sigma0"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me, batch_size: 1}]}").find("batch_size"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me, iso_sigma: 0.1}]}").find("iso_sigma"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me, restart: often}]}").find("restart"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me, x0: 2}]}").find("x0"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me}], scheduler: {type: bandit}}").find("active >= 1"),
            std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me}], scheduler: {active: 2}}").find("only 1 emitters"),
            std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_mae}], thresholds: {learning_rate: 2}}").find("learning_rate"),
            std::string::npos);
  EXPECT_NE(message("{emitters: []}").find("non-empty"), std::string::npos);
  EXPECT_NE(message("{emitters: [{type: cma_me, count: 0}]}").find("count"), std::string::npos);
}

TEST(ThresholdArchive, AnnealsTowardsTheObjectivesItSees) {
  ThresholdConfig c;
  c.learning_rate = 0.5;
  c.threshold_min = 0.0;
  ThresholdArchive t(c, -100.0, 4);
  EXPECT_EQ(t.threshold_min(), 0.0);
  ThresholdResult r = t.add(2, 4.0);
  EXPECT_EQ(r.status, AddStatus::kNew);
  EXPECT_DOUBLE_EQ(r.value, 4.0);
  EXPECT_DOUBLE_EQ(t.threshold(2), 2.0);  // (1 - 0.5) 0 + 0.5 4
  r = t.add(2, 3.0);
  EXPECT_EQ(r.status, AddStatus::kImproved);  // above the threshold, below the best objective
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  EXPECT_DOUBLE_EQ(t.threshold(2), 2.5);
  r = t.add(2, 2.0);
  EXPECT_EQ(r.status, AddStatus::kNotAdded);
  EXPECT_DOUBLE_EQ(r.value, -0.5);
  EXPECT_EQ(t.add(1, -1.0).status, AddStatus::kNotAdded);  // below threshold_min: not reached
  EXPECT_FALSE(t.reached(1));
  // learning_rate 1: the threshold is the best objective, as in CMA-ME; unset threshold_min is the fallback.
  ThresholdArchive one({1.0, std::nullopt}, -100.0, 2);
  EXPECT_EQ(one.threshold_min(), -100.0);
  one.add(0, 3.0);
  EXPECT_EQ(one.threshold(0), 3.0);
  StateBag bag;
  t.save(bag);
  ThresholdArchive copy(c, -100.0, 4);
  copy.load(bag);
  EXPECT_EQ(copy.threshold(2), 2.5);
  EXPECT_TRUE(copy.reached(2));
}

namespace {
// An emitter that only counts: a stand-in for the scheduler tests.
class FixedEmitter : public Emitter {
 public:
  explicit FixedEmitter(std::int64_t* restarts) : restarts_(restarts) {}
  std::size_t batch_size() const override { return 2; }
  void ask(const Archive&, Rng&, std::vector<double>* out) override {
    out[0].assign(1, 0.5);
    out[1].assign(1, 0.5);
  }
  void tell(const Archive&, Rng&, const std::vector<double>*, const EmitterFeedback*) override {}
  std::int64_t restarts() const override { return *restarts_; }

 private:
  std::int64_t* restarts_;
};

Scheduler fixed_scheduler(const SchedulerConfig& c, std::vector<std::int64_t>& restarts) {
  std::vector<std::unique_ptr<Emitter>> pool;
  for (auto& r : restarts) pool.push_back(std::make_unique<FixedEmitter>(&r));
  return Scheduler(c, std::move(pool));
}
}  // namespace

TEST(Scheduler, RoundRobinTakesActiveEmittersInTurn) {
  std::vector<std::int64_t> restarts(3, 0);
  SchedulerConfig c;
  c.active = 2;
  Scheduler s = fixed_scheduler(c, restarts);
  std::vector<std::vector<std::size_t>> plans;
  for (int i = 0; i < 3; ++i) {
    plans.push_back(s.plan());
    EXPECT_EQ(s.plan(), plans.back()) << "plan() has no side effect";
    s.commit(plans.back());
  }
  EXPECT_EQ(plans, (std::vector<std::vector<std::size_t>>{{0, 1}, {2, 0}, {1, 2}}));
}

TEST(Scheduler, BanditKeepsEmittersUntilTheyRestartThenPrefersTheSuccessful) {
  std::vector<std::int64_t> restarts(3, 0);
  SchedulerConfig c;
  c.type = SchedulerType::kBandit;
  c.active = 1;
  Scheduler s = fixed_scheduler(c, restarts);
  EXPECT_EQ(s.plan(), (std::vector<std::size_t>{0}));
  s.commit(s.plan());
  s.record(0, 2, 0);
  EXPECT_EQ(s.plan(), (std::vector<std::size_t>{0})) << "no restart: stays";
  restarts[0] = 1;
  // Emitters never selected have an infinite UCB1: 1 comes next, then 2.
  EXPECT_EQ(s.plan(), (std::vector<std::size_t>{1}));
  s.commit(s.plan());
  s.record(1, 2, 2);
  restarts[1] = 1;
  EXPECT_EQ(s.plan(), (std::vector<std::size_t>{2}));
  s.commit(s.plan());
  s.record(2, 2, 0);
  restarts[2] = 1;
  // All tried: emitter 1 (2 successes of 2) beats 0 and 2 (none).
  EXPECT_EQ(s.plan(), (std::vector<std::size_t>{1}));
  StateBag bag;
  s.save(bag);
  std::vector<std::int64_t> restarts2 = restarts;
  Scheduler t = fixed_scheduler(c, restarts2);
  t.load(bag);
  EXPECT_EQ(t.plan(), s.plan());
  EXPECT_EQ(t.successes(), s.successes());
}

TEST(CmaEmitter, RanksNewThenImprovedThenTheRestAndInvalidLast) {
  EmitterConfig c = default_emitter_config(EmitterType::kCmaMe);
  c.batch_size = 6;
  CmaEmitter e(c, 3);
  const PlanarArm arm(PlanarArmConfig{3, M_PI});
  const Archive archive(arm.archive_config(8), 3);
  Rng rng(1);
  std::vector<std::vector<double>> batch(6);
  e.ask(archive, rng, batch.data());
  for (const auto& x : batch) {
    ASSERT_EQ(x.size(), 3u);
    for (double v : x) ASSERT_TRUE(v >= 0.0 && v <= 1.0);
  }
  const Eigen::VectorXd before = e.es().state().mean;
  // 0: improved by 5, 1: new, 2: invalid, 3: not added, 4: new with a higher value, 5: improved by 1.
  const EmitterFeedback f[6] = {{true, AddStatus::kImproved, 5.0},  {true, AddStatus::kNew, 1.0},
                                {false, AddStatus::kNotAdded, 0.0}, {true, AddStatus::kNotAdded, 9.0},
                                {true, AddStatus::kNew, 2.0},       {true, AddStatus::kImproved, 1.0}};
  e.tell(archive, rng, batch.data(), f);
  // Four parents with weights from ln(4.5) - ln i: the new mean is their weighted mean, in the
  // order 4, 1, 0, 5.
  const CmaParameters p = cma_parameters(3, 6, 4, CmaWeights::kPositive);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(3);
  const std::size_t order[4] = {4, 1, 0, 5};
  for (std::size_t i = 0; i < 4; ++i)
    expected += p.weights[i] * Eigen::Map<const Eigen::VectorXd>(batch[order[i]].data(), 3);
  EXPECT_LT((e.es().state().mean - expected).norm(), 1e-12) << "before " << before.transpose();
  EXPECT_EQ(e.restarts(), 0);
  // Nothing added: CMA-ME restarts (from the centre while the archive is empty).
  e.ask(archive, rng, batch.data());
  const EmitterFeedback none[6] = {{true, AddStatus::kNotAdded, -1.0}, {true, AddStatus::kNotAdded, -2.0},
                                   {true, AddStatus::kNotAdded, -3.0}, {true, AddStatus::kNotAdded, -4.0},
                                   {true, AddStatus::kNotAdded, -5.0}, {true, AddStatus::kNotAdded, -6.0}};
  e.tell(archive, rng, batch.data(), none);
  EXPECT_EQ(e.restarts(), 1);
  EXPECT_EQ(e.es().state().generation, 0u);
}

// Both CMA emitters fill the 10-joint arm's map well beyond its first random batch (a loose
// check that they search at all; docs/performance.md compares them properly).
TEST(CmaEmitter, CmaMeAndCmaMaeIlluminateThePlanarArm) {
  for (const char* type : {"cma_me", "cma_mae"}) {
    const MapElitesConfig c = parse(std::string("{initial_batch: 100, emitters: [{type: ") + type +
                                    ", count: 5, batch_size: 36, sigma0: 0.1}]}");
    const MapElites me = arm_run(c, 3, 20000);
    const ArchiveStats s = me.archive().stats();
    EXPECT_GT(s.coverage, 0.4) << type;
    const MapElites random_only = arm_run(c, 3, 100);
    EXPECT_GT(s.qd_score, 3 * random_only.archive().stats().qd_score) << type;
    if (std::string(type) == "cma_mae") {
      ASSERT_NE(me.thresholds(), nullptr);
    }
  }
}
