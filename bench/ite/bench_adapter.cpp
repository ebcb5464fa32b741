// Time per trial spent outside the robot: Adapter::ask() + tell() (GP updates, acquisition over every
// cell, argmax) for each algorithm on a synthetic 5-D map, at trial t of a run. Target (issue 5): under
// 5 ms at 1,500 cells. The trial log's fsync (about 5 ms on a VM disk) is I/O, measured apart.
#include <benchmark/benchmark.h>

#include <cmath>

#include "safeite/core/rng.hpp"
#include "safeite/ite/adapter.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

MapPrior synthetic_map(Eigen::Index cells) {
  Rng rng(7);
  MapPrior p;
  p.inputs.resize(cells, 5);
  p.speed.resize(cells);
  p.safety.resize(cells, 1);
  p.safety_names = {"safety"};
  p.thresholds = {1.5};
  for (Eigen::Index i = 0; i < cells; ++i) {
    for (int k = 0; k < 5; ++k) p.inputs(i, k) = rng.uniform();
    p.speed(i) = 0.3 * std::exp(-(p.inputs.row(i).array() - 0.6).square().sum() / 0.3);
    p.safety(i, 0) = 1.0 + p.inputs(i, 4);
    p.solutions.push_back(std::vector<double>(37, 0.5));
    p.descriptors.push_back({p.inputs(i, 0), p.inputs(i, 1), p.inputs(i, 2), p.inputs(i, 3), p.inputs(i, 4)});
    p.cells.push_back(i);
  }
  return p;
}

Observation fake_observation(const MapPrior& p, Eigen::Index c) {
  Observation o;
  o.ok = true;
  o.speed = 0.8 * p.speed(c);
  o.safety = {p.safety(c, 0) + 0.05};
  return o;
}

// Runs `before` trials untimed, then times one more ask+tell (state restored by replaying from a copy).
void BM_Trial(benchmark::State& state) {
  const std::string algo = algorithm_names().at(static_cast<std::size_t>(state.range(0)));
  const Eigen::Index cells = state.range(1);
  const int before = static_cast<int>(state.range(2));
  const MapPrior prior = synthetic_map(cells);
  AdaptConfig config;
  config.algorithm = algo;
  config.stopping.max_trials = before + 1;
  Adapter warm(prior, config);
  for (int t = 0; t < before; ++t) warm.tell(fake_observation(prior, warm.ask().candidate));
  for (auto _ : state) {
    state.PauseTiming();
    Adapter a = Adapter(prior, config);
    for (const auto& r : warm.trials()) a.replay(r);
    state.ResumeTiming();
    const Proposal& p = a.ask();
    benchmark::DoNotOptimize(a.tell(fake_observation(prior, p.candidate)));
  }
  state.SetLabel(algo + ", " + std::to_string(cells) + " cells, trial " + std::to_string(before + 1));
}

}  // namespace

BENCHMARK(BM_Trial)
    // Every registered algorithm, by its index in algorithm_names().
    ->ArgsProduct({benchmark::CreateDenseRange(0, static_cast<int64_t>(algorithm_names().size()) - 1, 1),
                   {1500, 15000},
                   {0, 29}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
