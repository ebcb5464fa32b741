#pragma once
// Running the safe-ite binary from tests: fork/exec with stdout and stderr captured to files, an
// optional timeout, and files snapshots (name -> bytes) to prove that a failed command left no
// half-written output behind.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace safeite::testing {

inline std::string safeite_binary() { return std::string(SAFEITE_BINARY_DIR) + "/apps/safe-ite"; }

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Starts `safe-ite args...` in `cwd` with stdout/stderr to the given files; returns its pid.
inline pid_t spawn_safeite(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                           const std::filesystem::path& out, const std::filesystem::path& err) {
  const std::string bin = safeite_binary();
  std::vector<std::string> argv_s = {bin};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const int in_fd = open("/dev/null", O_RDONLY);
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) _exit(127);
    dup2(in_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

struct RunResult {
  int exit_code = -1;  // -1 if killed by a signal
  int signal = 0;
  bool timed_out = false;
  std::string out, err;
};

// Waits for `pid`; kills it (SIGKILL) after `timeout_s`.
inline RunResult wait_safeite(pid_t pid, double timeout_s, const std::filesystem::path& out,
                              const std::filesystem::path& err) {
  RunResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Runs safe-ite to completion (at most `timeout_s`), capturing into files under `capture_dir`.
inline RunResult run_safeite(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                             const std::filesystem::path& capture_dir, double timeout_s = 60.0) {
  const auto out = capture_dir / "stdout.txt";
  const auto err = capture_dir / "stderr.txt";
  return wait_safeite(spawn_safeite(cwd, args, out, err), timeout_s, out, err);
}

// Every regular file under `dir` (relative path -> content).
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
  }
  return files;
}

// A fresh, empty directory under the test's binary dir.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(SAFEITE_BINARY_DIR) / "tests" / "bad_inputs" / "work" /
                   (name + "." + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace safeite::testing
