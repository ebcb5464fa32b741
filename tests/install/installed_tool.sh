#!/usr/bin/env bash
# An installed safe-ite works anywhere (README, docs/packaging.md): install this build to a
# temporary prefix, move the prefix, hide the source tree (and the build tree inside it) behind an
# empty tmpfs in a private mount namespace, and from an empty folder run eval --reference, map
# build, map show --heatmap, adapt, the quick experiment and report, using built-in names.
# Needs unshare(1) and mount rights (root, or unprivileged user namespaces); otherwise exit 77
# (CTest: skipped, with the reason printed).
set -euo pipefail
build_dir=$(cd "$1" && pwd)
src_dir=$(cd "$2" && pwd)
threads=${3:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build_dir" --prefix "$tmp/staged" > "$tmp/install.log"
mv "$tmp/staged" "$tmp/prefix"   # a moved prefix still finds its share/safe-ite
mkdir "$tmp/work"

if unshare --mount true 2>/dev/null; then ns=(unshare --mount)
elif unshare --user --map-root-user --mount true 2>/dev/null; then ns=(unshare --user --map-root-user --mount)
else echo "installed_tool: skipped: no private mount namespace here (needs root or user namespaces)"; exit 77
fi

cat > "$tmp/run.sh" <<'INNER'
set -euo pipefail
src_dir=$1 build_dir=$2 prefix=$3 threads=$4
mount -t tmpfs none "$src_dir"
case "$build_dir" in "$src_dir"/*) ;; *) mount -t tmpfs none "$build_dir" ;; esac
[ -z "$(ls -A "$src_dir")" ] || { echo "the source tree is still visible"; exit 1; }
unset SAFEITE_DATA_DIR SAFEITE_SCRIPTS_DIR
S=$prefix/bin/safe-ite
set -x
$S --version
$S eval --reference
$S eval --robot icub_crawler --reference --damage locked_hip --json > eval.json
grep -q '"speed"' eval.json
$S map build --config map_icub_crawler --evals 1000 --threads "$threads" --out map.h5 --quiet
$S map show map.h5 --heatmap map.png
test -s map.png
$S adapt --map map.h5 --algo site --damage locked_hip --trials 3 --log site.jsonl --quiet
test "$(grep -c '"trial"' site.jsonl)" -ge 3
$S experiment --config quick --out quick --threads "$threads"
$S report quick
test -s quick/runs.csv && test -s quick/fig_comparison.png
INNER
cd "$tmp/work"
"${ns[@]}" bash "$tmp/run.sh" "$src_dir" "$build_dir" "$tmp/prefix" "$threads"
echo "installed tool: OK"
