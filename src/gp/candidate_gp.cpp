#include "safeite/gp/candidate_gp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cholesky.hpp"
#include "safeite/core/error.hpp"

namespace safeite::gp {

CandidateGp::CandidateGp(Kernel kernel, const Eigen::MatrixXd& candidates, Eigen::VectorXd prior_mean,
                         GpOptions options)
    : kernel_(std::move(kernel)), options_(options), prior_(std::move(prior_mean)) {
  validate(options_);
  if (candidates.rows() == 0) throw InvalidArgument("CandidateGp: no candidates, expected N >= 1 rows");
  kernel_.check_dimension(candidates.cols(), "CandidateGp: candidates");
  if (prior_.size() != candidates.rows()) {
    std::ostringstream msg;
    msg << "CandidateGp: prior_mean has " << prior_.size() << " values for " << candidates.rows()
        << " candidates, expected one per candidate";
    throw InvalidArgument(msg.str());
  }
  if (!candidates.allFinite())
    throw InvalidArgument("CandidateGp: candidates contain NaN or infinite values");
  if (!prior_.allFinite()) throw InvalidArgument("CandidateGp: prior_mean contains NaN or infinite values");
  inv_length_scales_ = kernel_.inverse_length_scales(candidates.cols());
  scaled_candidates_ = candidates * inv_length_scales_.asDiagonal();
  clear();
}

void CandidateGp::clear() {
  n_ = 0;
  scaled_inputs_.clear();
  values_.clear();
  residuals_.clear();
  cells_.clear();
  v_.clear();
  posterior_.mean = prior_;
  posterior_.variance = Eigen::VectorXd::Constant(prior_.size(), kernel_.diagonal());
}

double CandidateGp::diagonal() const {
  return kernel_.diagonal() + options_.noise_variance + options_.jitter * kernel_.signal_variance();
}

void CandidateGp::grow(Eigen::Index capacity) {
  if (capacity <= capacity_) return;
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(capacity, capacity);
  l.topLeftCorner(n_, n_) = l_.topLeftCorner(n_, n_);
  l_.swap(l);
  beta_.conservativeResize(capacity);
  const std::size_t cap = static_cast<std::size_t>(capacity);
  v_.reserve(cap * static_cast<std::size_t>(num_candidates()));
  scaled_inputs_.reserve(cap * static_cast<std::size_t>(dimension()));
  values_.reserve(cap);
  residuals_.reserve(cap);
  cells_.reserve(cap);
  capacity_ = capacity;
}

void CandidateGp::reserve(Eigen::Index max_observations) {
  if (max_observations < 0) throw InvalidArgument("CandidateGp::reserve: max_observations < 0");
  grow(max_observations);
}

void CandidateGp::observe(Eigen::Index cell, double y) {
  if (cell < 0 || cell >= num_candidates()) {
    std::ostringstream msg;
    msg << "CandidateGp::observe: cell " << cell << " out of range [0, " << num_candidates() << ")";
    throw InvalidArgument(msg.str());
  }
  if (!std::isfinite(y)) throw InvalidArgument("CandidateGp::observe: observation y is not finite");
  Eigen::VectorXd xs = scaled_candidates_.row(cell).transpose();
  append(xs.data(), prior_[cell], y, cell);
}

void CandidateGp::observe_input(const Eigen::VectorXd& x, double prior_mean_at_x, double y) {
  if (x.size() != dimension()) {
    std::ostringstream msg;
    msg << "CandidateGp::observe_input: x has dimension " << x.size() << ", expected " << dimension();
    throw InvalidArgument(msg.str());
  }
  if (!x.allFinite() || !std::isfinite(prior_mean_at_x) || !std::isfinite(y)) {
    throw InvalidArgument("CandidateGp::observe_input: x, prior_mean_at_x or y is not finite");
  }
  Eigen::VectorXd xs = x.cwiseProduct(inv_length_scales_);
  append(xs.data(), prior_mean_at_x, y, -1);
}

void CandidateGp::append(const double* scaled_x, double prior_mean, double y, Eigen::Index cell) {
  const Eigen::Index n = n_;
  const Eigen::Index big_n = num_candidates();
  const Eigen::Index d = dimension();
  if (n == capacity_) grow(std::max<Eigen::Index>(8, 2 * capacity_));
  Eigen::Map<const Eigen::VectorXd> xs(scaled_x, d);

  // new row of L: l = L^-1 k(X, x), and its pivot
  Eigen::VectorXd l(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::Map<const Eigen::VectorXd> xj(scaled_inputs_.data() + j * d, d);
    l[j] = kernel_.from_scaled_sqdist((xj - xs).squaredNorm());
  }
  if (n > 0) l_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solveInPlace(l);
  const double pivot = detail::extension_pivot(diagonal(), l.squaredNorm(), n);

  const double residual = y - prior_mean;
  const double b = (residual - l.dot(beta_.head(n))) / pivot;

  // New row of V, written in place, then the posterior update, block by block: squared distances, kernel,
  // minus V^T l (the old rows of V streamed once, four at a time), divided by the pivot, then
  // mean += b v and variance -= v^2. Blocks of 32k candidates (256 KB) keep the block in L2 while the
  // streams over V stay long enough for the hardware prefetcher (smaller blocks measured slower at 100k
  // cells, where V comes from DRAM).
  v_.resize(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(big_n));
  double* const new_row = v_.data() + n * big_n;
  const double* const old_rows = v_.data();
  constexpr Eigen::Index kBlock = 32768;
  for (Eigen::Index s = 0; s < big_n; s += kBlock) {
    const Eigen::Index len = std::min(kBlock, big_n - s);
    Eigen::Map<Eigen::ArrayXd> row(new_row + s, len);
    row = (scaled_candidates_.col(0).segment(s, len).array() - xs[0]).square();
    for (Eigen::Index k = 1; k < d; ++k)
      row += (scaled_candidates_.col(k).segment(s, len).array() - xs[k]).square();
    kernel_.apply_to_scaled_sqdist(row);
    Eigen::Index j = 0;
    for (; j + 4 <= n; j += 4) {
      const double* v0 = old_rows + j * big_n + s;
      row -= l[j] * Eigen::Map<const Eigen::ArrayXd>(v0, len) +
             l[j + 1] * Eigen::Map<const Eigen::ArrayXd>(v0 + big_n, len) +
             l[j + 2] * Eigen::Map<const Eigen::ArrayXd>(v0 + 2 * big_n, len) +
             l[j + 3] * Eigen::Map<const Eigen::ArrayXd>(v0 + 3 * big_n, len);
    }
    for (; j < n; ++j) row -= l[j] * Eigen::Map<const Eigen::ArrayXd>(old_rows + j * big_n + s, len);
    row /= pivot;
    posterior_.mean.segment(s, len).array() += b * row;
    posterior_.variance.segment(s, len) =
        (posterior_.variance.segment(s, len).array() - row.square()).max(0.0).matrix();
  }

  l_.row(n).head(n) = l.transpose();
  l_(n, n) = pivot;
  beta_[n] = b;
  scaled_inputs_.insert(scaled_inputs_.end(), scaled_x, scaled_x + d);
  values_.push_back(y);
  residuals_.push_back(residual);
  cells_.push_back(cell);
  n_ = n + 1;
}

void CandidateGp::remove_last_observation() {
  if (n_ == 0) throw StateError("CandidateGp::remove_last_observation: there is no observation to remove");
  const Eigen::Index n = n_ - 1;
  const Eigen::Index big_n = num_candidates();
  Eigen::Map<const Eigen::ArrayXd> row(v_.data() + n * big_n, big_n);
  posterior_.mean.array() -= beta_[n] * row;
  posterior_.variance.array() += row.square();
  v_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(big_n));
  scaled_inputs_.resize(static_cast<std::size_t>(n * dimension()));
  values_.pop_back();
  residuals_.pop_back();
  cells_.pop_back();
  n_ = n;
  if (n_ == 0) clear();  // exact prior again, no rounding left over
}

