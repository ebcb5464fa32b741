#include "safeite/core/child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <thread>
#include <utility>

#include "safeite/core/error.hpp"

extern char** environ;

namespace safeite {

namespace {

// A descriptor closed when it goes out of scope, unless released.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  int release() { return std::exchange(fd, -1); }
};

[[noreturn]] void throw_errno(const std::string& what, int error) {
  throw IoError(what + ": " + std::strerror(error));
}

// Moves a descriptor to 3 or above (still close-on-exec), so that dup2 onto 0, 1 or 2 in the
// child never meets one of our own descriptors there (a parent started with a closed stdin).
int above_stdio(int fd) {
  if (fd > STDERR_FILENO) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
  const int saved = errno;
  ::close(fd);
  if (moved < 0) throw_errno("cannot move a descriptor for a child process", saved);
  return moved;
}

// One standard stream of the child: the descriptor it gets, and our end of a pipe.
struct StreamEnds {
  Fd child;
  Fd ours;
};

void open_stream(const ChildStream& stream, bool is_input, StreamEnds& ends) {
  switch (stream.kind) {
    case ChildStream::Kind::kInherit:
      return;
    case ChildStream::Kind::kPipe: {
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0) throw_errno("cannot create a pipe for a child process", errno);
      Fd read_end(fds[0]), write_end(fds[1]);
      ends.child.fd = above_stdio(is_input ? read_end.release() : write_end.release());
      ends.ours.fd = above_stdio(is_input ? write_end.release() : read_end.release());
      return;
    }
    case ChildStream::Kind::kNull:
    case ChildStream::Kind::kFile: {
      const std::string path = stream.kind == ChildStream::Kind::kNull ? "/dev/null" : stream.path;
      const int flags = is_input ? O_RDONLY : O_WRONLY | O_CREAT | O_TRUNC;
      const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
      if (fd < 0) throw_errno(path + ": cannot open for a child process", errno);
      ends.child.fd = above_stdio(fd);
      return;
    }
  }
}

// posix_spawn's attributes and file actions, destroyed with the object.
struct SpawnSetup {
  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  SpawnSetup(bool own_group, const std::array<StreamEnds, 3>& ends) {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
    // The child starts with no blocked signal and default SIGPIPE, whatever ours are.
    sigset_t none, pipe_only;
    sigemptyset(&none);
    sigemptyset(&pipe_only);
    sigaddset(&pipe_only, SIGPIPE);
    short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
    if (own_group) flags |= POSIX_SPAWN_SETPGROUP;
    posix_spawnattr_setflags(&attr, flags);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &pipe_only);
    posix_spawnattr_setpgroup(&attr, 0);
    // dup2 onto 0/1/2 clears close-on-exec on the copy; the originals close at exec.
    for (int target = 0; target < 3; ++target) {
      if (ends[target].child.fd >= 0)
        posix_spawn_file_actions_adddup2(&actions, ends[target].child.fd, target);
    }
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

ExitStatus ExitStatus::from_wait_status(int status) {
  if (WIFSIGNALED(status)) return {Kind::kSignaled, WTERMSIG(status)};
  return {Kind::kExited, WIFEXITED(status) ? WEXITSTATUS(status) : 0};
}

ExitStatus ExitStatus::spawn_failed(int error) {
  return {error == ENOENT ? Kind::kNotFound : Kind::kNotStarted, error};
}

std::string ExitStatus::text() const {
  switch (kind_) {
    case Kind::kExited:
      return "exited with status " + std::to_string(code_);
    case Kind::kSignaled:
      return "was killed by signal " + std::to_string(code_) + " (" + ::strsignal(code_) + ")";
    case Kind::kNotFound:
      return "was not found";
    case Kind::kNotStarted:
      break;
  }
  return std::string("could not be started (") + std::strerror(code_) + ")";
}

ChildProcess ChildProcess::spawn(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty() || argv[0].empty()) throw InvalidArgument("ChildProcess: no program to start");
  std::array<StreamEnds, 3> ends;
  open_stream(options.in, true, ends[0]);
  open_stream(options.out, false, ends[1]);
  open_stream(options.err, false, ends[2]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  ChildProcess child;
  child.own_group_ = options.own_process_group;
  const SpawnSetup setup(options.own_process_group, ends);
  // glibc's posix_spawn reports a failed exec (ENOENT, EACCES) as its result.
  const bool bare_name = argv[0].find('/') == std::string::npos;
  const int rc = bare_name
                     ? ::posix_spawnp(&child.pid_, args[0], &setup.actions, &setup.attr, args.data(), environ)
                     : ::posix_spawn(&child.pid_, args[0], &setup.actions, &setup.attr, args.data(), environ);
  if (rc != 0) {
    child.pid_ = -1;
    child.status_ = ExitStatus::spawn_failed(rc);
    return child;  // our pipe ends close with `ends`: a child that never ran has no streams
  }
  child.reaped_ = false;
  child.stdin_fd_ = ends[0].ours.release();
  child.stdout_fd_ = ends[1].ours.release();
  child.stderr_fd_ = ends[2].ours.release();
  return child;
}

ChildProcess ChildProcess::shell(const std::string& command, const ChildOptions& options) {
  if (command.empty()) throw InvalidArgument("ChildProcess: the command line is empty");
  return spawn({"/bin/sh", "-c", command}, options);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept { *this = std::move(other); }

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this == &other) return *this;
  if (!reaped_) terminate(2.0);
  close_pipes();
  pid_ = std::exchange(other.pid_, -1);
  own_group_ = other.own_group_;
  reaped_ = std::exchange(other.reaped_, true);
  status_ = std::exchange(other.status_, std::nullopt);
  stdin_fd_ = std::exchange(other.stdin_fd_, -1);
  stdout_fd_ = std::exchange(other.stdout_fd_, -1);
  stderr_fd_ = std::exchange(other.stderr_fd_, -1);
  return *this;
}

