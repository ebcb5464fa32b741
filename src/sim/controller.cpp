#include "safeite/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

std::size_t PeriodicController::num_params(const RobotConfig& robot) {
  if (robot.controller.kind == ControllerConfig::Kind::kSquareWave)
    return 3 * robot.controller.signals.size();
  return 3 * robot.joints.size() + 1;
}

std::string PeriodicController::layout(const RobotConfig& robot) {
  if (robot.controller.kind == ControllerConfig::Kind::kSquareWave) {
    return "amplitude, phase, duty cycle for each of " + std::to_string(robot.controller.signals.size()) +
           " signals";
  }
  return "3 per joint for " + std::to_string(robot.joints.size()) + " joints + frequency";
}

void PeriodicController::validate(const RobotConfig& robot, const std::vector<double>& params) {
  const std::size_t n = num_params(robot);
  if (params.size() != n) {
    throw InvalidArgument("controller parameters for robot '" + robot.name + "': expected " +
                          std::to_string(n) + " values (" + layout(robot) + "), got " +
                          std::to_string(params.size()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(params[i] >= 0.0 && params[i] <= 1.0)) {
      throw InvalidArgument("controller parameter " + std::to_string(i) + " is " + std::to_string(params[i]) +
                            ": expected a value in [0, 1]");
    }
  }
}

std::vector<double> PeriodicController::square_wave(double amplitude, double phase, double duty_cycle,
                                                    int samples, double smoothing) {
  const int n = samples;
  const int up = std::min(n, static_cast<int>(n * duty_cycle));
  std::vector<double> raw(n, -amplitude);
  std::fill(raw.begin(), raw.begin() + up, amplitude);
  // circular convolution with a normalised Gaussian kernel
  const int half = static_cast<int>(std::lround(smoothing * n));
  std::vector<double> smooth = raw;
  if (half > 0) {
    const double sigma = half / 3.0;
    std::vector<double> kernel(2 * half + 1);
    double sum = 0;
    for (int k = -half; k <= half; ++k) sum += kernel[k + half] = std::exp(-k * k / (2 * sigma * sigma));
    for (int i = 0; i < n; ++i) {
      double v = 0;
      for (int k = -half; k <= half; ++k) v += raw[((i + k) % n + n) % n] * kernel[k + half];
      smooth[i] = v / sum;
    }
  }
  // phase: the wave starts floor(n phase) samples in
  const int start = std::min(n - 1, static_cast<int>(std::floor(n * phase)));
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) out[i] = smooth[(i + start) % n];
  return out;
}

PeriodicController::PeriodicController(const RobotConfig& robot, const std::vector<double>& params) {
  validate(robot, params);
  ramp_ = robot.episode.ramp;
  const ControllerConfig& cc = robot.controller;
  if (cc.kind == ControllerConfig::Kind::kSquareWave) {
    square_ = true;
    samples_ = cc.samples;
    frequency_ = cc.frequency;
    for (std::size_t s = 0; s < cc.signals.size(); ++s) {
      waves_.push_back(
          square_wave(params[3 * s], params[3 * s + 1], params[3 * s + 2], cc.samples, cc.smoothing));
      for (const SignalDrive& drive : cc.signals[s].drives) {
        const ControlledJoint& cj = robot.joints[drive.joint];
        channels_.push_back({cj.actuator_id, cj.posture, 0.0, drive.scale, 0.0, s, cj.ctrl_min, cj.ctrl_max});
      }
    }
    return;
  }
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const ControlledJoint& cj = robot.joints[j];
    Channel ch;
    ch.actuator = cj.actuator_id;
    ch.center = cj.posture;
    ch.amplitude = params[3 * j] * cj.amplitude_max;
    ch.phase = kTwoPi * params[3 * j + 1];
    ch.offset = (2.0 * params[3 * j + 2] - 1.0) * cj.offset_max;
    ch.wave = 0;
    ch.lo = cj.ctrl_min;
    ch.hi = cj.ctrl_max;
    channels_.push_back(ch);
  }
  frequency_ = robot.frequency_min + params.back() * (robot.frequency_max - robot.frequency_min);
}

double PeriodicController::ramp_factor(double t) const {
  if (!(ramp_ > 0 && t < ramp_)) return 1.0;
  const double s = std::max(0.0, t / ramp_);
  return s * s * (3.0 - 2.0 * s);  // smoothstep: zero velocity at both ends
}

void PeriodicController::targets(double t, double* ctrl) const {
  const double r = ramp_factor(t);
  if (square_) {
    // (+1e-9: t = k dt lands exactly on sample boundaries, which rounding must not move)
    const auto k = static_cast<long long>(std::floor(t * frequency_ * samples_ + 1e-9));
    const auto i = static_cast<std::size_t>(((k % samples_) + samples_) % samples_);
    for (const Channel& ch : channels_) {
      ctrl[ch.actuator] = std::clamp(ch.center + r * ch.amplitude * waves_[ch.wave][i], ch.lo, ch.hi);
    }
    return;
  }
  const double omega_t = kTwoPi * frequency_ * t;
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
    values.push_back(
        parse_number<double>(what + ": value " + std::to_string(values.size()), item, Range::probability()));
  }
  return values;
}

}  // namespace safeite::sim
