#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cma_test_functions.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/cma_es.hpp"

using namespace safeite;
using namespace safeite::qd;
using namespace safeite::qd::testing;

// The defaults of the tutorial's Appendix A for n = 10, as python3-cmaes 0.9.1 (an independent
// implementation of the same equations) computes them: CMA(mean=np.zeros(10), sigma=0.5).
TEST(CmaParameters, TutorialDefaultsForDimensionTen) {
  const CmaParameters p = cma_parameters(10, default_population_size(10), 5, CmaWeights::kActive);
  EXPECT_EQ(p.lambda, 10u);
  EXPECT_EQ(p.mu, 5u);
  EXPECT_NEAR(p.mu_eff, 3.1672992814107026, 1e-14);
  EXPECT_NEAR(p.c_sigma, 0.2844285879463675, 1e-15);
  EXPECT_NEAR(p.d_sigma, 1.2844285879463675, 1e-15);
  EXPECT_NEAR(p.c_c, 0.29499038303562225, 1e-15);
  EXPECT_NEAR(p.c_1, 0.015283824524751714, 1e-16);
  EXPECT_NEAR(p.c_mu, 0.02015428276120838, 1e-16);
  EXPECT_NEAR(p.chi_n, 3.0847265651690123, 1e-14);
  const double expected[] = {0.45627264690340597, 0.2707530970017852,   0.1622311171586698,
                             0.08523354710016448, 0.025509591835974777, -0.08532086250759853,
                             -0.236476601148097,  -0.36741365771166457, -0.4829083267842344,
                             -0.5862218287788353};
  for (std::size_t i = 0; i < 10; ++i) EXPECT_NEAR(p.weights[i], expected[i], 1e-15) << i;
}

