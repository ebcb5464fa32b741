#pragma once
// Shared helpers of the gp tests: random inputs from an explicit Rng, and a dense direct-solve posterior.

#include <Eigen/Dense>

#include "safeite/core/rng.hpp"
#include "safeite/gp/kernel.hpp"
#include "safeite/gp/posterior.hpp"

namespace safeite::gp::test {

inline Eigen::MatrixXd uniform_matrix(Rng& rng, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = rng.uniform();
  return m;
}

inline Eigen::VectorXd normal_vector(Rng& rng, Eigen::Index n, double scale = 1.0) {
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = scale * rng.normal();
  return v;
}

// mu = m_q + K_q^T (K + s I)^-1 (y - m),  var = s_f^2 - diag(K_q^T (K + s I)^-1 K_q), by a dense LU solve.
inline Posterior dense_posterior(const Kernel& kernel, double diagonal_term, const Eigen::MatrixXd& x,
                                 const Eigen::VectorXd& y, const Eigen::VectorXd& prior_x,
                                 const Eigen::MatrixXd& xq, const Eigen::VectorXd& prior_q) {
  Eigen::MatrixXd k(x.rows(), x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.rows(); ++j) k(i, j) = kernel(x.row(i).transpose(), x.row(j).transpose());
  k.diagonal().array() += diagonal_term;
  Eigen::MatrixXd kq(x.rows(), xq.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < xq.rows(); ++j)
      kq(i, j) = kernel(x.row(i).transpose(), xq.row(j).transpose());
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
  Posterior p;
  p.mean = prior_q + kq.transpose() * lu.solve(y - prior_x);
  p.variance = (Eigen::VectorXd::Constant(xq.rows(), kernel.signal_variance()).array() -
                (kq.array() * lu.solve(kq).array()).colwise().sum().transpose())
                   .matrix();
  return p;
}

}  // namespace safeite::gp::test
