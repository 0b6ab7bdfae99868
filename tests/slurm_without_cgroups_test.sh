#!/usr/bin/env bash
# CTest (label slurm): scripts/slurm-local.sh where no cgroup filesystem is mounted (containers,
# chroots). Slurm 22.05's slurmd refuses to start there unless told which cgroup plugin to
# load; the script detects that and writes a cgroup.conf. This test hides /sys/fs/cgroup
# behind an empty tmpfs in a mount namespace of its own, starts the cluster, and checks
# that a batch job runs and that the script said why it runs without cgroups.
# Exit 77 (skipped, with the reason) where Slurm or a private mount namespace is not available.
# Usage: slurm_without_cgroups_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
# unshare makes every mount private by changing the propagation of /, which fails inside a
# chroot (its / is no mount point); there, keep the propagation and make /sys private from
# inside, so the tmpfs below cannot reach the mounts outside the namespace.
unshare_args=(-m)
if ! unshare -m true 2>/dev/null; then
  unshare_args=(-m --propagation unchanged)
  if ! unshare "${unshare_args[@]}" true 2>/dev/null; then
    echo "SKIPPED: cannot make a private mount namespace here (unshare -m needs CAP_SYS_ADMIN)"
    exit 77
  fi
fi
# The inner script runs inside the namespace; its daemons are stopped before it leaves.
cat >"$work/inner.sh" <<'INNER'
set -euo pipefail
src=$1 work=$2 cluster=$2/cluster
if [ "$3" = private-sys ]; then
  mount --make-rprivate /sys 2>/dev/null || mount --make-rprivate /sys/fs/cgroup 2>/dev/null || {
    echo "SKIPPED: cannot make /sys private in the mount namespace"; exit 77; }
fi
mount -t tmpfs none /sys/fs/cgroup
set +e
bash "$src/scripts/slurm-local.sh" start "$cluster" >"$work/start.log" 2>&1
rc=$?
set -e
if [ $rc -eq 3 ]; then echo "SKIPPED: Slurm cannot run here: $(tail -1 "$work/start.log")"; exit 77; fi
[ $rc -eq 0 ] || { echo "FAIL: the cluster did not start without cgroups:"; cat "$work/start.log"; exit 1; }
trap 'bash "$src/scripts/slurm-local.sh" stop "$cluster" >/dev/null 2>&1 || true' EXIT
grep -q "no cgroup filesystem on /sys/fs/cgroup" "$work/start.log" ||
  { echo "FAIL: the script did not say it runs without cgroups"; cat "$work/start.log"; exit 1; }
grep -qx "CgroupPlugin=cgroup/v1" "$cluster/cgroup.conf" || { echo "FAIL: no cgroup.conf"; exit 1; }
eval "$(bash "$src/scripts/slurm-local.sh" env "$cluster")"
export PATH=$PATH:/usr/sbin:/sbin
sbatch --wait -o "$work/job.out" --wrap "echo job-ran-on-\$(hostname -s)" >/dev/null
grep -q "^job-ran-on-" "$work/job.out" || { echo "FAIL: the job did not run"; cat "$work/job.out"; exit 1; }
echo "a batch job ran on a cluster without cgroups: $(cat "$work/job.out")"
INNER
mode=as-is
[ ${#unshare_args[@]} -eq 1 ] || mode=private-sys
timeout 200 unshare "${unshare_args[@]}" bash "$work/inner.sh" "$src" "$work" "$mode"
