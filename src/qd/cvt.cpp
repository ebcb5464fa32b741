#include "safeite/qd/cvt.hpp"

#include <cmath>
#include <limits>
#include <nanoflann.hpp>

#include "bucket_grid.hpp"
#include "safeite/core/error.hpp"

namespace safeite::qd {

namespace {

// nanoflann's view of the row-major point array. With DIM > 0 the row stride is a constant, so
// the leaf scans compile to unrolled loads without a multiply by a runtime dimension.
template <int DIM>
struct PointCloud {
  const double* points;
  std::size_t count;
  std::size_t dim;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t k) const {
    return points[i * (DIM > 0 ? static_cast<std::size_t>(DIM) : dim) + k];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // let nanoflann compute it
  }
};

// The dimension as a template argument (DIM > 0) lets nanoflann keep its per-query distance
// vector on the stack and unroll the loops: about 2x faster lookups than DIM = -1 (which allocates
// per query), so dimensions 1-8 get their own tree and the others the generic one.
template <int DIM>
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloud<DIM>, double, std::size_t>, PointCloud<DIM>, DIM,
    std::size_t>;

// A result set of one point for nanoflann's search: what KNNResultSet(1) does, without its
// insertion loop, and with brute force's tie rule. nanoflann offers only candidates closer than
// worstDist(), so that is a hair above the best distance, to be offered an equally near point
// too; addPoint() keeps the lower index of the two. (nanoflann compares a leaf's points with
// worstDist() as it was on entering the leaf, so addPoint() compares again.)
class NearestResult {
 public:
  double worstDist() const { return bound_; }
  bool addPoint(double distance2, std::size_t index) {
    if (distance2 < distance2_ || (distance2 == distance2_ && index < index_)) {
      distance2_ = distance2;
      bound_ = std::nextafter(distance2, std::numeric_limits<double>::infinity());
      index_ = index;
    }
    return true;  // keep searching: a closer point may follow
  }
  bool full() const { return true; }
  std::size_t index() const { return index_; }

 private:
  double distance2_ = std::numeric_limits<double>::infinity();
  double bound_ = std::numeric_limits<double>::infinity();
  std::size_t index_ = std::numeric_limits<std::size_t>::max();
};

}  // namespace

struct CentroidIndex::Tree {
  virtual ~Tree() = default;
  virtual std::size_t nearest(const double* query) const = 0;
};

