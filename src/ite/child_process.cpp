#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "safeite/core/error.hpp"

namespace safeite::ite::detail {

namespace {

// Only async-signal-safe calls between fork() and exec().
[[noreturn]] void exec_child(const char* command, int stdin_read, int stdout_write) {
  // dup2 onto 0/1 clears FD_CLOEXEC on the copies; a pipe end already at 0 or 1
  // keeps its flag, so clear it by hand.
  if (stdin_read == STDIN_FILENO) {
    ::fcntl(stdin_read, F_SETFD, 0);
  } else if (::dup2(stdin_read, STDIN_FILENO) < 0) {
    ::_exit(126);
  }
  if (stdout_write == STDOUT_FILENO) {
    ::fcntl(stdout_write, F_SETFD, 0);
  } else if (::dup2(stdout_write, STDOUT_FILENO) < 0) {
    ::_exit(126);
  }
  ::setpgid(0, 0);
  // The bridge starts with default signal handling whatever ours is.
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  ::execl("/bin/sh", "sh", "-c", command, static_cast<char*>(nullptr));
  ::_exit(127);
}

}  // namespace

ChildProcess::ChildProcess(const std::string& command) {
  if (command.empty()) throw RobotError("bridge command is empty");
  int to_child[2];
  int from_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0) {
    throw RobotError(std::string("cannot create a pipe for the bridge: ") + std::strerror(errno));
  }
  if (::pipe2(from_child, O_CLOEXEC) != 0) {
    const int saved = errno;
    ::close(to_child[0]);
    ::close(to_child[1]);
    throw RobotError(std::string("cannot create a pipe for the bridge: ") + std::strerror(saved));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int saved = errno;
    for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) ::close(fd);
    throw RobotError("cannot start bridge '" + command + "': fork failed: " + std::strerror(saved));
  }
  if (pid == 0) exec_child(command.c_str(), to_child[0], from_child[1]);
  ::setpgid(pid, pid);  // also done in the child; whichever runs first wins the race
  ::close(to_child[0]);
  ::close(from_child[1]);
  pid_ = pid;
  stdin_fd_ = to_child[1];
  stdout_fd_ = from_child[0];
}

ChildProcess::~ChildProcess() { terminate(2.0); }

std::optional<int> ChildProcess::wait_exit(double timeout_s) {
  if (reaped_) return status_;
  if (pid_ < 0) return std::nullopt;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      status_ = status;
      return status_;
    }
    if (r < 0 && errno != EINTR) {
      // ECHILD: someone else reaped it (e.g. SIGCHLD set to SIG_IGN); treat as gone.
      reaped_ = true;
      status_ = 0;
      return status_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ChildProcess::terminate(double grace_s) {
  if (stdin_fd_ >= 0) ::close(std::exchange(stdin_fd_, -1));
  if (stdout_fd_ >= 0) ::close(std::exchange(stdout_fd_, -1));
  if (pid_ < 0 || reaped_) return;
  if (wait_exit(grace_s)) return;
  ::kill(-pid_, SIGTERM);
  if (wait_exit(0.5)) return;
  ::kill(-pid_, SIGKILL);
  while (!wait_exit(1.0)) ::kill(-pid_, SIGKILL);
}

std::string ChildProcess::describe_exit() {
  const auto status = wait_exit(0.0);
  if (!status) return "is still running";
  if (WIFEXITED(*status)) return "exited with status " + std::to_string(WEXITSTATUS(*status));
  if (WIFSIGNALED(*status)) {
    const int sig = WTERMSIG(*status);
    return "was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  return "stopped";
}

}  // namespace safeite::ite::detail
