#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "safeite/bo/ehvi.hpp"
#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/pareto.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/gp/candidate_gp.hpp"

namespace safeite::bo {
namespace {

Eigen::MatrixXd observed_points() {
  Eigen::MatrixXd p(6, 2);
  p << 1.0, 4.0,  // front
      2.0, 3.0,   // front
      3.0, 1.5,   // front
      4.0, 0.5,   // front
      1.5, 2.0,   // dominated by (2, 3)
      2.0, 3.0;   // duplicate of row 1
  return p;
}

TEST(Pareto, FrontAndHypervolumeByHand) {
  const std::vector<Eigen::Index> front = pareto_front(observed_points());
  EXPECT_EQ(front, (std::vector<Eigen::Index>{3, 2, 1, 0}));
  // strips from the reference (0, 0): 4*0.5 + 3*1.0 + 2*1.5 + 1*1.0
  EXPECT_DOUBLE_EQ(hypervolume_2d(observed_points(), Eigen::Vector2d(0.0, 0.0)), 9.0);
  // reference (1.5, 1): (4, 0.5) and (1, 4) no longer count: (3-1.5)*0.5 + (2-1.5)*1.5
  EXPECT_DOUBLE_EQ(hypervolume_2d(observed_points(), Eigen::Vector2d(1.5, 1.0)), 1.5);
  EXPECT_THROW(pareto_front(Eigen::MatrixXd::Zero(3, 3)), InvalidArgument);
}

// Hypervolume improvement of one point y over the sorted front, by brute force on the union.
double improvement(const Eigen::MatrixXd& observed, const Eigen::Vector2d& ref, double y1, double y2,
                   double base) {
  Eigen::MatrixXd all(observed.rows() + 1, 2);
  all << observed, y1, y2;
  return hypervolume_2d(all, ref) - base;
}

// Exact EHVI against a Monte Carlo estimate with 10^6 samples, within 1%.
TEST(Ehvi, MatchesMonteCarlo) {
  const Eigen::MatrixXd obs = observed_points();
  const Eigen::Vector2d ref(0.0, 0.0);
  const ExpectedHypervolumeImprovement2d ehvi(obs, ref);
  EXPECT_DOUBLE_EQ(ehvi.hypervolume(), 9.0);
  ASSERT_EQ(ehvi.front().rows(), 4);
  const std::array<std::array<double, 4>, 4> cases{{
      {2.5, 0.5, 2.5, 0.5},  // inside the dominated region, uncertain
      {3.5, 1.0, 2.0, 1.0},  // near the front
      {5.0, 0.3, 1.0, 0.8},  // right of the front
      {1.0, 2.0, 1.0, 2.0},  // very uncertain
  }};
  // the sorted front, for a fast per-sample improvement (same strips as a sweep over the union)
  Rng rng(2024);
  for (const auto& c : cases) {
    const double exact = ehvi(c[0], c[1], c[2], c[3]);
    double sum = 0.0;
    const int samples = 1000000;
    for (int s = 0; s < samples; ++s) {
      const double y1 = c[0] + c[1] * rng.normal();
      const double y2 = c[2] + c[3] * rng.normal();
      // improvement = area of [ref, y] not dominated by the front, by strips of the front
      double gain = 0.0;
      if (y1 > 0.0 && y2 > 0.0) {
        // front sorted by f1 descending: (4, .5) (3, 1.5) (2, 3) (1, 4); strip edges in f1
        const double xs[5] = {INFINITY, 4.0, 3.0, 2.0, 1.0};
        const double hs[5] = {0.0, 0.5, 1.5, 3.0, 4.0};
        for (int j = 0; j < 5; ++j) {
          const double hi = std::min(y1, xs[j]);
          const double lo = j < 4 ? xs[j + 1] : 0.0;
          if (hi > lo && y2 > hs[j]) gain += (hi - lo) * (y2 - hs[j]);
        }
      }
      sum += gain;
    }
    const double mc = sum / samples;
    ASSERT_GT(mc, 1e-3);
    EXPECT_NEAR(exact, mc, 0.01 * mc)
        << "candidate (" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ")";
  }
}

TEST(Ehvi, PerSampleImprovementHelperAgreesWithHypervolume) {
  // guards the Monte Carlo test's hand-written strips against the library's hypervolume
  const Eigen::MatrixXd obs = observed_points();
  const ExpectedHypervolumeImprovement2d ehvi(obs, Eigen::Vector2d(0.0, 0.0));
  // sigma = 0: EHVI is the exact improvement of the point
  for (const auto& y : {Eigen::Vector2d(2.5, 2.5), Eigen::Vector2d(5.0, 1.0), Eigen::Vector2d(0.5, 5.0),
                        Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(-1.0, 7.0)}) {
    EXPECT_NEAR(ehvi(y[0], 0.0, y[1], 0.0), improvement(obs, Eigen::Vector2d(0, 0), y[0], y[1], 9.0), 1e-12);
  }
}

TEST(Ehvi, EmptyFrontIsAProductOfExpectedImprovements) {
  const ExpectedHypervolumeImprovement2d ehvi(Eigen::MatrixXd(0, 2), Eigen::Vector2d(0.5, -1.0));
  EXPECT_EQ(ehvi.hypervolume(), 0.0);
  EXPECT_NEAR(ehvi(1.0, 0.4, 0.0, 2.0),
              expected_improvement(1.0, 0.4, 0.5) * expected_improvement(0.0, 2.0, -1.0), 1e-14);
}

TEST(Ehvi, BatchAndNegatedMinimisedObjective) {
  // maximise speed, minimise force: the force enters negated, with a negated reference force
  Eigen::MatrixXd obs(2, 2);
  obs << 0.3, -1.8,  // speed 0.3 m/s at 1.8 body weights
      0.1, -1.2;
  const ExpectedHypervolumeImprovement2d ehvi(obs, Eigen::Vector2d(0.0, -2.5));
  gp::Posterior speed{Eigen::Vector2d(0.35, 0.2), Eigen::Vector2d(0.01, 0.01)};
  gp::Posterior force{Eigen::Vector2d(1.5, 2.4), Eigen::Vector2d(0.04, 0.04)};
  const Eigen::VectorXd v = ehvi(speed, negated(force));
  EXPECT_NEAR(v[0], ehvi(0.35, 0.1, -1.5, 0.2), 1e-15);
  EXPECT_GT(v[0], v[1]);  // faster and gentler
  EXPECT_THROW(ehvi(speed, gp::Posterior{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)}),
               InvalidArgument);
}

}  // namespace
}  // namespace safeite::bo

