#!/usr/bin/env bash
# The installed package works for a project of its own: installs this build into a fresh
# prefix, configures examples/cpp_consumer against it with find_package(poise), builds it
# and runs it on the bundled Dodo (it checks the facade's ticks; exit 0 when they hold).
# usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
# the package is self-contained: nothing of the source or build tree on its include path
if grep -rq "$src/src" "$work/prefix/lib/cmake/poise"; then
  echo "the installed package refers to the source tree" >&2
  exit 1
fi
cmake -S "$src/examples/cpp_consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
"$work/build/poise_consumer" "$src/models/dodo/dodo.yaml"
