#!/bin/bash
# The whole experiment on Slurm, as three dependent jobs (docs/cluster.md, "Experiments as job arrays"):
#   scripts/slurm/experiment.sh CONFIG DIR SHARDS
# maps (one MPI job) -> SHARDS array tasks -> merge. Prints the three job ids. Run it again after a
# failure: finished maps are reused and finished runs skipped.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
config=${1:?usage: experiment.sh CONFIG DIR SHARDS}
dir=${2:?usage: experiment.sh CONFIG DIR SHARDS}
shards=${3:?usage: experiment.sh CONFIG DIR SHARDS}
case $shards in '' | *[!0-9]* | 0*) echo "experiment.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 1 ;; esac
maps=$(sbatch --parsable "$here/experiment_maps.sbatch" "$config" "$dir")
array=$(sbatch --parsable --dependency="afterok:$maps" --array="1-$shards" \
  --export="ALL,SAFEITE_SHARDS=$shards" "$here/experiment_shards.sbatch" "$config" "$dir")
merge=$(sbatch --parsable --dependency="afterok:$array" "$here/experiment_merge.sbatch" "$dir")
echo "maps: job $maps; shards: array job $array (1-$shards); merge: job $merge"