namespace safeite::bo {
namespace {

// EHVI scales linearly with a positive linear map of either objective applied to the observations,
// the reference AND the posterior (variance by the square). This is arithmetic, not what MO-IT&E does:
// see the next test.
TEST(Ehvi, ScalesLinearlyWhenObservationsReferenceAndPosteriorShareOneLinearMap) {
  Rng rng(77);
  const Eigen::MatrixXd observed = observed_points();
  const Eigen::Vector2d ref(0.2, -0.5);
  gp::Posterior f1, f2;
  const Eigen::Index n = 200;
  f1.mean = Eigen::VectorXd::NullaryExpr(n, [&] { return 5.0 * rng.uniform(); });
  f2.mean = Eigen::VectorXd::NullaryExpr(n, [&] { return 5.0 * rng.uniform() - 0.5; });
  f1.variance = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.01 + rng.uniform(); });
  f2.variance = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.01 + rng.uniform(); });
  const Eigen::VectorXd base = ExpectedHypervolumeImprovement2d(observed, ref)(f1, f2);
  const double a = 0.37, b = 12.5, shift = 3.0;  // f1 -> a f1 + shift, f2 -> b f2 - shift
  Eigen::MatrixXd obs2 = observed;
  obs2.col(0) = a * observed.col(0).array() + shift;
  obs2.col(1) = b * observed.col(1).array() - shift;
  gp::Posterior g1 = f1, g2 = f2;
  g1.mean = a * f1.mean.array() + shift;
  g1.variance = a * a * f1.variance;
  g2.mean = b * f2.mean.array() - shift;
  g2.variance = b * b * f2.variance;
  const Eigen::Vector2d ref2(a * ref[0] + shift, b * ref[1] - shift);
  const Eigen::VectorXd scaled = ExpectedHypervolumeImprovement2d(obs2, ref2)(g1, g2);
  Eigen::Index i_base = 0, i_scaled = 0;
  base.maxCoeff(&i_base);
  scaled.maxCoeff(&i_scaled);
  EXPECT_EQ(i_base, i_scaled);
  EXPECT_LT(((scaled / (a * b)) - base).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + base.cwiseAbs().maxCoeff()));
}

