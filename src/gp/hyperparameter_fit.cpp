#include "safeite/gp/hyperparameter_fit.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/gp/gaussian_process.hpp"

namespace safeite::gp {
namespace {

struct Problem {
  const Eigen::MatrixXd& x;
  const Eigen::VectorXd& y;
  const Eigen::VectorXd& prior_mean;
  const Kernel& initial;
  const GpOptions& options;
  const FitOptions& fit;
  Eigen::VectorXd lower, upper;  // log-space bounds

  Eigen::Index num_kernel_params() const { return initial.num_params(); }

  GaussianProcess model(const Eigen::VectorXd& p) const {
    GpOptions o = options;
    if (fit.fit_noise) o.noise_variance = std::exp(p[num_kernel_params()]);
    return GaussianProcess(initial.with_log_params(p.head(num_kernel_params())), o);
  }

  // log-likelihood and gradient at p, or nothing if the matrix is singular there.
  std::optional<std::pair<double, Eigen::VectorXd>> evaluate(const Eigen::VectorXd& p) const {
    GaussianProcess gp = model(p);
    try {
      gp.fit(x, y, prior_mean);
    } catch (const NumericError&) {
      return std::nullopt;
    }
    Eigen::VectorXd g = gp.log_marginal_likelihood_gradient();
    if (!fit.fit_noise) g.conservativeResize(num_kernel_params());
    const double f = gp.log_marginal_likelihood();
    if (!std::isfinite(f) || !g.allFinite()) return std::nullopt;
    return std::make_pair(f, g);
  }
};

void check_range(double lo, double hi, const char* name) {
  if (!(lo > 0.0) || !(hi >= lo) || !std::isfinite(hi)) {
    std::ostringstream msg;
    msg << "FitOptions: " << name << " bounds [" << lo << ", " << hi << "], expected 0 < min <= max < inf";
    throw InvalidArgument(msg.str());
  }
}

void check_arguments(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& prior_mean,
                     const Kernel& initial, const GpOptions& options, const FitOptions& fit) {
  validate(options);
  if (x.rows() < 2 || y.size() != x.rows() || prior_mean.size() != x.rows()) {
    std::ostringstream msg;
    msg << "fit_hyperparameters: x has " << x.rows() << " rows, y " << y.size() << " and prior_mean "
        << prior_mean.size() << " values, expected the same count >= 2";
    throw InvalidArgument(msg.str());
  }
  if (fit.restarts < 0 || fit.iterations < 1) {
    throw InvalidArgument("FitOptions: expected restarts >= 0 and iterations >= 1");
  }
  check_range(fit.min_length_scale, fit.max_length_scale, "length_scale");
  check_range(fit.min_signal_variance, fit.max_signal_variance, "signal_variance");
  if (fit.fit_noise) check_range(fit.min_noise_variance, fit.max_noise_variance, "noise_variance");
  initial.check_dimension(x.cols(), "fit_hyperparameters");
}

// Log-space bounds: length-scales, signal variance, then (if fitted) noise variance.
void set_bounds(Problem& problem) {
  const FitOptions& fit = problem.fit;
  const Eigen::Index nk = problem.num_kernel_params();
  problem.lower.head(nk - 1).setConstant(std::log(fit.min_length_scale));
  problem.upper.head(nk - 1).setConstant(std::log(fit.max_length_scale));
  problem.lower[nk - 1] = std::log(fit.min_signal_variance);
  problem.upper[nk - 1] = std::log(fit.max_signal_variance);
  if (fit.fit_noise) {
    problem.lower[nk] = std::log(fit.min_noise_variance);
    problem.upper[nk] = std::log(fit.max_noise_variance);
  }
}

// The best point seen over every restart.
struct Best {
  double f = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd p;
};

// One iRprop+ ascent from p: per-parameter step sizes grow while the gradient sign holds, shrink (and
// revert the step if the likelihood got worse) when it flips. Updates `best`; returns false if the
// likelihood could not be evaluated at any point of the ascent.
bool ascend(const Problem& problem, Eigen::VectorXd p, Best& best) {
  const Eigen::Index np = p.size();
  Eigen::VectorXd step = Eigen::VectorXd::Constant(np, 0.1);
  Eigen::VectorXd prev_grad = Eigen::VectorXd::Zero(np);
  Eigen::VectorXd prev_delta = Eigen::VectorXd::Zero(np);
  double prev_f = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (int it = 0; it < problem.fit.iterations; ++it) {
    const auto eval = problem.evaluate(p);
    if (!eval) {
      // singular here: step back halfway and try again
      p = (p - 0.5 * prev_delta).cwiseMax(problem.lower).cwiseMin(problem.upper);
      prev_delta *= 0.5;
      continue;
    }
    any = true;
    const double f = eval->first;
    const Eigen::VectorXd& g = eval->second;
    if (f > best.f) {
      best.f = f;
      best.p = p;
    }
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(np);
    for (Eigen::Index i = 0; i < np; ++i) {
      const double sign_change = prev_grad[i] * g[i];
      if (sign_change > 0) {
        step[i] = std::min(step[i] * 1.2, 1.0);
        delta[i] = (g[i] > 0 ? 1.0 : -1.0) * step[i];
      } else if (sign_change < 0) {
        step[i] = std::max(step[i] * 0.5, 1e-6);
        if (f < prev_f) delta[i] = -prev_delta[i];
        prev_grad[i] = 0.0;
        continue;
      } else if (g[i] != 0.0) {
        delta[i] = (g[i] > 0 ? 1.0 : -1.0) * step[i];
      }
      prev_grad[i] = g[i];
    }
    prev_f = f;
    const Eigen::VectorXd next = (p + delta).cwiseMax(problem.lower).cwiseMin(problem.upper);
    prev_delta = next - p;
    p = next;
    if (step.maxCoeff() < 1e-5) break;
  }
  return any;
}

}  // namespace

FitResult fit_hyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                              const Eigen::VectorXd& prior_mean, const Kernel& initial,
                              const GpOptions& options, const FitOptions& fit, Rng& rng) {
  check_arguments(x, y, prior_mean, initial, options, fit);
  const Eigen::Index nk = initial.num_params();
  const Eigen::Index np = nk + (fit.fit_noise ? 1 : 0);
  Problem problem{x, y, prior_mean, initial, options, fit, Eigen::VectorXd(np), Eigen::VectorXd(np)};
  set_bounds(problem);

  Eigen::VectorXd start(np);
  start.head(nk) = initial.log_params();
  if (fit.fit_noise) start[nk] = std::log(std::max(options.noise_variance, fit.min_noise_variance));
  start = start.cwiseMax(problem.lower).cwiseMin(problem.upper);

  Best best;
  int failed = 0;
  for (int s = 0; s <= fit.restarts; ++s) {
    Eigen::VectorXd p = start;
    if (s > 0) {
      for (Eigen::Index i = 0; i < np; ++i) p[i] = rng.uniform(problem.lower[i], problem.upper[i]);
    }
    if (!ascend(problem, p, best)) ++failed;
  }
  if (best.p.size() == 0) {
    throw NumericError(
        "fit_hyperparameters: the marginal likelihood could not be evaluated at any start "
        "(covariance singular everywhere): check the inputs for duplicates or raise the noise");
  }
  GaussianProcess model = problem.model(best.p);
  return FitResult{model.kernel(), model.options(), best.f, failed};
}

}  // namespace safeite::gp
