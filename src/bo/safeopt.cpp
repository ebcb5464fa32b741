#include "safeite/bo/safeopt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "safeite/core/error.hpp"

namespace safeite::bo {

namespace {

void check_beta(double beta) {
  if (!std::isfinite(beta) || beta <= 0)
    throw InvalidArgument("SafeOpt: beta must be > 0, got " + std::to_string(beta));
}

Eigen::ArrayXd lower(const gp::Posterior& p, double beta) {
  return p.mean.array() - beta * p.variance.array().sqrt();
}

// Widest-first order key: width (GP units), then the optimistic objective value.
struct Key {
  double width = -std::numeric_limits<double>::infinity();
  double upper = -std::numeric_limits<double>::infinity();
  bool operator>(const Key& o) const { return width > o.width || (width == o.width && upper > o.upper); }
};

}  // namespace

std::vector<bool> safe_set(const std::vector<const gp::Posterior*>& constraints, double beta) {
  check_beta(beta);
  if (constraints.empty()) throw InvalidArgument("SafeOpt: needs at least one constraint");
  const Eigen::Index n = constraints[0]->size();
  Eigen::ArrayXd worst = Eigen::ArrayXd::Constant(n, std::numeric_limits<double>::infinity());
  for (const auto* c : constraints) {
    if (c->size() != n) throw InvalidArgument("SafeOpt: constraint posteriors differ in size");
    worst = worst.min(lower(*c, beta));
  }
  std::vector<bool> safe(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) safe[static_cast<std::size_t>(i)] = worst[i] >= 0.0;
  return safe;
}

std::vector<bool> maximisers(const gp::Posterior& objective, const std::vector<bool>& safe, double beta) {
  check_beta(beta);
  const Eigen::Index n = objective.size();
  if (static_cast<Eigen::Index>(safe.size()) != n)
    throw InvalidArgument("SafeOpt: safe set of the wrong size");
  const Eigen::ArrayXd l = lower(objective, beta);
  const Eigen::ArrayXd u = objective.mean.array() + beta * objective.variance.array().sqrt();
  double best = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (safe[static_cast<std::size_t>(i)]) best = std::max(best, l[i]);
  }
  std::vector<bool> m(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n; ++i)
    m[static_cast<std::size_t>(i)] = safe[static_cast<std::size_t>(i)] && u[i] >= best;
  return m;
}

bool is_expander(Eigen::Index x, const std::vector<const gp::CandidateGp*>& constraints,
                 const std::vector<bool>& safe, double beta) {
  check_beta(beta);
  const Eigen::Index n = static_cast<Eigen::Index>(safe.size());
  Eigen::ArrayXd worst = Eigen::ArrayXd::Constant(n, std::numeric_limits<double>::infinity());
  for (const auto* gp : constraints) {
    const gp::Posterior& p = gp->posterior();
    if (p.size() != n) throw InvalidArgument("SafeOpt: constraint model and safe set differ in size");
    // Rank-one update with the optimistic value y = u(x) = mu(x) + beta sigma(x) observed at x.
    const double var_x = p.variance[x];
    const double sd_x = std::sqrt(var_x);
    const double denom = var_x + gp->options().noise_variance;
    if (denom <= 0) return false;
    const Eigen::ArrayXd cov = gp->posterior_covariance(x).array();
    const Eigen::ArrayXd mean = p.mean.array() + cov * (beta * sd_x / denom);
    const Eigen::ArrayXd var = (p.variance.array() - cov.square() / denom).max(0.0);
    worst = worst.min(mean - beta * var.sqrt());
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!safe[static_cast<std::size_t>(i)] && worst[i] >= 0.0) return true;
  }
  return false;
}

SafeOptSelection select_safeopt(const gp::CandidateGp& objective,
                                const std::vector<const gp::CandidateGp*>& constraints, double beta,
                                const std::vector<bool>& excluded) {
  check_beta(beta);
  const gp::Posterior& f = objective.posterior();
  const Eigen::Index n = f.size();
  if (!excluded.empty() && static_cast<Eigen::Index>(excluded.size()) != n) {
    throw InvalidArgument("SafeOpt: exclusion mask has " + std::to_string(excluded.size()) + " flags for " +
                          std::to_string(n) + " candidates");
  }
  std::vector<const gp::Posterior*> posts;
  for (const auto* c : constraints) posts.push_back(&c->posterior());
  const std::vector<bool> safe = safe_set(posts, beta);
  const std::vector<bool> m = maximisers(f, safe, beta);
  auto eligible = [&](Eigen::Index i) { return excluded.empty() || !excluded[static_cast<std::size_t>(i)]; };

  // Width over every GP, and the optimistic objective, for the order.
  Eigen::ArrayXd sd = f.variance.array().sqrt();
  for (const auto* p : posts) sd = sd.max(p->variance.array().sqrt());
  const Eigen::ArrayXd width = 2.0 * beta * sd;
  const Eigen::ArrayXd upper = f.mean.array() + beta * f.variance.array().sqrt();

  SafeOptSelection out;
  out.safe_set_size = std::count(safe.begin(), safe.end(), true);
  std::vector<Eigen::Index> safe_open;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (safe[static_cast<std::size_t>(i)] && eligible(i)) safe_open.push_back(i);
  }
  if (safe_open.empty()) {
    // Nothing known safe: the cell whose worst constraint lower bound is highest.
    Eigen::ArrayXd worst = Eigen::ArrayXd::Constant(n, std::numeric_limits<double>::infinity());
    for (const auto* p : posts) worst = worst.min(lower(*p, beta));
    out.selection = argmax(worst.matrix(), excluded);
    out.selection.threshold_fallback = true;
    return out;
  }
  Eigen::Index best = -1;
  Key best_key;
  for (Eigen::Index i : safe_open) {
    if (!m[static_cast<std::size_t>(i)]) continue;
    ++out.num_maximisers;
    const Key k{width[i], upper[i]};
    if (best < 0 || k > best_key) best = i, best_key = k;
  }
  // Expanders, widest first, while wider than the best maximiser.
  std::stable_sort(safe_open.begin(), safe_open.end(), [&](Eigen::Index a, Eigen::Index b) {
    return Key{width[a], upper[a]} > Key{width[b], upper[b]};
  });
  for (Eigen::Index i : safe_open) {
    if (best >= 0 && !(width[i] > best_key.width)) break;
    if (m[static_cast<std::size_t>(i)]) continue;
    if (is_expander(i, constraints, safe, beta)) {
      best = i;
      best_key = Key{width[i], upper[i]};
      out.expander = true;
      break;
    }
  }
  if (best < 0) best = safe_open.front();  // no maximiser open, no expander: the widest safe cell
  out.selection.index = best;
  out.selection.score = width[best];
  out.selection.num_eligible = static_cast<Eigen::Index>(safe_open.size());
  return out;
}

}  // namespace safeite::bo
