// ChildProcess and run_process: exit codes, signals, a missing program, deadlines, the process
// group, close-on-exec descriptors, SIGPIPE-safe writes and large outputs without deadlock.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "safeite/core/child_process.hpp"
#include "safeite/core/error.hpp"

namespace safeite {
namespace {

using Kind = ExitStatus::Kind;

ExitStatus shell_status(const std::string& command) { return ChildProcess::shell(command).wait(); }

// True once `pid` is gone or a zombie (no longer running), polled for up to 10 s.
bool stops_running(pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;
    const auto close = line.rfind(')');
    if (close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z') return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(ExitStatus, SaysHowTheChildEnded) {
  const ExitStatus three = shell_status("exit 3");
  EXPECT_EQ(three.kind(), Kind::kExited);
  EXPECT_EQ(three.code(), 3);
  EXPECT_FALSE(three.success());
  EXPECT_EQ(three.text(), "exited with status 3");
  EXPECT_TRUE(shell_status("exit 0").success());

  const ExitStatus killed = shell_status("kill -9 $$");
  EXPECT_EQ(killed.kind(), Kind::kSignaled);
  EXPECT_EQ(killed.code(), 9);
  EXPECT_EQ(killed.text(), "was killed by signal 9 (Killed)");
}

TEST(ChildProcess, AMissingProgramIsAStatusNotACrash) {
  for (const char* program : {"/nonexistent/safeite-no-such-program", "safeite-no-such-program"}) {
    ChildProcess child = ChildProcess::spawn({program, "--help"});
    ASSERT_TRUE(child.status().has_value()) << program;
    EXPECT_EQ(child.status()->kind(), Kind::kNotFound) << program;
    EXPECT_EQ(child.status()->text(), "was not found");
    EXPECT_EQ(child.pid(), -1);
    EXPECT_EQ(child.wait().kind(), Kind::kNotFound);
  }
  // A file that is not executable starts nothing either, and says why.
  const std::string plain = ::testing::TempDir() + "/safeite_not_executable";
  std::ofstream(plain) << "#!/bin/sh\n";
  ::chmod(plain.c_str(), 0644);
  const auto status = ChildProcess::spawn({plain}).status();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->kind(), Kind::kNotStarted);
  EXPECT_NE(status->text().find("Permission denied"), std::string::npos) << status->text();
  EXPECT_THROW(ChildProcess::spawn({}), InvalidArgument);
  EXPECT_THROW(ChildProcess::shell(""), InvalidArgument);
}

TEST(ChildProcess, ArgumentsReachTheProgramAsTheyAreWithoutAShell) {
  const ProcessOutput r = run_process({"/bin/echo", "a b", "'quoted'", "$HOME", ";", "*"});
  EXPECT_TRUE(r.status.success()) << r.status.text();
  EXPECT_EQ(r.out, "a b 'quoted' $HOME ; *\n");
}

TEST(ChildProcess, WaitHasADeadlineAndTerminateStopsTheChild) {
  ChildProcess child = ChildProcess::spawn({"sleep", "30"});
  ASSERT_GT(child.pid(), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(child.wait_for(0.05).has_value()) << "still running";
  const ExitStatus status = child.terminate(0.0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(status.kind(), Kind::kSignaled);
  EXPECT_EQ(status.code(), SIGTERM);
  EXPECT_EQ(child.status()->code(), SIGTERM);
}

TEST(ChildProcess, StoppingReachesTheWholeProcessGroup) {
  ChildOptions options;
  options.out = ChildStream::pipe();
  ChildProcess child = ChildProcess::shell("sleep 30 & echo $!; wait", options);
  std::string pid_text;
  char c = 0;
  while (::read(child.stdout_fd(), &c, 1) == 1 && c != '\n') pid_text += c;
  const pid_t grandchild = static_cast<pid_t>(std::stoi(pid_text));
  EXPECT_EQ(::getpgid(grandchild), child.pid()) << "the shell's children share its group";
  child.terminate(0.0);
  EXPECT_TRUE(stops_running(grandchild)) << "the shell's child outlived the group's SIGTERM";
}

TEST(ChildProcess, OurPipeEndsAreNotInheritedByOtherChildren) {
  ChildOptions options;
  options.in = ChildStream::pipe();
  ChildProcess holder = ChildProcess::spawn({"cat"}, options);
  const int fd = holder.stdin_fd();
  ASSERT_GE(fd, 3);
  const std::string test = "[ -e /proc/$$/fd/" + std::to_string(fd) + " ] && echo open || echo closed";
  EXPECT_EQ(run_process({"/bin/sh", "-c", test}).out, "closed\n");
  holder.close_stdin();
  EXPECT_TRUE(holder.wait().success());
}

TEST(ChildProcess, WritingToAChildThatIsGoneIsEpipeNotSigpipe) {
  ChildOptions options;
  options.in = ChildStream::pipe();
  ChildProcess child = ChildProcess::spawn({"true"}, options);
  EXPECT_TRUE(child.wait().success());
  const std::string data(1 << 20, 'x');  // more than a pipe holds
  EXPECT_EQ(write_all_no_sigpipe(child.stdin_fd(), data.data(), data.size()), EPIPE);
}

TEST(ChildProcess, TheChildGetsDefaultSigpipeWhateverOursIs) {
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  const ProcessOutput r = run_process({"/bin/sh", "-c", "grep SigIgn /proc/$$/status"});
  ::sigaction(SIGPIPE, &old, nullptr);
  ASSERT_EQ(r.out.rfind("SigIgn:", 0), 0u) << r.out;
  const unsigned long long ignored = std::stoull(r.out.substr(7), nullptr, 16);
  EXPECT_EQ(ignored & (1ull << (SIGPIPE - 1)), 0u) << r.out;
}

TEST(RunProcess, LargeOutputsOnBothStreamsDoNotDeadlock) {
  const ProcessOutput r =
      run_process({"/bin/sh", "-c", "head -c 3000000 /dev/zero; head -c 2000000 /dev/zero >&2; exit 4"});
  EXPECT_EQ(r.out.size(), 3000000u);
  EXPECT_EQ(r.err.size(), 2000000u);
  EXPECT_EQ(r.status.code(), 4);
  EXPECT_FALSE(r.timed_out);
}

TEST(RunProcess, ALargeInputIsFedWhileTheOutputIsRead) {
  RunOptions options;
  options.input.assign(4 << 20, 'y');
  options.timeout_s = 60;
  const ProcessOutput r = run_process({"cat"}, options);
  EXPECT_TRUE(r.status.success()) << r.status.text();
  EXPECT_EQ(r.out, options.input);
}

TEST(RunProcess, TheDeadlineKillsTheChild) {
  RunOptions options;
  options.timeout_s = 0.2;
  const auto start = std::chrono::steady_clock::now();
  const ProcessOutput r = run_process({"/bin/sh", "-c", "echo started; sleep 30"}, options);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.status.kind(), Kind::kSignaled);
  EXPECT_EQ(r.status.code(), SIGKILL);
  EXPECT_EQ(r.out, "started\n");
}

TEST(RunProcess, AMissingProgramIsReportedInTheStatus) {
  const ProcessOutput r = run_process({"/nonexistent/program"});
  EXPECT_EQ(r.status.kind(), Kind::kNotFound);
  EXPECT_FALSE(r.timed_out);
}

}  // namespace
}  // namespace safeite
