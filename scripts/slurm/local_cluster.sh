#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for testing the job scripts of this folder: munged,
# slurmctld and slurmd from Debian's packages (slurm-wlm, munge), configured for 127.0.0.1 in DIR,
# with their own key, sockets, ports, state and logs there; nothing outside DIR is written.  As root.
#
#   scripts/slurm/local_cluster.sh start DIR   # prints the SLURM_CONF to export for sbatch & co.
#   scripts/slurm/local_cluster.sh stop DIR    # stops the three daemons (by their pid files)
#
# The node has this machine's CPUs and 1 GB of memory per job step by default; jobs run as root.
set -euo pipefail

die() { echo "local_cluster: $*" >&2; exit 1; }

# A free TCP port on 127.0.0.1 (the kernel's choice).
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# Wait up to $2 s for the command $1 to succeed.
wait_for() {
  local i
  for ((i = 0; i < $2 * 10; i++)); do
    if eval "$1" >/dev/null 2>&1; then return 0; fi
    sleep 0.1
  done
  return 1
}

start() {
  local d=$1
  [ "$(id -u)" -eq 0 ] || die "needs root (slurmd starts the jobs)"
  for b in munged slurmctld slurmd sbatch; do command -v "$b" >/dev/null || die "$b missing: apt-get install slurm-wlm munge"; done
  mkdir -p "$d"/{munge,state,spool,log}
  d=$(cd "$d" && pwd)
  chmod 755 "$d/munge" # the socket: reachable by every job's user
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$d/munge/munge.key"
  munged --force --key-file="$d/munge/munge.key" --socket="$d/munge/munge.socket" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" --seed-file="$d/munge/munged.seed"
  wait_for "[ -S '$d/munge/munge.socket' ]" 10 || die "munged did not start (see $d/log/munged.log)"
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$d/slurm.conf" <<CONF
# one-node test cluster (scripts/slurm/local_cluster.sh)
ClusterName=mmcsim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$d/slurm.conf
  slurmctld -f "$d/slurm.conf" -i
  slurmd -f "$d/slurm.conf"
  wait_for "sinfo -h -o %T | grep -q -E '^(idle|mixed|allocated)'" 30 ||
    die "the node did not come up (see $d/log/slurmctld.log, $d/log/slurmd.log)"
  echo "$d/slurm.conf"
}

stop() {
  local d=$1 f pid
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    [ -f "$d/$f" ] || continue
    pid=$(cat "$d/$f")
    [ -n "$pid" ] && kill "$pid" 2>/dev/null || true
    for ((i = 0; i < 100; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}

case "${1:-}" in
  start) start "${2:?DIR}" ;;
  stop) stop "${2:?DIR}" ;;
  *) echo "usage: $0 start|stop DIR" >&2; exit 2 ;;
esac
