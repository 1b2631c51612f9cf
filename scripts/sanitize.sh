#!/usr/bin/env bash
# Builds poise and its tests with AddressSanitizer + UndefinedBehaviorSanitizer (clang,
# -O1, line tables) into build-asan/ and runs the whole test suite there. Any sanitizer
# report fails the test that triggered it. Extra arguments go to ctest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${POISE_ASAN_BUILD_DIR:-$here/build-asan}"
POISE_BUILD_DIR="$build_dir" \
  POISE_BUILD_TYPE=None \
  POISE_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPOISE_SANITIZE=ON -DPOISE_BUILD_BENCH=OFF -DPOISE_BUILD_PYTHON=OFF ${POISE_CMAKE_ARGS:-}" \
  "$here/scripts/setup.sh"
# halt on the first report of either sanitizer; MuJoCo's own library is not instrumented
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -LE viewer "$@"
# the viewer's tests render through Mesa's llvmpipe driver, which leaves 112 bytes
# allocated at exit from code it has already unloaded (LeakSanitizer shows "<unknown
# module>", which no suppression can name); they run with every other check, leaks off
echo "sanitize: the viewer tests run without LeakSanitizer (Mesa's driver leaks at exit)"
ASAN_OPTIONS="detect_leaks=0:abort_on_error=0:halt_on_error=1" \
  ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -L viewer "$@"
