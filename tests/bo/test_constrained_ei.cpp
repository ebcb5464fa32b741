#include <gtest/gtest.h>

#include <cmath>

#include "safeite/bo/constrained_ei.hpp"
#include "safeite/bo/feasibility.hpp"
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

TEST(Incumbent, IsTheBestFeasibleObservation) {
  Eigen::VectorXd objective(4);
  objective << 3.0, 5.0, 4.0, 4.0;
  Eigen::MatrixXd constraints(4, 2);
  constraints << 1.0, 0.5,  // feasible
      -1.0, 2.0,            // best objective but infeasible
      0.0, 0.0,             // feasible (c >= 0), ties with the next one
      3.0, 3.0;
  const Incumbent inc = Incumbent::best_feasible(objective, constraints);
  ASSERT_TRUE(inc.has_value());
  EXPECT_DOUBLE_EQ(inc.value(), 4.0);
  EXPECT_EQ(inc.observation(), 2);  // the earlier of two equal values

  Eigen::MatrixXd none_ok(4, 1);
  none_ok << -1.0, -0.1, -2.0, -1e-9;
  const Incumbent none = Incumbent::best_feasible(objective, none_ok);
  EXPECT_FALSE(none.has_value());
  EXPECT_THROW(none.value(), StateError);
  EXPECT_THROW(Incumbent::best_feasible(objective, Eigen::MatrixXd(3, 1)), InvalidArgument);
  EXPECT_THROW(Incumbent::best_feasible(objective, std::vector<bool>{true}), InvalidArgument);
}

TEST(ProbabilityOfFeasibility, ProductOverConstraintsInLogSpace) {
  const gp::Posterior c1 = posterior({0.0, 0.5, -50.0, -60.0}, {1.0, 1.0, 1.0, 1.0});
  const gp::Posterior c2 = posterior({0.5, -0.2, 0.0, 0.0}, {1.0, 0.4, 1.0, 1.0});
  const Eigen::VectorXd lpf = log_probability_of_feasibility({&c1, &c2}, 4);
  EXPECT_NEAR(std::exp(lpf[0]), 0.5 * 0.6914624612740131, 1e-14);
  EXPECT_NEAR(std::exp(lpf[1]), 0.21334212592289703, 1e-14);
  // Phi(-50) and Phi(-60) both underflow to 0 but stay ordered, and finite
  ASSERT_TRUE(lpf.allFinite());
  EXPECT_GT(lpf[2], lpf[3]);
  EXPECT_NEAR(lpf[2], -1255.5245083199798, 1e-9);  // log Phi(-50) + log 1/2
  // no constraint: PF = 1
  EXPECT_EQ(log_probability_of_feasibility({}, 3), Eigen::VectorXd::Zero(3));
  // sigma = 0: certain
  const gp::Posterior sure = posterior({0.1, -0.1}, {0.0, 0.0});
  const Eigen::VectorXd l = log_probability_of_feasibility({&sure}, 2);
  EXPECT_EQ(l[0], 0.0);
  EXPECT_TRUE(std::isinf(l[1]));
  EXPECT_THROW(log_probability_of_feasibility({&sure}, 3), InvalidArgument);
}

// ECI = EI(f*) * PF by hand: candidate 0 has mu = f*, sigma 1 (EI = phi(0)) and PF 1/2.
TEST(ConstrainedEi, HandComputed) {
  const gp::Posterior objective = posterior({4.0, 6.0}, {1.0, 0.5});
  const gp::Posterior constraint = posterior({0.0, -1.0}, {1.0, 0.5});
  Eigen::VectorXd observed(2);
  observed << 4.0, 7.0;
  const Incumbent inc = Incumbent::best_feasible(observed, std::vector<bool>{true, false});
  const ConstrainedEiScores s = constrained_expected_improvement(objective, {&constraint}, inc);
  EXPECT_FALSE(s.feasibility_only);
  EXPECT_NEAR(std::exp(s.log_score[0]), 0.19947114020071635, 1e-15);
  // candidate 1: EI(6, 0.5; 4) = 2 Phi(4) + 0.5 phi(4); PF = Phi(-2)
  const double ei1 = 2.0 * 0.9999683287581669 + 0.5 * 0.00013383022576488537;
  EXPECT_NEAR(std::exp(s.log_score[1]), ei1 * 0.022750131948179195, 1e-14);
  const Selection sel = select_constrained_expected_improvement(objective, {&constraint}, inc);
  EXPECT_EQ(sel.index, 0);  // 0.1995 > 0.0455: the safer candidate wins despite a lower EI
}

