#!/usr/bin/env bash
# Blender 3.4 reads every pass passforge writes (docs/exr-layout.md, "What Blender and Nuke
# read"): every example is rendered small, single-part and multi-part (plus a lossy file,
# whose data passes get a part of their own, and a turntable frame with every pass), Blender
# loads each as a MultiLayer image and writes every pass as its compositor sees it
# (read_passes.py), and blender_read_check compares each pass's per-channel min, max and mean
# with passforge's reader. Fails on a pass Blender drops, blacks out or reads wrong, and on
# any complaint of Blender's EXR reader in its log.
# Usage: blender_read_test.sh PASSFORGE CHECKER SOURCE_DIR OUT_DIR
# Exits 77 (CTest: skipped) when Blender is not installed.
set -euo pipefail
passforge=$1 checker=$2 source=$3 out=$4
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v blender >/dev/null; then
  echo "SKIPPED: blender is not installed (scripts/install-deps.sh --test installs it)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out/blender"
small=(--resolution 40x30 --samples 1 --preview none --quiet)
files=()
for scene in "$source"/examples/*.json; do
  name=$(basename "$scene" .json)
  frame=()
  grep -q '"frames"' "$scene" && frame=(--frame 1010)
  "$passforge" render "$scene" "${small[@]}" "${frame[@]}" -o "$out/$name.exr"
  "$passforge" render "$scene" "${small[@]}" "${frame[@]}" --set outputs.multipart=true \
    -o "$out/$name-multipart.exr"
  files+=("$out/$name.exr" "$out/$name-multipart.exr")
done
# Every pass group, motion_back included, single- and multi-part.
every='outputs.passes=["beauty","lighting","utility","data","motion","motion_back"]'
"$passforge" render "$source/examples/turntable.json" "${small[@]}" --frame 1010 --set "$every" \
  -o "$out/every-pass.exr"
"$passforge" render "$source/examples/turntable.json" "${small[@]}" --frame 1010 --set "$every" \
  --set outputs.multipart=true -o "$out/every-pass-multipart.exr"
# A region: data window inside the display window, in every part.
"$passforge" render "$source/examples/cornell.json" "${small[@]}" --region 5 4 33 27 \
  --set outputs.multipart=true -o "$out/region-multipart.exr"
# Lossy colour passes: the data passes move to a zip part "data".
"$passforge" render "$source/examples/textured.json" "${small[@]}" \
  --set outputs.compression=dwaa -o "$out/lossy-two-parts.exr"
files+=("$out/every-pass.exr" "$out/every-pass-multipart.exr" "$out/lossy-two-parts.exr"
  "$out/region-multipart.exr")

log=$out/blender.log
if ! blender -b --factory-startup -P "$here/read_passes.py" -- "$out/manifest.json" \
    "$out/blender" "${files[@]}" >"$log" 2>&1; then
  cat "$log"
  echo "FAIL: blender -b -P read_passes.py failed"
  exit 1
fi
status=0
# Blender's reader prints these when it drops a channel or a part's pixels.
if grep -E "multilayer read:|OpenEXR-readPixels|No frame buffer|channel with no rect" "$log"; then
  echo "FAIL: Blender's EXR reader complained (above; whole log: $log)"
  status=1
fi
"$checker" "$out/manifest.json" || status=1
exit $status
