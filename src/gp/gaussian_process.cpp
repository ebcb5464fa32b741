#include "safeite/gp/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "cholesky.hpp"
#include "safeite/core/error.hpp"

namespace safeite::gp {
namespace {

void check_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
  if (!m.allFinite()) throw InvalidArgument(std::string(what) + " contains NaN or infinite values");
}

}  // namespace

GaussianProcess::GaussianProcess(Kernel kernel, GpOptions options)
    : kernel_(std::move(kernel)), options_(options) {
  validate(options_);
}

void GaussianProcess::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                          const Eigen::VectorXd& prior_mean) {
  if (y.size() != x.rows() || prior_mean.size() != x.rows()) {
    std::ostringstream msg;
    msg << "GaussianProcess::fit: x has " << x.rows() << " rows, y " << y.size() << " values and prior_mean "
        << prior_mean.size() << " values, expected the same count";
    throw InvalidArgument(msg.str());
  }
  if (x.rows() > 0) kernel_.check_dimension(x.cols(), "GaussianProcess::fit");
  check_finite(x, "GaussianProcess::fit: x");
  check_finite(y, "GaussianProcess::fit: y");
  check_finite(prior_mean, "GaussianProcess::fit: prior_mean");
  Eigen::MatrixXd k = kernel_.matrix(x, x);
  k.diagonal().array() = diagonal();
  l_ = detail::cholesky_lower(k);
  x_ = x;
  y_ = y;
  residual_ = y - prior_mean;
  beta_ = l_.triangularView<Eigen::Lower>().solve(residual_);
}

void GaussianProcess::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const ConstantMean& mean) {
  fit(x, y, mean(x));
}

void GaussianProcess::add_observation(const Eigen::VectorXd& x, double y, double prior_mean) {
  const Eigen::Index n = num_observations();
  if (n > 0 && x.size() != x_.cols()) {
    std::ostringstream msg;
    msg << "GaussianProcess::add_observation: x has dimension " << x.size() << ", expected " << x_.cols();
    throw InvalidArgument(msg.str());
  }
  kernel_.check_dimension(x.size(), "GaussianProcess::add_observation");
  if (!x.allFinite() || !std::isfinite(y) || !std::isfinite(prior_mean)) {
    throw InvalidArgument("GaussianProcess::add_observation: x, y or prior_mean is not finite");
  }
  const Eigen::VectorXd kx = n > 0 ? Eigen::VectorXd(kernel_.matrix(x_, x.transpose())) : Eigen::VectorXd();
  const Eigen::VectorXd l =
      n > 0 ? Eigen::VectorXd(l_.triangularView<Eigen::Lower>().solve(kx)) : Eigen::VectorXd();
  const double d = detail::extension_pivot(diagonal(), l.squaredNorm(), n);
  const double r = y - prior_mean;

  l_.conservativeResize(n + 1, n + 1);
  l_.row(n).head(n) = l.transpose();
  l_.col(n).setZero();
  l_(n, n) = d;
  x_.conservativeResize(n + 1, x.size());
  x_.row(n) = x.transpose();
  y_.conservativeResize(n + 1);
  y_[n] = y;
  residual_.conservativeResize(n + 1);
  residual_[n] = r;
  beta_.conservativeResize(n + 1);
  beta_[n] = (r - l.dot(beta_.head(n))) / d;
}

Posterior GaussianProcess::predict(const Eigen::MatrixXd& xq, const Eigen::VectorXd& prior_mean) const {
  if (prior_mean.size() != xq.rows()) {
    std::ostringstream msg;
    msg << "GaussianProcess::predict: xq has " << xq.rows() << " rows but prior_mean has "
        << prior_mean.size() << " values";
    throw InvalidArgument(msg.str());
  }
  kernel_.check_dimension(xq.cols(), "GaussianProcess::predict");
  if (num_observations() > 0 && xq.cols() != x_.cols()) {
    std::ostringstream msg;
    msg << "GaussianProcess::predict: xq has dimension " << xq.cols() << ", expected " << x_.cols();
    throw InvalidArgument(msg.str());
  }
  check_finite(xq, "GaussianProcess::predict: xq");
  Posterior post;
  post.mean = prior_mean;
  post.variance = Eigen::VectorXd::Constant(xq.rows(), kernel_.diagonal());
  if (num_observations() == 0) return post;
  Eigen::MatrixXd v = kernel_.matrix(x_, xq);  // n x m, then whitened in place
  l_.triangularView<Eigen::Lower>().solveInPlace(v);
  post.mean.noalias() += v.transpose() * beta_;
  post.variance = (post.variance - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  return post;
}

Posterior GaussianProcess::predict(const Eigen::MatrixXd& xq, const ConstantMean& mean) const {
  return predict(xq, mean(xq));
}

double GaussianProcess::log_marginal_likelihood() const {
  const double n = static_cast<double>(num_observations());
  return -0.5 * beta_.squaredNorm() - l_.diagonal().array().log().sum() - 0.5 * n * std::log(2.0 * M_PI);
}

Eigen::VectorXd GaussianProcess::log_marginal_likelihood_gradient() const {
  const Eigen::Index n = num_observations();
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(kernel_.num_params() + 1);
  if (n == 0) return grad;
  // W = alpha alpha^T - K^-1, with alpha = K^-1 r = L^-T beta; dlogp/dtheta = 1/2 tr(W dK/dtheta).
  const Eigen::VectorXd alpha = l_.transpose().triangularView<Eigen::Upper>().solve(beta_);
  Eigen::MatrixXd kinv = Eigen::MatrixXd::Identity(n, n);
  l_.triangularView<Eigen::Lower>().solveInPlace(kinv);
  kinv = (kinv.transpose() * kinv).eval();
  const Eigen::MatrixXd w = alpha * alpha.transpose() - kinv;
  const std::vector<Eigen::MatrixXd> dk = kernel_.log_param_gradients(x_);
  for (std::size_t p = 0; p < dk.size(); ++p) grad[p] = 0.5 * w.cwiseProduct(dk[p]).sum();
  // The jitter term scales with s_f^2 too: include it in the signal-variance derivative.
  grad[kernel_.num_params() - 1] += 0.5 * w.trace() * options_.jitter * kernel_.signal_variance();
  grad[kernel_.num_params()] = 0.5 * w.trace() * options_.noise_variance;
  return grad;
}

}  // namespace safeite::gp
