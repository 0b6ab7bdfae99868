#!/usr/bin/env bash
# CTest (label slurm): passforge farm on a real one-node Slurm cluster (scripts/slurm-local.sh).
# 1. 3 frames x 2 tiles submitted, merged on the farm, each frame bit-identical (every pass,
#    the metadata but time stamps) to a local render of the same frame.
# 2. A second job with one render task cancelled before it runs: status reports that frame
#    failed, --resume submits exactly one render task and one merge, and the job finishes.
# Exit 77 (skipped, with the reason) where Slurm cannot run here.
# Usage: farm_slurm_test.sh PASSFORGE SOURCE_DIR WORK_DIR
set -euo pipefail
pf=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cluster=$work/cluster
set +e
bash "$src/scripts/slurm-local.sh" start "$cluster" > "$work/cluster-start.log" 2>&1
rc=$?
set -e
if [ $rc -eq 3 ]; then
  echo "SKIPPED: Slurm cannot run here: $(tail -1 "$work/cluster-start.log")"
  exit 77
elif [ $rc -ne 0 ]; then
  cat "$work/cluster-start.log"; exit 1
fi
trap 'bash "$src/scripts/slurm-local.sh" stop "$cluster" > /dev/null 2>&1 || true' EXIT
eval "$(bash "$src/scripts/slurm-local.sh" env "$cluster")"

scene=$src/examples/turntable.json
small=(--resolution 32x24 --samples 1 --set options.final_gather.enabled=false)
fail() { echo "FAIL: $*"; exit 1; }

same_as_local() {  # FRAME MERGED: bit-identical pixels and metadata but time stamps
  "$pf" render "$scene" --frame "$1" "${small[@]}" --quiet --preview none -o "$work/local.$1.exr"
  idiff -a -q -fail 0 -warn 0 "$work/local.$1.exr" "$2" > /dev/null || fail "frame $1 differs: $2"
  diff <("$pf" info "$work/local.$1.exr" | tail -n +2 | grep -v 'DateTime\|renderSeconds') \
       <("$pf" info "$2" | tail -n +2 | grep -v 'DateTime\|renderSeconds') \
    || fail "frame $1: metadata differ"
}

# --- 1: a whole job
start=$(date +%s%N)
"$pf" farm submit "$scene" --frames 1001-1003 --tiles 2 "${small[@]}" --cpus-per-task 1 \
  --job-dir "$work/job1" | tee "$work/submit1.txt"
grep -q "submitted: render job [0-9]* (6 tasks), 3 merge jobs" "$work/submit1.txt" \
  || fail "first submission"
"$pf" farm status "$work/job1" --wait --timeout 180 | tee "$work/status1.txt" \
  || fail "job 1 did not finish: $(cat "$work/status1.txt")"
end=$(date +%s%N)
grep -q "3 frames: 3 done" "$work/status1.txt" || fail "job 1 status"
for f in 1001 1002 1003; do same_as_local $f "$work/job1/frames/turntable.$f.exr"; done
echo "job 1: 3 frames x 2 tiles on Slurm in $(( (end - start) / 1000000 )) ms, merged bit-identical"

# --- 2: a cancelled task, then --resume
"$pf" farm submit "$scene" --frames 1001-1003 --tiles 2 "${small[@]}" --cpus-per-task 1 \
  --sbatch-arg=--begin=now+4 --job-dir "$work/job2" | tee "$work/submit2.txt"
job=$(sed -n 's/^submitted: render job \([0-9]*\) .*/\1/p' "$work/submit2.txt")
scancel "${job}_3"  # frame 1002, tile 1, before it starts
set +e
"$pf" farm status "$work/job2" --wait --timeout 180 > "$work/status2.txt"
rc=$?
set -e
cat "$work/status2.txt"
[ $rc -eq 3 ] || fail "status after the cancel should exit 3, got $rc"
grep -q "frame   1002  failed   tiles 1/2" "$work/status2.txt" || fail "frame 1002 not failed"
grep -q "3 frames: 2 done, 0 running, 0 pending, 1 failed" "$work/status2.txt" || fail "status 2"
"$pf" farm submit --resume "$work/job2" | tee "$work/resume.txt"
grep -q "resume .*: 1 render tasks, 1 merges to submit" "$work/resume.txt" || fail "resume plan"
grep -q "sbatch --array=3 " "$work/resume.txt" || fail "resume should submit task 3 only"
"$pf" farm status "$work/job2" --wait --timeout 180 | tee "$work/status3.txt" \
  || fail "job 2 did not finish after --resume"
grep -q "3 frames: 3 done" "$work/status3.txt" || fail "status 3"
same_as_local 1002 "$work/job2/frames/turntable.1002.exr"
# Nothing left: a second resume submits nothing and renders no finished frame again.
"$pf" farm submit --resume "$work/job2" | grep -q "0 render tasks, 0 merges" || fail "resume 2"
echo "PASS"
