#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"

using safeite::Rng;

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a(), y = b(), z = c();
    EXPECT_EQ(x, y);
    differs = differs || x != z;
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(1);
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double z = rng.normal();
    nsum += z;
    nsum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0, 0.003);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum2 / n, 1.0, 0.02);
}

TEST(Rng, BelowCoversRangeWithoutBias) {
  Rng rng(7);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) counts[rng.below(5)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_THROW(rng.below(0), safeite::InvalidArgument);
}

TEST(Rng, StateRoundTripIncludingCachedNormal) {
  Rng a(99);
  a.normal();  // leaves a cached deviate
  Rng b(0);
  b.set_state(a.state());
  EXPECT_EQ(a, b);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.normal(), b.normal());
  EXPECT_THROW(b.set_state("garbage"), safeite::InvalidArgument);
  EXPECT_THROW(b.set_state("1 0 0 0 0 0 0"), safeite::InvalidArgument);
}

TEST(Rng, SplitIsIndependentOfDrawCount) {
  Rng a(5), b(5);
  for (int i = 0; i < 17; ++i) b();
  EXPECT_EQ(a.split(3)(), b.split(3)());
  EXPECT_NE(a.split(3)(), a.split(4)());
}
