// SafeOpt on a finite candidate set (bo::select_safeopt): safe set, maximisers and expanders by hand and
// against a brute-force hypothetical update.
#include <gtest/gtest.h>

#include <cmath>

#include "safeite/bo/safeopt.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {
namespace {

constexpr int kCells = 21;
constexpr double kBeta = 2.0;

Eigen::MatrixXd line() { return Eigen::VectorXd::LinSpaced(kCells, 0.0, 1.0); }

gp::Kernel kernel() {
  return gp::Kernel(gp::KernelType::kSquaredExponential, Eigen::VectorXd::Constant(1, 0.1), 1.0);
}

gp::GpOptions options() {
  gp::GpOptions o;
  o.noise_variance = 0.01;
  return o;
}

// Constraint prior: c(x) = 2.5 - 5 x (the map: safe below x = 0.5), objective prior: speed x.
gp::CandidateGp constraint_gp() {
  return gp::CandidateGp(kernel(), line(), (2.5 - 5.0 * line().array()).matrix(), options());
}
gp::CandidateGp objective_gp() { return gp::CandidateGp(kernel(), line(), line().col(0), options()); }

std::vector<bool> brute_force_safe(const gp::CandidateGp& g) {
  std::vector<bool> s;
  for (Eigen::Index i = 0; i < kCells; ++i) {
    s.push_back(g.posterior().mean[i] - kBeta * std::sqrt(g.posterior().variance[i]) >= 0);
  }
  return s;
}

TEST(SafeOpt, SafeSetIsTheCellsWhoseLowerBoundIsNonNegative) {
  const gp::CandidateGp c = constraint_gp();
  const std::vector<bool> safe = safe_set({&c.posterior()}, kBeta);
  // Prior sigma 1: safe iff 2.5 - 5x - 2 >= 0, i.e. x <= 0.1 (cells 0, 1, 2).
  for (int i = 0; i < kCells; ++i) EXPECT_EQ(safe[i], i <= 2) << i;
  EXPECT_THROW(safe_set({&c.posterior()}, 0.0), InvalidArgument);
}

TEST(SafeOpt, MaximisersAreSafeCellsWhoseUpperBoundReachesTheBestSafeLowerBound) {
  gp::CandidateGp f = objective_gp();
  gp::CandidateGp c = constraint_gp();
  for (int i : {0, 1, 2, 3, 4}) c.observe(i, 2.5 - 5.0 * i / 20.0);  // truthful: safe set grows to x <= 0.3
  f.observe(2, 0.1);                                                 // cell 2 is now well known
  const std::vector<bool> safe = brute_force_safe(c);
  EXPECT_EQ(safe, safe_set({&c.posterior()}, kBeta));
  const std::vector<bool> m = maximisers(f.posterior(), safe, kBeta);
  double best_lower = -1e300;
  for (int i = 0; i < kCells; ++i) {
    if (safe[i])
      best_lower = std::max(best_lower, f.posterior().mean[i] - kBeta * std::sqrt(f.posterior().variance[i]));
  }
  int count = 0;
  for (int i = 0; i < kCells; ++i) {
    const bool expected =
        safe[i] && f.posterior().mean[i] + kBeta * std::sqrt(f.posterior().variance[i]) >= best_lower;
    EXPECT_EQ(m[i], expected) << i;
    count += m[i];
  }
  EXPECT_GT(count, 0);
}

TEST(SafeOpt, ExpandersAgreeWithAHypotheticalObservationOnACopyOfTheModel) {
  gp::CandidateGp c = constraint_gp();
  c.observe(1, 2.25);
  const std::vector<bool> safe = brute_force_safe(c);
  int expanders = 0;
  for (Eigen::Index x = 0; x < kCells; ++x) {
    if (!safe[x]) continue;
    gp::CandidateGp copy = c;
    copy.observe(x, c.posterior().mean[x] + kBeta * std::sqrt(c.posterior().variance[x]));
    const std::vector<bool> after = brute_force_safe(copy);
    bool grows = false;
    for (int i = 0; i < kCells; ++i) grows = grows || (after[i] && !safe[i]);
    EXPECT_EQ(is_expander(x, {&c}, safe, kBeta), grows) << x;
    expanders += grows;
  }
  EXPECT_GT(expanders, 0);  // the boundary cells can push the safe set outwards
}

TEST(SafeOpt, ChoosesTheWidestMaximiserOrExpanderInsideTheSafeSet) {
  gp::CandidateGp f = objective_gp();
  gp::CandidateGp c = constraint_gp();
  std::vector<bool> excluded(kCells, false);
  for (int t = 0; t < 8; ++t) {
    const SafeOptSelection s = select_safeopt(f, {&c}, kBeta, excluded);
    const std::vector<bool> safe = safe_set({&c.posterior()}, kBeta);
    ASSERT_FALSE(s.selection.threshold_fallback);
    EXPECT_TRUE(safe[s.selection.index]) << "trial " << t;
    EXPECT_EQ(s.safe_set_size, std::count(safe.begin(), safe.end(), true));
    const double x = s.selection.index / 20.0;
    f.observe(s.selection.index, x);
    c.observe(s.selection.index, 2.5 - 5.0 * x);  // the truth is the map: the safe set may only grow
    excluded[s.selection.index] = true;
  }
  // Truthful safe observations push the safe set towards the boundary x = 0.5 (cell 10), never past it.
  const std::vector<bool> safe = safe_set({&c.posterior()}, kBeta);
  EXPECT_GT(std::count(safe.begin(), safe.end(), true), 3);
  for (int i = 11; i < kCells; ++i) EXPECT_FALSE(safe[i]) << i;
}

TEST(SafeOpt, EmptySafeSetFallsBackToTheHighestLowerBound) {
  const gp::CandidateGp f = objective_gp();
  const gp::CandidateGp c(kernel(), line(), Eigen::VectorXd::Constant(kCells, -1.0) - line(), options());
  const SafeOptSelection s = select_safeopt(f, {&c}, kBeta);
  EXPECT_TRUE(s.selection.threshold_fallback);
  EXPECT_EQ(s.selection.index, 0);
  EXPECT_EQ(s.safe_set_size, 0);
  std::vector<bool> all(kCells, true);
  EXPECT_THROW(select_safeopt(f, {&c}, kBeta, all), InvalidArgument);
  EXPECT_THROW(select_safeopt(f, {&c}, kBeta, std::vector<bool>(3, false)), InvalidArgument);
}

}  // namespace
}  // namespace safeite::bo
