// run_process (declared in child_process.hpp): a ChildProcess whose pipes one poll() loop feeds
// and drains, so that no amount of input or output can deadlock it.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

#include "safeite/core/child_process.hpp"
#include "safeite/core/error.hpp"

namespace safeite {

namespace {

int ms_until(ChildProcess::Clock::time_point deadline) {
  const auto left = deadline - ChildProcess::Clock::now();
  if (left <= ChildProcess::Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<long long>(ms, 1'000'000'000));
}

[[noreturn]] void throw_errno(const std::string& what, int error) {
  throw IoError(what + ": " + std::strerror(error));
}

}  // namespace

namespace {

// The pipes of run_process: feeds stdin and drains stdout and stderr with one poll() loop.
class Pump {
 public:
  Pump(ChildProcess& child, const std::string& input, ProcessOutput& output)
      : child_(child), input_(input), output_(output) {
    for (int fd : {child.stdin_fd(), child.stdout_fd(), child.stderr_fd()}) {
      if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    }
  }

  // false if `deadline` passed before every stream was done.
  bool run(ChildProcess::Clock::time_point deadline, bool has_deadline) {
    while (child_.stdin_fd() >= 0 || child_.stdout_fd() >= 0 || child_.stderr_fd() >= 0) {
      std::array<pollfd, 3> p{{{child_.stdin_fd(), POLLOUT, 0},
                               {child_.stdout_fd(), POLLIN, 0},
                               {child_.stderr_fd(), POLLIN, 0}}};
      const int r = ::poll(p.data(), p.size(), has_deadline ? ms_until(deadline) : -1);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throw_errno("poll on a child's pipes", errno);
      if (r == 0) return false;
      if (p[0].revents != 0) feed();
      if (p[1].revents != 0) drain(child_.stdout_fd(), output_.out, &ChildProcess::release_stdout);
      if (p[2].revents != 0) drain(child_.stderr_fd(), output_.err, &ChildProcess::release_stderr);
    }
    return true;
  }

 private:
  void feed() {
    const ssize_t n = write_no_sigpipe(child_.stdin_fd(), input_.data() + written_, input_.size() - written_);
    if (n > 0) written_ += static_cast<std::size_t>(n);
    const bool again = n < 0 && (errno == EAGAIN || errno == EINTR);
    if (written_ == input_.size() || (n < 0 && !again)) child_.close_stdin();  // done, or the reader is gone
  }

  void drain(int fd, std::string& sink, int (ChildProcess::*release)()) {
    char chunk[65536];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n > 0) {
      sink.append(chunk, static_cast<std::size_t>(n));
    } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
      ::close((child_.*release)());
    }
  }

  ChildProcess& child_;
  const std::string& input_;
  ProcessOutput& output_;
  std::size_t written_ = 0;
};

}  // namespace

ProcessOutput run_process(const std::vector<std::string>& argv, const RunOptions& options) {
  ChildOptions co;
  co.in = options.input.empty() ? ChildStream::null() : ChildStream::pipe();
  co.out = options.capture_out ? ChildStream::pipe() : ChildStream::inherit();
  co.err = options.capture_err ? ChildStream::pipe() : ChildStream::inherit();
  co.own_process_group = options.own_process_group;
  ChildProcess child = ChildProcess::spawn(argv, co);
  ProcessOutput output;
  if (child.status()) {
    output.status = *child.status();
    return output;
  }
  const bool has_deadline = options.timeout_s > 0;
  const auto deadline =
      ChildProcess::Clock::now() + std::chrono::duration_cast<ChildProcess::Clock::duration>(
                                       std::chrono::duration<double>(options.timeout_s));
  output.timed_out = !Pump(child, options.input, output).run(deadline, has_deadline);
  if (!output.timed_out && has_deadline) output.timed_out = !child.wait_until(deadline);
  if (output.timed_out) child.kill(SIGKILL);
  output.status = child.wait();
  return output;
}

}  // namespace safeite
