#!/usr/bin/env bash
# The push-test videos: set up and build poise (scripts/setup.sh), then render headless, for
# 6 s each (1280x720, 30 fps, the camera tracking the robot):
#   out/push_test.mp4  Dodo with the default preset, pushed 18 N sideways at 1.5 s and 18 N
#                      forward at 3.5 s (0.1 s each)
#   out/step_test.mp4  Dodo with qp-step, pushed 30 N forward at 1.5 s and 26 N backward at
#                      4 s (0.1 s each): beyond what qp stands, so it steps
# Extra arguments go to both recordings (e.g. --fps 60); a --frames-dir keeps the second's.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" poise
build_dir="${POISE_BUILD_DIR:-$here/build}"
mkdir -p "$here/out"
cd "$here"
video=(--width 1280 --height 720 --fps 30 --camera track)
"$build_dir/poise" record --robot models/dodo/dodo.yaml --preset qp --duration 6 \
  --push force,dir=y,mag=18,start=1.5,dur=0.1 \
  --push force,dir=x,mag=18,start=3.5,dur=0.1 \
  "${video[@]}" -o out/push_test.mp4 "$@"
"$build_dir/poise" record --robot models/dodo/dodo.yaml --preset qp-step --duration 6 \
  --push force,dir=x,mag=30,start=1.5,dur=0.1 \
  --push force,dir=-x,mag=26,start=4,dur=0.1 \
  "${video[@]}" -o out/step_test.mp4 "$@"
