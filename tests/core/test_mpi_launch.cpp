// mpi_launch: the one test of "started by an MPI launcher", and the rank it gave, for each launcher.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "safeite/core/mpi_launch.hpp"

namespace safeite {
namespace {

MpiLaunch launch_with(const std::map<std::string, std::string>& env) {
  return mpi_launch([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(MpiLaunch, EachLaunchersVariablesAreRecognised) {
  struct Case {
    std::map<std::string, std::string> env;
    int rank;
    const char* variable;
  };
  const Case cases[] = {
      {{{"OMPI_COMM_WORLD_SIZE", "3"}, {"OMPI_COMM_WORLD_RANK", "2"}}, 2, "OMPI_COMM_WORLD_RANK"},
      {{{"PMIX_RANK", "1"}}, 1, "PMIX_RANK"},                   // OpenMPI 5, srun pmix
      {{{"PMI_SIZE", "4"}, {"PMI_RANK", "3"}}, 3, "PMI_RANK"},  // Hydra, Slurm PMI
      {{{"MV2_COMM_WORLD_SIZE", "2"}, {"MV2_COMM_WORLD_RANK", "1"}}, 1, "MV2_COMM_WORLD_RANK"},
      {{{"PMI_SIZE", "4"}}, 0, "PMI_SIZE"},  // a size alone
      {{{"MPI_LOCALNRANKS", "2"}}, 0, "MPI_LOCALNRANKS"},
      {{{"OMPI_COMM_WORLD_SIZE", "2"}, {"PMIX_RANK", "1"}}, 1, "PMIX_RANK"},  // a rank wins
  };
  for (const Case& c : cases) {
    const MpiLaunch l = launch_with(c.env);
    EXPECT_TRUE(l.launched) << c.variable;
    EXPECT_EQ(l.rank, c.rank) << c.variable;
    EXPECT_EQ(l.variable, c.variable);
  }
}

TEST(MpiLaunch, NoLauncherMeansRankZeroAndNotLaunched) {
  for (const auto& env : std::map<std::string, std::string>{{"SLURM_PROCID", "3"}, {"PMI_RANK", ""}}) {
    const MpiLaunch l = launch_with({env});
    EXPECT_FALSE(l.launched) << env.first << " is not an MPI launch";
    EXPECT_EQ(l.rank, 0);
    EXPECT_EQ(l.variable, "");
  }
}

}  // namespace
}  // namespace safeite
