#!/usr/bin/env bash
# The equal-noise race of issue #14: the occlusion scene (Cornell box, bunny x4, the
# 1M-triangle bumpy ball; every surface mib_amb_occlusion) rendered by Blender 3.4 Cycles
# (CPU, 2 threads, 64 spp, AO pass) and by passforge (occlusion pass), at 640x360.
#
# - Cycles' noise: the RMS of the difference of two seeds' renders divided by sqrt(2),
#   over every pixel (background pixels are 0 in both renderers and count in both).
# - passforge's noise: the RMSE against a converged passforge render (REFERENCE camera
#   samples x probes, cached in WORKDIR by binary and scene), over every pixel.
# - The race: the cheapest passforge setting (camera samples x probes, from LADDER) whose
#   noise is <= Cycles' 64-spp noise, and the ratio of the wall times, each measured from
#   process start to file written, the renderers alternating in the same run.
#
# The same quantity (see ao_vs_cycles_blender.py for the Cycles side): Cycles' AO pass is a
# cosine-weighted binary visibility about the shading normal, one ray per sample, up to the
# world's AO distance. passforge's occlusion pass (docs/passes.md: occlusion.A is the
# unoccluded share, R/G/B the bright/dark mix, here 1/0, so equal) with spread 1.0 probes
# the same cosine hemisphere and with max_distance 0 counts any hit. The AO distance
# (AO_DISTANCE, 1000) exceeds the scene diagonal (~3.5, checked by the Blender script), so
# "within the distance" is "anywhere". The script checks it: the means of the two images
# (whole frame and quadrants, which also checks orientation and framing) must agree within
# MEAN_TOLERANCE / QUADRANT_TOLERANCE, else exit 1.
#
# Usage: ao_vs_cycles.sh [PASSFORGE] [SHARED] [WORKDIR] [BUMPY_OBJ]
#   PASSFORGE  default build/src/cmd/passforge;  SHARED  default ../shared
#   WORKDIR    default build/bench/ao_vs_cycles-data (all outputs go there)
#   BUMPY_OBJ  the gen_bumpy.py 1000 500 ball; generated into WORKDIR when not given
# Environment: CYCLES_SPP (64), WIDTH/HEIGHT (640/360), THREADS (2), REFERENCE (32x32),
#   LADDER ("1x16 1x32 2x16 1x64 2x32 4x16 5x16 4x20 2x64 4x32 8x16 8x32 16x16"), AO_DISTANCE (1000),
#   MEAN_TOLERANCE (0.005), QUADRANT_TOLERANCE (0.01), BLENDER (blender);
#   PREPARE_ONLY=1 renders and caches the reference, then exits before the timed runs.
# The reference's own noise counts in passforge's RMSE (conservatively, against passforge):
# at 32x32 = 1024 probes against a 64-probe setting it adds sqrt(1 + 64/1024) = +3% at most.
# Exit: 0 measured, 1 a failed run or a failed check, 77 "SKIPPED" when Blender is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pf=${1:-build/src/cmd/passforge}
shared=${2:-../shared}
work=${3:-build/bench/ao_vs_cycles-data}
bumpy=${4:-}
spp=${CYCLES_SPP:-64} width=${WIDTH:-640} height=${HEIGHT:-360} threads=${THREADS:-2}
reference=${REFERENCE:-32x32}
ladder=${LADDER:-"1x16 1x32 2x16 1x64 2x32 4x16 5x16 4x20 2x64 4x32 8x16 8x32 16x16"}
ao_distance=${AO_DISTANCE:-1000}
mean_tol=${MEAN_TOLERANCE:-0.005} quad_tol=${QUADRANT_TOLERANCE:-0.01}
blender=${BLENDER:-blender}
py=/usr/bin/python3
stats=$here/ao_vs_cycles_stats.py

