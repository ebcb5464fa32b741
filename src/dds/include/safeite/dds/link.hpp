#pragma once
// One side of safe-ite's DDS link (docs/ros2.md): a participant on a DDS domain with the two topics
// rt/safe_ite/trial_request and rt/safe_ite/trial_result, both reliable and transient-local. The
// adapter's side writes requests and reads results; the robot's side reads requests and writes
// results. CycloneDDS (Debian's libddsc0debian) is opened at run time, so safe-ite starts, and runs
// every other robot mode, without it; a missing library is a RobotError naming the package.
// SAFEITE_DDS_LIBRARY names another libddsc (CycloneDDS 0.10) to open instead, and CYCLONEDDS_URI
// configures CycloneDDS itself (interfaces, discovery peers; docs/ros2.md).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "safeite/core/range.hpp"

namespace safeite::dds {

// safe_ite_msgs/msg/TrialRequest (share/safe-ite/ros2/safe_ite_msgs/msg/TrialRequest.msg).
struct RequestMessage {
  std::string run_id;
  std::int32_t trial = 0;
  std::int32_t revalidation = 0;  // 0: a trial; k: re-run k of `reruns`
  std::int32_t reruns = 0;
  std::int64_t cell = -1;
  std::vector<double> params;
  std::vector<double> descriptor;
  std::string damage;
};

// safe_ite_msgs/msg/TrialResult.
struct ResultMessage {
  std::string run_id;
  std::int32_t trial = 0;
  std::int32_t revalidation = 0;
  double speed = 0.0;
  std::vector<double> safety;
  bool ok = false;
  std::string message;
  std::string robot;
};

// DDS domain ids that map to valid UDP ports in the RTPS specification's default mapping.
inline Range domain_range() { return limits::dds_domain(); }

class Link {
 public:
  enum class Side { kAdapter, kRobot };

  // Joins `domain` (domain_range()) as `side`. Throws RobotError when CycloneDDS cannot be loaded
  // or the participant cannot be created (its configuration, CYCLONEDDS_URI, is named then).
  Link(Side side, int domain);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  void write(const RequestMessage& request);  // kAdapter only
  void write(const ResultMessage& result);    // kRobot only
  // What arrived, waiting up to `wait_s` for the first sample (0: no wait).
  std::vector<RequestMessage> take_requests(double wait_s);  // kRobot only
  std::vector<ResultMessage> take_results(double wait_s);    // kAdapter only
  // Peers matched on both topics: remote readers of our writer and remote writers of our reader,
  // the smaller count (0 until discovery has matched a peer, and again once it has left).
  int peers() const;
  int domain() const;

  // The DDS type names compiled in from idl/safe_ite_msgs.idl (names.hpp's mapping must give them).
  static std::string request_type_name();
  static std::string result_type_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace safeite::dds
