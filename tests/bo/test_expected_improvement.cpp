#include <gtest/gtest.h>

#include <cmath>

#include "safeite/bo/argmax.hpp"
#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/ucb.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {
namespace {

gp::Posterior posterior(std::initializer_list<double> mean, std::initializer_list<double> stddev) {
  gp::Posterior p;
  p.mean = Eigen::Map<const Eigen::VectorXd>(mean.begin(), static_cast<Eigen::Index>(mean.size()));
  p.variance = Eigen::Map<const Eigen::VectorXd>(stddev.begin(), static_cast<Eigen::Index>(stddev.size()))
                   .array()
                   .square()
                   .matrix();
  return p;
}

TEST(Ucb, MeanPlusKappaSigma) {
  const Eigen::VectorXd s = upper_confidence_bound(posterior({1.0, 2.0}, {2.0, 0.0}), 0.05);
  EXPECT_DOUBLE_EQ(s[0], 1.1);
  EXPECT_DOUBLE_EQ(s[1], 2.0);
  EXPECT_THROW(upper_confidence_bound(posterior({1.0}, {1.0}), -1.0), InvalidArgument);
}

// Hand computations: EI = (mu - f*) Phi(z) + sigma phi(z), z = (mu - f*) / sigma.
TEST(ExpectedImprovement, HandComputedCases) {
  EXPECT_NEAR(expected_improvement(1.0, 1.0, 0.0), 0.8413447460685429 + 0.24197072451914337, 1e-15);
  EXPECT_NEAR(expected_improvement(0.0, 2.0, 0.0), 2.0 * 0.3989422804014327, 1e-15);
  EXPECT_NEAR(expected_improvement(0.5, 0.3, 0.8), 0.024994641176305888, 1e-15);
  // sigma = 0: the improvement itself
  EXPECT_DOUBLE_EQ(expected_improvement(3.0, 0.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(expected_improvement(0.5, 0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(log_expected_improvement(3.0, 0.0, 1.0), std::log(2.0));
  EXPECT_TRUE(std::isinf(log_expected_improvement(0.5, 0.0, 1.0)));
  const Eigen::VectorXd v = expected_improvement(posterior({1.0, 0.0}, {1.0, 2.0}), 0.0);
  EXPECT_NEAR(v[0], 1.0833154705876864, 1e-15);
  EXPECT_NEAR(v[1], 0.7978845608028654, 1e-15);
}

TEST(ExpectedImprovement, LogMatchesLinearWhereBothAreRepresentable) {
  for (double mu : {-3.0, -1.0, 0.0, 0.4, 2.0}) {
    for (double sigma : {0.01, 0.3, 1.0, 5.0}) {
      const double ei = expected_improvement(mu, sigma, 0.5);
      if (ei < 1e-300) continue;
      EXPECT_NEAR(log_expected_improvement(mu, sigma, 0.5), std::log(ei), 1e-10) << mu << " " << sigma;
    }
  }
}

// Where EI underflows to 0 for every candidate, log EI still ranks them: the nearest to the incumbent wins.
TEST(ExpectedImprovement, TinySigmaStaysOrderedInLogSpace) {
  const gp::Posterior p = posterior({-1.0, -0.5, -2.0}, {1e-3, 1e-3, 1e-3});
  const Eigen::VectorXd ei = expected_improvement(p, 0.0);
  EXPECT_EQ(ei.maxCoeff(), 0.0);  // all underflowed
  const Eigen::VectorXd log_ei = log_expected_improvement(p, 0.0);
  ASSERT_TRUE(log_ei.allFinite());
  EXPECT_EQ(argmax(log_ei).index, 1);
  EXPECT_GT(log_ei[0], log_ei[2]);
  // extreme: z = -1e10
  EXPECT_TRUE(std::isfinite(log_expected_improvement(-1.0, 1e-10, 0.0)));
  EXPECT_GT(log_expected_improvement(-1.0, 1e-10, 0.0), log_expected_improvement(-1.0 - 1e-9, 1e-10, 0.0));
  // huge positive z: EI = mu - f*
  EXPECT_NEAR(expected_improvement(2.0, 1e-12, 1.0), 1.0, 1e-15);
}

TEST(ExpectedImprovement, RejectsNonFiniteIncumbent) {
  EXPECT_THROW(expected_improvement(posterior({1.0}, {1.0}), NAN), InvalidArgument);
}

}  // namespace
}  // namespace safeite::bo
