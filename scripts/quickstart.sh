#!/usr/bin/env bash
# Installs what is missing, builds, and renders the bundled Cornell box to
# out/cornell.exr (all passes) and out/cornell.png (the preview).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Only the tool: the tests and benchmarks are the test command's (scripts/test.sh).
bash scripts/build.sh --target passforge -DPASSFORGE_BUILD_TESTS=OFF -DPASSFORGE_BUILD_BENCH=OFF
mkdir -p out
./build/src/cmd/passforge render examples/cornell.json -o out/cornell.exr
./build/src/cmd/passforge info out/cornell.exr
