#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/gp/candidate_gp.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "test_helpers.hpp"

namespace safeite::gp {
namespace {

struct Map {
  Eigen::MatrixXd cells;
  Eigen::VectorXd prior;
};

Map random_map(Rng& rng, Eigen::Index n, Eigen::Index d) {
  return Map{test::uniform_matrix(rng, n, d), test::normal_vector(rng, n)};
}

TEST(CandidateGp, NoObservationIsThePrior) {
  Rng rng(10);
  const Map map = random_map(rng, 50, 5);
  CandidateGp gp(Kernel::squared_exponential(0.1, 1.5), map.cells, MapPriorMean(map.prior));
  EXPECT_EQ(gp.posterior().mean, map.prior);
  EXPECT_TRUE((gp.posterior().variance.array() == 1.5).all());
}

// The incremental posterior over all candidates equals a full refit of the general GP within 1e-9, for
// observations at candidates (including a repeated cell) and at arbitrary inputs.
TEST(CandidateGp, IncrementalEqualsFullRefit) {
  Rng rng(11);
  const Map map = random_map(rng, 400, 5);
  for (const Kernel& kernel : {Kernel::squared_exponential(0.3, 1.2), Kernel::matern52(0.4, 0.8),
                               Kernel::squared_exponential(0.1, 1.0).with_offset_variance(0.3)}) {
    const GpOptions options{0.01, 1e-10};
    CandidateGp inc(kernel, map.cells, map.prior, options);
    Eigen::MatrixXd x(0, 5);
    Eigen::VectorXd y(0), prior_x(0);
    auto push = [&](const Eigen::VectorXd& xi, double yi, double mi) {
      x.conservativeResize(x.rows() + 1, 5);
      x.row(x.rows() - 1) = xi.transpose();
      y.conservativeResize(y.size() + 1);
      y[y.size() - 1] = yi;
      prior_x.conservativeResize(prior_x.size() + 1);
      prior_x[prior_x.size() - 1] = mi;
    };
    for (int t = 0; t < 40; ++t) {
      const double yi = rng.normal();
      if (t % 7 == 3) {
        const Eigen::VectorXd xi = test::uniform_matrix(rng, 1, 5).row(0).transpose();
        const double mi = rng.normal();
        inc.observe_input(xi, mi, yi);
        push(xi, yi, mi);
      } else {
        Eigen::Index cell = static_cast<Eigen::Index>(rng.below(400));
        if (t == 5 || t == 20) cell = 5;  // a cell observed twice
        inc.observe(cell, yi);
        push(map.cells.row(cell).transpose(), yi, map.prior[cell]);
      }
    }
    GaussianProcess refit(kernel, options);
    refit.fit(x, y, prior_x);
    const Posterior ref = refit.predict(map.cells, map.prior);
    EXPECT_EQ(inc.num_observations(), 40);
    EXPECT_LT((inc.posterior().mean - ref.mean).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((inc.posterior().variance - ref.variance).cwiseAbs().maxCoeff(), 1e-9);

    // batch query at arbitrary inputs agrees too
    const Eigen::MatrixXd xq = test::uniform_matrix(rng, 30, 5);
    const Eigen::VectorXd mq = test::normal_vector(rng, 30);
    const Posterior a = inc.predict(xq, mq);
    const Posterior b = refit.predict(xq, mq);
    EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// The log marginal likelihood is log N(y; M(X), K(X, X) + (s_n^2 + jitter s_f^2) I), computed here densely
// from the definition; after remove_last_observation it is the shorter history's again.
TEST(CandidateGp, LogMarginalLikelihoodIsTheDenseGaussianDensity) {
  Rng rng(14);
  const Map map = random_map(rng, 60, 3);
  const Kernel kernel = Kernel::matern52(0.3, 0.9);
  const GpOptions options{0.02, 1e-10};
  CandidateGp gp(kernel, map.cells, map.prior, options);
  EXPECT_EQ(gp.log_marginal_likelihood(), 0.0);
  std::vector<Eigen::Index> cells;
  Eigen::VectorXd y(12);
  for (Eigen::Index t = 0; t < y.size(); ++t) {
    cells.push_back(static_cast<Eigen::Index>(rng.below(60)));
    y[t] = rng.normal();
    gp.observe(cells.back(), y[t]);
  }
  auto dense = [&](Eigen::Index n) {
    Eigen::MatrixXd k(n, n);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      r[i] = y[i] - map.prior[cells[static_cast<std::size_t>(i)]];
      for (Eigen::Index j = 0; j < n; ++j) {
        const double d2 = (map.cells.row(cells[static_cast<std::size_t>(i)]) -
                           map.cells.row(cells[static_cast<std::size_t>(j)]))
                              .squaredNorm();
        const double a = std::sqrt(5.0 * d2) / 0.3;
        k(i, j) = 0.9 * (1 + a + a * a / 3) * std::exp(-a);
      }
      k(i, i) += 0.02 + 1e-10 * 0.9;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    const Eigen::MatrixXd l = llt.matrixL();
    return -0.5 * r.dot(llt.solve(r)) - l.diagonal().array().log().sum() -
           0.5 * static_cast<double>(n) * std::log(2 * M_PI);
  };
  EXPECT_NEAR(gp.log_marginal_likelihood(), dense(12), 1e-8);
  gp.remove_last_observation();
  EXPECT_NEAR(gp.log_marginal_likelihood(), dense(11), 1e-8);
}

// With an offset variance s0^2, one observation far from every candidate (correlation ~0 in the
// stationary part) shifts every candidate's mean by s0^2 / (s0^2 + sf^2 + noise) of its residual:
// a damage that slows the whole map is learned from one trial (adapt's offset_variance).
TEST(CandidateGp, OffsetVarianceMovesEveryPrediction) {
  Eigen::MatrixXd cells(3, 2);
  cells << 0.0, 0.0, 0.5, 0.5, 1.0, 1.0;
  const Eigen::VectorXd prior = Eigen::Vector3d(0.2, 0.5, 0.9);
  const GpOptions options{0.01, 0.0};
  CandidateGp plain(Kernel::squared_exponential(0.05, 1.0), cells, prior, options);
  CandidateGp offset(Kernel::squared_exponential(0.05, 1.0).with_offset_variance(0.5), cells, prior, options);
  plain.observe(0, 0.2 - 0.6);  // the damaged robot is 0.6 slower than the map said at cell 0
  offset.observe(0, 0.2 - 0.6);
  EXPECT_NEAR(plain.posterior().mean[2], 0.9, 1e-12);  // 20 length-scales away: unchanged
  EXPECT_NEAR(offset.posterior().mean[2], 0.9 - 0.6 * 0.5 / (0.5 + 1.0 + 0.01), 1e-12);
  EXPECT_NEAR(offset.posterior().mean[1], 0.5 - 0.6 * 0.5 / (0.5 + 1.0 + 0.01), 1e-12);
  EXPECT_NEAR(offset.posterior().variance[2], 1.5 - 0.25 / 1.51, 1e-12);
}

TEST(CandidateGp, MatchesDenseSolveOnCandidates) {
  Rng rng(12);
  const Map map = random_map(rng, 200, 5);
  const Kernel kernel = Kernel::squared_exponential(0.25);
  CandidateGp gp(kernel, map.cells, map.prior, GpOptions{0.01, 0.0});
  Eigen::MatrixXd x(10, 5);
  Eigen::VectorXd y(10), prior_x(10);
  for (int i = 0; i < 10; ++i) {
    const Eigen::Index cell = 17 * i + 3;
    y[i] = rng.normal();
    gp.observe(cell, y[i]);
    x.row(i) = map.cells.row(cell);
    prior_x[i] = map.prior[cell];
  }
  const Posterior ref = test::dense_posterior(kernel, 0.01, x, y, prior_x, map.cells, map.prior);
  EXPECT_LT((gp.posterior().mean - ref.mean).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((gp.posterior().variance - ref.variance).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(gp.observation_cell(3), 54);
  EXPECT_DOUBLE_EQ(gp.observation_value(3), y[3]);
}

TEST(CandidateGp, RemoveLastObservationRestoresPosterior) {
  Rng rng(13);
  const Map map = random_map(rng, 300, 5);
  CandidateGp gp(Kernel::matern52(0.3), map.cells, map.prior);
  for (int i = 0; i < 10; ++i) gp.observe(static_cast<Eigen::Index>(rng.below(300)), rng.normal());
  const Posterior before = gp.posterior();
  gp.observe(7, 2.5);
  EXPECT_GT((gp.posterior().mean - before.mean).cwiseAbs().maxCoeff(), 1e-3);
  gp.remove_last_observation();
  EXPECT_EQ(gp.num_observations(), 10);
  EXPECT_LT((gp.posterior().mean - before.mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((gp.posterior().variance - before.variance).cwiseAbs().maxCoeff(), 1e-12);
  gp.clear();
  EXPECT_EQ(gp.posterior().mean, map.prior);
  EXPECT_THROW(gp.remove_last_observation(), StateError);
}

TEST(CandidateGp, DuplicateCellZeroNoise) {
  Rng rng(14);
  const Map map = random_map(rng, 20, 5);
  CandidateGp jittered(Kernel::squared_exponential(0.3), map.cells, map.prior, GpOptions{0.0, 1e-10});
  jittered.observe(4, 1.0);
  jittered.observe(4, 2.0);
  ASSERT_TRUE(jittered.posterior().mean.allFinite());
  EXPECT_NEAR(jittered.posterior().mean[4], 1.5, 1e-4);
  EXPECT_GE(jittered.posterior().variance.minCoeff(), 0.0);
  EXPECT_LT(jittered.posterior().variance[4], 1e-6);

  CandidateGp exact(Kernel::squared_exponential(0.3), map.cells, map.prior, GpOptions{0.0, 0.0});
  exact.observe(4, 1.0);
  EXPECT_THROW(exact.observe(4, 2.0), NumericError);
  EXPECT_EQ(exact.num_observations(), 1);  // the failed observation left no trace
  EXPECT_NO_THROW(exact.observe(5, 2.0));
}

TEST(CandidateGp, RejectsBadArguments) {
  Rng rng(15);
  const Map map = random_map(rng, 10, 5);
  EXPECT_THROW(CandidateGp(Kernel::squared_exponential(0.3), map.cells, Eigen::VectorXd::Zero(9)),
               InvalidArgument);
  Eigen::VectorXd ls = Eigen::VectorXd::Constant(4, 0.2);
  EXPECT_THROW(CandidateGp(Kernel(KernelType::kMatern52, ls, 1.0), map.cells, map.prior), InvalidArgument);
  CandidateGp gp(Kernel::squared_exponential(0.3), map.cells, map.prior);
  EXPECT_THROW(gp.observe(10, 1.0), InvalidArgument);
  EXPECT_THROW(gp.observe(-1, 1.0), InvalidArgument);
  EXPECT_THROW(gp.observe(0, std::nan("")), InvalidArgument);
  EXPECT_THROW(gp.observe_input(Eigen::VectorXd::Zero(4), 0.0, 1.0), InvalidArgument);
  EXPECT_THROW(gp.predict(Eigen::MatrixXd::Zero(2, 5), Eigen::VectorXd::Zero(3)), InvalidArgument);
}

}  // namespace
}  // namespace safeite::gp
