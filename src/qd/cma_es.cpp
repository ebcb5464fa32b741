#include "safeite/qd/cma_es.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

const char* cma_weights_name(CmaWeights weights) {
  return weights == CmaWeights::kActive ? "active" : "positive";
}

std::size_t default_population_size(std::size_t n) {
  if (n == 0) throw InvalidArgument("CMA-ES: the dimension must be >= 1");
  return 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(n))));
}

namespace {

// The raw weights w'_i (eq. 49; kPositive: ln(mu + 1/2) - ln i for the mu parents, 0 beyond).
std::vector<double> raw_weights(std::size_t lambda, std::size_t mu, CmaWeights rule) {
  std::vector<double> w(lambda, 0.0);
  const double top = rule == CmaWeights::kActive ? std::log((lambda + 1.0) / 2.0) : std::log(mu + 0.5);
  for (std::size_t i = 0; i < lambda; ++i) {
    if (rule == CmaWeights::kActive || i < mu) w[i] = top - std::log(i + 1.0);
  }
  return w;
}

// (sum w)^2 / sum w^2 over [begin, end).
double selection_mass(const std::vector<double>& w, std::size_t begin, std::size_t end) {
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    sum += w[i];
    sum2 += w[i] * w[i];
  }
  return sum2 > 0.0 ? sum * sum / sum2 : 0.0;
}

}  // namespace

CmaParameters cma_parameters(std::size_t n, std::size_t lambda, std::size_t mu, CmaWeights rule) {
  if (n == 0) throw InvalidArgument("CMA-ES: the dimension must be >= 1");
  if (lambda < 2)
    throw InvalidArgument("CMA-ES: the population size must be >= 2, got " + std::to_string(lambda));
  if (mu < 1 || mu > lambda) {
    throw InvalidArgument("CMA-ES: the number of parents must be in [1, " + std::to_string(lambda) +
                          "], got " + std::to_string(mu));
  }
  if (rule == CmaWeights::kActive && mu != lambda / 2) {
    throw InvalidArgument("CMA-ES: active weights need mu = floor(lambda / 2) = " +
                          std::to_string(lambda / 2));
  }
  CmaParameters p;
  p.n = n;
  p.lambda = lambda;
  p.mu = mu;
  const double dn = static_cast<double>(n);
  const std::vector<double> raw = raw_weights(lambda, mu, rule);
  p.mu_eff = selection_mass(raw, 0, mu);
  // Learning rates (eqs. 55-58, alpha_cov = alpha_mu = 2).
  p.c_sigma = (p.mu_eff + 2.0) / (dn + p.mu_eff + 5.0);
  p.d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((p.mu_eff - 1.0) / (dn + 1.0)) - 1.0) + p.c_sigma;
  p.c_c = (4.0 + p.mu_eff / dn) / (dn + 4.0 + 2.0 * p.mu_eff / dn);
  p.c_1 = 2.0 / ((dn + 1.3) * (dn + 1.3) + p.mu_eff);
  p.c_mu =
      std::min(1.0 - p.c_1, 2.0 * (p.mu_eff - 2.0 + 1.0 / p.mu_eff) / ((dn + 2.0) * (dn + 2.0) + p.mu_eff));
  p.chi_n = std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (21.0 * dn * dn));
  // Weights (eq. 53): the positive ones sum to 1; the negative ones to -alpha_min (eqs. 50-52).
  double positive = 0.0, negative = 0.0;
  for (double w : raw) (w >= 0.0 ? positive : negative) += std::abs(w);
  double alpha_min = 0.0;
  if (negative > 0.0) {
    const double mu_eff_minus = selection_mass(raw, mu, lambda);
    alpha_min = std::min({1.0 + p.c_1 / p.c_mu, 1.0 + 2.0 * mu_eff_minus / (p.mu_eff + 2.0),
                          (1.0 - p.c_1 - p.c_mu) / (dn * p.c_mu)});
  }
  p.weights.resize(lambda);
  for (std::size_t i = 0; i < lambda; ++i)
    p.weights[i] = raw[i] >= 0.0 ? raw[i] / positive : alpha_min / negative * raw[i];
  return p;
}

