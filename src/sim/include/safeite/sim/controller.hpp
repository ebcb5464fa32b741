#pragma once
// Periodic open-loop controller (docs/controller.md). A solution x in [0,1]^n, n = 3 J + 1 for J
// actuated joints, holds per joint (amplitude a, phase p, offset o), then the gait frequency:
//   target_j(t) = posture_j + r(t) [ (2 o - 1) offset_max_j + a amplitude_max_j sin(2 pi (f t + p)) ]
//   f = frequency_min + x_last (frequency_max - frequency_min)
// clamped to the actuator's control range; r(t) ramps smoothly from 0 to 1 over `ramp` seconds so
// that no controller starts with a jump. Every x in [0,1]^n is a valid controller.

#include <string>
#include <vector>

#include "safeite/sim/robot.hpp"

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

 private:
  struct Channel {
    int actuator;
    double center;     // posture
    double offset;     // rad
    double amplitude;  // rad
    double phase;      // rad
    double lo, hi;
  };
  std::vector<Channel> channels_;
  double frequency_;
  double ramp_;
};

// Parses a solution written as comma-separated numbers ("0.5,0.2,..."); InvalidArgument naming
// `what` (e.g. "--params") and the position of a value that is empty or not a number. The range is
// checked by PeriodicController::validate.
std::vector<double> parse_solution(const std::string& text, const std::string& what);

}  // namespace safeite::sim