// What the adapter does: each objective is divided by its scale BEFORE the GP sees it (prior mean and
// observations), and every GP has signal variance 1 in its own units. The posterior variance does not
// depend on the observed values, so it does not follow the scale: dividing speed by a multiplies the
// speed means' spread by 1/a while sigma stays put. EHVI's choice therefore depends on speed_scale
// (and on constraint_scale / the safety range), unlike in the test above.
TEST(Ehvi, ChoiceDependsOnTheUnitsWhenEachGpHasUnitSignalVariance) {
  Rng rng(5);
  const Eigen::Index n = 150;
  const Eigen::MatrixXd inputs = Eigen::MatrixXd::NullaryExpr(n, 2, [&] { return rng.uniform(); });
  Eigen::VectorXd speed(n), margin(n);  // map values: a trade-off, fast cells have small safety margins
  for (Eigen::Index i = 0; i < n; ++i) {
    speed[i] = 0.4 * inputs(i, 0) + 0.05 * rng.uniform();
    margin[i] = 0.5 - inputs(i, 0) + 0.2 * inputs(i, 1);
  }
  const gp::Kernel k(gp::KernelType::kSquaredExponential, Eigen::VectorXd::Constant(1, 0.1), 1.0);
  gp::GpOptions o;
  o.noise_variance = 0.01;
  const std::vector<Eigen::Index> tried = {3, 40, 77, 120};
  auto choice = [&](double speed_scale, Eigen::VectorXd* variance) {
    gp::CandidateGp f1(k, inputs, speed / speed_scale, o), f2(k, inputs, margin, o);
    Eigen::MatrixXd observed(static_cast<Eigen::Index>(tried.size()), 2);
    for (std::size_t j = 0; j < tried.size(); ++j) {
      const Eigen::Index c = tried[j];
      const double y1 = 0.8 * speed[c] / speed_scale, y2 = margin[c] - 0.1;  // the damaged robot
      f1.observe(c, y1);
      f2.observe(c, y2);
      observed.row(static_cast<Eigen::Index>(j)) << y1, y2;
    }
    *variance = f1.posterior().variance;
    Eigen::Index best = 0;
    ExpectedHypervolumeImprovement2d(observed, Eigen::Vector2d(0.0, -1.0))(f1.posterior(), f2.posterior())
        .maxCoeff(&best);
    return best;
  };
  Eigen::VectorXd var_base, var;
  const Eigen::Index base = choice(1.0, &var_base);
  int changed = 0;
  for (double s : {0.05, 0.2, 5.0, 20.0}) {
    changed += choice(s, &var) != base;
    EXPECT_LT((var - var_base).cwiseAbs().maxCoeff(), 1e-12) << "the posterior variance ignores the scale";
  }
  EXPECT_GT(changed, 0) << "EHVI's choice should move with the speed scale";
}

}  // namespace
}  // namespace safeite::bo