namespace {

template <int DIM>
struct TreeOf final : CentroidIndex::Tree {
  PointCloud<DIM> cloud;
  KdTree<DIM> tree;
  // Leaves of 10 points (nanoflann's default; 4, 20 and 40 were slower in `bench cvt`).
  TreeOf(const std::vector<double>* points, std::size_t dim)
      : cloud{points->data(), points->size() / dim, dim},
        tree(static_cast<int>(dim), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  std::size_t nearest(const double* query) const override {
    NearestResult result;
    tree.findNeighbors(result, query, nanoflann::SearchParams());
    return result.index();
  }
};

struct GridOf final : CentroidIndex::Tree {
  BucketGrid grid;
  GridOf(const std::vector<double>* points, std::size_t dim)
      : grid(points->data(), points->size() / dim, dim) {}
  std::size_t nearest(const double* query) const override { return grid.nearest(query); }
};

std::unique_ptr<CentroidIndex::Tree> make_tree(const std::vector<double>* points, std::size_t dim) {
  switch (dim) {
    case 1:
      return std::make_unique<TreeOf<1>>(points, dim);
    case 2:
      return std::make_unique<TreeOf<2>>(points, dim);
    case 3:
      return std::make_unique<TreeOf<3>>(points, dim);
    case 4:
      return std::make_unique<TreeOf<4>>(points, dim);
    case 5:
      return std::make_unique<TreeOf<5>>(points, dim);
    case 6:
      return std::make_unique<TreeOf<6>>(points, dim);
    case 7:
      return std::make_unique<TreeOf<7>>(points, dim);
    case 8:
      return std::make_unique<TreeOf<8>>(points, dim);
    default:
      return std::make_unique<TreeOf<-1>>(points, dim);
  }
}

}  // namespace

const char* to_string(NearestSearch search) {
  switch (search) {
    case NearestSearch::kAuto:
      return "auto";
    case NearestSearch::kKdTree:
      return "kd-tree";
    case NearestSearch::kBucketGrid:
      return "bucket grid";
  }
  return "?";
}

CentroidIndex::CentroidIndex(std::vector<double> points, std::size_t dim, NearestSearch search)
    : points_(std::move(points)), dim_(dim), search_(search) {
  if (dim_ < 1 || dim_ > kMaxCvtDimensions) {
    throw InvalidArgument("CentroidIndex: dim must be in [1, " + std::to_string(kMaxCvtDimensions) +
                          "], got " + std::to_string(dim_));
  }
  if (points_.empty() || points_.size() % dim_ != 0) {
    throw InvalidArgument("CentroidIndex: expected K x " + std::to_string(dim_) +
                          " values with K >= 1, got " + std::to_string(points_.size()));
  }
  if (search_ == NearestSearch::kAuto) search_ = auto_search(dim_);
  if (search_ == NearestSearch::kBucketGrid) {
    tree_ = std::make_unique<GridOf>(&points_, dim_);
  } else {
    tree_ = make_tree(&points_, dim_);
  }
}

CentroidIndex::~CentroidIndex() = default;

std::size_t CentroidIndex::nearest(const double* query) const { return tree_->nearest(query); }

std::size_t CentroidIndex::nearest_brute_force(const double* query) const {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = point(i);
    double d2 = 0.0;
    for (std::size_t k = 0; k < dim_; ++k) d2 += (query[k] - p[k]) * (query[k] - p[k]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

namespace {

double squared_distance(const double* a, const double* b, std::size_t dim) {
  double d2 = 0.0;
  for (std::size_t k = 0; k < dim; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
  return d2;
}

// One Lloyd step: assigns every sample to its nearest centroid (into `assignment`), moves each
// centroid to the mean of its samples. Returns the number of samples whose centroid changed.
std::size_t lloyd_step(const std::vector<double>& samples, std::size_t dim, std::vector<double>& centroids,
                       std::vector<std::size_t>& assignment) {
  const std::size_t n = samples.size() / dim, k = centroids.size() / dim;
  std::size_t changed = 0;
  {
    const CentroidIndex index(centroids, dim);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = index.nearest(&samples[i * dim]);
      changed += c != assignment[i];
      assignment[i] = c;
    }
  }
  std::vector<double> sums(k * dim, 0.0);
  std::vector<std::size_t> counts(k, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = assignment[i];
    ++counts[c];
    for (std::size_t j = 0; j < dim; ++j) sums[c * dim + j] += samples[i * dim + j];
  }
  for (std::size_t c = 0; c < k; ++c) {
    if (counts[c] == 0) continue;  // an empty cluster keeps its centroid
    for (std::size_t j = 0; j < dim; ++j) centroids[c * dim + j] = sums[c * dim + j] / counts[c];
  }
  return changed;
}

}  // namespace

double quantisation_error(const std::vector<double>& samples, const std::vector<double>& centroids,
                          std::size_t dim) {
  const CentroidIndex index(centroids, dim);
  const std::size_t n = samples.size() / dim;
  if (n == 0) throw InvalidArgument("quantisation_error: no sample");
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* s = &samples[i * dim];
    sum += squared_distance(s, index.point(index.nearest(s)), dim);
  }
  return sum / static_cast<double>(n);
}

KMeansResult lloyd_kmeans(const std::vector<double>& samples, std::size_t dim, std::size_t k,
                          int iterations) {
  if (dim == 0 || samples.size() % dim != 0) throw InvalidArgument("lloyd_kmeans: samples is not S x dim");
  const std::size_t n = samples.size() / dim;
  if (k < 1 || n < k) {
    throw InvalidArgument("lloyd_kmeans: need 1 <= k <= samples, got k = " + std::to_string(k) + ", " +
                          std::to_string(n) + " samples");
  }
  if (iterations < 1) throw InvalidArgument("lloyd_kmeans: iterations must be >= 1");
  KMeansResult r;
  // The samples are independent and uniform, so the first k are a uniformly random choice of k.
  r.centroids.assign(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k * dim));
  r.initial_error = quantisation_error(samples, r.centroids, dim);
  std::vector<std::size_t> assignment(n, k);  // k: no centroid yet, so the first step changes all
  while (r.iterations < iterations) {
    ++r.iterations;
    if (lloyd_step(samples, dim, r.centroids, assignment) == 0) break;
  }
  r.final_error = quantisation_error(samples, r.centroids, dim);
  return r;
}

KMeansResult cvt_centroids(const ArchiveConfig& config, Rng& rng) {
  validate(config);
  if (!config.is_cvt()) throw InvalidArgument("cvt_centroids: the archive config is of type 'grid'");
  const std::size_t d = config.descriptor_dim();
  std::vector<double> samples(config.cvt.samples * d);
  for (double& x : samples) x = rng.uniform();
  KMeansResult r = lloyd_kmeans(samples, d, config.cvt.centroids, config.cvt.iterations);
  for (std::size_t c = 0; c < config.cvt.centroids; ++c) {
    for (std::size_t k = 0; k < d; ++k) {
      const GridDimension& g = config.dimensions[k];
      double& x = r.centroids[c * d + k];
      x = g.lower + x * (g.upper - g.lower);
    }
  }
  return r;
}

Archive make_archive(const ArchiveConfig& config, std::size_t solution_dim, std::uint64_t seed,
                     KMeansResult* kmeans) {
  if (!config.is_cvt()) return Archive(config, solution_dim);
  Rng rng = Rng(seed).split(kCvtSeedStream);
  KMeansResult r = cvt_centroids(config, rng);
  std::vector<double> centroids = r.centroids;
  if (kmeans != nullptr) *kmeans = std::move(r);
  return Archive(config, solution_dim, std::move(centroids));
}

}  // namespace safeite::qd
