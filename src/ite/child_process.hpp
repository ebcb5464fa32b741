#pragma once
// Private to src/ite: a bridge child process, `/bin/sh -c COMMAND` with pipes
// to its stdin and stdout (stderr is shared with ours), in its own process
// group so that cleanup reaches whatever the shell started. Never leaves a zombie.

#include <optional>
#include <string>
#include <utility>

namespace safeite::ite::detail {

class ChildProcess {
 public:
  // Starts the command; throws RobotError if the process cannot be created.
  explicit ChildProcess(const std::string& command);
  // Same as terminate(2.0).
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int pid() const { return pid_; }
  // Our ends of the pipes; release_*() hands them over (the caller closes them).
  int release_stdin() { return std::exchange(stdin_fd_, -1); }
  int release_stdout() { return std::exchange(stdout_fd_, -1); }

  // Waits up to `timeout_s` for the process to exit; returns its wait status
  // (reaped), or nullopt if it is still running.
  std::optional<int> wait_exit(double timeout_s);
  // Closes our pipe ends if still held, waits `grace_s` for a voluntary exit,
  // then SIGTERM to the group, then SIGKILL; always reaps.
  void terminate(double grace_s);

  // "exited with status 3", "was killed by signal 9 (Killed)", or "is still running".
  std::string describe_exit();

 private:
  int pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
};

}  // namespace safeite::ite::detail
