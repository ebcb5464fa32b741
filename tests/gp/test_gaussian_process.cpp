#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "safeite/core/error.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "test_helpers.hpp"

namespace safeite::gp {
namespace {

Eigen::MatrixXd to_matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows.at(0).size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

Eigen::VectorXd to_vector(const nlohmann::json& values) {
  Eigen::VectorXd v(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) v[i] = values[i].get<double>();
  return v;
}

TEST(GaussianProcess, MatchesDenseDirectSolve) {
  Rng rng(1);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 30, 5);
  const Eigen::VectorXd prior = test::normal_vector(rng, 30);
  const Eigen::VectorXd y = prior + test::normal_vector(rng, 30, 0.3);
  const Eigen::MatrixXd xq = test::uniform_matrix(rng, 40, 5);
  const Eigen::VectorXd prior_q = test::normal_vector(rng, 40);
  for (const Kernel& kernel : {Kernel::squared_exponential(0.3, 1.7), Kernel::matern52(0.5, 0.9)}) {
    GaussianProcess gp(kernel, GpOptions{0.01, 1e-10});
    gp.fit(x, y, prior);
    const Posterior p = gp.predict(xq, prior_q);
    const Posterior ref =
        test::dense_posterior(kernel, 0.01 + 1e-10 * kernel.signal_variance(), x, y, prior, xq, prior_q);
    EXPECT_LT((p.mean - ref.mean).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((p.variance - ref.variance).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(GaussianProcess, MatchesNumpyReference) {
  std::ifstream in(std::string(SAFEITE_SOURCE_DIR) + "/tests/data/gp/reference.json");
  ASSERT_TRUE(in.good()) << "tests/data/gp/reference.json missing: run scripts/gp_reference.py";
  const nlohmann::json ref = nlohmann::json::parse(in);
  ASSERT_EQ(ref.at("gp_cases").size(), 3u);
  for (const auto& c : ref.at("gp_cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const Kernel kernel(parse_kernel_type(c.at("kernel").get<std::string>()),
                        to_vector(c.at("length_scales")), c.at("signal_variance").get<double>());
    GaussianProcess gp(kernel, GpOptions{c.at("noise_variance").get<double>(), c.at("jitter").get<double>()});
    gp.fit(to_matrix(c.at("x")), to_vector(c.at("y")), to_vector(c.at("prior_x")));
    const Posterior p = gp.predict(to_matrix(c.at("xq")), to_vector(c.at("prior_q")));
    const Eigen::VectorXd mean = to_vector(c.at("mean"));
    const Eigen::VectorXd var = to_vector(c.at("variance"));
    // The noise-free case is conditioned by its 1e-8 jitter: allow for numpy's own rounding.
    const double tol = c.at("noise_variance").get<double>() > 0 ? 1e-9 : 1e-6;
    EXPECT_LT((p.mean - mean).cwiseAbs().maxCoeff(), tol);
    EXPECT_LT((p.variance - var.cwiseMax(0.0)).cwiseAbs().maxCoeff(), tol);
    EXPECT_NEAR(gp.log_marginal_likelihood(), c.at("log_marginal_likelihood").get<double>(), 1e-6);
  }
}

TEST(GaussianProcess, AddObservationEqualsRefit) {
  Rng rng(2);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 25, 3);
  const Eigen::VectorXd prior = test::normal_vector(rng, 25);
  const Eigen::VectorXd y = test::normal_vector(rng, 25);
  const Eigen::MatrixXd xq = test::uniform_matrix(rng, 10, 3);
  const Eigen::VectorXd prior_q = test::normal_vector(rng, 10);
  GaussianProcess incremental(Kernel::matern52(0.4), GpOptions{0.001, 1e-10});
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    incremental.add_observation(x.row(i).transpose(), y[i], prior[i]);
  GaussianProcess refit(Kernel::matern52(0.4), GpOptions{0.001, 1e-10});
  refit.fit(x, y, prior);
  const Posterior a = incremental.predict(xq, prior_q);
  const Posterior b = refit.predict(xq, prior_q);
  EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(incremental.log_marginal_likelihood(), refit.log_marginal_likelihood(), 1e-9);
}

TEST(GaussianProcess, NoObservationsGivesPrior) {
  GaussianProcess gp(Kernel::squared_exponential(0.1, 2.0));
  Eigen::MatrixXd xq(2, 1);
  xq << 0.2, 0.4;
  const Posterior p = gp.predict(xq, ConstantMean(3.0));
  EXPECT_DOUBLE_EQ(p.mean[1], 3.0);
  EXPECT_DOUBLE_EQ(p.variance[0], 2.0);
}

TEST(GaussianProcess, ZeroNoiseInterpolates) {
  Rng rng(3);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 8, 2);
  const Eigen::VectorXd y = test::normal_vector(rng, 8);
  GaussianProcess gp(Kernel::squared_exponential(0.3), GpOptions{0.0, 1e-10});
  gp.fit(x, y, ConstantMean(0.0));
  const Posterior p = gp.predict(x, ConstantMean(0.0));
  EXPECT_LT((p.mean - y).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(p.variance.maxCoeff(), 1e-8);
  EXPECT_GE(p.variance.minCoeff(), 0.0);
}

TEST(GaussianProcess, DuplicateInputsZeroNoiseWithJitterAverage) {
  Eigen::MatrixXd x(3, 1);
  x << 0.5, 0.5, 0.9;
  Eigen::VectorXd y(3);
  y << 1.0, 2.0, 0.0;
  GaussianProcess gp(Kernel::squared_exponential(0.2), GpOptions{0.0, 1e-10});
  gp.fit(x, y, ConstantMean(0.0));
  Eigen::MatrixXd xq(1, 1);
  xq << 0.5;
  const Posterior p = gp.predict(xq, ConstantMean(0.0));
  ASSERT_TRUE(p.mean.allFinite());
  EXPECT_NEAR(p.mean[0], 1.5, 1e-4);  // two equally trusted readings of the same point
  EXPECT_GE(p.variance[0], 0.0);
  EXPECT_LT(p.variance[0], 1e-6);
}

TEST(GaussianProcess, DuplicateInputsWithoutNoiseOrJitterThrow) {
  Eigen::MatrixXd x(2, 1);
  x << 0.5, 0.5;
  Eigen::VectorXd y(2);
  y << 1.0, 2.0;
  GaussianProcess gp(Kernel::squared_exponential(0.2), GpOptions{0.0, 0.0});
  EXPECT_THROW(gp.fit(x, y, ConstantMean(0.0)), NumericError);
  GaussianProcess inc(Kernel::squared_exponential(0.2), GpOptions{0.0, 0.0});
  inc.add_observation(x.row(0).transpose(), 1.0, 0.0);
  EXPECT_THROW(inc.add_observation(x.row(1).transpose(), 2.0, 0.0), NumericError);
  // with noise the same data are fine
  GaussianProcess noisy(Kernel::squared_exponential(0.2), GpOptions{0.01, 0.0});
  EXPECT_NO_THROW(noisy.fit(x, y, ConstantMean(0.0)));
}

TEST(GaussianProcess, RejectsBadArguments) {
  GaussianProcess gp(Kernel::squared_exponential(0.2));
  Eigen::MatrixXd x(2, 1);
  x << 0.1, 0.2;
  EXPECT_THROW(gp.fit(x, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)), InvalidArgument);
  Eigen::VectorXd y(2);
  y << 1.0, std::nan("");
  EXPECT_THROW(gp.fit(x, y, Eigen::VectorXd::Zero(2)), InvalidArgument);
  EXPECT_THROW(GaussianProcess(Kernel::squared_exponential(0.2), GpOptions{-1.0, 0.0}), InvalidArgument);
}

TEST(GaussianProcess, LogLikelihoodGradientMatchesFiniteDifferences) {
  Rng rng(4);
  const Eigen::MatrixXd x = test::uniform_matrix(rng, 15, 2);
  const Eigen::VectorXd y = test::normal_vector(rng, 15);
  Eigen::VectorXd ls(2);
  ls << 0.3, 0.6;
  const Kernel kernel(KernelType::kMatern52, ls, 1.4);
  const GpOptions options{0.05, 1e-10};
  GaussianProcess gp(kernel, options);
  gp.fit(x, y, ConstantMean(0.0));
  const Eigen::VectorXd g = gp.log_marginal_likelihood_gradient();
  Eigen::VectorXd p(4);
  p << kernel.log_params(), std::log(options.noise_variance);
  auto lml = [&](const Eigen::VectorXd& q) {
    GaussianProcess m(kernel.with_log_params(q.head(3)), GpOptions{std::exp(q[3]), options.jitter});
    m.fit(x, y, ConstantMean(0.0));
    return m.log_marginal_likelihood();
  };
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd hi = p, lo = p;
    hi[i] += 1e-5;
    lo[i] -= 1e-5;
    EXPECT_NEAR(g[i], (lml(hi) - lml(lo)) / 2e-5, 1e-5) << "param " << i;
  }
}

}  // namespace
}  // namespace safeite::gp