fail() { echo "ao_vs_cycles: $*" >&2; exit 1; }
command -v "$blender" >/dev/null || { echo "SKIPPED: $blender not found (Debian package blender)"; exit 77; }
[ -x "$pf" ] || fail "passforge binary '$pf' not found or not executable"
[ -d "$shared/scenes" ] || fail "shared dir '$shared' has no scenes/"
command -v oiiotool >/dev/null || fail "oiiotool not found (openimageio-tools)"
"$py" -c "import numpy" 2>/dev/null || fail "$py has no numpy (python3-numpy)"
mkdir -p "$work"
pf=$(realpath "$pf") shared=$(realpath "$shared") work=$(realpath "$work")
cornell=$shared/scenes/cornell/CornellBox-Original.obj
bunny=$shared/scenes/bunny/bunny.obj
for f in "$cornell" "$bunny"; do [ -f "$f" ] || fail "missing $f"; done
if [ -z "$bumpy" ]; then
  bumpy=$work/bumpy1m.obj
  if [ ! -s "$bumpy" ]; then
    echo "generating $bumpy (gen_bumpy.py 1000 500)"
    "$py" "$shared/scenes/gen_bumpy.py" 1000 500 "$bumpy.tmp" && mv "$bumpy.tmp" "$bumpy"
  fi
fi
[ -s "$bumpy" ] || fail "bumpy OBJ '$bumpy' missing or empty"
bumpy=$(realpath "$bumpy")

# passforge's scene: ao16.json of issue 14 at the race resolution, spread 1 (see above).
scene=$work/ao_race.json
cat >"$scene" <<EOF
{
  "options": {"width": $width, "height": $height, "samples": 1},
  "camera": {"eye": [0, 1, 3.9], "target": [0, 1, 0], "fov": 40},
  "shaders": [{"name": "ao", "type": "mib_amb_occlusion",
               "params": {"samples": 16, "spread": 1.0, "max_distance": 0,
                          "bright": [1, 1, 1, 1], "dark": [0, 0, 0, 0]}}],
  "materials": [{"name": "ao", "surface": "ao"}],
  "objects": [
    {"name": "cornell", "type": "mesh", "file": "$cornell"},
    {"name": "bunny", "type": "mesh", "file": "$bunny"},
    {"name": "bumpy", "type": "mesh", "file": "$bumpy"}
  ],
  "instances": [
    {"name": "cornell", "object": "cornell", "material": "ao"},
    {"name": "bunny", "object": "bunny", "material": "ao",
     "transform": {"scale": 4, "translate": [-0.45, 0.28, 0.45]}},
    {"name": "bumpy", "object": "bumpy", "material": "ao",
     "transform": {"scale": 0.35, "translate": [0.33, 0.98, 0.3]}}
  ],
  "outputs": {"exr": "ao_race.exr", "passes": ["occlusion"]}
}
EOF

