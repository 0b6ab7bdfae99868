#!/usr/bin/env bash
# A throwaway one-node Slurm cluster on this machine for tests, without systemd.
# Usage: slurm-local.sh start|stop|env DIR   (eval "$(slurm-local.sh env DIR)")
# Exit 3 means "Slurm cannot run here" (callers skip); exit 1 means it failed.
set -euo pipefail

usage() { echo "usage: $0 start|stop|env DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
DIR=$(realpath -m "$2")
CONF=$DIR/slurm.conf
export SLURM_CONF=$CONF
export PATH=$PATH:/usr/sbin:/sbin # the daemons live in sbin
NODE=$(hostname -s)               # slurmd names itself so; the conf must agree
TIMEOUT=${SLURM_LOCAL_TIMEOUT:-20}

skip() { echo "slurm-local: skip: $*" >&2; exit 3; }
have_tools() {
  local t
  for t in slurmctld slurmd sbatch munged munge unmunge; do command -v "$t" >/dev/null || return 1; done
}
ensure_tools() {
  have_tools && return 0
  command -v apt-get >/dev/null || skip "Slurm is not installed and there is no apt-get"
  inst() { DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge; }
  # Refresh the package lists only when the cached ones are not enough.
  { inst || { apt-get update && inst; }; } >>"$DIR/apt.log" 2>&1 ||
    skip "apt-get install slurm-wlm munge failed (see $DIR/apt.log)"
  have_tools || skip "slurm-wlm is installed but its commands are still missing"
}

munge_ok() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }
ensure_munge() {
  munge_ok && return 0
  local key=/etc/munge/munge.key _
  if [ ! -s "$key" ]; then
    mkdir -p /etc/munge
    (umask 077; mungekey --create --keyfile="$key" 2>/dev/null || dd if=/dev/urandom of="$key" bs=1024 count=1 status=none)
    chown munge:munge "$key" 2>/dev/null || true
    chmod 0400 "$key"
  fi
  mkdir -p /run/munge /var/lib/munge /var/log/munge
  chown munge:munge /run/munge /var/lib/munge /var/log/munge 2>/dev/null || true
  # No init system: run it as root; --force turns the ownership checks into warnings.
  munged --force 2>"$DIR/munged.err" || true
  for _ in $(seq 50); do munge_ok && return 0; sleep 0.1; done
  skip "munged does not work here: $(tail -n1 "$DIR/munged.err")"
}

# alive NAME: DIR/NAME.pid names a live NAME process (not a recycled pid).
alive() { [ "$(cat "/proc/$(cat "$DIR/$1.pid" 2>/dev/null)/comm" 2>/dev/null)" = "$1" ]; }
running() { kill -0 "$1" 2>/dev/null; }
kill_wait() {
  local pid _
  for pid; do
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do running "$pid" || break; sleep 0.1; done
    if running "$pid"; then kill -9 "$pid" 2>/dev/null || true; fi
  done
}

write_conf() {
  local mem hw
  # Claiming more memory than slurmd measures drains the node: keep 10% back.
  mem=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  # A socket/core/thread layout other than the real one also drains it.
  hw=$(slurmd -C 2>/dev/null | head -n1 | tr ' ' '\n' |
    grep -E '^(CPUs|Boards|SocketsPerBoard|CoresPerSocket|ThreadsPerCore)=' | tr '\n' ' ') || true
  cat >"$CONF" <<EOF
ClusterName=passforge-local
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Start jobs on the next 1 s tick instead of batching them for 3 s.
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
MpiDefault=none
ReturnToService=2
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
JobAcctGatherType=jobacct_gather/none
# No slurmdbd, so no sacct: finished jobs stay in squeue -t all / scontrol
# for MinJobAge s (up to a minute more), and in the jobcomp file for good.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/jobcomp.txt
MinJobAge=60
KillWait=5
NodeName=$NODE NodeAddr=127.0.0.1 ${hw:-CPUs=$(nproc) }RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  write_cgroup_conf
}

