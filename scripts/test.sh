#!/usr/bin/env bash
# Sets up and builds poise (scripts/setup.sh), then runs the whole test suite with CTest.
# Extra arguments go to ctest (e.g. -L unit for the fast part, -R Stance for a subset).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build_dir="${POISE_BUILD_DIR:-$here/build}"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
