#pragma once
// The speed benchmark of the QD library: MAP-Elites on the planar arm (10 joints, 2-D descriptor,
// 64x64 grid, batches of 128, iso+line-dd), timing the whole ask / evaluate / tell loop on one
// thread. Used by bench/qd and `safe-ite bench qd`.

#include <cstdint>

#include "safeite/qd/variation.hpp"

namespace safeite::qd {

struct PlanarArmBenchmarkConfig {
  std::uint64_t evaluations = 2'000'000;
  std::uint64_t seed = 1;
  std::size_t joints = 10;
  int bins = 64;
  std::size_t batch_size = 128;
  VariationKind variation = VariationKind::kIsoLineDD;
};

struct PlanarArmBenchmarkResult {
  std::uint64_t evaluations = 0;
  double seconds = 0.0;       // wall time
  double evals_per_s = 0.0;   // per wall-clock second
  double cpu_seconds = 0.0;   // CPU time of the calling thread (robust to a loaded machine)
  double evals_per_cpu_s = 0.0;
  std::size_t filled_cells = 0;
  double coverage = 0.0;
  double qd_score = 0.0;
  double best_objective = 0.0;
};

PlanarArmBenchmarkResult run_planar_arm_benchmark(const PlanarArmBenchmarkConfig& config);

}  // namespace safeite::qd
