#include "safeite/ite/robot.hpp"

#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::ite {

std::string Robot::name() const { return "robot"; }

Observation Robot::rerun(const RerunRequest& request) {
  validate_request(request);
  if (!request.noise) {
    throw InvalidArgument(name() + ": re-run " + std::to_string(request.rerun) +
                          ": a noise-free re-run needs a simulated robot (this robot runs every gait with "
                          "its own noise)");
  }
  return execute(request.gait);
}

void validate_request(const TrialRequest& request) {
  const std::string where = "trial request " + std::to_string(request.trial) + ": ";
  if (request.trial < 1) throw InvalidArgument(where + "trial must be >= 1 (trials count from 1)");
  if (request.cell < 0)
    throw InvalidArgument(where + "cell must be >= 0, got " + std::to_string(request.cell));
  if (request.params.empty()) throw InvalidArgument(where + "params is empty");
  for (std::size_t i = 0; i < request.params.size(); ++i) {
    const double p = request.params[i];
    if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
      throw InvalidArgument(where + "params[" + std::to_string(i) + "] = " + std::to_string(p) +
                            " is outside [0, 1]");
    }
  }
  for (std::size_t i = 0; i < request.descriptor.size(); ++i) {
    if (!std::isfinite(request.descriptor[i])) {
      throw InvalidArgument(where + "descriptor[" + std::to_string(i) + "] is not finite");
    }
  }
}

void validate_request(const RerunRequest& request) {
  if (request.rerun < 1 || request.rerun > request.reruns) {
    throw InvalidArgument("re-run request: rerun must be in 1.." + std::to_string(request.reruns) + ", got " +
                          std::to_string(request.rerun));
  }
  validate_request(request.gait);
}

std::string measurement_problem(const Observation& obs) {
  if (!obs.ok) return "";
  if (!speed_range().contains(obs.speed)) {
    return "\"speed\" is " + number_text(obs.speed) + ", outside " + speed_range().text() + " m/s";
  }
  for (std::size_t i = 0; i < obs.safety.size(); ++i) {
    if (!safety_range().contains(obs.safety[i])) {
      return "\"safety\"[" + std::to_string(i) + "] is " + number_text(obs.safety[i]) + ", outside " +
             safety_range().text();
    }
  }
  return "";
}

bool is_safe(const std::vector<double>& safety, const std::vector<double>& thresholds) {
  if (safety.size() != thresholds.size()) {
    throw InvalidArgument("is_safe: " + std::to_string(safety.size()) + " safety values but " +
                          std::to_string(thresholds.size()) + " thresholds");
  }
  bool safe = true;
  for (std::size_t i = 0; i < safety.size(); ++i) {
    if (!std::isfinite(safety[i]) || !std::isfinite(thresholds[i])) {
      throw InvalidArgument("is_safe: safety value or threshold " + std::to_string(i) + " is not finite");
    }
    if (safety[i] > thresholds[i]) safe = false;
  }
  return safe;
}

}  // namespace safeite::ite
