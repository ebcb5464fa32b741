#include "bucket_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safeite/core/error.hpp"
#include "safeite/qd/archive_config.hpp"

namespace safeite::qd {

namespace {

// Points per bucket: fewer mean more (mostly empty) buckets per ring, more mean more distances
// per bucket. For 10,000 uniform points (`safe-ite bench cvt`, grid / kd-tree time side by side):
// 2-D 0.50 at 0.5, 0.47 at 1, 0.59 at 2; 3-D 0.82 at 0.25, 0.74 at 0.5, 0.93 at 1 and 2.
double points_per_bucket(std::size_t dim) { return dim <= 2 ? 1.0 : 0.5; }

}  // namespace

BucketGrid::BucketGrid(const double* points, std::size_t count, std::size_t dim)
    : dim_(dim), lower_(dim), width_(dim), inverse_width_(dim), slack_(dim), counts_(dim), strides_(dim) {
  if (count == 0 || dim == 0 || dim > kMaxCvtDimensions) {
    throw InvalidArgument("BucketGrid: need at least one point and 1 to " +
                          std::to_string(kMaxCvtDimensions) + " dimensions");
  }
  std::vector<double> upper(dim, -std::numeric_limits<double>::infinity());
  std::fill(lower_.begin(), lower_.end(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < dim; ++k) {
      const double x = points[i * dim + k];
      if (!std::isfinite(x))
        throw InvalidArgument("BucketGrid: point " + std::to_string(i) + " is not finite");
      lower_[k] = std::min(lower_[k], x);
      upper[k] = std::max(upper[k], x);
    }
  }
  const long per_dim = std::max(1L, static_cast<long>(std::floor(std::pow(
                                        static_cast<double>(count) / points_per_bucket(dim), 1.0 / dim))));
  std::size_t total = 1;
  for (std::size_t k = dim; k-- > 0;) {
    const double range = upper[k] - lower_[k];
    counts_[k] = range > 0.0 ? per_dim : 1;
    width_[k] = range > 0.0 ? range / static_cast<double>(counts_[k]) : 1.0;
    inverse_width_[k] = range > 0.0 ? 1.0 / width_[k] : 0.0;
    // Rounding can put a point a few ulps outside its bucket: the ring bound gives that much away.
    slack_[k] = 1e-9 * std::max({std::abs(lower_[k]), std::abs(upper[k]), width_[k]});
    strides_[k] = total;
    total *= static_cast<std::size_t>(counts_[k]);
  }
  // Counting sort of the points by bucket; stable, so a bucket lists its points by index.
  std::vector<std::size_t> bucket_of(count);
  start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t b = 0;
    for (std::size_t k = 0; k < dim; ++k) {
      const double x = (points[i * dim + k] - lower_[k]) * inverse_width_[k];
      const long c = !(x > 0.0) ? 0 : std::min(counts_[k] - 1, static_cast<long>(x));
      b += static_cast<std::size_t>(c) * strides_[k];
    }
    bucket_of[i] = b;
    ++start_[b + 1];
  }
  for (std::size_t b = 0; b < total; ++b) start_[b + 1] += start_[b];
  std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
  coords_.resize(count * dim);
  index_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = next[bucket_of[i]]++;
    index_[j] = i;
    std::copy(points + i * dim, points + (i + 1) * dim,
              coords_.begin() + static_cast<std::ptrdiff_t>(j * dim));
  }
}

std::size_t BucketGrid::nearest(const double* query) const {
  switch (dim_) {
    case 1:
      return nearest_in<1>(query);
    case 2:
      return nearest_in<2>(query);
    case 3:
      return nearest_in<3>(query);
    default:
      return nearest_in<0>(query);
  }
}

template <int D>
std::size_t BucketGrid::nearest_in(const double* query) const {
  const std::size_t dim = D > 0 ? static_cast<std::size_t>(D) : dim_;
  long centre[kMaxCvtDimensions];
  for (std::size_t k = 0; k < dim; ++k) {
    const double x = (query[k] - lower_[k]) * inverse_width_[k];
    centre[k] =
        !(x > 0.0) ? 0 : (x >= static_cast<double>(counts_[k]) ? counts_[k] - 1 : static_cast<long>(x));
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (long ring = 0;; ++ring) {
    scan_ring<D>(query, centre, ring, best_d2, best);
    // Every unvisited bucket lies beyond this ring in some dimension, so at least `gap` away.
    double gap = std::numeric_limits<double>::infinity();
    bool unvisited = false;
    for (std::size_t k = 0; k < dim; ++k) {
      if (centre[k] - ring - 1 >= 0) {
        unvisited = true;
        gap = std::min(
            gap, query[k] - (lower_[k] + static_cast<double>(centre[k] - ring) * width_[k]) - slack_[k]);
      }
      if (centre[k] + ring + 1 < counts_[k]) {
        unvisited = true;
        gap = std::min(
            gap, lower_[k] + static_cast<double>(centre[k] + ring + 1) * width_[k] - query[k] - slack_[k]);
      }
    }
    if (!unvisited) break;
    // Strict, and a little short of the gap, so that a point at the same rounded distance with a
    // lower index is still seen.
    if (gap > 0.0 && best_d2 < gap * gap * (1.0 - 1e-12)) break;
  }
  return index_[best];
}

template <int D>
void BucketGrid::scan_ring(const double* query, const long* centre, long ring, double& best_d2,
                           std::size_t& best) const {
  const std::size_t dim = D > 0 ? static_cast<std::size_t>(D) : dim_;
  const std::size_t last = dim - 1;
  // Scans the points of buckets [first, first + n) of one row (last dimension: stride 1).
  const auto scan_row = [&](std::size_t first, std::size_t n) {
    for (std::size_t j = start_[first], end = start_[first + n]; j < end; ++j) {
      const double* p = &coords_[j * dim];
      double d2 = 0.0;
      for (std::size_t k = 0; k < dim; ++k) d2 += (query[k] - p[k]) * (query[k] - p[k]);
      if (d2 < best_d2 || (d2 == best_d2 && index_[j] < index_[best])) {
        best_d2 = d2;
        best = j;
      }
    }
  };
  long lo[kMaxCvtDimensions], hi[kMaxCvtDimensions], at[kMaxCvtDimensions];
  for (std::size_t k = 0; k < dim; ++k) {
    lo[k] = std::max(0L, centre[k] - ring);
    hi[k] = std::min(counts_[k] - 1, centre[k] + ring);
    at[k] = lo[k];
  }
  // Odometer over the leading dimensions; per row, the whole row if a leading coordinate is on
  // the ring, else only the row's two ends (the buckets in between are inside the ring).
  for (;;) {
    std::size_t row = 0;
    bool on_ring = false;
    for (std::size_t k = 0; k < last; ++k) {
      row += static_cast<std::size_t>(at[k]) * strides_[k];
      on_ring = on_ring || std::abs(at[k] - centre[k]) == ring;
    }
    if (on_ring || ring == 0) {
      scan_row(row + static_cast<std::size_t>(lo[last]), static_cast<std::size_t>(hi[last] - lo[last] + 1));
    } else {
      if (centre[last] - ring >= 0) scan_row(row + static_cast<std::size_t>(centre[last] - ring), 1);
      if (centre[last] + ring < counts_[last])
        scan_row(row + static_cast<std::size_t>(centre[last] + ring), 1);
    }
    std::size_t k = last;
    while (k-- > 0) {
      if (++at[k] <= hi[k]) break;
      at[k] = lo[k];
    }
    if (k == static_cast<std::size_t>(-1)) break;
  }
}

}  // namespace safeite::qd
