#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

MapElitesConfig arm_config(VariationKind kind = VariationKind::kIsoLineDD) {
  MapElitesConfig c;
  c.initial_batch = 100;
  c.batch_size = 64;
  c.variation.kind = kind;
  return c;
}

MapElites arm_map_elites(std::uint64_t seed, int bins = 32, VariationKind kind = VariationKind::kIsoLineDD) {
  const PlanarArm arm;
  return MapElites(arm_config(kind), Archive(arm.archive_config(bins), arm.solution_dim()), Rng(seed));
}

std::vector<Evaluation> evaluate_arm(const std::vector<std::vector<double>>& batch) {
  PlanarArmEvaluator evaluator;
  std::vector<Evaluation> results;
  evaluator.evaluate(batch, 0, results);
  return results;
}

}  // namespace

TEST(MapElites, AskTellMisuseRaisesStateError) {
  MapElites me = arm_map_elites(1);
  EXPECT_THROW(me.tell({}), StateError);
  const auto batch = me.ask();
  EXPECT_EQ(batch.size(), 100u);
  EXPECT_THROW(me.ask(), StateError);
  EXPECT_THROW(me.state(), StateError);
  auto results = evaluate_arm(batch);
  // Wrong count or wrong descriptor size: rejected, nothing changes, the batch stays pending.
  std::vector<Evaluation> short_results(results.begin(), results.end() - 1);
  EXPECT_THROW(me.tell(short_results), InvalidArgument);
  auto bad = results;
  bad[3].descriptor.push_back(0.0);
  EXPECT_THROW(me.tell(bad), InvalidArgument);
  EXPECT_TRUE(me.pending());
  EXPECT_TRUE(me.archive().empty());
  me.tell(results);
  EXPECT_FALSE(me.pending());
  EXPECT_THROW(me.tell(results), StateError);
  EXPECT_EQ(me.evaluations(), 100u);
  EXPECT_EQ(me.next_batch_size(), 64u);
  EXPECT_EQ(me.ask().size(), 64u);
}

TEST(MapElites, FirstBatchIsUniformlyRandomThenVariationsOfElites) {
  MapElites me = arm_map_elites(2);
  const auto first = me.ask();
  double mean = 0.0;
  for (const auto& s : first) {
    ASSERT_EQ(s.size(), 10u);
    for (double x : s) {
      ASSERT_GE(x, 0.0);
      ASSERT_LT(x, 1.0);
      mean += x;
    }
  }
  EXPECT_NEAR(mean / 1000.0, 0.5, 0.05);
  me.tell(evaluate_arm(first));
  // With iso_line_dd (sigma 0.01), children stay close to some elite.
  const auto second = me.ask();
  for (const auto& child : second) {
    double nearest = 1e9;
    for (const std::size_t cell : me.archive().filled_cells()) {
      const double* e = me.archive().solution_data(cell);
      double d = 0.0;
      for (int i = 0; i < 10; ++i) d = std::max(d, std::abs(child[i] - e[i]));
      nearest = std::min(nearest, d);
    }
    EXPECT_LT(nearest, 1.0);
  }
}

TEST(MapElites, InvalidEvaluationsAreCountedAndNeverArchived) {
  MapElites me = arm_map_elites(3);
  auto results = evaluate_arm(me.ask());
  for (std::size_t i = 0; i < results.size(); i += 2) {
    results[i].valid = false;
    results[i].reason = "fell over";
  }
  results[1].objective = std::numeric_limits<double>::quiet_NaN();
  const TellSummary s = me.tell(results);
  EXPECT_EQ(s.invalid, 51u);
  EXPECT_EQ(me.invalid_evaluations(), 51u);
  EXPECT_EQ(me.invalid_reasons().at("fell over"), 50u);
  EXPECT_EQ(me.invalid_reasons().at("non-finite objective, descriptor or measure"), 1u);
  EXPECT_EQ(s.new_cells + s.improved + s.not_added + s.invalid, 100u);
  for (const std::size_t cell : me.archive().filled_cells()) {
    const std::uint64_t k = me.archive().eval_index(cell);
    EXPECT_EQ(k % 2, 1u) << "an invalid evaluation was archived";
    EXPECT_NE(k, 1u);
  }
}