# Slurm 22.05's slurmd loads a cgroup plugin at start whatever ProctrackType and TaskPlugin
# say, and its autodetection fails where no cgroup filesystem is mounted (containers,
# chroots): "No filesystem mounted on /sys/fs/cgroup", "Unable to initialize cgroup plugin".
# There, name the v1 plugin instead of autodetecting: its init touches no filesystem, and
# with proctrack/linuxproc and task/none (above) nothing later asks it for a cgroup.
cgroup_mounted() { [ -e /sys/fs/cgroup/cgroup.controllers ] || [ -d /sys/fs/cgroup/systemd ]; }
write_cgroup_conf() {
  rm -f "$DIR/cgroup.conf"
  cgroup_mounted && return 0
  echo "slurm-local: no cgroup filesystem on /sys/fs/cgroup; running without cgroups" \
    "(proctrack/linuxproc, task/none, CgroupPlugin=cgroup/v1 unused)" >&2
  echo "CgroupPlugin=cgroup/v1" >"$DIR/cgroup.conf"
}

# wait_idle CTLD_PID SLURMD_PID: on failure, show why and stop both.
wait_idle() {
  local _ f st=none why=
  for _ in $(seq $((TIMEOUT * 4))); do
    # A daemon that died (bad config, port taken) will never get there.
    running "$1" || { why="slurmctld exited"; break; }
    running "$2" || { why="slurmd exited"; break; }
    st=$(timeout 3 sinfo -h -n "$NODE" -o %T 2>/dev/null | head -n1) || st=none
    case $st in idle | mixed | allocated) return 0 ;; esac
    sleep 0.25
  done
  echo "slurm-local: ${why:-node $NODE not idle after ${TIMEOUT}s (state: ${st:-none})}" >&2
  for f in slurmctld slurmd; do # the .out has what came before the log opened
    echo "--- $f (tail)" >&2; tail -n 20 "$DIR/$f.log" >&2 2>/dev/null || tail -n 20 "$DIR/$f.out" >&2 || true
  done
  kill_wait "$2" "$1"
  exit 1
}

stop_daemons() {
  local name
  for name in slurmd slurmctld; do if alive "$name"; then kill_wait "$(cat "$DIR/$name.pid")"; fi; done
}
start() {
  [ "$(id -u)" -eq 0 ] || skip "needs root (to install, run munged, and run the daemons as SlurmUser=root)"
  mkdir -p "$DIR"
  ensure_tools
  ensure_munge
  if alive slurmctld && alive slurmd; then # reuse it
    wait_idle "$(cat "$DIR/slurmctld.pid")" "$(cat "$DIR/slurmd.pid")"
    return 0
  fi
  stop_daemons # a half-running leftover would hold a port
  # Another cluster's daemons would own ports 6817/6818, and our sinfo would
  # then happily report *its* idle node.
  local name pid
  for name in slurmctld slurmd; do
    pid=$(pgrep -x "$name" | head -n1) || true
    [ -z "$pid" ] || { echo "slurm-local: another $name (pid $pid) is running; stop it first" >&2; exit 1; }
  done
  mkdir -p "$DIR/state" "$DIR/spool"
  write_conf
  # -D in a session of their own rather than self-daemonizing: we know the pids
  # at once, with no window before the pid files appear. -c: a fresh cluster
  # must not resurrect jobs from an earlier run's state.
  setsid slurmctld -D -c -f "$CONF" </dev/null >"$DIR/slurmctld.out" 2>&1 &
  local ctld=$!
  setsid slurmd -D -f "$CONF" </dev/null >"$DIR/slurmd.out" 2>&1 &
  wait_idle "$ctld" "$!"
}
stop() {
  local _
  if alive slurmctld; then
    scancel --partition=local 2>/dev/null || true
    # Let the steps die while slurmd is still there to clean them up.
    for _ in $(seq 40); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.25; done
  fi
  stop_daemons
}

case $1 in
  start) start ;;
  stop) stop ;;
  env) printf 'export SLURM_CONF=%q\n' "$CONF" ;;
  *) usage ;;
esac
