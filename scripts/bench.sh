#!/usr/bin/env bash
# Builds poise (Release) and runs its benchmarks in one go: the QP solver on the shared
# instance families next to the Cholesky floor, then the control step and one mj_step of
# Dodo and of every shared robot found (the library facade's tick next to it), what the
# Python binding adds per call, the round trip of poise serve on loopback at 1 kHz, and the
# QP solver next to the open peers on the shared and the controller's families
# (scripts/qp_peers.sh, when ../shared/bench/peers is there).
# Medians are what to read; compare ratios within one run (the machine is shared).
# Extra arguments go to both benchmark binaries (e.g. --benchmark_repetitions=5).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${POISE_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" poise_qp_bench poise_control_bench poise_python poise_serve_bench
echo "== QP solver on ../shared/bench/qp (per solve; ratio = median / Cholesky floor)"
"$build_dir/bench/qp/poise_qp_bench" "$@"
echo "== control step and physics step of Dodo"
"$build_dir/bench/control/poise_control_bench" "$@"
echo "== the Python binding's cost per compute call"
PYTHONPATH="$build_dir/python" /usr/bin/python3 "$here/bench/python/compute_bench.py"
echo "== poise serve: round trip on loopback at 1 kHz"
"$build_dir/bench/serve/poise_serve_bench" 5
shared="${POISE_SHARED:-$here/../shared}"
if [ -f "$shared/bench/peers/run.sh" ]; then
  echo "== QP solver against qpmad, DAQP and eiquadprog (scripts/qp_peers.sh)"
  "$here/scripts/qp_peers.sh" 7
fi
