#!/usr/bin/env bash
# Builds the parsers' fuzz target with clang (libFuzzer + ASan + UBSan) into build-fuzz/ and
# runs it for a bounded time (default 60 s, or the first argument) from the seed corpus in
# fuzz/corpus (copied, so the repository's seeds stay as they are). Exit code non-zero on a
# crash, a sanitizer report or an unexpected exception.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
POISE_BUILD_DIR="${POISE_FUZZ_BUILD_DIR:-$here/build-fuzz}" \
  POISE_BUILD_TYPE=RelWithDebInfo \
  POISE_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPOISE_BUILD_FUZZ=ON -DPOISE_BUILD_TESTS=OFF -DPOISE_BUILD_BENCH=OFF -DPOISE_BUILD_PYTHON=OFF" \
  "$here/scripts/setup.sh" poise_parsers_fuzz
corpus="$(mktemp -d)"
trap 'rm -rf "$corpus"' EXIT
cp "$here"/fuzz/corpus/* "$corpus"/
build="${POISE_FUZZ_BUILD_DIR:-$here/build-fuzz}"
log="$build/fuzz.log"
# libFuzzer prints a line per new input: keep them in the log, show the end on a failure
echo "fuzz: poise_parsers_fuzz for ${seconds} s (log: $log)"
if ! "$build/fuzz/poise_parsers_fuzz" "$corpus" \
  -max_total_time="$seconds" -print_final_stats=1 -max_len=4096 \
  -artifact_prefix="$build/crash-" > "$log" 2>&1; then
  tail -n 80 "$log"
  echo "fuzz: FAILED (the input that failed is in $build/crash-*)"
  exit 1
fi
grep -E "^Done|stat::number_of_executed_units|stat::new_units_added" "$log" || true
