#include "line_channel.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "safeite/core/child_process.hpp"
#include "safeite/core/error.hpp"

namespace safeite::ite::detail {

namespace {

void set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
    throw RobotError(std::string("cannot make a bridge descriptor non-blocking: ") + std::strerror(errno));
  }
}

}  // namespace

int ms_until(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return ms > 1'000'000'000 ? 1'000'000'000 : static_cast<int>(ms);
}

LineChannel::LineChannel(int read_fd, int write_fd, bool is_socket)
    : read_fd_(read_fd), write_fd_(write_fd), is_socket_(is_socket) {
  set_nonblocking(read_fd_);
  if (write_fd_ != read_fd_) set_nonblocking(write_fd_);
}

LineChannel::~LineChannel() { close(); }

LineChannel::Status LineChannel::write_line(const std::string& line, Clock::time_point deadline) {
  if (write_fd_ < 0) return Status::kClosed;
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = is_socket_ ? ::send(write_fd_, data.data() + done, data.size() - done, MSG_NOSIGNAL)
                                 : write_no_sigpipe(write_fd_, data.data() + done, data.size() - done);
    if (n >= 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE || errno == ECONNRESET) return Status::kClosed;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw RobotError(std::string("writing to the bridge failed: ") + std::strerror(errno));
    }
    pollfd p{write_fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, ms_until(deadline));
    if (r < 0 && errno != EINTR) throw RobotError(std::string("poll failed: ") + std::strerror(errno));
    if (r == 0) return Status::kTimeout;
    if (r > 0 && (p.revents & POLLERR) && !(p.revents & POLLOUT)) return Status::kClosed;
  }
  return Status::kOk;
}

LineChannel::Status LineChannel::read_line(std::string* line, Clock::time_point deadline) {
  char chunk[65536];
  for (;;) {
    const auto eol = buffer_.find('\n');
    if (eol != std::string::npos) {
      *line = buffer_.substr(0, eol);
      buffer_.erase(0, eol + 1);
      if (!line->empty() && line->back() == '\r') line->pop_back();
      return Status::kOk;
    }
    if (buffer_.size() > kMaxLine) return Status::kTooLong;
    if (read_fd_ < 0) return Status::kClosed;
    pollfd p{read_fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, ms_until(deadline));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw RobotError(std::string("poll failed: ") + std::strerror(errno));
    }
    if (r == 0) return Status::kTimeout;
    // POLLHUP with data still buffered in the pipe: read() drains it first and returns 0 at the end.
    const ssize_t n = ::read(read_fd_, chunk, sizeof chunk);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
    } else if (n == 0) {
      return Status::kClosed;
    } else if (errno == ECONNRESET) {
      return Status::kClosed;
    } else if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) {
      throw RobotError(std::string("reading from the bridge failed: ") + std::strerror(errno));
    }
  }
}

void LineChannel::close_write() {
  if (write_fd_ < 0) return;
  if (is_socket_) {
    ::shutdown(write_fd_, SHUT_WR);
  } else {
    ::close(write_fd_);
  }
  write_fd_ = -1;
}

void LineChannel::close() {
  if (write_fd_ >= 0 && write_fd_ != read_fd_) ::close(write_fd_);
  if (read_fd_ >= 0) ::close(read_fd_);
  write_fd_ = -1;
  read_fd_ = -1;
}

int connect_tcp(const std::string& host, const std::string& port, double timeout_s) {
  const std::string endpoint = "tcp://" + host + ":" + port;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int gai = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found);
  if (gai != 0) throw RobotError(endpoint + ": cannot resolve host: " + ::gai_strerror(gai));
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  std::string why = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) {
      why = std::strerror(errno);
      continue;
    }
    int err = 0;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      err = errno;
      if (err == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        int r;
        do {
          r = ::poll(&p, 1, ms_until(deadline));
        } while (r < 0 && errno == EINTR);
        if (r == 0) {
          err = ETIMEDOUT;
        } else {
          socklen_t len = sizeof err;
          if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
        }
      }
    }
    if (err == 0) {
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      ::freeaddrinfo(found);
      return fd;
    }
    if (err == ETIMEDOUT) {
      char text[64];
      std::snprintf(text, sizeof text, "no connection within %g s", timeout_s);
      why = text;
    } else {
      why = std::strerror(err);
    }
    ::close(fd);
  }
  ::freeaddrinfo(found);
  throw RobotError(endpoint + ": cannot connect: " + why + " (is the bridge listening?)");
}

}  // namespace safeite::ite::detail
