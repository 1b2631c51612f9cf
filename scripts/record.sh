#!/usr/bin/env bash
# The push-test video: set up and build poise (scripts/setup.sh), then render Dodo with the
# default preset, pushed 18 N sideways at 1.5 s and 18 N forward at 3.5 s (0.1 s each), for
# 6 s, headless, into out/push_test.mp4 (1280x720, 30 fps, the camera tracking the robot).
# Extra arguments go to poise record (e.g. --frames-dir out/frames, --fps 60).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" poise
build_dir="${POISE_BUILD_DIR:-$here/build}"
mkdir -p "$here/out"
cd "$here"
"$build_dir/poise" record --robot models/dodo/dodo.yaml --preset qp --duration 6 \
  --push force,dir=y,mag=18,start=1.5,dur=0.1 \
  --push force,dir=x,mag=18,start=3.5,dur=0.1 \
  --width 1280 --height 720 --fps 30 --camera track \
  -o out/push_test.mp4 "$@"
