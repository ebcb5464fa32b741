#pragma once
// Descriptive statistics used across safe-ite (map summaries, the safety measure, the safety
// threshold, `eval --summary`, benchmarks, map transfer): the one copy of each.
//
// Definitions (n sorted values x_0 <= ... <= x_{n-1}):
//   quantile(q), q in [0, 1]: linear interpolation between order statistics at h = (n - 1) q,
//     x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)): numpy's default (method="linear",
//     Hyndman & Fan 1996 type 7).
//   percentile(p), p in [0, 100]: quantile(p / 100) (numpy.percentile).
//   median: quantile(0.5), the mean of the two middle values when n is even.
//   quantile_nearest_rank(q), q in [0, 1]: x_{k-1} with k = max(1, ceil(q n)), the smallest value
//     with at least a share q of the values at or below it (numpy method="inverted_cdf"). Always one
//     of the values: the safety measure (a force percentile over control steps) is one.
//   pearson: sample correlation coefficient sum (a - mean a)(b - mean b) / sqrt(sum (a - mean a)^2
//     sum (b - mean b)^2) (scipy.stats.pearsonr's statistic).
//   spearman: Pearson's coefficient of the ranks, tied values sharing their average rank
//     (scipy.stats.spearmanr's statistic).
//
// Bad input throws InvalidArgument naming the function and the fault: no values, a NaN (any
// non-finite value for the correlations), q or p out of range, samples of different lengths or
// fewer than 2 pairs. A correlation with a constant sample is undefined: NaN (as scipy).

#include <vector>

namespace safeite::stats {

double quantile(std::vector<double> values, double q);
double percentile(std::vector<double> values, double p);
double median(std::vector<double> values);
double quantile_nearest_rank(std::vector<double> values, double q);

// Average ranks, 1-based (ties share the mean of their ranks): ranks({3, 1, 3}) = {2.5, 1, 2.5}.
std::vector<double> ranks(const std::vector<double>& values);

double pearson(const std::vector<double>& a, const std::vector<double>& b);
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace safeite::stats
