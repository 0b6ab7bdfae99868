#!/usr/bin/env bash
# Cryptomatte through passforge's own tools: diff compares the rank layers by manifest name
# (same names -> pass; a renamed instance -> fail naming both names, not the float ids),
# and sheet draws them as id colours.
# Usage: crypto_cli_test.sh PASSFORGE OUT_DIR
set -euo pipefail
passforge=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
scene=$here/crypto-scene.json
rm -rf "$out" && mkdir -p "$out"
small=(--resolution 32x24 --samples 4 -q)
"$passforge" render "$scene" "${small[@]}" -o "$out/a.exr"
"$passforge" render "$scene" "${small[@]}" --threads 1 -o "$out/b.exr"
"$passforge" diff "$out/a.exr" "$out/b.exr" >"$out/same.txt"
grep -q "CryptoObject" "$out/same.txt" || { cat "$out/same.txt"; echo "FAIL: no CryptoObject row"; exit 1; }
if grep -q "CryptoObject00" "$out/same.txt"; then
  cat "$out/same.txt"; echo "FAIL: rank layers compared by value"; exit 1
fi

# The same instance under another name: the object matte fails, by name; materials pass.
"$passforge" render "$scene" "${small[@]}" --set instances.ball_left.name=ball_moved \
  -o "$out/renamed.exr"
set +e
"$passforge" diff "$out/a.exr" "$out/renamed.exr" --json "$out/renamed.json" >"$out/renamed.txt"
code=$?
set -e
cat "$out/renamed.txt"
[[ $code == 2 ]] || { echo "FAIL: diff exit $code, expected 2"; exit 1; }
grep -q "'ball_left' coverage" "$out/renamed.txt" || { echo "FAIL: ball_left not named"; exit 1; }
# Both names are channels of the CryptoObject result, with their coverage lost / gained.
/usr/bin/python3 - "$out/renamed.json" <<'PY'
import json, sys
layers = {l["name"]: l for l in json.load(open(sys.argv[1]))["layers"]}
names = {c["name"]: c for c in layers["CryptoObject"]["channels"]}
assert set(names) == {"ball_left", "ball_moved"}, names.keys()
assert names["ball_left"]["maxAbs"] == 1 and names["ball_moved"]["maxAbs"] == 1, names
assert layers["CryptoMaterial"]["status"] == "pass" and layers["CryptoAsset"]["status"] == "pass"
assert not any(n.startswith("CryptoObject0") for n in layers), layers.keys()
PY

"$passforge" sheet "$out/a.exr" -o "$out/sheet.png" -q
test -s "$out/sheet.png"
echo PASS
