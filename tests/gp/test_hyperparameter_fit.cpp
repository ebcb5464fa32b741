#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "safeite/gp/hyperparameter_fit.hpp"
#include "test_helpers.hpp"

namespace safeite::gp {
namespace {

// y ~ GP(0, k) + noise sampled through the Cholesky factor of K + s_n^2 I.
Eigen::VectorXd sample_gp(const Kernel& kernel, double noise, const Eigen::MatrixXd& x, Rng& rng) {
  Eigen::MatrixXd k = kernel.matrix(x, x);
  k.diagonal().array() += noise;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  return llt.matrixL() * test::normal_vector(rng, x.rows());
}

TEST(HyperparameterFit, RecoversKnownLengthScale) {
  Rng rng(21);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 150, 2);
  const Kernel truth = Kernel::squared_exponential(0.2, 1.0);
  const Eigen::VectorXd y = sample_gp(truth, 0.01, x, rng);
  FitOptions fit;
  fit.restarts = 3;
  Rng fit_rng(5);
  const FitResult r = fit_hyperparameters(x, y, Eigen::VectorXd::Zero(150), Kernel::squared_exponential(1.0),
                                          GpOptions{0.1, 1e-10}, fit, fit_rng);
  EXPECT_GT(r.kernel.length_scales()[0], 0.14);
  EXPECT_LT(r.kernel.length_scales()[0], 0.28);
  EXPECT_GT(r.kernel.signal_variance(), 0.3);
  EXPECT_LT(r.kernel.signal_variance(), 3.0);
  EXPECT_LT(r.options.noise_variance, 0.05);
  // the optimum beats the truth-agnostic start
  GaussianProcess start(Kernel::squared_exponential(1.0), GpOptions{0.1, 1e-10});
  start.fit(x, y, Eigen::VectorXd::Zero(150));
  EXPECT_GT(r.log_marginal_likelihood, start.log_marginal_likelihood());
}

TEST(HyperparameterFit, ArdFindsTheIrrelevantDimension) {
  Rng rng(22);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 120, 2);
  Eigen::VectorXd ls(2);
  ls << 0.25, 50.0;  // the second input barely matters
  const Eigen::VectorXd y = sample_gp(Kernel(KernelType::kMatern52, ls, 1.0), 0.01, x, rng);
  FitOptions fit;
  fit.restarts = 2;
  fit.fit_noise = false;
  Rng fit_rng(6);
  const FitResult r = fit_hyperparameters(
      x, y, Eigen::VectorXd::Zero(120), Kernel(KernelType::kMatern52, Eigen::VectorXd::Constant(2, 0.5), 1.0),
      GpOptions{0.01, 1e-10}, fit, fit_rng);
  EXPECT_LT(r.kernel.length_scales()[0], 0.5);
  EXPECT_GT(r.kernel.length_scales()[1], 2.0);
  EXPECT_DOUBLE_EQ(r.options.noise_variance, 0.01);
}

TEST(HyperparameterFit, SameSeedSameResult) {
  Rng rng(23);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 40, 1);
  const Eigen::VectorXd y = sample_gp(Kernel::squared_exponential(0.3), 0.01, x, rng);
  FitOptions fit;
  fit.iterations = 50;
  Rng a(9), b(9);
  const FitResult ra = fit_hyperparameters(x, y, Eigen::VectorXd::Zero(40), Kernel::squared_exponential(1.0),
                                           GpOptions{}, fit, a);
  const FitResult rb = fit_hyperparameters(x, y, Eigen::VectorXd::Zero(40), Kernel::squared_exponential(1.0),
                                           GpOptions{}, fit, b);
  EXPECT_EQ(ra.kernel.length_scales(), rb.kernel.length_scales());
  EXPECT_EQ(ra.log_marginal_likelihood, rb.log_marginal_likelihood);
}

TEST(HyperparameterFit, RejectsBadArguments) {
  Rng rng(1);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_THROW(fit_hyperparameters(x, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                                   Kernel::squared_exponential(1.0), GpOptions{}, FitOptions{}, rng),
               InvalidArgument);
  FitOptions bad;
  bad.min_length_scale = 0.0;
  const Eigen::MatrixXd x2 = Eigen::MatrixXd::Random(5, 1);
  EXPECT_THROW(fit_hyperparameters(x2, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5),
                                   Kernel::squared_exponential(1.0), GpOptions{}, bad, rng),
               InvalidArgument);
}

}  // namespace
}  // namespace safeite::gp
