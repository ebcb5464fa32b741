#!/bin/bash
# One map as one MPI job: `sbatch scripts/slurm/map_build.sbatch CONFIG OUT.h5 [MAP BUILD FLAGS]`
# (docs/cluster.md), e.g. `... maps/m.gap-hard.h5 --gap gap-hard` for one of site-multi's maps.
# Rank 0 runs MAP-Elites and writes the map; the other ranks evaluate. A requeued or resubmitted
# job continues from the last checkpoint (--resume), and gives the map an uninterrupted run gives.
#SBATCH --job-name=safe-ite-map
#SBATCH --ntasks=16
#SBATCH --time=12:00:00
#SBATCH --requeue
#SBATCH --output=%x-%j.out
set -euo pipefail
config=${1:?usage: sbatch map_build.sbatch CONFIG OUT.h5}
out=${2:?usage: sbatch map_build.sbatch CONFIG OUT.h5}
export HDF5_USE_FILE_LOCKING=FALSE  # one writer (rank 0); NFS and Lustre often lack flock
resume=()
[ -e "$out" ] && resume=(--resume)
exec srun --mpi="${SAFEITE_SRUN_MPI:-pmix}" "${SAFEITE:-safe-ite}" map build --config "$config" --out "$out" \
  --threads 1 "${resume[@]}" "${@:3}"
