// `mpirun -np 3 safe-ite map build` (rank 0 runs MAP-Elites, 2 ranks evaluate) gives the same map
// as the threaded build: batching does not depend on who evaluates.
#include "cli_fixture.hpp"

using namespace cli;

TEST_F(Cli, MpiBuildWithThreeRanksEqualsTheThreadedBuild) {
  const auto d = fresh("mpi");
  const std::string env =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  const auto r = run(std::string(SAFEITE_MPIRUN) + " --oversubscribe -np 3 " + kBin + " map build --config " +
                         map_config_.string() + " --out " + (d / "mpi.h5").string() + " --quiet",
                     d, env);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  ASSERT_EQ(
      run(kBin + " map export " + (d / "mpi.h5").string() + " --csv " + (d / "mpi.csv").string(), d).code, 0);
  ASSERT_EQ(run(kBin + " map export " + map_.string() + " --csv " + (d / "threads.csv").string(), d).code, 0);
  EXPECT_EQ(safeite::io::read_file((d / "mpi.csv").string()),
            safeite::io::read_file((d / "threads.csv").string()));
}

// `mpirun -np 3 safe-ite map build --gap-profiles`: every profile's map in one MPI session (one task
// farm, tasks naming their map), each equal to the threaded build's.
TEST_F(Cli, MpiBuildOfSeveralGapProfilesEqualsTheThreadedBuild) {
  const auto d = fresh("mpi_profiles");
  const std::string env =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  const std::string build =
      " map build --config " + map_config_.string() + " --gap-profiles nominal,gap-medium --quiet";
  const auto r = run(std::string(SAFEITE_MPIRUN) + " --oversubscribe -np 3 " + kBin + build + " --out " +
                         (d / "mpi.h5").string(),
                     d, env);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("== " + (d / "mpi.gap-medium.h5").string()), std::string::npos) << r.out;
  ASSERT_EQ(run(kBin + build + " --out " + (d / "threads.h5").string(), d).code, 0);
  for (const std::string profile : {"nominal", "gap-medium"}) {
    const auto csv = [&](const std::string& stem) {
      const auto out = d / (stem + "." + profile + ".csv");
      EXPECT_EQ(run(kBin + " map export " + (d / (stem + "." + profile + ".h5")).string() + " --csv " +
                        out.string(),
                    d)
                    .code,
                0);
      return safeite::io::read_file(out.string());
    };
    EXPECT_EQ(csv("mpi"), csv("threads")) << profile;
  }
}

// `mpirun -np 3 safe-ite experiment`: rank 0 hands the runs to 2 worker ranks; the outcomes
// (runs.csv without wall times) equal the threaded experiment's, and --resume skips every run.
TEST_F(Cli, MpiExperimentEqualsTheThreadedOneAndResumes) {
  const auto d = fresh("mpi_experiment");
  // The shared test map, with the config it was built from (a map built otherwise is refused).
  std::ofstream(d / "preset.yaml") << "maps:\n  config: " << map_config_.string() << "\n"
                                   << "  seeds: [3]\n  paths: [" << map_.string() << "]\n"
                                   << "damages: [locked_hip, combined]\nalgorithms: [ite, site]\n"
                                   << "replicates: 3\nseed: 5\ntrials: 4\nnoise: true\n";
  const std::string env =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  const std::string args =
      " experiment --config " + (d / "preset.yaml").string() + " --no-report --quiet --out ";
  const auto m = run(
      std::string(SAFEITE_MPIRUN) + " --oversubscribe -np 3 " + kBin + args + (d / "mpi").string(), d, env);
  ASSERT_EQ(m.code, 0) << m.out << m.err;
  const auto t = run(kBin + args + (d / "threads").string() + " --threads 2", d);
  ASSERT_EQ(t.code, 0) << t.err;
  const auto outcomes = [](const fs::path& csv) {
    std::ifstream in(csv);
    std::string all, line;
    while (std::getline(in, line)) {  // drop wall_time_s, the 13th column
      std::size_t at = 0;
      for (int comma = 0; comma < 12; ++comma) at = line.find(',', at) + 1;
      const std::size_t end = line.find(',', at);
      all += line.substr(0, at) + (end == std::string::npos ? "" : line.substr(end + 1)) + "\n";
    }
    return all;
  };
  const std::string mpi = outcomes(d / "mpi" / "runs.csv");
  EXPECT_EQ(std::count(mpi.begin(), mpi.end(), '\n'), 1 + 2 * 2 * 3);
  EXPECT_EQ(mpi, outcomes(d / "threads" / "runs.csv"));
  const auto again = run(std::string(SAFEITE_MPIRUN) + " --oversubscribe -np 3 " + kBin + args +
                             (d / "mpi").string() + " --resume --json",
                         d, env);
  ASSERT_EQ(again.code, 0) << again.err;
  const auto j = nlohmann::json::parse(again.out);
  EXPECT_EQ(j["runs_skipped"], 12);
  EXPECT_EQ(j["mpi_ranks"], 3);
}