TEST(CmaParameters, PositiveWeightsSumToOneForAnyNumberOfParents) {
  for (std::size_t mu = 1; mu <= 12; ++mu) {
    const CmaParameters p = cma_parameters(6, 12, mu, CmaWeights::kPositive);
    double sum = 0.0;
    for (std::size_t i = 0; i < 12; ++i) {
      if (i < mu) {
        EXPECT_GT(p.weights[i], 0.0);
      } else {
        EXPECT_EQ(p.weights[i], 0.0);
      }
      if (i > 0 && i < mu) {
        EXPECT_LT(p.weights[i], p.weights[i - 1]);
      }
      sum += p.weights[i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << mu;
    EXPECT_LE(p.c_1 + p.c_mu, 1.0);
  }
  // For mu = lambda / 2 and even lambda they are the positive half of the tutorial's weights.
  const CmaParameters a = cma_parameters(6, 12, 6, CmaWeights::kActive);
  const CmaParameters b = cma_parameters(6, 12, 6, CmaWeights::kPositive);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(a.weights[i], b.weights[i], 1e-15);
}

TEST(CmaParameters, BadSizesAreRefused) {
  EXPECT_THROW(cma_parameters(0, 10, 5, CmaWeights::kActive), InvalidArgument);
  EXPECT_THROW(cma_parameters(3, 1, 1, CmaWeights::kActive), InvalidArgument);
  EXPECT_THROW(cma_parameters(3, 10, 0, CmaWeights::kPositive), InvalidArgument);
  EXPECT_THROW(cma_parameters(3, 10, 11, CmaWeights::kPositive), InvalidArgument);
  EXPECT_THROW(cma_parameters(3, 10, 3, CmaWeights::kActive), InvalidArgument);
  EXPECT_THROW(CmaEs(Eigen::VectorXd::Zero(3), 0.0), InvalidArgument);
  EXPECT_THROW(CmaEs(Eigen::VectorXd::Zero(3), std::nan("")), InvalidArgument);
}

// Convergence to 1e-8 in n = 10 from x0 = (1, ..., 1), sigma0 = 0.5 (sphere, ellipsoid of condition
// 1e6) or x0 = 0 (Rosenbrock), default population (lambda = 10). For orientation: python3-cmaes
// needs medians of about 1,400, 4,100 and 5,200 evaluations on these (tests/qd/cmaes_reference.py,
// 25 seeds), the order reported for the default CMA-ES in n = 10 (Hansen & Ostermeier 2001,
// Evolutionary Computation 9(2); Hansen's tutorial, Section 3). The limits leave room for the
// seeds' noise; a broken update or step-size rule misses them by far.
struct Convergence {
  const char* function;
  double x0;
  std::uint64_t median_at_most;
  CmaWeights weights;
};

class CmaConvergence : public ::testing::TestWithParam<Convergence> {};

TEST_P(CmaConvergence, ReachesTheTargetWithinThePublishedOrder) {
  const Convergence c = GetParam();
  std::vector<std::uint64_t> evaluations;
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    const RunResult r =
        minimise(test_function(c.function), Eigen::VectorXd::Constant(10, c.x0), 0.5, seed, c.weights);
    if (r.reached) ++reached;
    evaluations.push_back(r.reached ? r.evaluations : 100000);
  }
  std::sort(evaluations.begin(), evaluations.end());
  EXPECT_GE(reached, 9) << c.function;
  EXPECT_LE(evaluations[5], c.median_at_most) << c.function;
  // Not suspiciously fast either: below 1e-8 from f ~ 10 needs many generations.
  EXPECT_GE(evaluations[5], c.median_at_most / 5) << c.function;
}

INSTANTIATE_TEST_SUITE_P(Tutorial, CmaConvergence,
                         ::testing::Values(Convergence{"sphere", 1.0, 2500, CmaWeights::kActive},
                                           Convergence{"ellipsoid", 1.0, 9000, CmaWeights::kActive},
                                           Convergence{"rosenbrock", 0.0, 9000, CmaWeights::kActive},
                                           Convergence{"sphere", 1.0, 3000, CmaWeights::kPositive},
                                           Convergence{"ellipsoid", 1.0, 12000, CmaWeights::kPositive},
                                           Convergence{"rosenbrock", 0.0, 12000, CmaWeights::kPositive}));

TEST(CmaEs, BoundedSamplesStayInTheBox) {
  CmaEs es(Eigen::VectorXd::Constant(4, 0.95), 0.3);
  es.set_bounds(0.0, 1.0);
  Rng rng(3);
  const Eigen::MatrixXd& x = es.sample(rng);
  EXPECT_GE(x.minCoeff(), 0.0);
  EXPECT_LE(x.maxCoeff(), 1.0);
}

TEST(CmaEs, RestoredStateContinuesBitForBit) {
  CmaEs a(Eigen::VectorXd::Constant(5, 1.0), 0.5);
  Rng rng(9);
  std::vector<std::size_t> ranking(a.population_size());
  auto step = [&](CmaEs& es, Rng& r) {
    const Eigen::MatrixXd& x = es.sample(r);
    std::vector<double> f(ranking.size());
    for (std::size_t k = 0; k < f.size(); ++k) f[k] = rosenbrock(x.col(static_cast<Eigen::Index>(k)));
    for (std::size_t k = 0; k < f.size(); ++k) ranking[k] = k;
    std::stable_sort(ranking.begin(), ranking.end(),
                     [&](std::size_t p, std::size_t q) { return f[p] < f[q]; });
    es.update(ranking);
  };
  for (int g = 0; g < 30; ++g) step(a, rng);
  CmaEs b(Eigen::VectorXd::Zero(5), 0.5);
  b.restore(a.state());
  Rng rng_b = rng;
  for (int g = 0; g < 30; ++g) {
    step(a, rng);
    step(b, rng_b);
  }
  EXPECT_EQ(a.state().generation, 60u);
  EXPECT_TRUE(a.state().mean == b.state().mean);
  EXPECT_TRUE(a.state().C == b.state().C);
  EXPECT_EQ(a.state().sigma, b.state().sigma);
}

TEST(CmaEs, DegenerateDistributionsAreReported) {
  CmaEs es(Eigen::VectorXd::Zero(3), 0.5);
  EXPECT_EQ(es.degenerate(), "");
  CmaState s = es.state();
  s.sigma = 1e-13;
  es.restore(s);
  EXPECT_NE(es.degenerate().find("below"), std::string::npos);
  s.sigma = 0.5;
  s.C(0, 0) = 1e-20;
  es.restore(s);
  EXPECT_NE(es.degenerate().find("condition"), std::string::npos);
  Rng rng(1);
  EXPECT_THROW(CmaEs(Eigen::VectorXd::Zero(3), 0.5).update({0, 1, 2, 3, 4, 5, 6}), StateError);
}
