// BridgeRobot end to end: the example bridge over a pipe and over TCP, and
// every fault a bridge can commit, each with a short timeout.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "safeite/core/error.hpp"
#include "safeite/ite/bridge_robot.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::ite;

namespace {

const std::string kBridge = std::string(SAFEITE_ITE_PYTHON) + " " + SAFEITE_ITE_EXAMPLE_BRIDGE;

TrialRequest request(int trial, std::size_t n_params = 3) {
  TrialRequest r;
  r.trial = trial;
  r.cell = 10 * trial;
  r.params.assign(n_params, 0.5);
  r.descriptor = {0.25, 0.5, 0.75, 1.0, 0.4};
  return r;
}

BridgeOptions fast(std::size_t safety_count = 1) {
  BridgeOptions o;
  o.safety_count = safety_count;
  o.timeout_s = 0.3;
  o.connect_timeout_s = 0.5;
  o.shutdown_timeout_s = 0.2;
  return o;
}

// The message of the RobotError that executing one trial on `command` raises.
std::string fault_of(const std::string& command, const BridgeOptions& options = fast(),
                     const TrialRequest& req = request(1)) {
  auto robot = BridgeRobot::spawn(command, options);
  try {
    robot->execute(req);
  } catch (const RobotError& e) {
    return e.what();
  }
  return "(no error)";
}

bool reaped(int pid) { return ::waitpid(pid, nullptr, WNOHANG) < 0 && errno == ECHILD; }

// Waits (at most 10 s) until a child of this process has exited, and leaves it unreaped
// (WNOWAIT): the robot that started it still collects its exit status.
bool a_child_exited() {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    siginfo_t info{};
    if (::waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// Reads from `fd` until the peer closes the connection.
void read_until_closed(int fd) {
  char buf[256];
  while (::read(fd, buf, sizeof buf) > 0) {
  }
}

// A loopback TCP server on a free port running `handler(client_fd)` for one client.
class OneShotServer {
 public:
  explicit OneShotServer(std::function<void(int)> handler) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    EXPECT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(listen_fd_, 1), 0);
    socklen_t len = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this, handler] {
      const int client = ::accept(listen_fd_, nullptr, nullptr);
      if (client >= 0) {
        handler(client);
        ::close(client);
      }
    });
  }
  ~OneShotServer() {
    ::shutdown(listen_fd_, SHUT_RDWR);
    thread_.join();
    ::close(listen_fd_);
  }
  std::string endpoint() const { return "tcp://127.0.0.1:" + std::to_string(port_); }

 private:
  int listen_fd_ = -1;
  int port_ = 0;
  std::thread thread_;
};