ChildProcess::~ChildProcess() {
  if (!reaped_) terminate(2.0);
  close_pipes();
}

int ChildProcess::release_stdin() { return std::exchange(stdin_fd_, -1); }
int ChildProcess::release_stdout() { return std::exchange(stdout_fd_, -1); }
int ChildProcess::release_stderr() { return std::exchange(stderr_fd_, -1); }

void ChildProcess::close_stdin() {
  if (stdin_fd_ >= 0) ::close(std::exchange(stdin_fd_, -1));
}

void ChildProcess::close_pipes() {
  for (int* fd : {&stdin_fd_, &stdout_fd_, &stderr_fd_}) {
    if (*fd >= 0) ::close(std::exchange(*fd, -1));
  }
}

std::optional<ExitStatus> ChildProcess::wait_until(Clock::time_point deadline) {
  if (reaped_) return status_;
  // Polls with a growing pause (0.5 ms to 20 ms): a child that exits at once is seen at once, and
  // a long wait costs little.
  for (auto pause = std::chrono::microseconds(500);; pause = std::min(2 * pause, decltype(pause)(20000))) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      status_ = ExitStatus::from_wait_status(status);
      reaped_ = true;
      return status_;
    }
    if (r < 0 && errno == ECHILD) {
      // Someone else reaped it (SIGCHLD set to SIG_IGN): gone, with no status to tell.
      status_ = ExitStatus::exited(0);
      reaped_ = true;
      return status_;
    }
    if (r < 0 && errno == EINTR) continue;
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::min<Clock::duration>(pause, deadline - now));
  }
}

std::optional<ExitStatus> ChildProcess::wait_for(double seconds) {
  return wait_until(Clock::now() +
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
}

ExitStatus ChildProcess::wait() {
  if (reaped_) return *status_;
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  status_ = r == pid_ ? ExitStatus::from_wait_status(status) : ExitStatus::exited(0);
  reaped_ = true;
  return *status_;
}

void ChildProcess::kill(int signal) {
  if (reaped_ || pid_ <= 0) return;
  ::kill(own_group_ ? -pid_ : pid_, signal);
}

ExitStatus ChildProcess::terminate(double grace_s) {
  close_pipes();
  if (reaped_) return status_ ? *status_ : ExitStatus::exited(0);
  if (auto s = wait_for(grace_s)) return *s;
  kill(SIGTERM);
  if (auto s = wait_for(0.5)) return *s;
  for (;;) {
    kill(SIGKILL);
    if (auto s = wait_for(1.0)) return *s;
  }
}

void ChildProcess::detach() {
  close_pipes();
  reaped_ = true;
}

ssize_t write_no_sigpipe(int fd, const void* data, std::size_t size) {
  // Block SIGPIPE in this thread for the call and swallow the one the call raised, so that the
  // rest of the program keeps its own SIGPIPE disposition.
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const ssize_t n = ::write(fd, data, size);
  const int saved = errno;
  if (n < 0 && saved == EPIPE) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  errno = saved;
  return n;
}

int write_all_no_sigpipe(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write_no_sigpipe(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EPIPE;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace safeite
