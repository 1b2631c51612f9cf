#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm: slurmctld and slurmd started here on this
# machine, auth/none, on ports of their own; stopped at the end) runs a small study as a
# job array of 3 shards with a dependent merge job (scripts/slurm_study.sh); the merged
# CSV and JSON must be byte for byte those of the same study run locally in one shard.
# Exit 77 (skipped, the reason printed) when Slurm is not installed or will not start.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
poise="${POISE_BINARY:-$here/build/poise}"
skip() {
  echo "SKIPPED: $*"
  exit 77
}
for tool in slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" > /dev/null || skip "no $tool (Debian's slurmctld, slurmd, slurm-client)"
done
plugins=$(dirname "$(find /usr/lib -name auth_none.so -path '*slurm*' 2>/dev/null | head -1)")
[[ -f "$plugins/auth_none.so" ]] || skip "Slurm has no auth/none plugin"

work="$(mktemp -d /tmp/poise-slurm.XXXXXX)"
ctld_pid="" d_pid=""
cleanup() {
  [[ -n "$d_pid" ]] && kill "$d_pid" 2> /dev/null || true
  [[ -n "$ctld_pid" ]] && kill "$ctld_pid" 2> /dev/null || true
  wait 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work/state" "$work/spool"
host="$(hostname -s)"
user="$(id -un)"
port=$((20000 + $$ % 20000))
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" << CONF
ClusterName=poisetest
SlurmctldHost=$host
AuthType=auth/none
CredType=cred/none
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/ctld.pid
SlurmdPidFile=$work/d.pid
SlurmctldLogFile=$work/ctld.log
SlurmdLogFile=$work/d.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=poise Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -f "$SLURM_CONF" > "$work/ctld.out" 2>&1 &
ctld_pid=$!
sleep 1
slurmd -D -f "$SLURM_CONF" -N "$host" > "$work/d.out" 2>&1 &
d_pid=$!
for _ in $(seq 60); do
  sinfo -h -o '%t' 2> /dev/null | grep -q idle && break
  sleep 0.5
done
if ! sinfo -h -o '%t' 2> /dev/null | grep -q idle; then
  tail -5 "$work/ctld.out" "$work/d.out" "$work/ctld.log" "$work/d.log" 2> /dev/null || true
  skip "the single-node Slurm did not come up (logs above)"
fi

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
