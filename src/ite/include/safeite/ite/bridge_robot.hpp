#pragma once
// A robot behind a bridge: a child process started from a shell command, or a
// TCP endpoint, speaking the JSON-lines protocol of docs/robot-bridge.md.
// Every failure (timeout, malformed answer, dead process, closed socket) is a
// RobotError naming the bridge, the trial and the problem; nothing here can
// hang past its timeout or be killed by SIGPIPE.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "safeite/core/range.hpp"
#include "safeite/ite/protocol.hpp"
#include "safeite/ite/robot.hpp"

namespace safeite::ite {

struct BridgeOptions {
  // Number of safety values each answer must carry (one per safety measure of the map).
  std::size_t safety_count = 1;
  // Per trial: from sending the request to receiving the whole answer line, s.
  double timeout_s = 300.0;
  // TCP only: time allowed to establish the connection, s.
  double connect_timeout_s = 10.0;
  // Child process only: time the bridge gets to exit after its stdin closes,
  // before SIGTERM (then SIGKILL 0.5 s later), s.
  double shutdown_timeout_s = 2.0;

  // Every wait: more than 0 s and at most a day (a longer one overflows no clock, but is no answer).
  static Range timeout_range() { return Range::above_up_to(0, 86400); }
  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

class BridgeRobot : public Robot {
 public:
  // "tcp://HOST:PORT" connects to a listening bridge; anything else is a shell command.
  static std::unique_ptr<BridgeRobot> open(const std::string& target, const BridgeOptions& options = {});
  // Starts `/bin/sh -c command`, its stdin and stdout piped to us, its stderr shared with ours.
  static std::unique_ptr<BridgeRobot> spawn(const std::string& command, const BridgeOptions& options = {});
  // Connects to "tcp://HOST:PORT" (HOST a name, an IPv4 address or "[IPv6]").
  static std::unique_ptr<BridgeRobot> connect(const std::string& endpoint, const BridgeOptions& options = {});

  ~BridgeRobot() override;
  BridgeRobot(const BridgeRobot&) = delete;
  BridgeRobot& operator=(const BridgeRobot&) = delete;

  // Sends the request and waits for its answer. After any RobotError the
  // bridge is out of step and every later call throws RobotError too (restart it).
  Observation execute(const TrialRequest& request) override;
  // A re-run of the recommended gait: its trial request with "revalidation": k (docs/robot-bridge.md).
  // Noise-free re-runs are refused (InvalidArgument): a bridge runs a robot with its own noise.
  Observation rerun(const RerunRequest& request) override;
  // "bridge 'COMMAND'" or "bridge tcp://HOST:PORT", plus " (robot NAME)" once a hello named it.
  std::string name() const override;

  // The bridge's hello line, once received (it precedes the first answer).
  const std::optional<BridgeHello>& hello() const;
  // The child's process id (the group id of everything it started); -1 for TCP.
  int process_id() const;
  // Ends the session: EOF to the bridge, then (child) waits shutdown_timeout_s
  // for it to exit before SIGTERM/SIGKILL. Idempotent; the destructor calls it.
  void close();

 private:
  struct Impl;
  explicit BridgeRobot(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace safeite::ite
