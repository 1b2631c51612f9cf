#!/usr/bin/env bash
# The main job: set up and build poise (scripts/setup.sh), then run Dodo balancing with the
# default preset and a sideways push, and print the result summary. The per-tick log and
# the JSON summary land in out/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" poise
build_dir="${POISE_BUILD_DIR:-$here/build}"
mkdir -p "$here/out"
cd "$here"
"$build_dir/poise" run --robot models/dodo/dodo.yaml --preset qp --duration 5 \
  --push force,dir=y,mag=10,start=2,dur=0.1 \
  --log out/demo.csv --summary out/demo.json "$@"