now_ns() { date +%s%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", (b - a) / 1e9 }'; }
# Sets run_written (process start to OUT's last write, its mtime) and run_exit (to process
# exit: Blender spends a moment shutting down after the file is written). Runs in this
# shell, not in $(...), so that fail ends the script.
elapsed() {
  local t0=$1 t1=$2 out=$3 written
  written=$(stat -c %.9Y "$out" | tr -d .)
  run_written=$(seconds "$t0" "$written") run_exit=$(seconds "$t0" "$t1")
}

# passforge_run CxP OUT LOG: one timed render (elapsed sets run_written, run_exit).
passforge_run() {
  local cam=${1%x*} probes=${1#*x} out=$2 log=$3 t0 t1
  rm -f "$out"
  t0=$(now_ns)
  "$pf" render "$scene" -o "$out" --preview none --threads "$threads" \
    --set "options.samples=$cam" --set "shaders.ao.params.samples=$probes" >"$log" 2>&1 ||
    fail "passforge $1 failed (exit $?), see $log"
  t1=$(now_ns)
  [ -s "$out" ] || fail "passforge $1 wrote no $out"
  elapsed "$t0" "$t1" "$out"
}
# passforge's own phase times: "build B + render R" (build: OBJ parse and BVH).
passforge_render_s() {
  sed -n 's/^time:.* build \([0-9.]*\)s *render \([0-9.]*\)s.*/build \1 + render \2/p' "$1" | tail -n1
}

# cycles_run SEED OUT LOG: one timed render (elapsed sets run_written, run_exit).
cycles_run() {
  local seed=$1 out=$2 log=$3 t0 t1
  rm -f "$out"
  t0=$(now_ns)
  "$blender" -b --factory-startup --python-exit-code 1 -t "$threads" \
    -P "$here/ao_vs_cycles_blender.py" -- "$cornell" "$bunny" "$bumpy" "$out" \
    "$spp" "$seed" "$width" "$height" "$threads" "$ao_distance" >"$log" 2>&1 ||
    fail "Cycles seed $seed failed (exit $?), see $log"
  t1=$(now_ns)
  [ -s "$out" ] || fail "Cycles seed $seed wrote no $out"
  elapsed "$t0" "$t1" "$out"
}
# Blender's own "Time:" (scene sync + BVH + path tracing) and the path tracing alone.
cycles_time_s() { sed -n 's/^ *Time: \([0-9]*\):\([0-9.]*\).*/\1 \2/p' "$1" | tail -n1 |
  awk '{ printf "%.2f", $1 * 60 + $2 }'; }
cycles_trace_s() {
  oiiotool --info -v "$1" | sed -n 's/.*cycles.ViewLayer.render_time: "\([0-9]*\):\([0-9.]*\)".*/\1 \2/p' |
    awk '{ printf "%.2f", $1 * 60 + $2 }'
}
value() { awk -v k="$1" '$1 == k { $1 = ""; sub(/^ /, ""); print; exit }'; }

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
pf_version=$("$pf" --version 2>&1 | head -n1)
bl_version=$("$blender" --version 2>/dev/null | head -n1)
echo "machine: ${cpu:-unknown}, $(nproc) cores, $(free -g | awk '/^Mem:/ { print $2 }') GiB; $(date '+%F %T')"
echo "passforge: $pf ($pf_version); $bl_version; ${width}x${height}, $threads threads each"

# The converged passforge render, cached by binary, scene and setting (untimed).
key=$(cat "$pf" "$scene" <(echo "$reference") | sha256sum | cut -c1-16)
ref=$work/reference-$reference-$key.exr
if [ ! -s "$ref" ]; then
  echo "rendering the converged passforge reference ($reference, untimed; cached as $ref)"
  passforge_run "$reference" "$ref.tmp.exr" "$work/reference.log"
  mv "$ref.tmp.exr" "$ref"
fi

[ "${PREPARE_ONLY:-0}" = 1 ] && { echo "reference cached: $ref"; exit 0; }

load_before=$(cut -d" " -f1-3 /proc/loadavg)
# Alternate: Cycles seed 1, the passforge ladder, Cycles seed 2, the chosen setting twice.
echo "Cycles seed 1 ($spp spp)..."
cycles_run 1 "$work/cycles_s1.exr" "$work/cycles_s1.log"
c1_wall=$run_written c1_exit=$run_exit
declare -A wall exit_s noise render
chosen="" tried=()
level=""
for s in $ladder; do
  [[ $s =~ ^[0-9]+x[0-9]+$ ]] || fail "bad LADDER entry '$s' (want CAMxPROBES)"
  product=$((${s%x*} * ${s#*x}))
  # Stop after the first probe-count level that reaches the target.
  if [ -n "$chosen" ] && [ "$product" != "$level" ]; then break; fi
  echo "passforge $s..."
  passforge_run "$s" "$work/passforge_$s.exr" "$work/passforge_$s.log"
  wall[$s]=$run_written exit_s[$s]=$run_exit
  render[$s]=$(passforge_render_s "$work/passforge_$s.log")
  tried+=("$s")
  noise[$s]=$("$py" "$stats" rmse "$work/passforge_$s.exr" "$ref" occlusion.A | value rmse)
  if [ -z "${target:-}" ]; then  # after the first passforge run, so the renderers alternate
    echo "Cycles seed 2 ($spp spp)..."
    cycles_run 2 "$work/cycles_s2.exr" "$work/cycles_s2.log"
    c2_wall=$run_written c2_exit=$run_exit
    "$py" "$stats" noise "$work/cycles_s1.exr" "$work/cycles_s2.exr" ViewLayer.AO.R \
      >"$work/cycles_noise.txt"
    target=$(value noise <"$work/cycles_noise.txt")
    echo "Cycles $spp-spp noise: $target"
  fi
  echo "  noise ${noise[$s]}, wall ${wall[$s]} s"
  if awk -v n="${noise[$s]}" -v t="$target" 'BEGIN { exit !(n <= t) }'; then
    if [ -z "$chosen" ] || awk -v a="${wall[$s]}" -v b="${wall[$chosen]}" 'BEGIN { exit !(a < b) }'; then
      chosen=$s
    fi
    level=$product
  fi
done

if [ -n "$chosen" ]; then
  echo "passforge $chosen again (twice, for its median)..."
  passforge_run "$chosen" "$work/passforge_$chosen.exr" "$work/passforge_${chosen}_2.log"
  w2=$run_written
  passforge_run "$chosen" "$work/passforge_$chosen.exr" "$work/passforge_${chosen}_3.log"
  w3=$run_written
  chosen_runs="${wall[$chosen]} $w2 $w3"
  chosen_wall=$(printf '%s\n' "${wall[$chosen]}" "$w2" "$w3" | sort -n | sed -n 2p)
fi
load_after=$(cut -d" " -f1-3 /proc/loadavg)

cmp=$("$py" "$stats" compare "$work/cycles_s1.exr" "$work/cycles_s2.exr" ViewLayer.AO.R \
  "$ref" occlusion.A occlusion.R)
c1_time=$(cycles_time_s "$work/cycles_s1.log") c2_time=$(cycles_time_s "$work/cycles_s2.log")
c1_trace=$(cycles_trace_s "$work/cycles_s1.exr") c2_trace=$(cycles_trace_s "$work/cycles_s2.exr")
cycles_wall=$(awk -v a="$c1_wall" -v b="$c2_wall" 'BEGIN { printf "%.2f", (a + b) / 2 }')

echo
echo "load average: $load_before before the timed runs, $load_after after (2 cores)"
echo
echo "| ${width}x${height}, $threads threads | setting | noise (RMS) | wall to file written (to exit), s | render, s |"
echo "|---|---|---|---|---|"
echo "| Cycles seed 1 | $spp spp | $target (two seeds) | $c1_wall ($c1_exit) | $c1_time (path tracing $c1_trace) |"
echo "| Cycles seed 2 | $spp spp | | $c2_wall ($c2_exit) | $c2_time (path tracing $c2_trace) |"
for s in "${tried[@]}"; do
  mark=""
  [ "$s" = "$chosen" ] && mark=" **chosen**"
  runs="${wall[$s]} (${exit_s[$s]})"
  [ "$s" = "$chosen" ] && runs="$chosen_wall (median of $chosen_runs)"
  echo "| passforge$mark | $s (camera x probes) | ${noise[$s]} | $runs | ${render[$s]} |"
done
if [ -n "$chosen" ]; then
  ratio=$(awk -v c="$cycles_wall" -v p="$chosen_wall" 'BEGIN { printf "%.2f", c / p }')
  echo "| **Cycles / passforge, wall at equal noise** | | | **x$ratio** | |"
else
  echo "| passforge | none of: $ladder | reached $target | | |"
fi
covered=$(value covered_fraction <"$work/cycles_noise.txt")
echo
echo "Noise is over all ${width}x${height} pixels; over the $(awk -v c="$covered" \
  'BEGIN { printf "%.1f", 100 * c }')% a surface covers (background is 0 in both renderers)" \
  "each noise figure is divided by sqrt($covered): Cycles $(value noise_covered <"$work/cycles_noise.txt")."
echo
echo "Same quantity: converged passforge ($reference) against the mean of the two Cycles seeds"
echo
echo "| image | mean | quadrant means TL TR BL BR |"
echo "|---|---|---|"
echo "| Cycles AO pass (seeds 1+2) | $(value cycles_mean <<<"$cmp") | $(value cycles_quadrants <<<"$cmp") |"
echo "| passforge occlusion.A ($reference) | $(value passforge_mean <<<"$cmp") | $(value passforge_quadrants <<<"$cmp") |"
echo
echo "per-pixel RMS of the difference $(value rms_difference <<<"$cmp"), of which not explained" \
  "by Cycles' noise $(value rms_unexplained <<<"$cmp"); passforge max |occlusion.A - occlusion.R|" \
  "$(value passforge_check_max <<<"$cmp")"

mean_delta=$(awk -v a="$(value cycles_mean <<<"$cmp")" -v b="$(value passforge_mean <<<"$cmp")" \
  'BEGIN { d = a - b; if (d < 0) d = -d; printf "%.6f", d }')
quad_delta=$(value max_quadrant_delta <<<"$cmp")
echo "mean difference $mean_delta (tolerance $mean_tol), largest quadrant difference $quad_delta" \
  "(tolerance $quad_tol)"
awk -v m="$mean_delta" -v mt="$mean_tol" -v q="$quad_delta" -v qt="$quad_tol" \
  'BEGIN { exit !(m <= mt && q <= qt) }' || fail "the two renderers' converged means disagree"