TEST(MapElites, AllInvalidKeepsSamplingRandomly) {
  MapElites me = arm_map_elites(4);
  auto results = evaluate_arm(me.ask());
  for (auto& r : results) r.valid = false;
  me.tell(results);
  EXPECT_TRUE(me.archive().empty());
  EXPECT_EQ(me.ask().size(), 64u);  // random batch, no elite to vary
}

TEST(MapElites, SameSeedSameArchiveWhateverTheEvaluator) {
  const PlanarArm arm;
  MapElites a = arm_map_elites(11), b = arm_map_elites(11), c = arm_map_elites(12);
  PlanarArmEvaluator batch_evaluator;
  SerialEvaluator serial([&arm](const std::vector<double>& x, std::uint64_t) { return arm.evaluate(x); });
  RunOptions options;
  options.max_evaluations = 3000;
  run_map_elites(a, batch_evaluator, options);
  run_map_elites(b, serial, options);
  run_map_elites(c, batch_evaluator, options);
  EXPECT_TRUE(a.archive() == b.archive());
  EXPECT_FALSE(a.archive() == c.archive());
}

TEST(MapElites, PlanarArmReachesExpectedCoverage) {
  // Measured (seed 21): 20,000 evaluations on a 32x32 grid fill 793 (iso_line_dd), 743 (gaussian)
  // and 790 (polynomial) of the 856 cells that touch the reachable unit disk; assert a sound
  // margin below, and never more than the reachable cells.
  for (const VariationKind kind :
       {VariationKind::kIsoLineDD, VariationKind::kGaussian, VariationKind::kPolynomial}) {
    MapElites me = arm_map_elites(21, 32, kind);
    PlanarArmEvaluator evaluator;
    RunOptions options;
    options.max_evaluations = 20000;
    const RunSummary summary = run_map_elites(me, evaluator, options);
    SCOPED_TRACE(variation_kind_name(kind));
    EXPECT_GE(summary.stats.filled_cells, 650u) << "coverage " << summary.stats.coverage;
    EXPECT_LE(summary.stats.filled_cells, 856u);
    EXPECT_GT(summary.stats.best_objective, -0.05);  // near-straight arms are found
  }
}

TEST(RunMapElites, BudgetIsRoundedDownToWholeBatchesAndCallbacksFire) {
  MapElites me = arm_map_elites(5);
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 1000;  // 100 + 14 * 64 = 996
  options.checkpoint_every = 300;
  std::vector<std::uint64_t> checkpoints;
  int batches = 0;
  options.on_checkpoint = [&](const MapElites& m) { checkpoints.push_back(m.evaluations()); };
  options.on_batch = [&](const MapElites&, const RunProgress& p) {
    ++batches;
    EXPECT_LE(p.evaluations, 1000u);
  };
  const RunSummary s = run_map_elites(me, evaluator, options);
  EXPECT_EQ(s.evaluations, 996u);
  EXPECT_EQ(batches, 15);
  EXPECT_FALSE(s.stopped);
  EXPECT_EQ(checkpoints, (std::vector<std::uint64_t>{356, 612, 932, 996}));
  // Nothing left to do: no batch, no checkpoint.
  const RunSummary again = run_map_elites(me, evaluator, options);
  EXPECT_EQ(again.batches_this_run, 0u);
  EXPECT_EQ(checkpoints.size(), 4u);
}

TEST(RunMapElites, ShouldStopEndsAtABatchBoundary) {
  MapElites me = arm_map_elites(6);
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 100000;
  int polls = 0;
  options.should_stop = [&] { return ++polls > 3; };
  const RunSummary s = run_map_elites(me, evaluator, options);
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.evaluations, 100u + 2 * 64u);
  EXPECT_FALSE(me.pending());
  options.max_evaluations = 0;
  EXPECT_THROW(run_map_elites(me, evaluator, options), InvalidArgument);
}

TEST(MapElitesConfig, ParsesYaml) {
  const auto c = parse_map_elites_config(config::Node::parse(
      "{initial_batch: 500, batch_size: 32, variation: {operator: gaussian, sigma: 0.05}}", "t.yaml"));
  EXPECT_EQ(c.initial_batch, 500u);
  EXPECT_EQ(c.batch_size, 32u);
  EXPECT_EQ(c.variation.kind, VariationKind::kGaussian);
  EXPECT_THROW(parse_map_elites_config(config::Node::parse("{batch_size: 0}", "t")), ConfigError);
  EXPECT_THROW(parse_map_elites_config(config::Node::parse("{batchsize: 3}", "t")), ConfigError);
}
