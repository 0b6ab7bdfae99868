#!/usr/bin/env bash
# Re-renders the regression scenes (tests/regression/scenes.txt) and accepts the renders
# as the new references in tests/regression/references/ (passforge diff --update: a
# reference is only rewritten when its render differs). Review with git diff / the
# printed report, then commit. See docs/diff.md, "Regression suite".
# Usage: scripts/update-references.sh [BUILD_DIR] [SCENE...]   (BUILD_DIR defaults to build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ $# -gt 0 ] && shift
pf=$build/src/cmd/passforge
[ -x "$pf" ] || { echo "no $pf: build first (scripts/build.sh)" >&2; exit 1; }
out=$build/regression
mkdir -p "$out" tests/regression/references
while read -r scene args; do
  case "$scene" in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$scene"; then continue; fi
  if [ ! -f "examples/$scene.json" ]; then
    echo "skipping $scene: no examples/$scene.json" >&2
    continue
  fi
  # shellcheck disable=SC2086  # the render options are words
  "$pf" render "examples/$scene.json" $args --preview none --quiet -o "$out/$scene.exr"
  "$pf" diff "tests/regression/references/$scene.exr" "$out/$scene.exr" \
    --config tests/regression/thresholds.json --update
done < tests/regression/scenes.txt
echo "done; re-run cmake (new references are picked up at configure time) and ctest -R regression"
