#pragma once
// The speed benchmark of the QD library: MAP-Elites on the planar arm (10 joints, 2-D descriptor,
// 64x64 grid or a CVT archive of 10,000 centroids, batches of 128, iso+line-dd), timing the whole
// ask / evaluate / tell loop on one thread. Used by bench/qd and `safe-ite bench qd`.

#include <cstdint>

#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/variation.hpp"

namespace safeite::qd {

struct PlanarArmBenchmarkConfig {
  std::uint64_t evaluations = 2'000'000;
  std::uint64_t seed = 1;
  std::size_t joints = 10;
  ArchiveType archive = ArchiveType::kGrid;
  int bins = 64;                          // grid
  std::size_t centroids = 10'000;         // cvt
  std::size_t samples_per_centroid = 20;  // cvt: S = 20 K uniform samples for the k-means
  std::size_t batch_size = 128;
  VariationKind variation = VariationKind::kIsoLineDD;
};

struct PlanarArmBenchmarkResult {
  std::uint64_t evaluations = 0;
  double seconds = 0.0;      // wall time
  double evals_per_s = 0.0;  // per wall-clock second
  double cpu_seconds = 0.0;  // CPU time of the calling thread (robust to a loaded machine)
  double evals_per_cpu_s = 0.0;
  std::size_t filled_cells = 0;
  double coverage = 0.0;
  double qd_score = 0.0;
  double best_objective = 0.0;
  std::size_t num_cells = 0;
  // CVT: computing the centroids, before the timed loop (wall and CPU time).
  double centroid_seconds = 0.0;
  double centroid_cpu_seconds = 0.0;
};

// CPU time of the calling thread, in seconds (robust to a loaded machine).
double thread_cpu_seconds();

PlanarArmBenchmarkResult run_planar_arm_benchmark(const PlanarArmBenchmarkConfig& config);

}  // namespace safeite::qd
