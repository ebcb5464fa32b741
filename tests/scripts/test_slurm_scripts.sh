#!/bin/bash
# scripts/slurm/ without a cluster: each script's syntax, its refusals, and the experiment's three
# steps run as plain bash with the environment Slurm gives a job (SLURM_ARRAY_TASK_ID, ...): the
# merged runs.csv (but for wall_time_s) must equal a one-process run's.
# Usage: test_slurm_scripts.sh SAFE_ITE SOURCE_DIR
set -uo pipefail
safe_ite=$(readlink -f "$1")
src=$(cd "$2" && pwd)
slurm=$src/scripts/slurm
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

for f in "$slurm"/*; do check "bash -n $f" "bash -n '$f'"; done
out=$(bash "$slurm/experiment.sh" c d x 2>&1); rc=$?
check "experiment.sh refuses SHARDS x" "[ $rc -eq 1 ] && [[ \"\$out\" == *'SHARDS must be a whole number'* ]]"
out=$(env -u SLURM_ARRAY_TASK_ID bash "$slurm/experiment_shards.sbatch" c d 2>&1); rc=$?
check "a shard outside an array is refused" "[ $rc -ne 0 ] && [[ \"\$out\" == *'--array=1-N'* ]]"

cat > "$tmp/exp.yaml" <<YAML
maps:
  config: $src/configs/map_icub_crawler.yaml
  seeds: [7]
  evaluations: 300
  initial_batch: 200
  episode_duration: 1.5
damages: [locked_shoulder, combined]
algorithms: [ite, site]
replicates: 2
seed: 3
trials: 4
noise: true
YAML
export SAFEITE=$safe_ite SLURM_CPUS_PER_TASK=2
check "maps job" "bash '$slurm/experiment_maps.sbatch' '$tmp/exp.yaml' '$tmp/dir' > '$tmp/maps.log' 2>&1"
for i in 1 2 3; do
  check "array task $i" "SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=3 bash '$slurm/experiment_shards.sbatch' '$tmp/exp.yaml' '$tmp/dir' > '$tmp/shard$i.log' 2>&1"
done
check "merge job" "bash '$slurm/experiment_merge.sbatch' '$tmp/dir' > '$tmp/merge.log' 2>&1"
check "one process" "'$safe_ite' experiment --config '$tmp/exp.yaml' --out '$tmp/one' --quiet --no-report --threads 2"
check "merged runs.csv equals the one-process run's" \
  "diff <(cut -d, -f1-12,14- '$tmp/dir/runs.csv') <(cut -d, -f1-12,14- '$tmp/one/runs.csv')"
check "the merge wrote the report" "[ -s '$tmp/dir/summary.json' ]"
if [ $fail -ne 0 ]; then
  for f in "$tmp"/*.log; do echo "== $f"; tail -5 "$f"; done
  exit 1
fi
echo "test_slurm_scripts: ok"
