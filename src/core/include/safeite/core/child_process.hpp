#pragma once
// Child processes: the one way safe-ite starts another program (a robot bridge, a Python script,
// ffmpeg, a browser). A program is started from an argv, without a shell; `/bin/sh -c` is used only
// for a command line the user wrote (the bridge's --robot-cmd). Each standard stream is inherited,
// a pipe, /dev/null or a file. Our pipe ends are close-on-exec, our writes to a child never raise
// SIGPIPE, waits take a deadline, and stopping a child reaches its whole process group. The exit
// status says what happened: "exited with status 3", "was killed by signal 9 (Killed)", "was not
// found". A ChildProcess never leaves a zombie behind (unless detach()ed).
//
//   ChildProcess ffmpeg = ChildProcess::spawn({"ffmpeg", "-i", "-", "out.mp4"},
//                                             {ChildStream::pipe(), ChildStream::null(), log});
//   write_all_no_sigpipe(ffmpeg.stdin_fd(), frame.data(), frame.size());
//   ffmpeg.close_stdin();
//   const ExitStatus status = ffmpeg.wait();   // status.text(): "exited with status 1"

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace safeite {

// How a child ended, or why it never started.
class ExitStatus {
 public:
  enum class Kind { kExited, kSignaled, kNotFound, kNotStarted };

  static ExitStatus from_wait_status(int status);  // a waitpid() status
  static ExitStatus spawn_failed(int error);       // errno of the start; ENOENT is kNotFound
  static ExitStatus exited(int code) { return {Kind::kExited, code}; }

  Kind kind() const { return kind_; }
  // The exit code (kExited), the signal (kSignaled) or the errno of the failed start.
  int code() const { return code_; }
  bool success() const { return kind_ == Kind::kExited && code_ == 0; }
  bool started() const { return kind_ == Kind::kExited || kind_ == Kind::kSignaled; }
  // "exited with status 3", "was killed by signal 9 (Killed)", "was not found",
  // "could not be started (Permission denied)".
  std::string text() const;

 private:
  ExitStatus(Kind kind, int code) : kind_(kind), code_(code) {}
  Kind kind_;
  int code_;
};

// Where one of a child's standard streams goes.
struct ChildStream {
  enum class Kind { kInherit, kPipe, kNull, kFile };
  Kind kind = Kind::kInherit;
  std::string path;  // kFile: created or truncated (stdout, stderr) or read (stdin)

  static ChildStream inherit() { return {}; }
  static ChildStream pipe() { return {Kind::kPipe, {}}; }
  static ChildStream null() { return {Kind::kNull, {}}; }
  static ChildStream file(std::string path) { return {Kind::kFile, std::move(path)}; }
};

struct ChildOptions {
  ChildStream in, out, err;
  // A process group of its own, so that stopping the child reaches everything it started (a
  // shell's children). Off for helpers run in the foreground (scripts, ffmpeg): they stay in our
  // group, so that a Ctrl-C at the terminal stops them with us.
  bool own_process_group = true;
};

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts argv[0] (a path, or a bare name looked up on PATH) with argv. A program that cannot be
  // started is not an exception: its status() is kNotFound or kNotStarted at once. Throws IoError
  // if a pipe or a redirection file cannot be made, InvalidArgument if argv is empty.
  static ChildProcess spawn(const std::vector<std::string>& argv, const ChildOptions& options = {});
  // `/bin/sh -c COMMAND`: only for a command line the user gave. InvalidArgument if it is empty.
  static ChildProcess shell(const std::string& command, const ChildOptions& options = {});

  // No child (a member to be assigned a spawned one).
  ChildProcess() = default;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  // terminate(2.0) unless the child was reaped or detached.
  ~ChildProcess();

  // The child's process id (kept after it is reaped), or -1 if it never started.
  pid_t pid() const { return pid_; }
  // Our ends of the pipes (-1 when not a pipe); release_*() hands one over (the caller closes it).
  int stdin_fd() const { return stdin_fd_; }
  int stdout_fd() const { return stdout_fd_; }
  int stderr_fd() const { return stderr_fd_; }
  int release_stdin();
  int release_stdout();
  int release_stderr();
  // Closes our end of stdin: the child reads end of input.
  void close_stdin();

  // The status once the child is reaped (at once for one that never started).
  const std::optional<ExitStatus>& status() const { return status_; }
  // Waits until `deadline` for the child to exit and reaps it; nullopt if it still runs.
  std::optional<ExitStatus> wait_until(Clock::time_point deadline);
  std::optional<ExitStatus> wait_for(double seconds);
  ExitStatus wait();
  // Sends `signal` to the child's process group (to the child alone without a group of its own).
  void kill(int signal);
  // Closes our pipe ends, waits `grace_s` for a voluntary exit, then SIGTERM, 0.5 s later SIGKILL;
  // always reaps.
  ExitStatus terminate(double grace_s);
  // Forgets the child: it is neither stopped nor waited for (a browser opened for the user).
  void detach();

 private:
  void close_pipes();

  pid_t pid_ = -1;
  bool own_group_ = false;
  bool reaped_ = true;
  std::optional<ExitStatus> status_;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
};

// write() that never raises SIGPIPE: a reader that is gone gives -1 with errno EPIPE. For blocking
// and non-blocking descriptors alike; EINTR is returned to the caller as write() does.
ssize_t write_no_sigpipe(int fd, const void* data, std::size_t size);
// Writes all of `data` to a blocking descriptor, retrying after EINTR; 0, or the errno that
// stopped it (EPIPE: the reader is gone).
int write_all_no_sigpipe(int fd, const void* data, std::size_t size);

// What a program printed, and how it ended.
struct ProcessOutput {
  ExitStatus status = ExitStatus::exited(0);
  std::string out, err;    // captured stdout and stderr ("" when not captured)
  bool timed_out = false;  // the deadline passed: the child's group was killed
};

struct RunOptions {
  std::string input;              // written to its stdin, then closed (stdin is /dev/null if empty)
  bool capture_out = true;        // otherwise inherited
  bool capture_err = true;        // otherwise inherited
  double timeout_s = 0.0;         // 0: no deadline
  bool own_process_group = true;  // see ChildOptions
};

// Runs argv to its end, feeding `input` and reading stdout and stderr at the same time (so that no
// amount of output can deadlock it). Throws as ChildProcess::spawn.
ProcessOutput run_process(const std::vector<std::string>& argv, const RunOptions& options = {});

}  // namespace safeite
