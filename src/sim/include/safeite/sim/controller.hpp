#pragma once
// Periodic open-loop controllers (docs/controller.md). The robot file selects the kind
// (`controller.type`, ControllerConfig in robot.hpp); every x in [0,1]^n is a valid controller.
//
// sine (the default, the crawler's): x holds per joint (amplitude a, phase p, offset o), then the
// gait frequency, n = 3 J + 1:
//   target_j(t) = posture_j + r(t) [ (2 o - 1) offset_max_j + a amplitude_max_j sin(2 pi (f t + p)) ]
//   f = frequency_min + x_last (frequency_max - frequency_min)
//
// square_wave (the Nature 2015 hexapod controller, after Cully et al.'s code): x holds per signal
// (amplitude a, phase p, duty cycle d), n = 3 S. A signal is a square wave of one period sampled
// at N points (+a for the first floor(N d) samples, -a for the rest), smoothed by a normalised
// Gaussian kernel (circular, half-width round(smoothing N), sigma = half-width / 3), then shifted
// by floor(N p) samples. At time t it takes sample floor(t f N) mod N (held between samples, as in
// the Nature code). Each signal drives one or more joints:
//   target_j(t) = posture_j + r(t) scale_j signal(t)
//
// Both: targets are clamped to the actuator's control range; r(t) ramps smoothly from 0 to 1 over
// `episode.ramp` seconds so that no controller starts with a jump.

#include <string>
#include <vector>

#include "safeite/sim/robot_model.hpp"

namespace safeite::sim {

class PeriodicController {
 public:
  // Throws InvalidArgument if `params` has the wrong size or a value outside [0,1] (or NaN).
  PeriodicController(const RobotConfig& robot, const std::vector<double>& params);

  // Writes the target of every controlled joint into ctrl (indexed by actuator id) at time t (s)
  // since the start of the measured episode.
  void targets(double t, double* ctrl) const;
  double frequency() const { return frequency_; }

  // Checks a solution for `robot`; throws InvalidArgument naming the bad index.
  static void validate(const RobotConfig& robot, const std::vector<double>& params);
  // The solution dimension of `robot`'s controller, and its layout in words for messages.
  static std::size_t num_params(const RobotConfig& robot);
  static std::string layout(const RobotConfig& robot);

  // One smoothed, phase-shifted square wave of `samples` points per period (square_wave kind).
  static std::vector<double> square_wave(double amplitude, double phase, double duty_cycle, int samples,
                                         double smoothing);

 private:
  struct Channel {
    int actuator;
    double center;     // posture
    double offset;     // rad (sine)
    double amplitude;  // rad (sine) or scale (square wave)
    double phase;      // rad (sine)
    std::size_t wave;  // index into waves_ (square wave)
    double lo, hi;
  };
  double ramp_factor(double t) const;
  std::vector<Channel> channels_;
  std::vector<std::vector<double>> waves_;  // square wave: one table per signal
  bool square_ = false;
  int samples_ = 0;
  double frequency_;
  double ramp_;
};

// Parses a solution written as comma-separated numbers in [0, 1] ("0.5,0.2,..."); InvalidArgument
// naming `what` (e.g. "--params") and the position of a value that is empty, not a number or outside
// [0, 1] ("--params: value 3: expected [0, 1], got 1e400"). The count is checked by
// PeriodicController::validate.
std::vector<double> parse_solution(const std::string& text, const std::string& what);

}  // namespace safeite::sim
