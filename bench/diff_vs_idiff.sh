#!/usr/bin/env bash
# passforge diff against idiff -a, in the same run, on the same two 1920x1080 float EXRs
# with 12 layers (zip). Scenarios: "regression" (3 of 12 layers differ, as after a shading
# change), "all" (every layer differs, so no byte-identical shortcut applies), "same" (an
# unchanged re-render); a "-multipart" suffix writes one part per layer (as Nuke does).
# The tools run alternately, run after run, so load on a shared machine hits them alike.
# Reports the median wall time, CPU time and peak RSS (GNU time) of each, and the ratios.
# BASELINE=/path/to/older/passforge adds that binary to the rotation (before/after).
# Usage: diff_vs_idiff.sh PASSFORGE DIFF_BENCH_INPUT WORKDIR [RUNS] [SCENARIOS]
set -euo pipefail
pf=$1 gen=$2 work=$3 runs=${4:-5} scenarios=${5:-"regression all"}
baseline=${BASELINE:-}
command -v idiff >/dev/null || { echo "idiff not found (openimageio-tools)"; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package 'time')"; exit 1; }
mkdir -p "$work"

median() { sort -n | sed -n "$(((runs + 1) / 2))p"; }

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
echo "machine: ${cpu:-unknown}, $(nproc) cores, $(free -g | awk '/^Mem:/ { print $2 }') GiB"
for scenario in $scenarios; do
  kind=${scenario%-multipart} layout=()
  [ "$kind" != "$scenario" ] && layout=(multipart)
  ref=$work/diff_ref_$scenario.exr new=$work/diff_new_$scenario.exr
  "$gen" "$ref" "$new" "$kind" "${layout[@]}"
  names=(passforge idiff) cmds=("$pf diff $ref $new --quiet" "idiff -a $ref $new")
  if [ -n "$baseline" ]; then
    names+=(baseline) cmds+=("$baseline diff $ref $new --quiet")
  fi
  # Warm the page cache, then alternate the tools on the same files.
  for c in "${cmds[@]}"; do $c >/dev/null 2>&1 || true; done
  declare -A wall=() cpus=() peak=() code=()
  for ((i = 0; i < runs; i++)); do
    for k in "${!cmds[@]}"; do
      t0=$(date +%s%N)
      /usr/bin/time -f "%U %S %M" -o "$work/time.txt" ${cmds[$k]} >/dev/null 2>&1 &&
        code[$k]=0 || code[$k]=$?
      t1=$(date +%s%N)
      read -r user sys rss < <(tail -n1 "$work/time.txt")
      wall[$k]+="$(((t1 - t0) / 1000)) "
      cpus[$k]+="$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%d", (u + s) * 1e6 }') "
      [ "$rss" -gt "${peak[$k]:-0}" ] && peak[$k]=$rss
    done
  done
  echo
  echo "scenario: $scenario ($(du -h "$ref" | cut -f1) + $(du -h "$new" | cut -f1)), load average: $(cut -d' ' -f1-3 /proc/loadavg)"
  printf '%-10s %10s %12s %14s %6s\n' tool "wall (s)" "CPU (s)" "peak RSS (MiB)" exit
  declare -A med=() medcpu=()
  for k in "${!cmds[@]}"; do
    med[$k]=$(printf '%s\n' ${wall[$k]} | median)
    medcpu[$k]=$(printf '%s\n' ${cpus[$k]} | median)
    printf '%-10s %10s %12s %14s %6s\n' "${names[$k]}" \
      "$(awk -v us="${med[$k]}" 'BEGIN { printf "%.3f", us / 1e6 }')" \
      "$(awk -v us="${medcpu[$k]}" 'BEGIN { printf "%.2f", us / 1e6 }')" \
      "$(awk -v k="${peak[$k]}" 'BEGIN { printf "%.1f", k / 1024 }')" "${code[$k]}"
  done
  awk -v a="${med[1]}" -v b="${med[0]}" -v c="${medcpu[1]}" -v d="${medcpu[0]}" \
    'BEGIN { printf "idiff/passforge: wall x%.2f, CPU x%.2f (median of '"$runs"' runs)\n", a / b, c / d }'
  if [ -n "$baseline" ]; then
    awk -v a="${med[2]}" -v b="${med[0]}" -v c="${med[1]}" \
      'BEGIN { printf "baseline/passforge: wall x%.2f; idiff/baseline: wall x%.2f\n", a / b, c / a }'
  fi
  unset wall cpus peak code med medcpu
done
