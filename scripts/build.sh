#!/usr/bin/env bash
# Configures and builds passforge (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPASSFORGE_WERROR=ON "$@"
cmake --build build -j "$(nproc)"
