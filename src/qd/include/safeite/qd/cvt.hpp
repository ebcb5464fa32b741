#pragma once
// Centroidal Voronoi tessellation (CVT) of a descriptor box, for CVT-MAP-Elites (Vassiliades,
// Chatzilygeroudis & Mouret, IEEE TEVC 2018, "Using Centroidal Voronoi Tessellations to Scale Up
// the Multidimensional Archive of Phenotypic Elites Algorithm"): K centroids placed by Lloyd's
// k-means over S uniform samples of the box; a descriptor's cell is its nearest centroid.
//
// Everything here works in the unit cube: each descriptor dimension divided by its range
// (upper - lower), the same units as the grid's epsilon-centre rule, so that no dimension
// dominates the distance because of its unit.

#include <cstddef>
#include <memory>
#include <vector>

#include "safeite/core/rng.hpp"
#include "safeite/qd/archive.hpp"
#include "safeite/qd/archive_config.hpp"

namespace safeite::qd {

// How CentroidIndex finds the nearest point: a kd-tree (nanoflann, Blanco & Rai 2014), or a
// uniform grid of buckets searched ring by ring (src/qd/bucket_grid.hpp). Both are exact.
// kAuto takes the bucket grid up to kBucketGridMaxDim dimensions, where it measured faster
// (`safe-ite bench cvt`, docs/performance.md), and the kd-tree above.
enum class NearestSearch { kAuto, kKdTree, kBucketGrid };
inline constexpr std::size_t kBucketGridMaxDim = 3;

const char* to_string(NearestSearch search);
// What kAuto resolves to for `dim` dimensions.
inline NearestSearch auto_search(std::size_t dim) {
  return dim <= kBucketGridMaxDim ? NearestSearch::kBucketGrid : NearestSearch::kKdTree;
}

// Nearest-centroid lookup over K points of the unit cube. Immutable once built; safe to query
// from several threads.
class CentroidIndex {
 public:
  // `points`: K x dim values, row-major, finite; K >= 1, dim in [1, kMaxCvtDimensions].
  CentroidIndex(std::vector<double> points, std::size_t dim, NearestSearch search = NearestSearch::kAuto);
  ~CentroidIndex();
  CentroidIndex(const CentroidIndex&) = delete;
  CentroidIndex& operator=(const CentroidIndex&) = delete;

  // Index of the point nearest to `query` (dim values; Euclidean distance). Exact, not
  // approximate, and the lowest index among equally near points, whichever the search.
  std::size_t nearest(const double* query) const;
  // Same by scanning every point (lowest index on a tie); the reference for tests and benchmarks.
  std::size_t nearest_brute_force(const double* query) const;

  // The search in use (never kAuto).
  NearestSearch search() const { return search_; }
  std::size_t size() const { return points_.size() / dim_; }
  std::size_t dim() const { return dim_; }
  const double* point(std::size_t i) const { return &points_[i * dim_]; }

  struct Tree;  // the kd-tree or bucket grid (src/qd/cvt.cpp)

 private:
  std::vector<double> points_;
  std::size_t dim_;
  NearestSearch search_;
  std::unique_ptr<Tree> tree_;
};

struct KMeansResult {
  std::vector<double> centroids;  // K x dim, row-major
  int iterations = 0;             // Lloyd steps done
  // Mean squared distance of a sample to its nearest centroid, before the first step and after
  // the last (Lloyd's steps never increase it).
  double initial_error = 0.0;
  double final_error = 0.0;
};

// Lloyd's k-means: starts from the first K samples, then at most `iterations` times assigns each
// sample to its nearest centroid (kd-tree) and moves every centroid to the mean of its samples; a
// centroid without sample stays where it is. Stops early once no assignment changes. `samples`:
// S x dim row-major, S >= k >= 1.
KMeansResult lloyd_kmeans(const std::vector<double>& samples, std::size_t dim, std::size_t k, int iterations);

// Mean squared distance of each sample to its nearest centroid (kd-tree).
double quantisation_error(const std::vector<double>& samples, const std::vector<double>& centroids,
                          std::size_t dim);

// The centroids of a CVT archive config (validated, type cvt): S uniform samples of the unit cube
// drawn from `rng`, k-means, and the result mapped to descriptor units (K x d, row-major). The
// same config and RNG state give the same centroids, bit for bit.
KMeansResult cvt_centroids(const ArchiveConfig& config, Rng& rng);

// An empty archive for `config`: a grid as is; a CVT with the centroids cvt_centroids() computes
// from Rng(seed).split(kCvtSeedStream). `kmeans` (optional) receives the k-means result.
Archive make_archive(const ArchiveConfig& config, std::size_t solution_dim, std::uint64_t seed,
                     KMeansResult* kmeans = nullptr);

// The stream of the map's seed that draws a CVT's samples: Rng(seed).split(kCvtSeedStream), apart
// from the stream MAP-Elites draws from Rng(seed).
inline constexpr std::uint64_t kCvtSeedStream = 0x637674;  // "cvt"

}  // namespace safeite::qd