CmaEs::CmaEs(Eigen::VectorXd mean, double sigma0, std::size_t lambda, CmaWeights weights)
    : n_(static_cast<std::size_t>(mean.size())),
      lambda_(lambda == 0 ? default_population_size(static_cast<std::size_t>(mean.size())) : lambda),
      sigma0_(sigma0),
      weights_(weights) {
  if (!(std::isfinite(sigma0) && sigma0 > 0.0))
    throw InvalidArgument("CMA-ES: sigma0 must be finite and > 0, got " + std::to_string(sigma0));
  if (!mean.allFinite()) throw InvalidArgument("CMA-ES: the initial mean is not finite");
  parameters_ = cma_parameters(n_, lambda_, lambda_ / 2, weights_);
  reset(mean);
}

void CmaEs::set_bounds(double lower, double upper) {
  if (!(lower < upper)) throw InvalidArgument("CMA-ES: bounds need lower < upper");
  bounded_ = true;
  lower_ = lower;
  upper_ = upper;
}

void CmaEs::reset(const Eigen::VectorXd& mean) {
  if (static_cast<std::size_t>(mean.size()) != n_ || !mean.allFinite())
    throw InvalidArgument("CMA-ES: reset needs a finite mean of " + std::to_string(n_) + " values");
  state_.mean = mean;
  state_.sigma = sigma0_;
  state_.C = Eigen::MatrixXd::Identity(n_, n_);
  state_.p_sigma = Eigen::VectorXd::Zero(n_);
  state_.p_c = Eigen::VectorXd::Zero(n_);
  state_.generation = 0;
  sampled_ = false;
  decompose();
}

void CmaEs::restore(const CmaState& s) {
  const auto n = static_cast<Eigen::Index>(n_);
  if (s.mean.size() != n || s.p_sigma.size() != n || s.p_c.size() != n || s.C.rows() != n || s.C.cols() != n)
    throw InvalidArgument("CMA-ES: a state of the wrong dimension (expected " + std::to_string(n_) + ")");
  if (!(std::isfinite(s.sigma) && s.sigma > 0.0))
    throw InvalidArgument("CMA-ES: the state's sigma is not > 0");
  state_ = s;
  sampled_ = false;
  decompose();
}

void CmaEs::decompose() {
  // Symmetric by construction up to rounding. Exactly symmetric afterwards, so that a restored C
  // (symmetrised again) is the same matrix; eval() because C^T aliases C.
  state_.C = (0.5 * (state_.C + state_.C.transpose())).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(state_.C);
  if (solver.info() != Eigen::Success || !state_.C.allFinite()) {
    B_ = Eigen::MatrixXd::Identity(n_, n_);
    eigenvalues_ = Eigen::VectorXd::Constant(n_, std::nan(""));
    return;
  }
  B_ = solver.eigenvectors();
  eigenvalues_ = solver.eigenvalues().cwiseMax(0.0);
}

const Eigen::MatrixXd& CmaEs::sample(Rng& rng) {
  samples_.resize(n_, lambda_);
  // B D, the transform of eq. 39.
  const Eigen::MatrixXd bd = B_ * eigenvalues_.cwiseSqrt().asDiagonal();
  Eigen::VectorXd z(n_);
  for (std::size_t k = 0; k < lambda_; ++k) {
    auto x = samples_.col(static_cast<Eigen::Index>(k));
    for (int attempt = 0;; ++attempt) {
      for (std::size_t i = 0; i < n_; ++i) z[static_cast<Eigen::Index>(i)] = rng.normal();
      x = state_.mean + state_.sigma * (bd * z);
      if (!bounded_ || (x.minCoeff() >= lower_ && x.maxCoeff() <= upper_)) break;
      if (attempt + 1 >= kMaxResampling) {
        x = x.cwiseMax(lower_).cwiseMin(upper_);
        break;
      }
    }
  }
  sampled_ = true;
  return samples_;
}

const CmaParameters& CmaEs::parameters_for(std::size_t parents) {
  if (parents == 0 || parents == parameters_.mu || weights_ == CmaWeights::kActive) return parameters_;
  if (varied_.mu != parents) varied_ = cma_parameters(n_, lambda_, parents, weights_);
  return varied_;
}

