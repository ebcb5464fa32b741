// `mpirun -np 3 safe-ite map build` (rank 0 runs MAP-Elites, 2 ranks evaluate) gives the same map
// as the threaded build: batching does not depend on who evaluates.
#include "cli_fixture.hpp"

using namespace cli;

TEST_F(Cli, MpiBuildWithThreeRanksEqualsTheThreadedBuild) {
  const auto d = fresh("mpi");
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  const auto r = run(std::string(SAFEITE_MPIRUN) + " --oversubscribe -np 3 " + kBin + " map build --config " +
                         map_config_.string() + " --out " + (d / "mpi.h5").string() + " --quiet",
                     d, env);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  ASSERT_EQ(run(kBin + " map export " + (d / "mpi.h5").string() + " --csv " + (d / "mpi.csv").string(), d).code, 0);
  ASSERT_EQ(run(kBin + " map export " + map_.string() + " --csv " + (d / "threads.csv").string(), d).code, 0);
  EXPECT_EQ(safeite::io::read_file((d / "mpi.csv").string()), safeite::io::read_file((d / "threads.csv").string()));
}
