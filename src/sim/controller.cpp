#include "safeite/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::sim {

void PeriodicController::validate(const RobotConfig& robot, const std::vector<double>& params) {
  const std::size_t n = 3 * robot.joints.size() + 1;
  if (params.size() != n) {
    throw InvalidArgument("controller parameters for robot '" + robot.name + "': expected " +
                          std::to_string(n) + " values (3 per joint for " +
                          std::to_string(robot.joints.size()) + " joints + frequency), got " +
                          std::to_string(params.size()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(params[i] >= 0.0 && params[i] <= 1.0)) {
      throw InvalidArgument("controller parameter " + std::to_string(i) + " is " + std::to_string(params[i]) +
                            ": expected a value in [0, 1]");
    }
  }
}

PeriodicController::PeriodicController(const RobotConfig& robot, const std::vector<double>& params) {
  validate(robot, params);
  constexpr double kTwoPi = 6.283185307179586;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const ControlledJoint& cj = robot.joints[j];
    Channel ch;
    ch.actuator = cj.actuator_id;
    ch.center = cj.posture;
    ch.amplitude = params[3 * j] * cj.amplitude_max;
    ch.phase = kTwoPi * params[3 * j + 1];
    ch.offset = (2.0 * params[3 * j + 2] - 1.0) * cj.offset_max;
    ch.lo = cj.ctrl_min;
    ch.hi = cj.ctrl_max;
    channels_.push_back(ch);
  }
  frequency_ = robot.frequency_min + params.back() * (robot.frequency_max - robot.frequency_min);
  ramp_ = robot.episode.ramp;
}

void PeriodicController::targets(double t, double* ctrl) const {
  double r = 1.0;
  if (ramp_ > 0 && t < ramp_) {
    const double s = std::max(0.0, t / ramp_);
    r = s * s * (3.0 - 2.0 * s);  // smoothstep: zero velocity at both ends
  }
  const double omega_t = 6.283185307179586 * frequency_ * t;
  for (const Channel& ch : channels_) {
    const double q = ch.center + r * (ch.offset + ch.amplitude * std::sin(omega_t + ch.phase));
    ctrl[ch.actuator] = std::clamp(q, ch.lo, ch.hi);
  }
}

std::vector<double> parse_solution(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos)
      throw InvalidArgument(what + ": empty value at position " + std::to_string(values.size()));
    item = item.substr(b, e - b + 1);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) {
      throw InvalidArgument(what + ": value " + std::to_string(values.size()) + " ('" + item +
                            "') is not a number");
    }
    values.push_back(v);
  }
  return values;
}

}  // namespace safeite::sim