void CmaEs::update(const std::vector<std::size_t>& ranking, std::size_t parents) {
  if (!sampled_) throw StateError("CMA-ES: update without a sample");
  if (ranking.size() != lambda_)
    throw InvalidArgument("CMA-ES: the ranking has " + std::to_string(ranking.size()) +
                          " entries, expected " + std::to_string(lambda_));
  if (parents > lambda_) throw InvalidArgument("CMA-ES: more parents than solutions");
  const CmaParameters& p = parameters_for(parents);
  const auto n = static_cast<Eigen::Index>(n_);
  const auto lambda = static_cast<Eigen::Index>(lambda_);
  // y_{i:lambda} = (x_{i:lambda} - m) / sigma, in rank order.
  Eigen::MatrixXd y(n, lambda);
  for (Eigen::Index i = 0; i < lambda; ++i) {
    const std::size_t k = ranking[static_cast<std::size_t>(i)];
    if (k >= lambda_) throw InvalidArgument("CMA-ES: ranking index " + std::to_string(k) + " out of range");
    y.col(i) = (samples_.col(static_cast<Eigen::Index>(k)) - state_.mean) / state_.sigma;
  }
  const Eigen::Map<const Eigen::VectorXd> w(p.weights.data(), lambda);
  // Selection and recombination (eqs. 41-42): the mu positive weights only.
  const Eigen::VectorXd y_w =
      y.leftCols(static_cast<Eigen::Index>(p.mu)) * w.head(static_cast<Eigen::Index>(p.mu));
  state_.mean += p.c_m * state_.sigma * y_w;
  // C^{-1/2} = B D^{-1} B^T of the distribution the sample came from.
  const Eigen::MatrixXd c_inv_sqrt =
      B_ * eigenvalues_.cwiseSqrt().cwiseInverse().asDiagonal() * B_.transpose();
  // Step-size control (eqs. 43-44).
  state_.p_sigma = (1.0 - p.c_sigma) * state_.p_sigma +
                   std::sqrt(p.c_sigma * (2.0 - p.c_sigma) * p.mu_eff) * (c_inv_sqrt * y_w);
  const double ps_norm = state_.p_sigma.norm();
  state_.sigma *= std::exp(p.c_sigma / p.d_sigma * (ps_norm / p.chi_n - 1.0));
  // Covariance matrix adaptation (eqs. 45-47); h_sigma stalls p_c while p_sigma is long.
  const double g1 = static_cast<double>(state_.generation + 1);
  const bool h_sigma = ps_norm / std::sqrt(1.0 - std::pow(1.0 - p.c_sigma, 2.0 * g1)) <
                       (1.4 + 2.0 / (static_cast<double>(n_) + 1.0)) * p.chi_n;
  state_.p_c =
      (1.0 - p.c_c) * state_.p_c + (h_sigma ? std::sqrt(p.c_c * (2.0 - p.c_c) * p.mu_eff) : 0.0) * y_w;
  Eigen::VectorXd w_o(lambda);  // w_i° (eq. 46)
  for (Eigen::Index i = 0; i < lambda; ++i) {
    if (w[i] >= 0.0) {
      w_o[i] = w[i];
      continue;
    }
    const double norm2 = (c_inv_sqrt * y.col(i)).squaredNorm();
    w_o[i] = norm2 > 0.0 ? w[i] * static_cast<double>(n_) / norm2 : 0.0;
  }
  const double delta_h = h_sigma ? 0.0 : p.c_c * (2.0 - p.c_c);
  const double decay = 1.0 + p.c_1 * delta_h - p.c_1 - p.c_mu * w.sum();
  state_.C = decay * state_.C + p.c_1 * state_.p_c * state_.p_c.transpose() +
             p.c_mu * (y * w_o.asDiagonal() * y.transpose());
  ++state_.generation;
  sampled_ = false;
  decompose();
}

std::string CmaEs::degenerate() const {
  if (!state_.mean.allFinite() || !std::isfinite(state_.sigma) || !eigenvalues_.allFinite())
    return "a non-finite mean, step size or covariance";
  const double smallest = eigenvalues_.minCoeff(), largest = eigenvalues_.maxCoeff();
  if (!(smallest > 0.0) || largest / smallest > 1e14) return "the condition number of C is above 1e14";
  const double step = state_.sigma * std::sqrt(largest);
  if (step < 1e-11) return "the step size is below 1e-11";
  if (step > 1e4) return "the step size is above 1e4 (divergence)";
  // A step of 0.2 standard deviations along a coordinate that leaves the mean as it is.
  for (Eigen::Index i = 0; i < state_.mean.size(); ++i) {
    const double m = state_.mean[i];
    if (m + 0.2 * state_.sigma * std::sqrt(state_.C(i, i)) == m)
      return "a coordinate step no longer moves the mean";
  }
  return "";
}

}  // namespace safeite::qd
