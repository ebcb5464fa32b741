#pragma once
// Stationary covariance functions: squared exponential and Matern 5/2, isotropic or ARD
// (Rasmussen & Williams 2006, "Gaussian Processes for Machine Learning", eqs. 4.9 and 4.17).
//
//   r^2 = sum_k ((a_k - b_k) / l_k)^2                (l_k: length-scale of input k; one l for all if
//   isotropic) squared exponential: k(a, b) = s_f^2 exp(-r^2 / 2) Matern 5/2:          k(a, b) = s_f^2 (1 +
//   sqrt(5) r + 5 r^2 / 3) exp(-sqrt(5) r)
//
// s_f^2 is the signal variance. IT&E (Cully et al. 2015) used Matern 5/2 with l = 0.4; the safe-ite paper
// (Papaspyros et al. 2016) a squared exponential with l = 0.1. Observation noise is not part of the kernel:
// it is GpOptions::noise_variance, added to the diagonal of the observations' covariance.
//
// An optional constant term s_0^2 (offset variance, default 0) makes k'(a, b) = k(a, b) + s_0^2: the GP
// then models f(x) = prior mean(x) + c + g(x) with an unknown constant c ~ N(0, s_0^2) shared by every
// input (Rasmussen & Williams 2006, section 2.7). Every observation moves the prediction everywhere by
// its estimate of c: a damage that slows or softens the whole map is learned from a few trials even when
// the length-scale is short. s_0^2 is fixed: fitting (log_params) leaves it alone.
//
// Inputs are matrices with one point per row (n x d).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace safeite::gp {

enum class KernelType { kSquaredExponential, kMatern52 };

// "squared_exponential" / "matern52"; parse_kernel_type() accepts the same names and throws
// InvalidArgument naming the accepted ones otherwise.
std::string to_string(KernelType type);
KernelType parse_kernel_type(const std::string& name);

class Kernel {
 public:
  // length_scales: size 1 (isotropic) or d (ARD, one per input dimension); all > 0 and finite.
  // signal_variance: s_f^2 > 0.
  Kernel(KernelType type, Eigen::VectorXd length_scales, double signal_variance = 1.0);

  // A copy with the constant term s_0^2 (>= 0, finite; InvalidArgument otherwise).
  Kernel with_offset_variance(double offset_variance) const;

  static Kernel squared_exponential(double length_scale, double signal_variance = 1.0);
  static Kernel matern52(double length_scale, double signal_variance = 1.0);

  KernelType type() const { return type_; }
  bool is_ard() const { return length_scales_.size() > 1; }
  const Eigen::VectorXd& length_scales() const { return length_scales_; }
  double signal_variance() const { return signal_variance_; }
  double offset_variance() const { return offset_variance_; }

  // Throws InvalidArgument unless inputs of dimension d are accepted (ARD: d == number of length-scales).
  void check_dimension(Eigen::Index d, const char* what) const;
  // Per-dimension inverse length-scales for inputs of dimension d (isotropic kernels broadcast).
  Eigen::VectorXd inverse_length_scales(Eigen::Index d) const;

  // k(a, b) for two points of the same dimension.
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& a,
                    const Eigen::Ref<const Eigen::VectorXd>& b) const;
  // Covariance matrix K(A, B), |A| x |B| (rows of A and B are points).
  Eigen::MatrixXd matrix(const Eigen::Ref<const Eigen::MatrixXd>& a,
                         const Eigen::Ref<const Eigen::MatrixXd>& b) const;
  // k(x, x) for a stationary kernel: s_f^2 + s_0^2.
  double diagonal() const { return signal_variance_ + offset_variance_; }

  // Kernel value from a scaled squared distance r^2, in place over an array (vectorised exp): the fast
  // path of CandidateGp, which computes r^2 once per new observation against every candidate.
  void apply_to_scaled_sqdist(Eigen::Ref<Eigen::ArrayXd> r2) const;
  double from_scaled_sqdist(double r2) const;

  // Hyperparameters in log space, for fitting: [log l_1 .. log l_L, log s_f^2].
  Eigen::VectorXd log_params() const;
  Kernel with_log_params(const Eigen::Ref<const Eigen::VectorXd>& log_params) const;  // keeps s_0^2
  Eigen::Index num_params() const { return length_scales_.size() + 1; }
  // dK(X, X) / d log_params[p] for every p (each n x n), for the marginal-likelihood gradient.
  std::vector<Eigen::MatrixXd> log_param_gradients(const Eigen::Ref<const Eigen::MatrixXd>& x) const;

 private:
  KernelType type_;
  Eigen::VectorXd length_scales_;
  double signal_variance_;
  double offset_variance_ = 0.0;
};

}  // namespace safeite::gp
