#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy, as in Hansen's tutorial ("The CMA
// Evolution Strategy: A Tutorial", arXiv:1604.00772, 2016; equation numbers below are its):
// full covariance, weighted recombination, cumulative step-size adaptation, rank-one and rank-mu
// covariance updates, the default parameters of its Appendix A (Table 1). sample() draws a
// population, update() takes its ranking (best first). One explicit Rng drives every draw and the
// whole state is plain data, so a checkpointed run continues exactly.

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "safeite/core/rng.hpp"

namespace safeite::qd {

enum class CmaWeights {
  // The tutorial's default (eqs. 49-53): lambda weights, the worse half negative ("active" CMA).
  kActive,
  // mu positive weights w'_i = ln(mu + 1/2) - ln i, 0 beyond (eq. 49 for mu = lambda / 2 and even
  // lambda): the truncation weights of pyribs' emitters, whose number of parents varies.
  kPositive,
};
const char* cma_weights_name(CmaWeights weights);

// The strategy parameters of one population size and number of parents (Appendix A).
struct CmaParameters {
  std::size_t n = 0;            // dimension
  std::size_t lambda = 0;       // population size
  std::size_t mu = 0;           // parents: the best mu solutions get positive weights
  std::vector<double> weights;  // lambda values w_i (eq. 53), sum of the positive ones 1
  double mu_eff = 0.0;          // variance effective selection mass of the positive weights
  double c_sigma = 0.0;         // eq. 55
  double d_sigma = 0.0;         // eq. 55
  double c_c = 0.0;             // eq. 56
  double c_1 = 0.0;             // eq. 57
  double c_mu = 0.0;            // eq. 58
  double c_m = 1.0;             // eq. 54
  double chi_n = 0.0;           // E||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
};

// 4 + floor(3 ln n) (eq. 48).
std::size_t default_population_size(std::size_t n);
// Throws InvalidArgument unless n >= 1, lambda >= 2 and 1 <= mu <= lambda (kActive: mu is
// floor(lambda / 2), as the tutorial's negative weights need the worse half).
CmaParameters cma_parameters(std::size_t n, std::size_t lambda, std::size_t mu, CmaWeights weights);

// What a checkpoint must hold to continue exactly (B and D are recomputed from C).
struct CmaState {
  Eigen::VectorXd mean;
  double sigma = 0.0;
  Eigen::MatrixXd C;
  Eigen::VectorXd p_sigma;
  Eigen::VectorXd p_c;
  std::uint64_t generation = 0;  // updates since the last reset
};

class CmaEs {
 public:
  // Most redraws of a sample outside the bounds before it is clipped (python3-cmaes does the same).
  static constexpr int kMaxResampling = 100;

  // lambda 0 = default_population_size(n). Throws InvalidArgument on a bad size or step size.
  CmaEs(Eigen::VectorXd mean, double sigma0, std::size_t lambda = 0,
        CmaWeights weights = CmaWeights::kActive);

  // Every sample inside [lower, upper] (per gene): a sample outside is redrawn up to
  // kMaxResampling times, then clipped.
  void set_bounds(double lower, double upper);

  // Draws lambda solutions x_k = m + sigma B D z_k, z_k ~ N(0, I) (eqs. 38-40), one per column.
  const Eigen::MatrixXd& sample(Rng& rng);
  // Updates from the last sample: `ranking` lists its columns best first (a permutation of
  // 0..lambda-1); the first `parents` get the positive weights (0: the parameters' mu; kActive
  // always uses mu = floor(lambda / 2)). parents is at most lambda.
  void update(const std::vector<std::size_t>& ranking, std::size_t parents = 0);

  // Why the distribution cannot usefully continue ("" if it can): a non-finite value, a condition
  // number of C above 1e14, a step sigma sqrt(max eig C) below 1e-11 or above 1e8 (pycma's and
  // pyribs' tolerances), or a step that no longer moves the mean.
  std::string degenerate() const;

  // Back to C = I, sigma = sigma0, zero paths, generation 0, around `mean`.
  void reset(const Eigen::VectorXd& mean);

  const CmaState& state() const { return state_; }
  // Throws InvalidArgument if the sizes or values do not fit this dimension.
  void restore(const CmaState& state);
  const CmaParameters& parameters() const { return parameters_; }
  std::size_t dimension() const { return n_; }
  std::size_t population_size() const { return lambda_; }
  double sigma0() const { return sigma0_; }
  CmaWeights weights() const { return weights_; }
  // Eigenvalues of C (D^2), ascending.
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }

 private:
  void decompose();
  const CmaParameters& parameters_for(std::size_t parents);

  std::size_t n_;
  std::size_t lambda_;
  double sigma0_;
  CmaWeights weights_;
  CmaParameters parameters_;  // for the default number of parents
  CmaParameters varied_;      // for the last other number of parents (kPositive)
  CmaState state_;
  bool bounded_ = false;
  double lower_ = 0.0, upper_ = 0.0;
  // C = B diag(eigenvalues) B^T, refreshed after every update.
  Eigen::MatrixXd B_;
  Eigen::VectorXd eigenvalues_;
  Eigen::MatrixXd samples_;  // n x lambda, the last sample
  bool sampled_ = false;
};

}  // namespace safeite::qd