// Gardner et al. 2014: with no feasible observation, maximise PF alone, whatever the objective says.
TEST(ConstrainedEi, NoFeasibleObservationMaximisesFeasibility) {
  const gp::Posterior objective = posterior({10.0, 0.0, 5.0}, {1.0, 1.0, 1.0});
  const gp::Posterior constraint = posterior({-1.0, 0.5, 0.2}, {1.0, 1.0, 1.0});
  const ConstrainedEiScores s = constrained_expected_improvement(objective, {&constraint}, Incumbent::none());
  EXPECT_TRUE(s.feasibility_only);
  EXPECT_EQ(s.log_score, s.log_feasibility);
  const Selection sel = select_constrained_expected_improvement(objective, {&constraint}, Incumbent::none());
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(sel.feasibility_only);
  EXPECT_FALSE(sel.threshold_fallback);
}

// Every candidate's EI and PF underflow in linear space; in log space the ranking survives.
TEST(ConstrainedEi, TinyProbabilitiesDoNotTie) {
  const gp::Posterior objective = posterior({-5.0, -5.0, -5.0}, {0.01, 0.01, 0.01});
  const gp::Posterior c1 = posterior({-40.0, -39.0, -41.0}, {1.0, 1.0, 1.0});
  const gp::Posterior c2 = posterior({-40.0, -40.0, -40.0}, {1.0, 1.0, 1.0});
  Eigen::VectorXd observed(1);
  observed << 0.0;
  const Incumbent inc = Incumbent::best_feasible(observed, std::vector<bool>{true});
  const ConstrainedEiScores s = constrained_expected_improvement(objective, {&c1, &c2}, inc);
  ASSERT_TRUE(s.log_score.allFinite());
  EXPECT_EQ(std::exp(s.log_score.maxCoeff()), 0.0);  // would all be 0 in linear space
  EXPECT_EQ(argmax(s.log_score).index, 1);
}

TEST(ConstrainedEi, ThresholdModeWithNoneEligibleFallsBackToSafest) {
  const gp::Posterior objective = posterior({1.0, 3.0, 2.0}, {1.0, 1.0, 1.0});
  const gp::Posterior constraint = posterior({0.0, -1.0, 0.5}, {1.0, 1.0, 1.0});  // PF 0.5, 0.16, 0.69
  Eigen::VectorXd observed(1);
  observed << 0.0;
  const Incumbent inc = Incumbent::best_feasible(observed, std::vector<bool>{true});
  ConstrainedSelectionOptions opt;
  opt.delta = 0.1;  // needs PF >= 0.9: nobody
  Selection s = select_constrained_expected_improvement(objective, {&constraint}, inc, opt);
  EXPECT_TRUE(s.threshold_fallback);
  EXPECT_EQ(s.num_eligible, 0);
  EXPECT_EQ(s.index, 2);
  // the safest cell already tried: the next safest
  s = select_constrained_expected_improvement(objective, {&constraint}, inc, opt, {false, false, true});
  EXPECT_TRUE(s.threshold_fallback);
  EXPECT_EQ(s.index, 0);
  // delta = 0.6: PF >= 0.4 admits 0 and 2; the best ECI among them
  opt.delta = 0.6;
  s = select_constrained_expected_improvement(objective, {&constraint}, inc, opt);
  EXPECT_FALSE(s.threshold_fallback);
  EXPECT_EQ(s.num_eligible, 2);
  EXPECT_EQ(s.index, 2);
}

}  // namespace
}  // namespace safeite::bo
