#include "safeite/qd/cvt_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/qd/cvt.hpp"
#include "safeite/qd/planar_arm_benchmark.hpp"

namespace safeite::qd {

CvtBenchmarkResult run_cvt_benchmark(const CvtBenchmarkConfig& config) {
  ArchiveConfig ac;
  ac.type = ArchiveType::kCvt;
  for (std::size_t k = 0; k < config.dimensions; ++k)
    ac.dimensions.push_back({"d" + std::to_string(k), 1, 0.0, 1.0});
  ac.cvt.centroids = config.centroids;
  ac.cvt.samples = config.samples_per_centroid * config.centroids;
  ac.cvt.iterations = config.iterations;
  validate(ac);
  if (config.lookups == 0) throw InvalidArgument("cvt benchmark: lookups must be > 0");
  CvtBenchmarkResult r;
  Rng rng = Rng(config.seed).split(kCvtSeedStream);
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  KMeansResult km = cvt_centroids(ac, rng);
  r.kmeans_cpu_seconds = thread_cpu_seconds() - cpu0;
  r.kmeans_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.iterations = km.iterations;
  r.initial_error = km.initial_error;
  r.final_error = km.final_error;

  const std::size_t d = config.dimensions;
  // The box is the unit cube: the centroids are in the index's units already.
  const CentroidIndex kdtree(km.centroids, d, NearestSearch::kKdTree);
  const CentroidIndex grid(std::move(km.centroids), d, NearestSearch::kBucketGrid);
  r.chosen = auto_search(d);
  Rng qrng = Rng(config.seed).split(2);
  std::vector<double> queries(config.lookups * d);
  for (double& x : queries) x = qrng.uniform();
  std::vector<std::size_t> by_tree(config.lookups), by_grid(config.lookups);
  // Side by side in the order tree, grid, grid, tree, so that a drift in the machine's speed
  // during the run falls on both alike.
  const auto time_all = [&](const CentroidIndex& index, std::vector<std::size_t>& out) {
    const double t0 = thread_cpu_seconds();
    for (std::size_t i = 0; i < config.lookups; ++i) out[i] = index.nearest(&queries[i * d]);
    return thread_cpu_seconds() - t0;
  };
  double tree_s = time_all(kdtree, by_tree), grid_s = time_all(grid, by_grid);
  grid_s += time_all(grid, by_grid);
  tree_s += time_all(kdtree, by_tree);
  r.kdtree_ns = 0.5e9 * tree_s / static_cast<double>(config.lookups);
  r.bucket_grid_ns = 0.5e9 * grid_s / static_cast<double>(config.lookups);
  // Brute force costs K x d per query: about 2e9 value comparisons at most.
  r.brute_force_lookups =
      std::min(std::max<std::size_t>(2'000'000'000 / (config.centroids * d), 100), config.lookups);
  const double t0 = thread_cpu_seconds();
  for (std::size_t i = 0; i < r.brute_force_lookups; ++i) {
    const std::size_t truth = kdtree.nearest_brute_force(&queries[i * d]);
    r.mismatches += truth != by_tree[i];
    r.grid_mismatches += truth != by_grid[i];
  }
  r.brute_force_ns = 1e9 * (thread_cpu_seconds() - t0) / static_cast<double>(r.brute_force_lookups);
  return r;
}

}  // namespace safeite::qd
