#!/usr/bin/env bash
# Cryptomatte from a real client: Blender 3.4's Cryptomatte node reads passforge's layers.
#   1. passforge renders tests/cryptomatte/crypto-scene.json with crypto_object, _material and
#      _asset; check_cryptomatte.py decodes them from the specification (its own MurmurHash3
#      and float conversion): metadata, manifest, ranking, coverage sums == alpha.
#   2. For each (type, name) below, the same scene is rendered with the same samples and
#      only that name's instances white (matte_white) and the rest black: its beauty R is the
#      name's coverage. The decoded coverage must equal it (float tolerance), and Blender's
#      Cryptomatte node (source Image, matte_id = the name) must give it within 1/255.
# Usage: blender_cryptomatte_test.sh PASSFORGE OUT_DIR
# Exits 77 (CTest: skipped) when Blender, oiiotool or numpy are missing.
set -euo pipefail
passforge=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
for tool in blender oiiotool; do
  if ! command -v $tool >/dev/null; then
    echo "SKIPPED: $tool is not installed (scripts/install-deps.sh --test installs it)"
    exit 77
  fi
done
if ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  echo "SKIPPED: /usr/bin/python3 has no numpy"
  exit 77
fi
rm -rf "$out" && mkdir -p "$out"
scene=$here/crypto-scene.json
check=$here/check_cryptomatte.py

"$passforge" render "$scene" -q -o "$out/crypto.exr"
/usr/bin/python3 "$check" decode "$out/crypto.exr" 6

# type, name, the instances that carry it
cases=(
  "CryptoObject ball_left ball_left"
  "CryptoObject hero hero"
  "CryptoMaterial glow_red ball_left,ball_right"
  "CryptoAsset ball ball_left,ball_right"
  "CryptoAsset hero_asset hero"
)
blender_args=() checks=()
for c in "${cases[@]}"; do
  read -r type name members <<<"$c"
  sets=()
  for inst in ball_left ball_right hero floor; do
    if [[ ",$members," == *",$inst,"* ]]; then m=matte_white; else m=matte_black; fi
    sets+=(--set "instances.$inst.material=$m")
  done
  "$passforge" render "$scene" -q "${sets[@]}" -o "$out/matte-$type-$name.exr"
  blender_args+=("$type" "$name" "$out/blender-$type-$name.exr")
  checks+=("$type:$name")
done
# One Blender session for every case (a fresh node tree each): each start costs seconds.
log=$out/blender.log
if ! blender -b --factory-startup --python "$here/blender_cryptomatte.py" -- \
    "$out/crypto.exr" 64x48 "${blender_args[@]}" >"$log" 2>&1; then
  cat "$log"
  echo "FAIL: blender failed"
  exit 1
fi
grep -E "cryptomatte layer|unknown channel" "$log" || true
/usr/bin/python3 "$check" cases "$out/crypto.exr" "$out" "${checks[@]}"
echo "PASS"
