#pragma once
// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun), and its rank, read
// from the launcher's environment before MPI is initialised: the one test both map building and
// the experiment use (and the CLI, to let rank 0 alone talk to the user). No MPI library needed.
//
// The variables, one table (mpi_launch.cpp): OpenMPI's OMPI_COMM_WORLD_RANK / _SIZE; PMI_RANK /
// PMI_SIZE of MPICH's Hydra, Intel MPI and Slurm's PMI-1/PMI-2; PMIX_RANK of PMIx (OpenMPI 5's
// prterun, srun --mpi=pmix); MVAPICH2's MV2_COMM_WORLD_RANK / _SIZE; and Hydra's MPI_LOCALNRANKS.
// Slurm's own SLURM_PROCID is not one: srun also starts programs that are not MPI programs.

#include <functional>
#include <string>

namespace safeite {

struct MpiLaunch {
  bool launched = false;  // one of the variables is set
  int rank = 0;           // this process's rank (0 if the launcher gave none)
  std::string variable;   // the variable that told (for messages), "" when not launched
};

// `getenv` is for tests; by default the process's environment.
MpiLaunch mpi_launch(const std::function<const char*(const char*)>& getenv = {});

}  // namespace safeite
