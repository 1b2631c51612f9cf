#!/usr/bin/env bash
# poise's QP solver next to the open peers (qpmad, DAQP, eiquadprog), in one run of
# ../shared/bench/peers/run.sh (an unedited copy) on the four shared instance families and
# on the controller's own QPs (bench/qp/controller, README there):
#
#   scripts/qp_peers.sh [REPS] [OUT_DIR]
#
# REPS: interleaved repeats (default 7). OUT_DIR (default: a new mktemp -d folder) receives
# the copy of the harness (peers/), the instance folder it reads (qp/: links to the shared
# files and the controller's, unpacked) and the run's results (run/, summary.md there).
# Builds libpoise_qp.a first (scripts/setup.sh). Medians are what to read; compare ratios
# within one run only (the machine is shared).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${POISE_SHARED:-$here/../shared}"
build_dir="${POISE_BUILD_DIR:-$here/build}"
reps="${1:-7}"
[ -f "$shared/bench/peers/run.sh" ] || { echo "qp_peers.sh: no $shared/bench/peers/run.sh" >&2; exit 1; }
"$here/scripts/setup.sh" poise_qp
out="${2:-$(mktemp -d -t poise-qp-peers.XXXXXX)}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/peers" "$out/qp" "$out/run"
cp -R "$shared/bench/peers" "$out/peers"
chmod -R u+w "$out/peers"
mkdir "$out/qp"
sets=A-seed,B-seedW,A-track,B-track-fmax
for s in ${sets//,/ }; do ln -s "$shared/bench/qp/$s.txt" "$out/qp/$s.txt"; done
for f in "$here"/bench/qp/controller/*.txt.gz; do
  name="$(basename "$f" .txt.gz)"
  gzip -dc "$f" > "$out/qp/$name.txt"
  sets+=",$name"
done
SETS="$sets" bash "$out/peers/run.sh" "$here/src" "$build_dir/src/poise/qp/libpoise_qp.a" \
  "$reps" "$out/run"
echo "qp_peers.sh: results in $out/run" >&2
