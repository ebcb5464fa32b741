#!/bin/bash
# Step 3: once every shard is done, DIR/runs.csv, curves.csv, timing.json and the report
# (`safe-ite experiment merge DIR`). It refuses, naming them, when shards are missing or differ.
#SBATCH --job-name=safe-ite-merge
#SBATCH --ntasks=1
#SBATCH --time=00:30:00
#SBATCH --output=%x-%j.out
set -euo pipefail
dir=${1:?usage: sbatch experiment_merge.sbatch DIR}
exec "${SAFEITE:-safe-ite}" experiment merge "$dir"
