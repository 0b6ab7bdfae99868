#!/usr/bin/env bash
# glTF from a real client: Blender 3.4 (background mode) exports, passforge renders.
#   cornell: Blender imports the shared Cornell OBJ and exports glTF; passforge renders both
#            with the same camera and lights, and `passforge diff` must pass.
#   scene:   Blender builds a shot with a hierarchy, a camera and three lights and exports it;
#            passforge renders the .glb as a whole scene, and gltf_blender_check compares
#            what passforge read and rendered with what Blender says of the scene.
# Usage: blender_gltf_test.sh MODE PASSFORGE CHECKER SHARED_DIR OUT_DIR
# Exits 77 (CTest: skipped) when Blender is not installed.
set -euo pipefail
mode=$1 passforge=$2 checker=$3 shared=$4 out=$5
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (scripts/install-deps.sh --test installs it)"
  exit 77
fi
mkdir -p "$out"
blender_run() {  # the script's own output only; Blender's is shown when it fails
  if ! blender -b --factory-startup -P "$@" >"$out/blender-$mode.log" 2>&1; then
    cat "$out/blender-$mode.log"
    echo "FAIL: blender -b -P $1 failed"
    exit 1
  fi
}
case $mode in
  cornell)
    blender_run "$here/export_cornell.py" -- "$shared/scenes/cornell/CornellBox-Original.obj" \
      "$out/cornell.glb"
    "$passforge" render "$here/cornell-obj.json" -q -o "$out/cornell-obj.exr"
    "$passforge" render "$here/cornell-gltf.json" -q --set "objects.box.file=$out/cornell.glb" \
      -o "$out/cornell-gltf.exr"
    "$passforge" diff "$out/cornell-obj.exr" "$out/cornell-gltf.exr" \
      --config "$here/obj-vs-gltf-thresholds.json"
    ;;
  scene)
    blender_run "$here/export_scene.py" -- "$shared/textures/wood-table.jpg" "$out/scene.glb" \
      "$out/scene-truth.json"
    "$passforge" render "$out/scene.glb" -q --resolution 160x90 --samples 1 -o "$out/scene.exr"
    # The lights are addressed by their Blender names, like any scene's.
    "$passforge" render "$out/scene.glb" -q --resolution 16x9 --samples 1 \
      --set lights.key.intensity=2 --set lights.spot.cone=50 --set lights.sun.intensity=0.5 \
      -o "$out/scene-set.exr"
    "$checker" "$out/scene.glb" "$out/scene-truth.json" "$out/scene.exr"
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
