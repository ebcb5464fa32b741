#include "safeite/core/mpi_launch.hpp"

#include <cstdlib>

namespace safeite {

namespace {

// Each launcher's variable for the rank (nullptr: it sets none) and for the launch itself.
struct LauncherVariables {
  const char* rank;
  const char* launch;
};

constexpr LauncherVariables kLaunchers[] = {
    {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},  // OpenMPI (mpirun)
    {"PMIX_RANK", "PMIX_RANK"},                        // PMIx: OpenMPI 5, srun --mpi=pmix
    {"PMI_RANK", "PMI_SIZE"},                          // MPICH/Hydra, Intel MPI, Slurm PMI-1/2
    {"MV2_COMM_WORLD_RANK", "MV2_COMM_WORLD_SIZE"},    // MVAPICH2
    {nullptr, "MPI_LOCALNRANKS"},                      // Hydra, local ranks only
};

bool is_set(const char* value) { return value != nullptr && *value != '\0'; }

}  // namespace

MpiLaunch mpi_launch(const std::function<const char*(const char*)>& getenv) {
  const auto get = [&](const char* name) { return getenv ? getenv(name) : std::getenv(name); };
  // A rank wins over a launch without one, whichever launcher set it.
  for (const auto& l : kLaunchers) {
    if (l.rank != nullptr && is_set(get(l.rank))) return {true, std::atoi(get(l.rank)), l.rank};
  }
  for (const auto& l : kLaunchers) {
    if (is_set(get(l.launch))) return {true, 0, l.launch};
  }
  return {};
}

}  // namespace safeite
