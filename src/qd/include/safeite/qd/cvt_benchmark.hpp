#pragma once
// The CVT benchmark (`safe-ite bench cvt`, docs/performance.md): the k-means that places K
// centroids in a d-dimensional box, then the nearest-centroid lookup by kd-tree, by bucket grid
// and by brute force on the same random queries (the measurement behind NearestSearch::kAuto,
// src/qd/cvt.hpp).

#include <cstddef>
#include <cstdint>

#include "safeite/qd/cvt.hpp"

namespace safeite::qd {

struct CvtBenchmarkConfig {
  std::size_t centroids = 20'000;
  std::size_t dimensions = 6;
  std::size_t samples_per_centroid = 20;  // S = 20 K
  int iterations = 20;                    // at most, as the archive's default
  std::size_t lookups = 200'000;          // random queries, timed for each lookup
  std::uint64_t seed = 1;
};

struct CvtBenchmarkResult {
  double kmeans_seconds = 0.0;      // wall time
  double kmeans_cpu_seconds = 0.0;  // CPU time of the calling thread
  int iterations = 0;
  double initial_error = 0.0, final_error = 0.0;  // mean squared distance, unit-cube units
  double kdtree_ns = 0.0;                         // per lookup, CPU time
  double bucket_grid_ns = 0.0;                    // per lookup, CPU time, timed side by side with the tree
  NearestSearch chosen = NearestSearch::kAuto;    // what archives of this dimension use
  double brute_force_ns = 0.0;                    // per lookup, CPU time (fewer queries when K x d is large)
  std::size_t brute_force_lookups = 0;
  std::size_t mismatches = 0;       // queries where the kd-tree disagrees with brute force (expected 0)
  std::size_t grid_mismatches = 0;  // same for the bucket grid
};

CvtBenchmarkResult run_cvt_benchmark(const CvtBenchmarkConfig& config);

}  // namespace safeite::qd
