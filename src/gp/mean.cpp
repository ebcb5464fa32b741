#include "safeite/gp/mean.hpp"

#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::gp {

ConstantMean::ConstantMean(double value) : value_(value) {
  if (!std::isfinite(value)) throw InvalidArgument("ConstantMean: value is not finite");
}

Eigen::VectorXd ConstantMean::operator()(const Eigen::Ref<const Eigen::MatrixXd>& x) const {
  return Eigen::VectorXd::Constant(x.rows(), value_);
}

MapPriorMean::MapPriorMean(Eigen::VectorXd values) : values_(std::move(values)) {
  if (values_.size() == 0) throw InvalidArgument("MapPriorMean: no values, expected one per cell");
  for (Eigen::Index i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) {
      std::ostringstream msg;
      msg << "MapPriorMean: values[" << i << "] = " << values_[i] << ", expected a finite value";
      throw InvalidArgument(msg.str());
    }
  }
}

double MapPriorMean::at(Eigen::Index cell) const {
  if (cell < 0 || cell >= values_.size()) {
    std::ostringstream msg;
    msg << "MapPriorMean::at: cell " << cell << " out of range [0, " << values_.size() << ")";
    throw InvalidArgument(msg.str());
  }
  return values_[cell];
}

}  // namespace safeite::gp
