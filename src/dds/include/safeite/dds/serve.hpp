#pragma once
// The robot's side of the DDS link: answers each TrialRequest by running it on an ite::Robot (the
// damaged simulated robot for `safe-ite serve-robot --dds`, or any other) and publishing its
// TrialResult. A request it already answered (same run id, trial and re-run) gets the same result
// again without a new run; a request the robot refuses (bad parameters, a robot fault) gets a
// result with ok false and the reason.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

#include "safeite/dds/link.hpp"
#include "safeite/ite/robot.hpp"

namespace safeite::dds {

struct ServeOptions {
  int domain = 0;
  // Return once a session that sent requests has left (no adapter matched for linger_s).
  bool one_session = false;
  double linger_s = 2.0;
  // Return after answering this many requests (0: no limit): a robot with a battery's worth of trials.
  std::size_t max_requests = 0;
  // Called after each answer (progress lines).
  std::function<void(const RequestMessage&, const ResultMessage&)> on_answer;
};

struct ServeReport {
  std::size_t requests = 0;  // requests answered (repeats included)
  std::size_t runs = 0;      // of them, run on the robot
};

// Serves until `stop` becomes true (checked every 0.1 s), with one_session until the session ends,
// or until max_requests are answered.
ServeReport serve(ite::Robot& robot, const ServeOptions& options, const std::atomic<bool>& stop);

}  // namespace safeite::dds
