#pragma once
// What happened at each measured control step of one episode: the summed ground normal force, which
// contact groups touched the floor, and where the speed body was. Recorded only when asked
// (Evaluator::set_trace), for force plots, gait diagrams and video overlays; map building and
// adaptation never record one, so they pay nothing for it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace safeite::sim {

struct StepTrace {
  double dt = 0.0;                     // s per control step
  double body_weight = 0.0;            // N, the unit of the safety measure
  double safety_percentile = 0.95;     // the robot file's safety statistic
  std::vector<std::string> groups;     // contact group names, in descriptor order
  std::array<double, 2> start{};       // m, speed body position after settling
  std::array<double, 2> heading{};     // unit vector on the floor: the direction of `speed`
  std::vector<double> force;           // N, summed normal force of all robot-ground contacts, per step
  std::vector<std::uint8_t> touching;  // steps x groups, row-major: 1 if the group touched the floor
  std::vector<double> position;        // steps x 2, row-major: speed body x, y (m)

  std::size_t steps() const { return force.size(); }
  void clear();
  // Forward displacement along the heading after step k, divided by the time elapsed (m/s).
  double speed_until(std::size_t k) const;
  // The safety statistic (body weights) of the forces of steps 0..k.
  double safety_until(std::size_t k) const;
  // {"dt", "body_weight", "safety_percentile", "groups", "force_bw": [...],
  //  "contacts": {group: "0110..."}, "speed": ..., "safety": ...}: the input of scripts/gait_plot.py.
  nlohmann::json to_json() const;
};

}  // namespace safeite::sim