std::string read_request_line(int fd) {
  std::string line;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

void send_text(int fd, const std::string& text) { ::send(fd, text.data(), text.size(), MSG_NOSIGNAL); }

// The example bridge in TCP mode, as a separate process.
class TcpBridgeProcess {
 public:
  TcpBridgeProcess() {
    dir_ = fs::temp_directory_path() / ("safeite_tcp_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const std::string port_file = (dir_ / "port").string();
    const std::string command =
        "exec " + kBridge + " --tcp 0 --once --safety-count 2 --port-file " + port_file;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // The bridge writes the file atomically once it listens: wait for it, not for a fixed time.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!fs::exists(port_file) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream(port_file) >> port_;
    if (port_ == 0) ADD_FAILURE() << "the TCP bridge wrote no port into " << port_file << " within 30 s";
  }
  ~TcpBridgeProcess() {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    fs::remove_all(dir_);
  }
  std::string endpoint() const { return "tcp://127.0.0.1:" + std::to_string(port_); }
  int port() const { return port_; }

 private:
  fs::path dir_;
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace

TEST(BridgeRobot, ExampleBridgeOverPipes) {
  BridgeOptions options = fast(2);
  options.timeout_s = 10.0;  // python start-up on a loaded machine
  auto robot = BridgeRobot::spawn(kBridge + " --safety-count 2 --robot-name testbot", options);
  const int pid = robot->process_id();
  EXPECT_GT(pid, 0);
  for (int t = 1; t <= 3; ++t) {
    const Observation obs = robot->execute(request(t));
    EXPECT_TRUE(obs.ok) << obs.message;
    EXPECT_GT(obs.speed, 0.0);
    EXPECT_LT(obs.speed, 1.0);
    ASSERT_EQ(obs.safety.size(), 2u);
    EXPECT_GT(obs.safety[0], 1.0);
    EXPECT_GE(obs.wall_time, 0.0);
  }
  ASSERT_TRUE(robot->hello().has_value());
  EXPECT_EQ(robot->hello()->robot, "testbot");
  EXPECT_NE(robot->name().find("(robot testbot)"), std::string::npos) << robot->name();
  robot->close();
  EXPECT_TRUE(reaped(pid));
}

// The example bridge answers re-validation requests: the gait again, fresh made-up noise, the key
// echoed; a bridge that ignores the key (a shell line that answers anything) is answered correctly too.
TEST(BridgeRobot, ReRunsOfTheExampleBridgeAndOfABridgeThatIgnoresThem) {
  BridgeOptions options = fast();
  options.timeout_s = 10.0;
  auto robot = BridgeRobot::spawn(kBridge + " --quiet", options);
  const Observation trial = robot->execute(request(4));
  const Observation first = robot->rerun(RerunRequest{1, 2, true, request(4)});
  const Observation second = robot->rerun(RerunRequest{2, 2, true, request(4)});
  for (const Observation* o : {&trial, &first, &second}) {
    EXPECT_TRUE(o->ok) << o->message;
    EXPECT_EQ(o->safety.size(), 1u);
  }
  EXPECT_NE(first.speed, trial.speed) << "a re-run draws its own noise";
  EXPECT_NE(first.speed, second.speed);
  EXPECT_THROW(robot->rerun(RerunRequest{2, 2, false, request(4)}), InvalidArgument);
  robot->close();

  auto ignoring = BridgeRobot::spawn(
      "while read line; do echo '{\"trial\": 4, \"speed\": 0.1, \"safety\": [1.2], \"ok\": true}'; done",
      fast());
  const Observation o = ignoring->rerun(RerunRequest{1, 1, true, request(4)});
  EXPECT_TRUE(o.ok);
  EXPECT_DOUBLE_EQ(o.speed, 0.1);
  auto wrong = BridgeRobot::spawn(
      "while read line; do echo '{\"revalidation\": 3, \"speed\": 0.1, \"safety\": [1.2], \"ok\": true}'; "
      "done",
      fast());
  try {
    wrong->rerun(RerunRequest{1, 1, true, request(4)});
    FAIL() << "an answer to another re-run";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("re-run 1 (trial 4's gait): answer is for re-run 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(BridgeRobot, ExampleBridgeWithoutHello) {
  BridgeOptions options = fast();
  options.timeout_s = 10.0;
  auto robot = BridgeRobot::open(kBridge + " --no-hello", options);
  const Observation obs = robot->execute(request(1));
  EXPECT_TRUE(obs.ok);
  EXPECT_FALSE(robot->hello().has_value());
}

TEST(BridgeRobot, ExampleBridgeOverTcp) {
  TcpBridgeProcess bridge;
  ASSERT_GT(bridge.port(), 0) << "the example bridge did not report its port";
  BridgeOptions options = fast(2);
  options.timeout_s = 10.0;
  auto robot = BridgeRobot::open(bridge.endpoint(), options);
  EXPECT_EQ(robot->process_id(), -1);
  for (int t = 1; t <= 3; ++t) {
    const Observation obs = robot->execute(request(t));
    EXPECT_TRUE(obs.ok) << obs.message;
    EXPECT_EQ(obs.safety.size(), 2u);
  }
  EXPECT_TRUE(robot->hello().has_value());
  EXPECT_NE(robot->name().find("tcp://127.0.0.1:"), std::string::npos);
}

TEST(BridgeRobot, NeverAnsweringIsATimeoutAndTheChildIsKilled) {
  auto robot = BridgeRobot::spawn("sleep 30", fast());
  const int pid = robot->process_id();
  try {
    robot->execute(request(4));
    FAIL() << "expected a timeout";
  } catch (const RobotError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("trial 4: no answer within 0.3 s"), std::string::npos) << what;
    EXPECT_NE(what.find("bridge 'sleep 30'"), std::string::npos) << what;
  }
  // Out of step now: later trials fail at once, naming the first error.
  try {
    robot->execute(request(5));
    FAIL() << "expected an error";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("out of step after an earlier error"), std::string::npos)
        << e.what();
  }
  robot.reset();
  EXPECT_TRUE(reaped(pid)) << "no zombie left behind";
}

TEST(BridgeRobot, GarbageIsReported) {
  const std::string what = fault_of("read l; echo 'starting robot'; sleep 1");
  EXPECT_NE(what.find("trial 1: answer is not JSON"), std::string::npos) << what;
  EXPECT_NE(what.find("stderr"), std::string::npos) << what;
}

TEST(BridgeRobot, UnusableValuesFailTheTrialAndTheSessionGoesOn) {
  auto robot = BridgeRobot::spawn(R"(read l; echo '{"speed": NaN, "safety": [1], "ok": true}'; )"
                                  R"(read l; echo '{"speed": "fast", "safety": [1], "ok": true}'; )"
                                  R"(read l; echo '{"speed": 0.2, "safety": [1.5], "ok": true}'; read l)",
                                  fast());
  const Observation nan = robot->execute(request(1));
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.message.find(R"({"speed": NaN, "safety": [1], "ok": true})"), std::string::npos)
      << nan.message;
  const Observation text = robot->execute(request(2));
  EXPECT_FALSE(text.ok);
  EXPECT_NE(text.message.find("\"speed\" must be a number"), std::string::npos) << text.message;
  const Observation good = robot->execute(request(3));
  EXPECT_TRUE(good.ok);
  EXPECT_DOUBLE_EQ(good.speed, 0.2);
}

TEST(BridgeRobot, MissingKeysAreReported) {
  EXPECT_NE(fault_of(R"(read l; echo '{"speed": 0.1, "ok": true}')").find("no \"safety\" key"),
            std::string::npos);
  EXPECT_NE(fault_of(R"(read l; echo '{"speed": 0.1, "safety": [1]}')").find("no \"ok\" key"),
            std::string::npos);
  EXPECT_NE(fault_of(R"(read l; echo '{"speed": 0.1, "safety": [1], "ok": true}')", fast(2))
                .find("\"safety\" has 1 values, expected 2"),
            std::string::npos);
}

TEST(BridgeRobot, OkFalseIsSurfacedNotThrown) {
  auto robot =
      BridgeRobot::spawn(R"(read l; echo '{"ok": false, "message": "operator abort"}'; read l)", fast());
  const Observation obs = robot->execute(request(1));
  EXPECT_FALSE(obs.ok);
  EXPECT_EQ(obs.message, "operator abort");
}

TEST(BridgeRobot, ProcessExitingEarlyIsReported) {
  std::string what = fault_of("read l; exit 3");
  EXPECT_NE(what.find("trial 1: no answer: the bridge process exited with status 3"), std::string::npos)
      << what;
  what = fault_of("read l; kill -9 $$");
  EXPECT_NE(what.find("killed by signal 9"), std::string::npos) << what;
  what = fault_of(R"(read l; printf '{"speed": 0.1'; exit 0)");
  EXPECT_NE(what.find("in the middle of its answer line"), std::string::npos) << what;
}

TEST(BridgeRobot, DeadProcessDoesNotRaiseSigpipe) {
  // The bridge is gone before the request is written: the write gets EPIPE, which
  // must become a RobotError, not a SIGPIPE that kills the test binary.
  auto robot = BridgeRobot::spawn("exit 5", fast());
  ASSERT_TRUE(a_child_exited());
  try {
    robot->execute(request(2, 200000));  // bigger than a pipe buffer
    FAIL() << "expected an error";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("exited with status 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("trial 2"), std::string::npos) << e.what();
  }
}

TEST(BridgeRobot, BridgeNotReadingIsAWriteTimeout) {
  const std::string what = fault_of("sleep 30", fast(), request(1, 200000));
  EXPECT_NE(what.find("did not read the request within 0.3 s"), std::string::npos) << what;
}

TEST(BridgeRobot, OutOfStepAnswerIsReported) {
  const std::string what =
      fault_of(R"(read l; echo '{"trial": 7, "speed": 0.1, "safety": [1], "ok": true}')");
  EXPECT_NE(what.find("answer is for trial 7, expected 1"), std::string::npos) << what;
}

TEST(BridgeRobot, UnsupportedHelloIsReported) {
  const std::string what = fault_of(R"(echo '{"hello": "x", "protocol": 9}'; read l)");
  EXPECT_NE(what.find("protocol 9"), std::string::npos) << what;
}

TEST(BridgeRobot, ClosedSocketIsReported) {
  OneShotServer server([](int fd) { read_request_line(fd); });
  auto robot = BridgeRobot::connect(server.endpoint(), fast());
  try {
    robot->execute(request(6));
    FAIL() << "expected an error";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("trial 6: no answer: the robot closed the connection"),
              std::string::npos)
        << e.what();
  }
}

TEST(BridgeRobot, SilentSocketIsATimeout) {
  OneShotServer server([](int fd) {
    read_request_line(fd);
    read_until_closed(fd);  // silent until the robot gives up and closes
  });
  auto robot = BridgeRobot::connect(server.endpoint(), fast());
  try {
    robot->execute(request(1));
    FAIL() << "expected a timeout";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("no answer within 0.3 s"), std::string::npos) << e.what();
  }
}

TEST(BridgeRobot, TcpAnswerAfterHello) {
  OneShotServer server([](int fd) {
    send_text(fd, "{\"hello\": \"safe-ite-bridge\", \"protocol\": 1, \"robot\": \"tcpbot\"}\n");
    read_request_line(fd);
    send_text(fd, "{\"speed\": 0.2, \"safety\": 1.1, \"ok\": true}\r\n");
    read_request_line(fd);
  });
  auto robot = BridgeRobot::connect(server.endpoint(), fast());
  const Observation obs = robot->execute(request(1));
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.2);
  EXPECT_EQ(robot->hello()->robot, "tcpbot");
}

TEST(BridgeRobot, RefusedConnectionAndBadEndpoints) {
  int port = 0;
  {
    OneShotServer server([](int) {});
    port = std::stoi(server.endpoint().substr(std::string("tcp://127.0.0.1:").size()));
    // Connect once so the server thread ends, then the port is closed.
    auto robot = BridgeRobot::connect(server.endpoint(), fast());
  }
  try {
    BridgeRobot::connect("tcp://127.0.0.1:" + std::to_string(port), fast());
    FAIL() << "expected a refused connection";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BridgeRobot::connect("tcp://localhost", fast()), InvalidArgument);
  EXPECT_THROW(BridgeRobot::connect("tcp://localhost:99999", fast()), InvalidArgument);
  EXPECT_THROW(BridgeRobot::connect("localhost:80", fast()), InvalidArgument);
  BridgeOptions bad = fast();
  bad.timeout_s = 0.0;
  EXPECT_THROW(BridgeRobot::spawn("cat", bad), InvalidArgument);
  bad = fast();
  bad.safety_count = 0;
  EXPECT_THROW(BridgeRobot::spawn("cat", bad), InvalidArgument);
}
