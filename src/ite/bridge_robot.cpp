#include "safeite/ite/bridge_robot.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "line_channel.hpp"
#include "safeite/core/child_process.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::ite {

using detail::Clock;
using detail::LineChannel;

namespace {

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

void check_seconds(double value, const char* field) {
  check_range(std::string("BridgeOptions.") + field + " (s)", value, BridgeOptions::timeout_range());
}

}  // namespace

void BridgeOptions::validate() const {
  if (safety_count < 1) throw InvalidArgument("BridgeOptions.safety_count must be >= 1");
  check_seconds(timeout_s, "timeout_s");
  check_seconds(connect_timeout_s, "connect_timeout_s");
  check_seconds(shutdown_timeout_s, "shutdown_timeout_s");
}

struct BridgeRobot::Impl {
  BridgeOptions options;
  std::string target;  // the command or the endpoint, for messages
  std::unique_ptr<ChildProcess> child;
  std::unique_ptr<LineChannel> channel;
  std::optional<BridgeHello> hello;
  bool answered = false;
  std::string broken;  // the first error, once the channel is out of step

  std::string label() const {
    std::string text = child ? "bridge '" + target + "'" : "bridge " + target;
    if (hello && !hello->robot.empty()) text += " (robot " + hello->robot + ")";
    return text;
  }

  // Why the stream ended: the child's fate, or the peer closing the socket.
  std::string closed_reason(const char* when) {
    if (!child) return std::string("the robot closed the connection ") + when;
    const auto status = child->wait_for(0.5);
    if (!status)
      return std::string("the bridge process closed its stdout ") + when + " (it is still running)";
    return std::string("the bridge process ") + status->text() + " " + when;
  }

  // Sends `line` and parses the answer with `parse`; `trial` ("trial 4: ", "re-run 2 (trial 4's gait): ")
  // begins every error.
  template <class Parse>
  Observation exchange(const std::string& line, const std::string& trial, Parse parse) {
    const auto start = Clock::now();
    const auto deadline =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));

    switch (channel->write_line(line, deadline)) {
      case LineChannel::Status::kOk:
        break;
      case LineChannel::Status::kTimeout:
        throw RobotError(trial + "the bridge did not read the request within " +
                         seconds_text(options.timeout_s));
      default:
        throw RobotError(trial + "cannot send the request: " + closed_reason("before the request was sent"));
    }

    std::string answer;
    for (;;) {
      switch (channel->read_line(&answer, deadline)) {
        case LineChannel::Status::kOk:
          break;
        case LineChannel::Status::kTimeout:
          throw RobotError(trial + "no answer within " + seconds_text(options.timeout_s) +
                           " (timeout; is the bridge stuck, or does the trial need a longer timeout?)");
        case LineChannel::Status::kTooLong:
          throw RobotError(trial + "answer longer than " + std::to_string(LineChannel::kMaxLine) +
                           " bytes without a newline");
        case LineChannel::Status::kClosed:
          throw RobotError(trial + "no answer: " +
                           closed_reason(channel->partial_line() ? "in the middle of its answer line"
                                                                 : "before answering"));
      }
      if (!answered && !hello) {
        if (auto h = parse_hello(answer)) {
          hello = *h;
          continue;  // the answer follows
        }
      }
      break;
    }
    Observation obs = parse(answer);
    answered = true;
    obs.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
    return obs;
  }

  // One exchange of `what` ("trial 4", "re-run 2 (trial 4's gait)"). After any RobotError the bridge is
  // out of step: this and every later call throws.
  template <class Parse>
  Observation call(const std::string& what, const std::string& line, Parse parse) {
    if (!channel) throw StateError(label() + ": " + what + " after close()");
    if (!broken.empty()) {
      throw RobotError(label() + ": " + what + ": the bridge is out of step after an earlier error (" +
                       broken + "); restart it");
    }
    try {
      return exchange(line, what + ": ", parse);
    } catch (const RobotError& e) {
      broken = e.what();
      throw RobotError(label() + ": " + e.what());
    }
  }
};

