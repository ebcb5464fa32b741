#pragma once
// Exact nearest-point search in a uniform grid of buckets (a cell list): the query's bucket first,
// then rings of buckets around it, until no unvisited bucket can hold a nearer point. In 1-3
// dimensions this beats the kd-tree by avoiding its branchy descent and backtracking
// (`safe-ite bench cvt`, docs/performance.md); in more dimensions a ring holds too many buckets.
// Private to src/qd: CentroidIndex chooses it.

#include <cstddef>
#include <vector>

namespace safeite::qd {

class BucketGrid {
 public:
  // `points`: count x dim values, row-major, finite; copied. count >= 1, dim >= 1.
  BucketGrid(const double* points, std::size_t count, std::size_t dim);

  // Index of the point nearest to `query` (Euclidean; lowest index among equally near points).
  // A query outside the points' bounding box is fine.
  std::size_t nearest(const double* query) const;

  std::size_t buckets() const { return start_.size() - 1; }

 private:
  // D > 0: the dimension as a constant, so the distance loops unroll (D = 0: dim_ at run time).
  template <int D>
  std::size_t nearest_in(const double* query) const;
  // Visits the buckets at Chebyshev distance exactly `ring` from `centre`.
  template <int D>
  void scan_ring(const double* query, const long* centre, long ring, double& best_d2,
                 std::size_t& best) const;

  std::size_t dim_;
  std::vector<double> lower_, width_, inverse_width_, slack_;  // per dimension
  std::vector<long> counts_;                                   // buckets per dimension
  std::vector<std::size_t> strides_;                           // row-major bucket strides
  std::vector<std::size_t> start_;  // bucket b's points: [start_[b], start_[b + 1]) of the arrays below
  std::vector<double> coords_;      // the points in bucket order
  std::vector<std::size_t> index_;  // their indices in the caller's array
};

}  // namespace safeite::qd
