#pragma once
// Private to src/ite: a line-oriented, deadline-bounded channel over a pipe
// pair or a socket, built on poll() so that no read or write can hang. Reports
// end-of-stream and timeouts as statuses so the caller can name the cause
// (which trial, how the process died).

#include <chrono>
#include <cstddef>
#include <string>

namespace safeite::ite::detail {

using Clock = std::chrono::steady_clock;

class LineChannel {
 public:
  enum class Status { kOk, kClosed, kTimeout, kTooLong };

  // Takes ownership of the descriptors (the same fd twice for a socket).
  LineChannel(int read_fd, int write_fd, bool is_socket);
  ~LineChannel();
  LineChannel(const LineChannel&) = delete;
  LineChannel& operator=(const LineChannel&) = delete;

  // Writes `line` plus '\n' before `deadline`. kClosed if the other end is gone
  // (EPIPE/ECONNRESET; never raises SIGPIPE). Throws RobotError on other errors.
  Status write_line(const std::string& line, Clock::time_point deadline);
  // Reads one line (without '\n', a trailing '\r' removed) before `deadline`.
  // kClosed at end of stream (`partial_line()` tells whether it cut a line);
  // kTooLong if more than kMaxLine bytes arrive without a newline.
  Status read_line(std::string* line, Clock::time_point deadline);
  bool partial_line() const { return !buffer_.empty(); }

  // Signals end of input to the other side (closes the pipe / shuts the socket's write half).
  void close_write();
  void close();

  static constexpr std::size_t kMaxLine = 1 << 20;

 private:
  int read_fd_ = -1;
  int write_fd_ = -1;
  bool is_socket_ = false;
  std::string buffer_;
};

// Connects to "HOST:PORT" (HOST may be "[v6addr]") within `timeout_s`; returns
// the socket. Throws RobotError naming the endpoint on failure.
int connect_tcp(const std::string& host, const std::string& port, double timeout_s);

// Milliseconds left until `deadline`, rounded up, at least 0 (for poll()).
int ms_until(Clock::time_point deadline);

}  // namespace safeite::ite::detail
