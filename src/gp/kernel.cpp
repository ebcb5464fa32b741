#include "safeite/gp/kernel.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"
#include "vector_exp.hpp"

namespace safeite::gp {
namespace {
constexpr double kSqrt5 = 2.23606797749978969641;
}  // namespace

std::string to_string(KernelType type) {
  return type == KernelType::kSquaredExponential ? "squared_exponential" : "matern52";
}

KernelType parse_kernel_type(const std::string& name) {
  if (name == "squared_exponential") return KernelType::kSquaredExponential;
  if (name == "matern52") return KernelType::kMatern52;
  throw InvalidArgument("unknown kernel '" + name + "': expected 'squared_exponential' or 'matern52'");
}

Kernel::Kernel(KernelType type, Eigen::VectorXd length_scales, double signal_variance)
    : type_(type), length_scales_(std::move(length_scales)), signal_variance_(signal_variance) {
  if (length_scales_.size() == 0)
    throw InvalidArgument("Kernel: length_scales is empty, expected 1 or d values");
  for (Eigen::Index i = 0; i < length_scales_.size(); ++i) {
    if (!(length_scales_[i] > 0.0) || !std::isfinite(length_scales_[i])) {
      std::ostringstream msg;
      msg << "Kernel: length_scales[" << i << "] = " << length_scales_[i] << ", expected a finite value > 0";
      throw InvalidArgument(msg.str());
    }
  }
  if (!(signal_variance_ > 0.0) || !std::isfinite(signal_variance_)) {
    std::ostringstream msg;
    msg << "Kernel: signal_variance = " << signal_variance_ << ", expected a finite value > 0";
    throw InvalidArgument(msg.str());
  }
}

Kernel Kernel::with_offset_variance(double offset_variance) const {
  if (!(offset_variance >= 0.0) || !std::isfinite(offset_variance)) {
    std::ostringstream msg;
    msg << "Kernel: offset_variance = " << offset_variance << ", expected a finite value >= 0";
    throw InvalidArgument(msg.str());
  }
  Kernel k = *this;
  k.offset_variance_ = offset_variance;
  return k;
}

Kernel Kernel::squared_exponential(double length_scale, double signal_variance) {
  return Kernel(KernelType::kSquaredExponential, Eigen::VectorXd::Constant(1, length_scale), signal_variance);
}

Kernel Kernel::matern52(double length_scale, double signal_variance) {
  return Kernel(KernelType::kMatern52, Eigen::VectorXd::Constant(1, length_scale), signal_variance);
}

void Kernel::check_dimension(Eigen::Index d, const char* what) const {
  if (d <= 0) throw InvalidArgument(std::string(what) + ": inputs have dimension 0, expected >= 1");
  if (is_ard() && d != length_scales_.size()) {
    std::ostringstream msg;
    msg << what << ": inputs have dimension " << d << " but the ARD kernel has " << length_scales_.size()
        << " length-scales";
    throw InvalidArgument(msg.str());
  }
}

Eigen::VectorXd Kernel::inverse_length_scales(Eigen::Index d) const {
  check_dimension(d, "Kernel::inverse_length_scales");
  if (is_ard()) return length_scales_.cwiseInverse();
  return Eigen::VectorXd::Constant(d, 1.0 / length_scales_[0]);
}

double Kernel::from_scaled_sqdist(double r2) const {
  if (type_ == KernelType::kSquaredExponential) {
    double e = -0.5 * r2;
    detail::exp_in_place(&e, 1);
    return signal_variance_ * e + offset_variance_;
  }
  const double r = std::sqrt(r2);
  double e = -kSqrt5 * r;
  detail::exp_in_place(&e, 1);
  return signal_variance_ * (1.0 + kSqrt5 * r + (5.0 / 3.0) * r2) * e + offset_variance_;
}

void Kernel::apply_to_scaled_sqdist(Eigen::Ref<Eigen::ArrayXd> r2) const {
  // every kernel value goes through this one function (and detail::exp_in_place), so that the full refit
  // and the incremental update see identical kernel values
  const auto n = static_cast<std::size_t>(r2.size());
  if (type_ == KernelType::kSquaredExponential) {
    r2 *= -0.5;
    detail::exp_in_place(r2.data(), n);
    r2 *= signal_variance_;
    if (offset_variance_ != 0.0) r2 += offset_variance_;
    return;
  }
  // Matern 5/2: one sqrt and one exp per entry
  const Eigen::ArrayXd r = r2.sqrt();
  Eigen::ArrayXd e = -kSqrt5 * r;
  detail::exp_in_place(e.data(), n);
  r2 = signal_variance_ * (1.0 + kSqrt5 * r + (5.0 / 3.0) * r2) * e + offset_variance_;
}

double Kernel::operator()(const Eigen::Ref<const Eigen::VectorXd>& a,
                          const Eigen::Ref<const Eigen::VectorXd>& b) const {
  if (a.size() != b.size()) throw InvalidArgument("Kernel: points of different dimensions");
  const Eigen::VectorXd inv = inverse_length_scales(a.size());
  return from_scaled_sqdist((a - b).cwiseProduct(inv).squaredNorm());
}

Eigen::MatrixXd Kernel::matrix(const Eigen::Ref<const Eigen::MatrixXd>& a,
                               const Eigen::Ref<const Eigen::MatrixXd>& b) const {
  if (a.cols() != b.cols()) {
    std::ostringstream msg;
    msg << "Kernel::matrix: inputs have " << a.cols() << " and " << b.cols() << " columns, expected equal";
    throw InvalidArgument(msg.str());
  }
  const Eigen::VectorXd inv = inverse_length_scales(a.cols());
  const Eigen::MatrixXd as = a * inv.asDiagonal();
  const Eigen::MatrixXd bs = b * inv.asDiagonal();
  // |a - b|^2 = |a|^2 + |b|^2 - 2 a.b would lose digits for close points; compute differences directly.
  Eigen::MatrixXd r2(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    r2.col(j) = (as.rowwise() - bs.row(j)).rowwise().squaredNorm();
  }
  Eigen::Map<Eigen::ArrayXd> flat(r2.data(), r2.size());
  apply_to_scaled_sqdist(flat);
  return r2;
}

Eigen::VectorXd Kernel::log_params() const {
  Eigen::VectorXd p(num_params());
  p.head(length_scales_.size()) = length_scales_.array().log().matrix();
  p[length_scales_.size()] = std::log(signal_variance_);
  return p;
}

Kernel Kernel::with_log_params(const Eigen::Ref<const Eigen::VectorXd>& log_params) const {
  if (log_params.size() != num_params()) {
    std::ostringstream msg;
    msg << "Kernel::with_log_params: got " << log_params.size() << " values, expected " << num_params();
    throw InvalidArgument(msg.str());
  }
  const Eigen::Index nl = length_scales_.size();
  return Kernel(type_, log_params.head(nl).array().exp().matrix(), std::exp(log_params[nl]))
      .with_offset_variance(offset_variance_);
}

std::vector<Eigen::MatrixXd> Kernel::log_param_gradients(const Eigen::Ref<const Eigen::MatrixXd>& x) const {
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  const Eigen::VectorXd inv = inverse_length_scales(d);
  const Eigen::Index nl = length_scales_.size();
  std::vector<Eigen::MatrixXd> grads(num_params(), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      const Eigen::VectorXd diff2 =
          (x.row(i) - x.row(j)).transpose().cwiseProduct(inv).array().square().matrix();
      const double r2 = diff2.sum();
      const double k = from_scaled_sqdist(r2) - offset_variance_;  // the stationary part; the offset is fixed
      // dk/d log l_k = f(r) * (a_k - b_k)^2 / l_k^2, with f = k for SE and
      // f = s_f^2 (5/3)(1 + sqrt5 r) exp(-sqrt5 r) for Matern 5/2 (no 1/r singularity at r = 0).
      double f = k;
      if (type_ == KernelType::kMatern52) {
        const double r = std::sqrt(r2);
        f = signal_variance_ * (5.0 / 3.0) * (1.0 + kSqrt5 * r) * std::exp(-kSqrt5 * r);
      }
      for (Eigen::Index p = 0; p < nl; ++p) {
        const double g = f * (is_ard() ? diff2[p] : r2);
        grads[p](i, j) = g;
        grads[p](j, i) = g;
      }
      grads[nl](i, j) = k;
      grads[nl](j, i) = k;
    }
  }
  return grads;
}

}  // namespace safeite::gp