Eigen::VectorXd CandidateGp::posterior_covariance(Eigen::Index cell) const {
  const Eigen::Index big_n = num_candidates();
  if (cell < 0 || cell >= big_n) {
    std::ostringstream msg;
    msg << "CandidateGp::posterior_covariance: cell " << cell << " out of range [0, " << big_n << ")";
    throw InvalidArgument(msg.str());
  }
  Eigen::ArrayXd cov = (scaled_candidates_.col(0).array() - scaled_candidates_(cell, 0)).square();
  for (Eigen::Index k = 1; k < dimension(); ++k) {
    cov += (scaled_candidates_.col(k).array() - scaled_candidates_(cell, k)).square();
  }
  kernel_.apply_to_scaled_sqdist(cov);
  for (Eigen::Index j = 0; j < n_; ++j) {
    Eigen::Map<const Eigen::ArrayXd> row(v_.data() + j * big_n, big_n);
    cov -= row[cell] * row;
  }
  return cov.matrix();
}

Posterior CandidateGp::predict(const Eigen::MatrixXd& xq, const Eigen::VectorXd& prior_mean) const {
  if (xq.cols() != dimension() || prior_mean.size() != xq.rows()) {
    std::ostringstream msg;
    msg << "CandidateGp::predict: xq is " << xq.rows() << " x " << xq.cols() << " and prior_mean has "
        << prior_mean.size() << " values, expected m x " << dimension() << " and m values";
    throw InvalidArgument(msg.str());
  }
  if (!xq.allFinite()) throw InvalidArgument("CandidateGp::predict: xq contains NaN or infinite values");
  Posterior post;
  post.mean = prior_mean;
  post.variance = Eigen::VectorXd::Constant(xq.rows(), kernel_.diagonal());
  if (n_ == 0) return post;
  const Eigen::Index d = dimension();
  const Eigen::MatrixXd xqs = xq * inv_length_scales_.asDiagonal();
  Eigen::MatrixXd v(n_, xq.rows());  // K(X, xq), whitened in place
  for (Eigen::Index j = 0; j < n_; ++j) {
    Eigen::Map<const Eigen::RowVectorXd> xj(scaled_inputs_.data() + j * d, d);
    Eigen::ArrayXd r2 = (xqs.rowwise() - xj).rowwise().squaredNorm().array();
    kernel_.apply_to_scaled_sqdist(r2);
    v.row(j) = r2.matrix().transpose();
  }
  l_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solveInPlace(v);
  post.mean.noalias() += v.transpose() * beta_.head(n_);
  post.variance = (post.variance - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  return post;
}

Eigen::Index CandidateGp::observation_cell(Eigen::Index i) const {
  if (i < 0 || i >= n_) throw InvalidArgument("CandidateGp::observation_cell: index out of range");
  return cells_[static_cast<std::size_t>(i)];
}

double CandidateGp::observation_value(Eigen::Index i) const {
  if (i < 0 || i >= n_) throw InvalidArgument("CandidateGp::observation_value: index out of range");
  return values_[static_cast<std::size_t>(i)];
}

double CandidateGp::log_marginal_likelihood() const {
  if (n_ == 0) return 0.0;
  const double n = static_cast<double>(n_);
  return -0.5 * beta_.head(n_).squaredNorm() - l_.diagonal().head(n_).array().log().sum() -
         0.5 * n * std::log(2.0 * M_PI);
}

}  // namespace safeite::gp
