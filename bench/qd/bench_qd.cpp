// Google Benchmark programs of the QD library: archive add throughput, planar-arm evaluation,
// and MAP-Elites per evaluation on the planar-arm task (10 joints, 64x64 grid, batches of 128),
// with and without the evaluation; the CVT archive's nearest-centroid lookup and its arm task.
// Figures: docs/performance.md.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "safeite/qd/archive.hpp"
#include "safeite/qd/cvt.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/planar_arm_benchmark.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

// Random candidates, evaluated once, offered to a 64x64 archive over and over.
void BM_ArchiveAdd(benchmark::State& state) {
  const PlanarArm arm;
  Archive archive(arm.archive_config(64), arm.solution_dim());
  Rng rng(1);
  const std::size_t n = 4096;
  std::vector<double> solutions(n * 10), objectives(n), descriptors(n * 2), measures(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 10; ++k) solutions[i * 10 + k] = rng.uniform();
    arm.evaluate(&solutions[i * 10], objectives[i], &descriptors[i * 2], &measures[i]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const AddResult r = archive.add(&solutions[i * 10], objectives[i], &descriptors[i * 2], &measures[i], i);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % n;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArchiveAdd);

void BM_PlanarArmEvaluate(benchmark::State& state) {
  const PlanarArm arm;
  Rng rng(2);
  std::vector<double> x(10);
  for (double& v : x) v = rng.uniform();
  double objective, descriptor[2], measure;
  for (auto _ : state) {
    arm.evaluate(x.data(), objective, descriptor, &measure);
    benchmark::DoNotOptimize(objective);
    benchmark::DoNotOptimize(descriptor);
    x[0] = x[0] < 0.99 ? x[0] + 1e-3 : 0.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlanarArmEvaluate);

MapElites warm_arm_map_elites(PlanarArmEvaluator& evaluator, VariationKind kind) {
  const PlanarArm& arm = evaluator.arm();
  MapElitesConfig c;
  c.initial_batch = 128;
  c.batch_size = 128;
  c.variation.kind = kind;
  MapElites me(c, Archive(arm.archive_config(64), arm.solution_dim()), Rng(3));
  std::vector<Evaluation> results;
  for (int b = 0; b < 200; ++b) {  // steady state: a well-filled archive
    const auto& batch = me.ask();
    evaluator.evaluate(batch, me.first_eval_index(), results);
    me.tell(results);
  }
  return me;
}

// Whole loop per evaluation: ask (selection + variation), evaluate, tell (archive add).
void BM_MapElitesPlanarArm(benchmark::State& state) {
  PlanarArmEvaluator evaluator;
  const auto kind = static_cast<VariationKind>(state.range(0));
  MapElites me = warm_arm_map_elites(evaluator, kind);
  std::vector<Evaluation> results;
  for (auto _ : state) {
    const auto& batch = me.ask();
    evaluator.evaluate(batch, me.first_eval_index(), results);
    me.tell(results);
  }
  state.SetItemsProcessed(state.iterations() * 128);
  state.SetLabel(variation_kind_name(kind));
}
BENCHMARK(BM_MapElitesPlanarArm)
    ->Arg(static_cast<int>(VariationKind::kIsoLineDD))
    ->Arg(static_cast<int>(VariationKind::kGaussian))
    ->Arg(static_cast<int>(VariationKind::kPolynomial));

// MAP-Elites overhead alone: ask + tell with results evaluated once outside the timed loop.
void BM_MapElitesOverhead(benchmark::State& state) {
  PlanarArmEvaluator evaluator;
  MapElites me = warm_arm_map_elites(evaluator, VariationKind::kIsoLineDD);
  std::vector<Evaluation> results;
  evaluator.evaluate(me.ask(), me.first_eval_index(), results);
  me.tell(results);
  for (auto _ : state) {
    me.ask();
    me.tell(results);
  }
  state.SetItemsProcessed(state.iterations() * 128);
}
BENCHMARK(BM_MapElitesOverhead);

// The `safe-ite bench qd` task end to end from an empty archive (includes run_map_elites).
void BM_PlanarArmBenchmarkRun(benchmark::State& state) {
  PlanarArmBenchmarkConfig c;
  c.evaluations = 1'000'000;
  for (auto _ : state) {
    const auto r = run_planar_arm_benchmark(c);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * c.evaluations);
}
BENCHMARK(BM_PlanarArmBenchmarkRun)->Unit(benchmark::kMillisecond);

// Nearest centroid among K uniform points of the unit square (the arm's 2-D descriptor): the
// kd-tree (arg 1) against brute force (arg 0), the measurement behind the CVT archive's lookup.
// Arg: 0 brute force, 1 kd-tree, 2 bucket grid (what 2-D archives use).
void BM_NearestCentroid(benchmark::State& state) {
  Rng rng(4);
  const std::size_t k = 10'000;
  std::vector<double> points(2 * k), queries(2 * 4096);
  for (double& x : points) x = rng.uniform();
  for (double& x : queries) x = rng.uniform();
  const int method = static_cast<int>(state.range(0));
  const CentroidIndex index(points, 2, method == 2 ? NearestSearch::kBucketGrid : NearestSearch::kKdTree);
  std::size_t i = 0;
  for (auto _ : state) {
    const double* q = &queries[2 * i];
    benchmark::DoNotOptimize(method == 0 ? index.nearest_brute_force(q) : index.nearest(q));
    i = (i + 1) % 4096;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(method == 0 ? "brute force" : to_string(index.search())) + ", K = 10000, 2-D");
}
BENCHMARK(BM_NearestCentroid)->Arg(0)->Arg(1)->Arg(2);

// The `safe-ite bench qd --archive cvt` task: 10,000 centroids (k-means outside the timing).
void BM_PlanarArmBenchmarkRunCvt(benchmark::State& state) {
  PlanarArmBenchmarkConfig c;
  c.evaluations = 1'000'000;
  c.archive = ArchiveType::kCvt;
  for (auto _ : state) {
    const auto r = run_planar_arm_benchmark(c);
    state.SetIterationTime(r.cpu_seconds);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * c.evaluations);
}
BENCHMARK(BM_PlanarArmBenchmarkRunCvt)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