BridgeRobot::BridgeRobot(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

BridgeRobot::~BridgeRobot() { close(); }

std::unique_ptr<BridgeRobot> BridgeRobot::open(const std::string& target, const BridgeOptions& options) {
  if (target.rfind("tcp://", 0) == 0) return connect(target, options);
  return spawn(target, options);
}

std::unique_ptr<BridgeRobot> BridgeRobot::spawn(const std::string& command, const BridgeOptions& options) {
  options.validate();
  if (command.empty()) throw RobotError("bridge command is empty");
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->target = command;
  // The user's command line, so through the shell; in its own process group, so that stopping it
  // reaches whatever the shell started. stderr stays ours: the bridge's logs.
  ChildOptions streams;
  streams.in = ChildStream::pipe();
  streams.out = ChildStream::pipe();
  try {
    impl->child = std::make_unique<ChildProcess>(ChildProcess::shell(command, streams));
  } catch (const IoError& e) {
    throw RobotError("cannot start bridge '" + command + "': " + e.what());
  }
  if (const auto& status = impl->child->status())
    throw RobotError("cannot start bridge '" + command + "': /bin/sh " + status->text());
  const int out = impl->child->release_stdin();
  const int in = impl->child->release_stdout();
  impl->channel = std::make_unique<LineChannel>(in, out, false);
  return std::unique_ptr<BridgeRobot>(new BridgeRobot(std::move(impl)));
}

std::unique_ptr<BridgeRobot> BridgeRobot::connect(const std::string& endpoint, const BridgeOptions& options) {
  options.validate();
  const std::string prefix = "tcp://";
  if (endpoint.rfind(prefix, 0) != 0) {
    throw InvalidArgument("bridge endpoint '" + endpoint + "' must look like tcp://HOST:PORT");
  }
  const std::string rest = endpoint.substr(prefix.size());
  std::string host;
  std::string port;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close != std::string::npos && close + 1 < rest.size() && rest[close + 1] == ':') {
      host = rest.substr(1, close - 1);
      port = rest.substr(close + 2);
    }
  } else if (const auto colon = rest.rfind(':'); colon != std::string::npos) {
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  const Range ports = Range::count(1, 65535);
  if (host.empty()) {
    throw InvalidArgument("bridge endpoint '" + endpoint + "' must look like tcp://HOST:PORT with PORT in " +
                          range_text<int>(ports));
  }
  std::string problem;
  const std::optional<int> port_number = try_parse_number<int>(port, ports, &problem);
  if (!port_number) {
    throw InvalidArgument("bridge endpoint '" + endpoint + "': PORT (tcp://HOST:PORT): " + problem);
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->target = endpoint;
  const int fd = detail::connect_tcp(host, std::to_string(*port_number), options.connect_timeout_s);
  impl->channel = std::make_unique<LineChannel>(fd, fd, true);
  return std::unique_ptr<BridgeRobot>(new BridgeRobot(std::move(impl)));
}

Observation BridgeRobot::execute(const TrialRequest& request) {
  const std::string line = encode_request(request);
  return impl_->call("trial " + std::to_string(request.trial), line, [&](const std::string& answer) {
    return parse_answer(answer, request, impl_->options.safety_count);
  });
}

Observation BridgeRobot::rerun(const RerunRequest& request) {
  const std::string line = encode_request(request);
  const std::string what = "re-run " + std::to_string(request.rerun) + " (trial " +
                           std::to_string(request.gait.trial) + "'s gait)";
  return impl_->call(what, line, [&](const std::string& answer) {
    return parse_answer(answer, request, impl_->options.safety_count);
  });
}

std::string BridgeRobot::name() const { return impl_->label(); }

const std::optional<BridgeHello>& BridgeRobot::hello() const { return impl_->hello; }

int BridgeRobot::process_id() const { return impl_->child ? impl_->child->pid() : -1; }

void BridgeRobot::close() {
  if (!impl_) return;
  if (impl_->channel) {
    impl_->channel->close_write();
    if (impl_->child) {
      // Keep reading side open until the child is gone so it never writes into a closed pipe mid-answer.
      impl_->child->terminate(impl_->options.shutdown_timeout_s);
    }
    impl_->channel.reset();
  } else if (impl_->child) {
    impl_->child->terminate(impl_->options.shutdown_timeout_s);
  }
}

}  // namespace safeite::ite
