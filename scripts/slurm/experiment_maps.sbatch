#!/bin/bash
# Step 1 of an experiment on a cluster: build (or resume) every map of the experiment into DIR
# (`sbatch scripts/slurm/experiment_maps.sbatch CONFIG DIR`), one after the other on one node's
# cores (`experiment --maps-only` builds on threads). For maps that need many nodes, build each
# with map_build.sbatch (MPI) and name them in the config's maps.paths instead. Then the shards.
#SBATCH --job-name=safe-ite-maps
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=%x-%j.out
set -euo pipefail
config=${1:?usage: sbatch experiment_maps.sbatch CONFIG DIR}
dir=${2:?usage: sbatch experiment_maps.sbatch CONFIG DIR}
export HDF5_USE_FILE_LOCKING=FALSE
exec "${SAFEITE:-safe-ite}" experiment --config "$config" --out "$dir" --maps-only --resume --quiet \
  --threads "${SLURM_CPUS_PER_TASK:-0}"
