#include <gtest/gtest.h>

#include <cmath>

#include "safeite/bo/argmax.hpp"
#include "safeite/core/error.hpp"

namespace safeite::bo {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  return Eigen::Map<const Eigen::VectorXd>(v.begin(), static_cast<Eigen::Index>(v.size()));
}

TEST(Argmax, LowestIndexWinsTies) {
  const Selection s = argmax(vec({1.0, 3.0, 3.0, 2.0}));
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.score, 3.0);
  EXPECT_EQ(s.num_eligible, 4);
  EXPECT_EQ(argmax(vec({-INFINITY, -INFINITY, -INFINITY})).index, 0);
}

TEST(Argmax, ExcludedCandidatesAreSkipped) {
  const Selection s = argmax(vec({1.0, 3.0, 3.0, 2.0}), {false, true, false, false});
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.num_eligible, 3);
  EXPECT_EQ(argmax(vec({-INFINITY, -INFINITY}), {true, false}).index, 1);
  EXPECT_THROW(argmax(vec({1.0, 2.0}), {true, true}), InvalidArgument);
  EXPECT_THROW(argmax(vec({1.0, 2.0}), {true}), InvalidArgument);
  EXPECT_THROW(argmax(Eigen::VectorXd()), InvalidArgument);
}

TEST(Argmax, NanIsAnError) { EXPECT_THROW(argmax(vec({1.0, NAN})), NumericError); }

TEST(ArgmaxWithThreshold, EligibleAndFallback) {
  const Eigen::VectorXd scores = vec({5.0, 4.0, 3.0, 2.0});
  const Eigen::VectorXd log_pf = vec({std::log(0.5), std::log(0.95), std::log(0.99), std::log(0.999)});
  Selection s = argmax_with_feasibility_threshold(scores, log_pf, 0.1);
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.num_eligible, 3);
  EXPECT_FALSE(s.threshold_fallback);
  s = argmax_with_feasibility_threshold(scores, log_pf, 0.1, {false, true, false, false});
  EXPECT_EQ(s.index, 2);
  s = argmax_with_feasibility_threshold(scores, log_pf, 0.0001);  // nobody reaches 0.9999
  EXPECT_TRUE(s.threshold_fallback);
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.score, 2.0);
  EXPECT_EQ(argmax_with_feasibility_threshold(scores, log_pf, 1.0).index, 0);  // delta 1: all eligible
  EXPECT_THROW(argmax_with_feasibility_threshold(scores, log_pf, 1.5), InvalidArgument);
  EXPECT_THROW(argmax_with_feasibility_threshold(scores, log_pf.head(2), 0.1), InvalidArgument);
  EXPECT_THROW(argmax_with_feasibility_threshold(scores, log_pf, 0.1, {true, true, true, true}),
               InvalidArgument);
}

}  // namespace
}  // namespace safeite::bo
