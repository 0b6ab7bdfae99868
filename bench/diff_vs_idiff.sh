#!/usr/bin/env bash
# passforge diff against idiff -a, in the same run, on the same two 1920x1080 float EXRs
# with 12 layers (zip). Two scenarios: "regression" (3 of 12 layers differ, as after a
# shading change) and "all" (every layer differs, so no byte-identical shortcut applies).
# Reports the median wall time and the peak RSS (GNU time) of each, and their ratios.
# Usage: diff_vs_idiff.sh PASSFORGE DIFF_BENCH_INPUT WORKDIR [RUNS] [SCENARIOS]
set -euo pipefail
pf=$1 gen=$2 work=$3 runs=${4:-5} scenarios=${5:-"regression all"}
command -v idiff >/dev/null || { echo "idiff not found (openimageio-tools)"; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package 'time')"; exit 1; }
mkdir -p "$work"

# Runs a command `runs` times (its exit code is a verdict, not an error); prints
# "median_seconds max_peak_rss_kib exit_code".
measure() {
  local times=() peak=0 code=0
  for ((i = 0; i < runs; i++)); do
    local t0 t1 rss
    t0=$(date +%s%N)
    /usr/bin/time -f "%M" -o "$work/rss.txt" "$@" >/dev/null 2>&1 && code=0 || code=$?
    t1=$(date +%s%N)
    times+=($(( (t1 - t0) / 1000 )))
    rss=$(tail -n1 "$work/rss.txt")
    [ "$rss" -gt "$peak" ] && peak=$rss
  done
  local median
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  echo "$(awk -v us="$median" 'BEGIN { printf "%.3f", us / 1e6 }') $peak $code"
}

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
echo "machine: ${cpu:-unknown}, $(nproc) cores, $(free -g | awk '/^Mem:/ { print $2 }') GiB"
for scenario in $scenarios; do
  ref=$work/diff_ref_$scenario.exr new=$work/diff_new_$scenario.exr
  "$gen" "$ref" "$new" "$scenario"
  ours=("$pf" diff "$ref" "$new" --quiet)
  theirs=(idiff -a "$ref" "$new")
  # Warm the page cache for both, then measure each on the same files in the same run.
  "${ours[@]}" >/dev/null 2>&1 || true
  "${theirs[@]}" >/dev/null 2>&1 || true
  read -r pf_s pf_kb pf_code < <(measure "${ours[@]}")
  read -r id_s id_kb id_code < <(measure "${theirs[@]}")
  echo
  echo "scenario: $scenario ($(du -h "$ref" | cut -f1) + $(du -h "$new" | cut -f1))"
  echo "passforge: ${ours[*]}  (exit $pf_code)"
  echo "idiff:     ${theirs[*]}  (exit $id_code)"
  printf '%-10s %10s %14s\n' tool "wall (s)" "peak RSS (MiB)"
  printf '%-10s %10s %14s\n' passforge "$pf_s" "$(awk -v k="$pf_kb" 'BEGIN { printf "%.1f", k / 1024 }')"
  printf '%-10s %10s %14s\n' idiff "$id_s" "$(awk -v k="$id_kb" 'BEGIN { printf "%.1f", k / 1024 }')"
  awk -v a="$id_s" -v b="$pf_s" -v c="$id_kb" -v d="$pf_kb" \
    'BEGIN { printf "idiff/passforge: wall x%.2f, peak memory x%.2f (median of '"$runs"' runs)\n", a / b, c / d }'
done
