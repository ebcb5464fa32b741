// core/stats against numpy 1.24.2 and scipy 1.10.1. The reference values were computed once with
// Debian's /usr/bin/python3:
//   x = [0.31, 2.7, -1.4, 0.8, 5.0, 1.9, 0.05]
//   np.quantile(x, q), np.quantile(x, q, method="inverted_cdf"), np.percentile(x, 37.5), np.median
//   y = np.round(np.sin(np.arange(20) * 1.7) * 3, 3); np.quantile(y, q, method="inverted_cdf")
//   a = [1, 2, 2, 3.5, 4, 4, 4, 7.25]; b = [0.3, 0.1, 0.9, 0.8, 1.7, 0.2, 1.1, 2.5]
//   scipy.stats.pearsonr(a, b)[0], scipy.stats.spearmanr(a, b)[0], scipy.stats.rankdata(a)
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/stats.hpp"

using namespace safeite;

namespace {

const std::vector<double> kX = {0.31, 2.7, -1.4, 0.8, 5.0, 1.9, 0.05};
const std::vector<double> kA = {1.0, 2.0, 2.0, 3.5, 4.0, 4.0, 4.0, 7.25};
const std::vector<double> kB = {0.3, 0.1, 0.9, 0.8, 1.7, 0.2, 1.1, 2.5};

void expect_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing '" << part << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Stats, QuantilesMatchNumpy) {
  struct Row {
    double q, linear, inverted_cdf;
  };
  const Row rows[] = {{0, -1.4, -1.4}, {0.1, -0.5299999999999998, -1.4}, {0.25, 0.18, 0.05},
                      {0.5, 0.8, 0.8}, {0.9, 3.620000000000001, 5.0},    {0.95, 4.309999999999999, 5.0},
                      {1, 5.0, 5.0}};
  for (const Row& r : rows) {
    EXPECT_NEAR(stats::quantile(kX, r.q), r.linear, 1e-12) << "q = " << r.q;
    EXPECT_EQ(stats::quantile_nearest_rank(kX, r.q), r.inverted_cdf) << "q = " << r.q;
  }
  EXPECT_NEAR(stats::percentile(kX, 37.5), 0.4325, 1e-12);
  EXPECT_DOUBLE_EQ(stats::median(kX), 0.8);
  EXPECT_DOUBLE_EQ(stats::median({0.31, 2.7, -1.4, 0.8, 5.0, 1.9}),
                   1.35);  // even count: mean of the middle two
  EXPECT_DOUBLE_EQ(stats::median({4.0}), 4.0);
}

TEST(Stats, NearestRankIsAlwaysOneOfTheValues) {
  // q n an integer (0.95 x 20 = 19): the 19th smallest value, not an interpolation.
  const std::vector<double> y = {0.0,    2.975,  -0.767, -2.777, 1.482,  2.395, -2.1,  -1.854, 2.577,  1.19,
                                 -2.884, -0.447, 2.999,  -0.326, -2.915, 1.077, 2.638, -1.757, -2.185, 2.32};
  EXPECT_EQ(stats::quantile_nearest_rank(y, 0.95), 2.975);
  EXPECT_EQ(stats::quantile_nearest_rank(y, 0.5), -0.326);
  EXPECT_EQ(stats::quantile_nearest_rank(y, 0.51), 0.0);
}

TEST(Stats, CorrelationsMatchScipy) {
  EXPECT_NEAR(stats::pearson(kA, kB), 0.806956198005367, 1e-12);
  EXPECT_NEAR(stats::spearman(kA, kB), 0.6383372009823073, 1e-12);
  const std::vector<double> want = {1, 2.5, 2.5, 4, 6, 6, 6, 8};
  EXPECT_EQ(stats::ranks(kA), want);
  EXPECT_DOUBLE_EQ(stats::spearman({1, 2, 3, 4}, {8, 4, 2, 1}), -1.0);  // monotone, not linear
  EXPECT_TRUE(std::isnan(stats::pearson({1, 2, 3}, {5, 5, 5})));        // constant sample: undefined
}

TEST(Stats, BadInputIsAnErrorNamingTheFault) {
  expect_error([] { stats::median({}); }, "median: no values");
  expect_error([] { stats::quantile({1.0, NAN}, 0.5); }, "quantile: value 1 is nan");
  expect_error([] { stats::quantile({1.0}, 1.5); }, "q = 1.5, expected a value in [0, 1]");
  expect_error([] { stats::quantile({1.0}, NAN); }, "q = nan");
  expect_error([] { stats::percentile({1.0}, 101); }, "p = 101, expected a value in [0, 100]");
  expect_error([] { stats::quantile_nearest_rank({1.0}, -0.1); }, "quantile_nearest_rank: q = -0.1");
  expect_error([] { stats::pearson({1, 2, 3}, {1, 2}); }, "pearson: the samples differ in length (3 and 2");
  expect_error([] { stats::spearman({1}, {2}); }, "spearman: 1 pairs, expected at least 2");
  expect_error([] { stats::pearson({1, INFINITY}, {1, 2}); }, "value 1 is inf, expected finite values");
  expect_error([] { stats::ranks({NAN}); }, "ranks: value 0 is nan");
}
