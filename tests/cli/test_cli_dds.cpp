// `adapt --robot-mode dds` against `serve-robot --dds`, two processes on a private loopback DDS
// domain: the trials equal --robot-mode sim's for the same map, damage and seed; a robot that
// stops mid-run leaves a log that --resume finishes; no robot is a clear error.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "dds/dds_fixture.hpp"
#include "safeite/core/child_process.hpp"

using namespace cli;

namespace {

class CliDds : public Cli {
 protected:
  void SetUp() override { dds_test::use_loopback(); }

  // serve-robot in the background, its stderr in `dir`/serve.txt.
  safeite::ChildProcess serve(const fs::path& dir, int domain, const std::vector<std::string>& more) {
    std::vector<std::string> argv = {
        kBin,    "serve-robot", "--dds", "--map",        map_.string(),         "--damage",
        kDamage, "--seed",      "5",     "--dds-domain", std::to_string(domain)};
    argv.insert(argv.end(), more.begin(), more.end());
    safeite::ChildOptions o;
    o.in = safeite::ChildStream::null();
    o.out = safeite::ChildStream::null();
    o.err = safeite::ChildStream::file((dir / "serve.txt").string());
    return safeite::ChildProcess::spawn(argv, o);
  }
  std::string adapt(const fs::path& log) const {
    return kBin + " adapt --map " + map_.string() + " --algo site --damage " + kDamage +
           " --trials 6 --seed 5 --revalidate 2 --json --log " + log.string();
  }
  // The trial and re-run lines, without their times.
  static std::vector<nlohmann::json> trials_of(const fs::path& log) {
    std::vector<nlohmann::json> out;
    for (nlohmann::json line : read_lines(log)) {
      if (line["type"] != "trial" && line["type"] != "revalidation") continue;
      line.erase("wall_time");
      out.push_back(line);
    }
    return out;
  }
  static inline const std::string kDamage = "locked_hip";
  int domain(int k) const { return (dds_test::private_domain() + 7 * k) % 230 + 1; }
};

}  // namespace

TEST_F(CliDds, TrialsEqualTheSimulatedRobotsAndAStoppedRobotResumes) {
  const auto d = fresh("dds_equal");
  const auto sim = run(adapt(d / "sim.jsonl") + " --robot-mode sim --revalidate-noise-free 0", d);
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto reference = trials_of(d / "sim.jsonl");
  ASSERT_EQ(reference.size(), 8u) << "6 trials and 2 re-runs";

  {
    safeite::ChildProcess robot = serve(d, domain(1), {"--one-session"});
    const auto r =
        run(adapt(d / "dds.jsonl") + " --robot-mode dds --dds-domain " + std::to_string(domain(1)), d);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto status = robot.wait_for(30);
    ASSERT_TRUE(status.has_value()) << "serve-robot --one-session did not end after its adapter left";
    EXPECT_TRUE(status->success()) << status->text() << ": "
                                   << safeite::io::read_file((d / "serve.txt").string());
    EXPECT_EQ(trials_of(d / "dds.jsonl"), reference);
    const auto header = read_lines(d / "dds.jsonl").front();
    EXPECT_EQ(header["config"]["robot"]["mode"], "dds") << header.dump();
    EXPECT_EQ(header["config"]["robot"]["domain"], domain(1));
  }

  // A robot that stops after 3 trials: the run fails naming it, with those trials in the log; a
  // robot back on the domain and --resume finish the same trials as the simulated robot.
  const std::string dds = adapt(d / "cut.jsonl") + " --robot-mode dds --connect-timeout 1 --dds-domain " +
                          std::to_string(domain(2));
  {
    safeite::ChildProcess robot = serve(d, domain(2), {"--max-requests", "3", "--quiet"});
    const auto r = run(dds, d);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("trial 4: "), std::string::npos) << r.err;
    EXPECT_TRUE(r.err.find("the robot left DDS domain") != std::string::npos ||
                r.err.find("no robot on DDS domain") != std::string::npos)
        << r.err;
    ASSERT_TRUE(robot.wait_for(30).has_value());
    EXPECT_EQ(trials_of(d / "cut.jsonl").size(), 3u);
  }
  {
    safeite::ChildProcess robot = serve(d, domain(2), {"--one-session", "--quiet"});
    const auto r = run(dds + " --resume", d);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(trials_of(d / "cut.jsonl"), reference);
    EXPECT_TRUE(robot.wait_for(30).has_value());
  }
}

TEST_F(CliDds, NoRobotOnTheDomainIsAClearErrorAndBadValuesAreRefused) {
  const auto d = fresh("dds_errors");
  const auto r = run(adapt(d / "none.jsonl") + " --robot-mode dds --connect-timeout 0.5 --dds-domain " +
                         std::to_string(domain(3)),
                     d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("trial 1: no robot on DDS domain " + std::to_string(domain(3))), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("serve-robot --dds"), std::string::npos) << r.err;

  const auto big = run(adapt(d / "big.jsonl") + " --robot-mode dds --dds-domain 233", d);
  EXPECT_EQ(big.code, 2) << big.err;
  EXPECT_NE(big.err.find("--dds-domain"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("0..232"), std::string::npos) << big.err;
  const auto serve_bad =
      run(kBin + " serve-robot --dds --map " + map_.string() + " --damage no_such_damage", d);
  EXPECT_EQ(serve_bad.code, 1) << serve_bad.err;
  EXPECT_NE(serve_bad.err.find("no_such_damage"), std::string::npos) << serve_bad.err;
  const auto no_dds = run(kBin + " serve-robot --map " + map_.string() + " --damage intact", d);
  EXPECT_EQ(no_dds.code, 2) << no_dds.err;
  EXPECT_NE(no_dds.err.find("--dds"), std::string::npos) << no_dds.err;
}
