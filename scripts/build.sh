#!/usr/bin/env bash
# Configures and builds passforge (Release) into build/.
# Usage: scripts/build.sh [--target NAME]... [CMAKE_CONFIGURE_ARGS...]
#   --target passforge builds only the command-line tool (what the quickstart runs);
#   without --target everything is built (the tool, the test suite, the benchmarks).
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
while [ $# -gt 0 ] && [ "$1" = "--target" ]; do
  targets+=(--target "$2")
  shift 2
done
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPASSFORGE_WERROR=ON "${launcher[@]}" "$@"
cmake --build build -j "$(nproc)" "${targets[@]}"
