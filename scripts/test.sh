#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite, then the fuzz-corpus
# replays again under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test-sanitized.sh
# --corpus; the whole sanitized suite does not fit CI's time, docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test
bash scripts/build.sh -DPASSFORGE_BUILD_TESTS=ON -DPASSFORGE_BUILD_BENCH=ON
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
bash scripts/test-sanitized.sh --corpus
