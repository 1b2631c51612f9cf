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
  POISE_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPOISE_BUILD_FUZZ=ON -DPOISE_BUILD_TESTS=OFF -DPOISE_BUILD_BENCH=OFF" \
  "$here/scripts/setup.sh" poise_parsers_fuzz
corpus="$(mktemp -d)"
trap 'rm -rf "$corpus"' EXIT
cp "$here"/fuzz/corpus/* "$corpus"/
"${POISE_FUZZ_BUILD_DIR:-$here/build-fuzz}/fuzz/poise_parsers_fuzz" "$corpus" \
  -max_total_time="$seconds" -print_final_stats=1 -max_len=4096 \
  -artifact_prefix="${POISE_FUZZ_BUILD_DIR:-$here/build-fuzz}/crash-"
