#!/usr/bin/env bash
# The study of docs/figures/study_three_robots.yaml (288 push-limit searches) through a
# single-node Slurm on this machine (scripts/slurm_local.sh: a job array of SHARDS shards,
# one CPU each, and the merge job), its report drawn into docs/figures/; then the same
# searches with `poise push-sweep -j 2` (one sweep per robot and fault set), and the two
# throughputs, searches per wall-clock second.
#
#   bench/study/slurm_vs_sweep.sh [SHARDS=4]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
shards="${1:-4}"
poise="$here/build/poise"
study="$here/docs/figures/study_three_robots.yaml"
work="$(mktemp -d /tmp/poise-study-bench.XXXXXX)"
trap '"$here/scripts/slurm_local.sh" stop "$work/daemons" || true' EXIT
eval "$("$here/scripts/slurm_local.sh" start "$work/daemons")"

start=$(date +%s.%N)
POISE_SHARD_CPUS=1 POISE_BINARY="$poise" "$here/scripts/slurm_study.sh" "$study" "$shards" "$work/slurm"
while [[ -n "$(squeue -h)" ]]; do sleep 1; done
slurm_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
"$poise" study report "$study" -d "$work/slurm" --shards "$shards" -o "$here/docs/figures/three_robots"
cp "$work/slurm/three_robots.csv" "$here/docs/figures/three_robots.csv"

# the same searches as push-sweeps: per robot and fault set, both presets and durations
start=$(date +%s.%N)
for robot in dodo robotis_op3 berkeley_humanoid; do
  for faults in "" "--fault mass-scale=1.2" "--fault delay=3 --fault joint-noise=0.002"; do
    # shellcheck disable=SC2086
    "$poise" push-sweep -r "$here/models/$robot/$robot.yaml" --presets qp,qp-step --durations 0.1,1 \
      --directions 8 --step 0.1 --resolution 0.02 -j 2 --no-plot -o "$work/sweep/$robot" $faults > /dev/null
  done
done
sweep_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
awk -v s="$slurm_s" -v w="$sweep_s" -v n="$shards" -v c="$(nproc)" 'BEGIN {
  printf "288 searches: Slurm (%d shards, 1 CPU each, on %d cores) %.1f s, %.3f searches/s; ", n, c, s, 288 / s
  printf "push-sweep -j 2 %.1f s, %.3f searches/s; Slurm / push-sweep throughput %.3f\n", w, 288 / w, w / s
}'
