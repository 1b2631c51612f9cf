#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm: slurmctld and slurmd started here on this
# machine, auth/none, on ports of their own; stopped at the end) runs a small study as a
# job array of 3 shards with a dependent merge job (scripts/slurm_study.sh); the merged
# CSV and JSON must be byte for byte those of the same study run locally in one shard.
# Exit 77 (skipped, the reason printed) when Slurm is not installed or will not start.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
poise="${POISE_BINARY:-$here/build/poise}"
work="$(mktemp -d /tmp/poise-slurm.XXXXXX)"
cleanup() {
  "$here/scripts/slurm_local.sh" stop "$work/slurm-daemons" || true
  rm -rf "$work"
}
trap cleanup EXIT
set +e
env_line="$("$here/scripts/slurm_local.sh" start "$work/slurm-daemons")"
code=$?
set -e
((code == 0)) || exit "$code"  # 77: skipped, the reason printed
eval "$env_line"

cat > "$work/study.yaml" << STUDY
name: slurmtest
robots: [$here/models/dodo/dodo.yaml]
presets: [qp]
faults: [none, [mass-scale=1.2]]
durations: [0.1]
directions: 3
search: {step: 0.4, resolution: 0.2, max_factor: 1.3}
STUDY
# the same study in one local shard
"$poise" study run "$work/study.yaml" -d "$work/local" -q > /dev/null
"$poise" study merge "$work/study.yaml" -d "$work/local" --shards 1 > /dev/null
# and as a job array of 3 shards on Slurm, one CPU each, merged by a dependent job
POISE_SHARD_CPUS=1 POISE_BINARY="$poise" "$here/scripts/slurm_study.sh" "$work/study.yaml" 3 "$work/slurm"
for _ in $(seq 600); do
  [[ -z "$(squeue -h 2> /dev/null)" ]] && break
  sleep 0.5
done
[[ -z "$(squeue -h)" ]] || { squeue; echo "FAIL: the jobs did not finish in 300 s"; exit 1; }
cat "$work/slurm/slurm-merge.out"
for f in slurmtest.csv slurmtest.json; do
  if ! cmp "$work/local/$f" "$work/slurm/$f"; then
    echo "FAIL: $f merged from Slurm's shards differs from the local run"
    exit 1
  fi
done
echo "ok: 3 shards on Slurm merged to the local run's CSV and JSON, byte for byte"
