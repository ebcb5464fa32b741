#include <gtest/gtest.h>

#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/gp/kernel.hpp"

namespace safeite::gp {
namespace {

TEST(Kernel, SquaredExponentialByHand) {
  const Kernel k = Kernel::squared_exponential(0.5, 2.0);
  Eigen::VectorXd a(2), b(2);
  a << 0.1, 0.2;
  b << 0.1, 0.7;  // |a - b| = 0.5 -> r^2 = 1
  EXPECT_NEAR(k(a, b), 2.0 * std::exp(-0.5), 1e-15);
  EXPECT_DOUBLE_EQ(k(a, a), 2.0);
}

TEST(Kernel, OffsetVarianceAddsAConstantAndIsNotFitted) {
  const Kernel base = Kernel::squared_exponential(0.5, 2.0);
  const Kernel k = base.with_offset_variance(0.3);
  Eigen::VectorXd a(2), b(2), far(2);
  a << 0.1, 0.2;
  b << 0.1, 0.7;
  far << 50.0, 50.0;
  EXPECT_NEAR(k(a, b), base(a, b) + 0.3, 1e-15);
  EXPECT_NEAR(k(a, far), 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(k.diagonal(), 2.3);
  Eigen::MatrixXd x(3, 2);
  x << 0.1, 0.2, 0.1, 0.7, 0.9, 0.3;
  EXPECT_LT((k.matrix(x, x) - base.matrix(x, x).array().matrix() - Eigen::MatrixXd::Constant(3, 3, 0.3))
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  // The offset is fixed: same fitted parameters, same gradients, kept by with_log_params.
  EXPECT_EQ(k.num_params(), base.num_params());
  EXPECT_DOUBLE_EQ(k.with_log_params(k.log_params()).offset_variance(), 0.3);
  const auto gk = k.log_param_gradients(x), gb = base.log_param_gradients(x);
  for (std::size_t p = 0; p < gk.size(); ++p) EXPECT_LT((gk[p] - gb[p]).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(base.with_offset_variance(-0.1), InvalidArgument);
  EXPECT_THROW(base.with_offset_variance(std::nan("")), InvalidArgument);
}

TEST(Kernel, Matern52ByHand) {
  const Kernel k = Kernel::matern52(0.5, 1.5);
  Eigen::VectorXd a(1), b(1);
  a << 0.0;
  b << 0.5;  // r = 1
  const double s5 = std::sqrt(5.0);
  EXPECT_NEAR(k(a, b), 1.5 * (1.0 + s5 + 5.0 / 3.0) * std::exp(-s5), 1e-15);
}

TEST(Kernel, ArdScalesEachDimension) {
  Eigen::VectorXd ls(2);
  ls << 0.5, 2.0;
  const Kernel k(KernelType::kSquaredExponential, ls, 1.0);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b(2);
  b << 0.5, 2.0;  // r^2 = 1 + 1
  EXPECT_NEAR(k(a, b), std::exp(-1.0), 1e-15);
  Eigen::MatrixXd three = Eigen::MatrixXd::Zero(1, 3);
  EXPECT_THROW(k.matrix(three, three), InvalidArgument);
}

TEST(Kernel, MatrixMatchesPointwise) {
  const Kernel k = Kernel::matern52(0.3, 1.2);
  Eigen::MatrixXd a(3, 2), b(2, 2);
  a << 0.1, 0.2, 0.4, 0.9, 0.0, 0.0;
  b << 0.3, 0.3, 1.0, 0.1;
  const Eigen::MatrixXd m = k.matrix(a, b);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(m(i, j), k(a.row(i).transpose(), b.row(j).transpose()), 1e-15);
}

TEST(Kernel, RejectsBadHyperparameters) {
  EXPECT_THROW(Kernel::squared_exponential(0.0), InvalidArgument);
  EXPECT_THROW(Kernel::squared_exponential(-1.0), InvalidArgument);
  EXPECT_THROW(Kernel::matern52(0.1, 0.0), InvalidArgument);
  EXPECT_THROW(Kernel::matern52(std::nan(""), 1.0), InvalidArgument);
  EXPECT_THROW(parse_kernel_type("rbf"), InvalidArgument);
  EXPECT_EQ(parse_kernel_type("matern52"), KernelType::kMatern52);
}

TEST(Kernel, LogParamGradientsMatchFiniteDifferences) {
  Eigen::VectorXd ls(2);
  ls << 0.4, 0.7;
  for (KernelType type : {KernelType::kSquaredExponential, KernelType::kMatern52}) {
    const Kernel k(type, ls, 1.3);
    Eigen::MatrixXd x(3, 2);
    x << 0.1, 0.2, 0.5, 0.1, 0.3, 0.9;
    const auto grads = k.log_param_gradients(x);
    const Eigen::VectorXd p = k.log_params();
    for (Eigen::Index q = 0; q < p.size(); ++q) {
      const double h = 1e-6;
      Eigen::VectorXd hi = p, lo = p;
      hi[q] += h;
      lo[q] -= h;
      const Eigen::MatrixXd fd =
          (k.with_log_params(hi).matrix(x, x) - k.with_log_params(lo).matrix(x, x)) / (2 * h);
      EXPECT_LT((fd - grads[static_cast<std::size_t>(q)]).cwiseAbs().maxCoeff(), 1e-8) << "param " << q;
    }
  }
}

}  // namespace
}  // namespace safeite::gp

namespace safeite::gp {
namespace {

// The kernel's vectorised exp stays within 2 ulp of std::exp, is exactly 1 at r = 0, and underflows to 0.
TEST(Kernel, VectorisedExpIsAccurate) {
  const Kernel se = Kernel::squared_exponential(1.0, 1.0);
  Eigen::ArrayXd r2 = Eigen::ArrayXd::LinSpaced(200001, 0.0, 1400.0);
  Eigen::ArrayXd k = r2;
  se.apply_to_scaled_sqdist(k);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < r2.size(); ++i) {
    const double e = std::exp(-0.5 * r2[i]);
    worst = std::max(worst, std::abs(k[i] - e) / e);
    ASSERT_EQ(k[i], se.from_scaled_sqdist(r2[i])) << "vector and scalar paths differ at r2 = " << r2[i];
  }
  EXPECT_LT(worst, 4.5e-16);
  EXPECT_EQ(k[0], 1.0);
  Eigen::ArrayXd far = Eigen::ArrayXd::Constant(3, 1e6);
  se.apply_to_scaled_sqdist(far);
  EXPECT_TRUE((far == 0.0).all());
}

}  // namespace
}  // namespace safeite::gp
