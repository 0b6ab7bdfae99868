#!/usr/bin/env bash
# passforge comp against the equivalent oiiotool command line, in the same run, on the same
# 1920x1080 float EXR (beauty + 7 lighting passes + 2 data passes, zip): sum the seven
# passes in the renderer's order, take alpha from beauty, write a zip float EXR.
# Reports, over alternating runs, the median wall time, the median CPU time (user+sys) and
# the peak RSS (GNU time) of each, and their ratios. The two outputs must be identical.
# Usage: comp_vs_oiiotool.sh PASSFORGE COMP_BENCH_INPUT WORKDIR [RUNS]
set -euo pipefail
pf=$1 gen=$2 work=$3 runs=${4:-5}
command -v oiiotool >/dev/null || { echo "oiiotool not found (openimageio-tools)"; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package 'time')"; exit 1; }
mkdir -p "$work"
in=$work/comp_input.exr
"$gen" "$in" 1920 1080

passes="ambient diffuse specular indirect glossy_reflection glossy_refraction emission"
oiio=(oiiotool)
n=0
for p in $passes; do
  oiio+=("$in" --ch "R=$p.R,G=$p.G,B=$p.B")
  [ $n -gt 0 ] && oiio+=(--add)
  n=$((n + 1))
done
oiio+=("$in" --ch A --chappend -d float --compression zip -o "$work/oiiotool.exr")
ours=("$pf" comp "$in" -o "$work/passforge.exr" --quiet)

# One timed run: appends wall microseconds, CPU seconds (user+sys) and peak RSS (KiB).
run_once() {
  local name=$1
  shift
  local t0 t1
  t0=$(date +%s%N)
  /usr/bin/time -f "%U %S %M" -o "$work/time.txt" "$@" >/dev/null
  t1=$(date +%s%N)
  read -r user sys rss <"$work/time.txt"
  echo "$(((t1 - t0) / 1000)) $(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }') $rss" \
    >>"$work/$name.runs"
}
median() { sort -n | sed -n "$(((runs + 1) / 2))p"; }

# Warm the page cache, then alternate the two tools so both see the same machine load.
load_before=$(cut -d" " -f1-3 /proc/loadavg)
"${ours[@]}" && "${oiio[@]}" >/dev/null
rm -f "$work/passforge.runs" "$work/oiiotool.runs"
for ((i = 0; i < runs; i++)); do
  run_once passforge "${ours[@]}"
  run_once oiiotool "${oiio[@]}"
done
stats() {  # name -> "wall_s cpu_s peak_kib"
  local f=$work/$1.runs
  echo "$(cut -d' ' -f1 "$f" | median | awk '{ printf "%.3f", $1 / 1e6 }')" \
    "$(cut -d' ' -f2 "$f" | median)" "$(cut -d' ' -f3 "$f" | sort -n | tail -n1)"
}
read -r pf_s pf_cpu pf_kb < <(stats passforge)
read -r oi_s oi_cpu oi_kb < <(stats oiiotool)

same="identical"
idiff -fail 0 -warn 0 "$work/passforge.exr" "$work/oiiotool.exr" >/dev/null || same="DIFFERENT"

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
echo "machine: ${cpu:-unknown}, $(nproc) cores, $(free -g | awk '/^Mem:/ { print $2 }') GiB," \
  "load average $load_before before, $(cut -d" " -f1-3 /proc/loadavg) after"
echo "passforge: ${ours[*]}"
echo "oiiotool:  ${oiio[*]}"
echo "outputs: $same (idiff -fail 0)"
printf '%-10s %10s %10s %14s\n' tool "wall (s)" "CPU (s)" "peak RSS (MiB)"
for t in passforge oiiotool; do
  if [ $t = passforge ]; then w=$pf_s c=$pf_cpu k=$pf_kb; else w=$oi_s c=$oi_cpu k=$oi_kb; fi
  printf '%-10s %10s %10s %14s\n' $t "$w" "$c" "$(awk -v k="$k" 'BEGIN { printf "%.1f", k / 1024 }')"
done
awk -v a="$oi_s" -v b="$pf_s" -v c="$oi_kb" -v d="$pf_kb" -v e="$oi_cpu" -v f="$pf_cpu" -v n="$runs" \
  'BEGIN { printf "oiiotool/passforge: wall x%.2f, CPU x%.2f, peak memory x%.2f (medians of %d alternating runs)\n", a / b, e / f, c / d, n }'
[ "$same" = identical ]
