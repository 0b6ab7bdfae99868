#!/usr/bin/env bash
# Installs what is missing, builds, and renders the bundled Cornell box to
# out/cornell.exr (all passes) and out/cornell.png (the preview).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh --target passforge
mkdir -p out
./build/src/cmd/passforge render examples/cornell.json -o out/cornell.exr
./build/src/cmd/passforge info out/cornell.exr
