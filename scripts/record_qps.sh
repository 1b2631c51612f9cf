#!/usr/bin/env bash
# Records the controller's own QP families into bench/qp/controller (README there): Dodo and
# PAL TALOS (the largest shared robot), push recovery on two feet and on one, 480 instances
# each with KKT-certified optima (build/bench/qp/poise_qp_record), packed with gzip -9n.
# Needs ../shared/robots for TALOS (or POISE_SHARED).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${POISE_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" poise_qp_record
dest="$here/bench/qp/controller"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for robot in dodo pal_talos; do
  short="${robot#pal_}"
  for mode in push one-foot; do
    "$build_dir/bench/qp/poise_qp_record" "$here/models/$robot/$robot.yaml" "$short-$mode" \
      "$mode" "$tmp/$short-$mode.txt"
    gzip -9nc "$tmp/$short-$mode.txt" > "$dest/$short-$mode.txt.gz"
  done
done
