#include "safeite/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "safeite/core/error.hpp"

namespace safeite::stats {

namespace {

// Throws unless `values` is non-empty and NaN-free (every value finite if `finite`).
void check_values(const std::vector<double>& values, const char* what, bool finite = false) {
  if (values.empty()) throw InvalidArgument(std::string(what) + ": no values");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i]) || (finite && !std::isfinite(values[i]))) {
      std::ostringstream msg;
      msg << what << ": value " << i << " is " << values[i] << (finite ? ", expected finite values" : "");
      throw InvalidArgument(msg.str());
    }
  }
}

void check_share(double q, double top, const char* what, const char* name) {
  if (!(q >= 0.0 && q <= top)) {
    std::ostringstream msg;
    msg << what << ": " << name << " = " << q << ", expected a value in [0, " << top << "]";
    throw InvalidArgument(msg.str());
  }
}

void check_pairs(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  if (a.size() != b.size()) {
    throw InvalidArgument(std::string(what) + ": the samples differ in length (" + std::to_string(a.size()) +
                          " and " + std::to_string(b.size()) + " values)");
  }
  if (a.size() < 2) {
    throw InvalidArgument(std::string(what) + ": " + std::to_string(a.size()) +
                          " pairs, expected at least 2");
  }
  check_values(a, what, true);
  check_values(b, what, true);
}

// quantile() on checked values.
double interpolated(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  const double h = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  check_values(values, "quantile");
  check_share(q, 1.0, "quantile", "q");
  return interpolated(values, q);
}

double percentile(std::vector<double> values, double p) {
  check_values(values, "percentile");
  check_share(p, 100.0, "percentile", "p");
  return interpolated(values, p / 100.0);
}

double median(std::vector<double> values) {
  check_values(values, "median");
  return interpolated(values, 0.5);
}

double quantile_nearest_rank(std::vector<double> values, double q) {
  check_values(values, "quantile_nearest_rank");
  check_share(q, 1.0, "quantile_nearest_rank", "q");
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  const std::size_t k = std::clamp<std::size_t>(rank, 1, values.size()) - 1;
  // A selection, not a sort: this runs once per simulated episode, over every control step.
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

std::vector<double> ranks(const std::vector<double>& values) {
  check_values(values, "ranks");
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> r(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  check_pairs(a, b, "pearson");
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (!(saa > 0 && sbb > 0)) return std::nan("");
  // Rounding can push |r| a hair above 1 for perfectly (anti)correlated samples.
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  check_pairs(a, b, "spearman");
  return pearson(ranks(a), ranks(b));
}

}  // namespace safeite::stats
