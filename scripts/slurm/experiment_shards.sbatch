#!/bin/bash
# Step 2: the experiment's runs as a job array of N shards, each on its own node's cores:
#   sbatch --array=1-N scripts/slurm/experiment_shards.sbatch CONFIG DIR
# Shard I runs every N-th run from the I-th (`safe-ite experiment --shard I/N`) into DIR (shared
# storage), resuming its own runs when requeued, and writes DIR/shards/shard-I-of-N.json when done.
# Step 3 merges them: sbatch --dependency=afterok:ARRAY_JOB scripts/slurm/experiment_merge.sbatch DIR
#SBATCH --job-name=safe-ite-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
config=${1:?usage: sbatch --array=1-N experiment_shards.sbatch CONFIG DIR}
dir=${2:?usage: sbatch --array=1-N experiment_shards.sbatch CONFIG DIR}
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
shards=${SAFEITE_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=1-N (or set SAFEITE_SHARDS)}}
exec "${SAFEITE:-safe-ite}" experiment --config "$config" --out "$dir" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet
