#pragma once
// `safe-ite serve-robot --dds`: the damaged simulated robot of a map behind the DDS link
// (docs/ros2.md), the peer that --robot-mode dds talks to when there is no real robot. Its trials
// are sim mode's for the same map, damage, gap, noise and seed (make_sim_robot), so a run through
// DDS can be checked against a run without it.

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace safeite::pipeline {

struct ServeRobotRequest {
  std::string map;
  std::string damage;
  std::string gap;
  std::string robot_config;  // "" : the map's robot
  bool noise = true;
  std::uint64_t seed = 0;          // the adaptation's --seed, for the same per-trial noise
  std::vector<double> thresholds;  // "" : the map's calibrated ones (judge falls, as in sim mode)
  int domain = 0;
  bool one_session = false;      // return when the adapter that sent requests has left
  std::size_t max_requests = 0;  // return after this many answers (0: no limit)
  bool quiet = false;            // no line per answer
};

struct ServeRobotReport {
  std::size_t requests = 0;
  std::size_t runs = 0;
};

// Serves until `stop` is set (or the session ends, with one_session). Progress lines go to `out`.
// Throws InvalidArgument when built without DDS (SAFEITE_WITH_DDS=OFF).
ServeRobotReport serve_robot(const ServeRobotRequest& request, std::ostream& out,
                             const std::atomic<bool>& stop);

}  // namespace safeite::pipeline
