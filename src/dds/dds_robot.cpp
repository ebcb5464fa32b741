#include "safeite/dds/dds_robot.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "safeite/core/error.hpp"
#include "safeite/dds/link.hpp"
#include "safeite/dds/names.hpp"

namespace safeite::dds {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

std::string number_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string made_run_id() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::to_string(::getpid()) + "-" +
         std::to_string(std::chrono::duration_cast<std::chrono::microseconds>(now).count());
}

// The values of a result, as a refused trial's message keeps them.
std::string values_text(const ResultMessage& r) {
  std::string text = "speed " + number_text(r.speed) + ", safety [";
  for (std::size_t i = 0; i < r.safety.size(); ++i) text += (i ? ", " : "") + number_text(r.safety[i]);
  return text + "]";
}

}  // namespace

void DdsRobotOptions::validate() const {
  check_range("DDS domain id", domain, domain_range());
  if (safety_count < 1) throw InvalidArgument("DdsRobotOptions.safety_count must be >= 1");
  check_range("DdsRobotOptions.timeout_s (s)", timeout_s, timeout_range());
  check_range("DdsRobotOptions.connect_timeout_s (s)", connect_timeout_s, timeout_range());
}

struct DdsRobot::Impl {
  DdsRobotOptions options;
  Link link;
  std::string robot_name;  // from the results
  std::size_t skipped = 0;

  explicit Impl(const DdsRobotOptions& o) : options(o), link(Link::Side::kAdapter, o.domain) {
    if (options.run_id.empty()) options.run_id = made_run_id();
  }

  std::string where() const { return "DDS domain " + std::to_string(options.domain); }

  // Waits until a peer is matched on both topics; false after `limit_s`.
  bool wait_for_peer(double limit_s) {
    const auto start = Clock::now();
    while (link.peers() == 0) {
      if (since(start) >= limit_s) return false;
      link.take_results(0.05);  // also drains stray results while waiting (skipped below)
    }
    return true;
  }

  void skip(const ResultMessage& r, const char* why, const std::string& label) {
    ++skipped;
    std::fprintf(stderr, "safe-ite: warning: %s: skipped a DDS result of %s (trial %d, re-run %d): %s\n",
                 label.c_str(),
                 r.run_id == options.run_id ? "this session" : ("session '" + r.run_id + "'").c_str(),
                 r.trial, r.revalidation, why);
  }

  ite::Observation exchange(const RequestMessage& m, const std::string& label) {
    if (!wait_for_peer(options.connect_timeout_s))
      throw RobotError(
          label + ": no robot on " + where() + " subscribes to " + dds_topic_name(kRequestTopic) +
          " and publishes " + dds_topic_name(kResultTopic) + " within " +
          seconds_text(options.connect_timeout_s) +
          " (is `safe-ite serve-robot --dds` or your node running on this domain? docs/ros2.md)");
    link.write(m);
    const auto start = Clock::now();
    double alone_since = -1;  // when the peer left, s after start
    for (;;) {
      for (const ResultMessage& r : link.take_results(0.1)) {
        if (r.run_id != options.run_id) {
          skip(r, "another session's", label);
        } else if (r.trial != m.trial || r.revalidation != m.revalidation) {
          const bool earlier = r.trial < m.trial || (r.trial == m.trial && r.revalidation < m.revalidation);
          skip(r, earlier ? "late or duplicate" : "not the pending request", label);
        } else {
          return observation(r, label, since(start));
        }
      }
      const double elapsed = since(start);
      if (elapsed >= options.timeout_s)
        throw RobotError(label + ": no result within " + seconds_text(options.timeout_s) + " on " + where() +
                         " (--timeout)");
      if (link.peers() == 0) {
        if (alone_since < 0) {
          alone_since = elapsed;
          std::fprintf(stderr, "safe-ite: warning: %s: the robot left %s; waiting %s for it to come back\n",
                       label.c_str(), where().c_str(), seconds_text(options.connect_timeout_s).c_str());
        } else if (elapsed - alone_since >= options.connect_timeout_s) {
          throw RobotError(label + ": the robot left " + where() +
                           " during the trial and did not come back within " +
                           seconds_text(options.connect_timeout_s));
        }
      } else {
        alone_since = -1;
      }
    }
  }

  ite::Observation observation(const ResultMessage& r, const std::string& label, double wall_time) {
    if (!r.robot.empty()) robot_name = r.robot;
    ite::Observation o;
    o.wall_time = wall_time;
    o.ok = r.ok;
    o.message = r.message;
    if (!r.ok) return o;
    if (r.safety.size() != options.safety_count)
      throw RobotError(label + ": the result has " + std::to_string(r.safety.size()) +
                       " safety values, the map has " + std::to_string(options.safety_count) +
                       " safety measure(s) (" + where() + ")");
    o.speed = r.speed;
    o.safety = r.safety;
    const std::string problem = ite::measurement_problem(o);
    if (!problem.empty()) {
      o.ok = false;
      o.message = "result refused (" + problem + "): " + values_text(r);
    }
    return o;
  }

  RequestMessage message_of(const ite::TrialRequest& t) const {
    RequestMessage m;
    m.run_id = options.run_id;
    m.trial = t.trial;
    m.cell = t.cell;
    m.params = t.params;
    m.descriptor = t.descriptor;
    m.damage = options.damage;
    return m;
  }
};

DdsRobot::DdsRobot(const DdsRobotOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(options);
}

DdsRobot::~DdsRobot() = default;

ite::Observation DdsRobot::execute(const ite::TrialRequest& request) {
  ite::validate_request(request);
  return impl_->exchange(impl_->message_of(request), "trial " + std::to_string(request.trial));
}

ite::Observation DdsRobot::rerun(const ite::RerunRequest& request) {
  ite::validate_request(request);
  if (!request.noise)
    throw InvalidArgument(
        "a noise-free re-run needs the simulated robot (--robot-mode sim); a DDS robot runs "
        "every gait with its own noise");
  RequestMessage m = impl_->message_of(request.gait);
  m.revalidation = request.rerun;
  m.reruns = request.reruns;
  return impl_->exchange(m, "re-run " + std::to_string(request.rerun) + " (trial " +
                                std::to_string(request.gait.trial) + "'s gait)");
}

std::string DdsRobot::name() const {
  std::string text = "dds domain " + std::to_string(impl_->options.domain);
  if (!impl_->robot_name.empty()) text += " (robot " + impl_->robot_name + ")";
  return text;
}

const std::string& DdsRobot::run_id() const { return impl_->options.run_id; }
std::size_t DdsRobot::skipped_results() const { return impl_->skipped; }

}  // namespace safeite::dds
