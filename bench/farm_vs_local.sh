#!/usr/bin/env bash
# The farm's overhead on a one-node local Slurm (scripts/slurm-local.sh): a 3-frame x
# 2-tile job of the turntable against the same frames rendered locally in one process,
# and one frame split in 4 tiles (rendered one after another, then merged) against the
# unsplit frame. Results go to bench/RESULTS.md ("farm").
# Usage: bench/farm_vs_local.sh [BUILD_DIR]   (starts and stops a cluster in BUILD/bench-slurm)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
pf=$PWD/$build/src/cmd/passforge
work=$PWD/$build/bench-farm
rm -rf "$work" && mkdir -p "$work"
bash scripts/slurm-local.sh start "$PWD/$build/bench-slurm" > /dev/null
trap 'bash scripts/slurm-local.sh stop "$PWD/$build/bench-slurm" > /dev/null' EXIT
eval "$(bash scripts/slurm-local.sh env "$PWD/$build/bench-slurm")"
scene=examples/turntable.json
ms() { echo $(( $(date +%s%N) / 1000000 )); }

t0=$(ms)
"$pf" farm submit "$scene" --frames 1001-1003 --tiles 2 --cpus-per-task 1 \
  --job-dir "$work/job" > /dev/null
t1=$(ms)
"$pf" farm status "$work/job" --wait --timeout 600 > /dev/null
t2=$(ms)
"$pf" render "$scene" --frames 1001-1003 --quiet --preview none -o "$work/local.####.exr"
t3=$(ms)
echo "3 frames x 2 tiles on Slurm: $((t2 - t0)) ms (submit $((t1 - t0)) ms)"
echo "the same 3 frames locally, one process: $((t3 - t2)) ms"
grep -h "^time:" "$work"/job/logs/render-*.log | sed -n 1,2p

t4=$(ms)
"$pf" render "$scene" --frame 1010 --quiet --preview none -o "$work/whole.exr"
t5=$(ms)
for i in 0 1 2 3; do
  "$pf" render "$scene" --frame 1010 --quiet --preview none --tile $i/4 -o "$work/t$i.exr"
done
t6=$(ms)
"$pf" merge "$work"/t{0,1,2,3}.exr -o "$work/merged.exr" --quiet
t7=$(ms)
"$pf" render "$scene" --frame 1010 --resolution 8x8 --samples 1 --quiet --preview none \
  --set options.final_gather.enabled=false -o "$work/empty.exr"
t8=$(ms)
echo "frame 1010 unsplit: $((t5 - t4)) ms; 4 tiles one after another: $((t6 - t5)) ms; merge: $((t7 - t6)) ms"
echo "a process that renders (almost) nothing: $((t8 - t7)) ms"
idiff -a -q -fail 0 -warn 0 "$work/whole.exr" "$work/merged.exr" > /dev/null && echo "merged == unsplit"
