#!/usr/bin/env bash
# Runs a poise study on Slurm: a job array of N shards (one `poise study run --shard i/N`
# each), then a merge job that starts once every shard has ended well (afterok), writing
# DIR/<name>.csv and .json. A shard that is killed or pre-empted resumes from its journal
# when the array task runs again (sbatch --requeue, or resubmit this script).
#
#   scripts/slurm_study.sh STUDY N [DIR] [-- extra sbatch options, e.g. --partition=cpu]
#
# CPUs per shard: $POISE_SHARD_CPUS (default 2), its workers. The poise binary:
# $POISE_BINARY (default build/poise). Prints the two job ids. docs/studies.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if (($# < 2)); then
  echo "usage: $0 STUDY N [DIR] [-- sbatch options]" >&2
  exit 2
fi
study="$(realpath "$1")"
shards="$2"
shift 2
dir=""
if (($#)) && [[ "$1" != "--" ]]; then
  dir="$(realpath -m "$1")"
  shift
fi
[[ "${1:-}" == "--" ]] && shift
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a whole number >= 1, got '$shards'" >&2
  exit 2
fi
poise="$(realpath "${POISE_BINARY:-$here/build/poise}")"
cpus="${POISE_SHARD_CPUS:-2}"
dir_args=()
[[ -n "$dir" ]] && dir_args=(-d "$dir")
# the study must load before anything is queued
"$poise" study plan "$study" "${dir_args[@]}" > /dev/null
logs="${dir:-$PWD}"
mkdir -p "$logs"
array=$(sbatch --parsable --job-name=poise-study --array="0-$((shards - 1))" \
  --cpus-per-task="$cpus" --requeue --output="$logs/slurm-shard-%a.out" "$@" \
  --wrap="exec '$poise' study run '$study' ${dir_args[*]:+-d '$dir'} --shard \$SLURM_ARRAY_TASK_ID/$shards -j $cpus -q")
merge=$(sbatch --parsable --job-name=poise-merge --dependency="afterok:${array%%;*}" \
  --output="$logs/slurm-merge.out" "$@" \
  --wrap="exec '$poise' study merge '$study' ${dir_args[*]:+-d '$dir'} --shards $shards")
echo "shards: job $array (array 0-$((shards - 1))); merge: job $merge (after all shards)"
