#pragma once
// A robot on DDS (--robot-mode dds, docs/ros2.md): each trial is a safe_ite_msgs/TrialRequest
// published on rt/safe_ite/trial_request, answered by the TrialResult on rt/safe_ite/trial_result
// that carries the request's run id, trial and re-run numbers. The peer is a ROS 2 node, a robot's
// own DDS program or `safe-ite serve-robot --dds`.
//
// What can go wrong, and what happens (every error is a RobotError naming the domain and trial;
// the adaptation then stops with its log intact, and --resume continues it):
// - no peer subscribes within connect_timeout_s: "no robot on DDS domain D ...";
// - no result within timeout_s: "trial N: no result within T s";
// - the peer leaves during a trial: the request stays published (transient-local), so a peer that
//   comes back within connect_timeout_s runs it; otherwise "the robot left ...";
// - a result of another session, an earlier trial (late) or one already taken (duplicate) is
//   skipped with a warning on stderr; a result with the wrong number of safety values is an error;
// - a result whose values are non-finite or absurd (robot.hpp's bounds) is a failed trial whose
//   message keeps the values, as for the JSON bridge.

#include <cstddef>
#include <memory>
#include <string>

#include "safeite/core/range.hpp"
#include "safeite/ite/robot.hpp"

namespace safeite::dds {

struct DdsRobotOptions {
  int domain = 0;                   // DDS domain id (link.hpp's domain_range())
  std::size_t safety_count = 1;     // safety values per result (the map's measures)
  double timeout_s = 300.0;         // per trial, from the request to its result
  double connect_timeout_s = 10.0;  // for a peer to appear (or come back), s
  std::string damage;               // sent with every request (the run's --damage label)
  std::string run_id;               // "" : made from the process id and the clock

  static Range timeout_range() { return Range::above_up_to(0, 86400); }
  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

class DdsRobot : public ite::Robot {
 public:
  explicit DdsRobot(const DdsRobotOptions& options);
  ~DdsRobot() override;

  ite::Observation execute(const ite::TrialRequest& request) override;
  // A noisy re-run (noise-free ones are refused: the robot runs with its own noise).
  ite::Observation rerun(const ite::RerunRequest& request) override;
  // "dds domain D", plus " (robot NAME)" once a result named it.
  std::string name() const override;
  const std::string& run_id() const;
  // Results skipped so far (other sessions, late, duplicate).
  std::size_t skipped_results() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace safeite::dds
