#!/usr/bin/env bash
# A single-node Slurm on this machine, for trying a study's job array without a cluster
# and for the tests: slurmctld and slurmd (Debian's slurm-wlm) with auth/none, their state,
# logs and ports under DIR. Not a production setup: auth/none trusts every local user.
#
#   scripts/slurm_local.sh start DIR   # prints `export SLURM_CONF=DIR/slurm.conf`; exit 77
#                                      # (and why) when Slurm is missing or does not come up
#   scripts/slurm_local.sh stop DIR
set -euo pipefail
cmd="${1:-}"
dir="${2:-}"
if [[ -z "$cmd" || -z "$dir" ]]; then
  echo "usage: $0 start|stop DIR" >&2
  exit 2
fi
dir="$(realpath -m "$dir")"
skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}
if [[ "$cmd" == stop ]]; then
  pids=()
  for p in d ctld; do
    [[ -f "$dir/$p.pid" ]] && pids+=("$(cat "$dir/$p.pid")")
  done
  ((${#pids[@]})) || exit 0
  kill "${pids[@]}" 2> /dev/null || true
  # they finish their work first: wait up to 10 s, then no longer
  for _ in $(seq 40); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null && alive=1; done
    ((alive)) || exit 0
    sleep 0.25
  done
  kill -9 "${pids[@]}" 2> /dev/null || true
  exit 0
fi
[[ "$cmd" == start ]] || { echo "$0: start or stop, not '$cmd'" >&2; exit 2; }
for tool in slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" > /dev/null || skip "no $tool (Debian's slurmctld, slurmd, slurm-client)"
done
find /usr/lib -name auth_none.so -path '*slurm*' 2> /dev/null | grep -q . || skip "Slurm has no auth/none plugin"
mkdir -p "$dir/state" "$dir/spool"
host="$(hostname -s)"
user="$(id -un)"
port=$((20000 + $$ % 20000))
conf="$dir/slurm.conf"
cat > "$conf" << CONF
ClusterName=poiselocal
SlurmctldHost=$host
AuthType=auth/none
CredType=cred/none
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/ctld.pid
SlurmdPidFile=$dir/d.pid
SlurmctldLogFile=$dir/ctld.log
SlurmdLogFile=$dir/d.log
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
export SLURM_CONF="$conf"
# daemonized: their pid files are what stop kills
slurmctld -f "$conf" > "$dir/ctld.out" 2>&1 || true
slurmd -f "$conf" -N "$host" > "$dir/d.out" 2>&1 || true
for _ in $(seq 60); do
  sinfo -h -o '%t' 2> /dev/null | grep -q idle && break
  sleep 0.5
done
if ! sinfo -h -o '%t' 2> /dev/null | grep -q idle; then
  tail -5 "$dir/ctld.out" "$dir/d.out" "$dir/ctld.log" "$dir/d.log" >&2 2> /dev/null || true
  "$0" stop "$dir"
  skip "the single-node Slurm did not come up (logs above)"
fi
echo "export SLURM_CONF=$conf"
