#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite, then the fuzz-corpus
# replays again under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test-sanitized.sh
# --corpus; the whole sanitized suite does not fit CI's time, docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test-build
# Blender, Chromium and Slurm are needed only when the tests run: they install while the
# code compiles (on CI's two cores that hides most of their download and unpacking).
mkdir -p build
tools_log=build/install-test-tools.log
bash scripts/install-deps.sh --test-tools >"$tools_log" 2>&1 &
tools_pid=$!
# If the build fails, the installation still finishes before this script exits.
trap 'wait "$tools_pid" 2>/dev/null || true' EXIT
bash scripts/build.sh -DPASSFORGE_BUILD_TESTS=ON -DPASSFORGE_BUILD_BENCH=ON
if ! wait "$tools_pid"; then
  cat "$tools_log"
  echo "test.sh: installing the test tools (scripts/install-deps.sh --test-tools) failed" >&2
  exit 1
fi
cat "$tools_log"
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
bash scripts/test-sanitized.sh --corpus
