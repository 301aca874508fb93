#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, on loopback, with its own configuration, state and
# logs under one folder (Debian's slurmctld, slurmd and munge; scripts/setup.sh installs them).
# For the test suite and for trying a campaign's Slurm backend without a cluster.
#   scripts/campaign/slurm_local.sh start DIR   start munged, slurmctld, slurmd; print the
#                                               SLURM_CONF line to export for sbatch/squeue
#   scripts/campaign/slurm_local.sh stop DIR    stop them (also after a failed start)
# Runs as root (munged is forced to; the daemons run as root, SlurmUser=root). Ports: two free
# ones picked at start. Plugins that need systemd or cgroups are left out (proctrack/linuxproc,
# task/none), so it runs in a container too.
set -euo pipefail

usage() { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; }
[ $# -ge 1 ] || { usage >&2; exit 2; }
case "$1" in -h|--help) usage; exit 0 ;; esac
[ $# -eq 2 ] || { usage >&2; exit 2; }
CMD=$1
D=$(mkdir -p "$2" && cd "$2" && pwd)

stop() {
  for f in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munge/munged.pid"; do
    if [ -f "$f" ]; then
      kill "$(cat "$f")" 2>/dev/null || true
    fi
  done
  for f in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munge/munged.pid"; do
    for _ in $(seq 50); do
      [ -f "$f" ] && kill -0 "$(cat "$f")" 2>/dev/null || break
      sleep 0.1
    done
    rm -f "$f"
  done
  # and any process still running on this folder's configuration or socket
  for _ in $(seq 50); do
    pgrep -f -- "$D/(slurm.conf|munge/munge.sock)" >/dev/null || break
    pkill -f -- "$D/(slurm.conf|munge/munge.sock)" 2>/dev/null || true
    sleep 0.1
  done
}

need() { command -v "$1" >/dev/null || { echo "slurm_local: $1 not found (scripts/setup.sh installs it)" >&2; exit 1; }; }

case "$CMD" in
  stop) stop; exit 0 ;;
  start) ;;
  *) usage >&2; exit 2 ;;
esac

for p in munged munge slurmctld slurmd sbatch squeue scancel; do need "$p"; done
[ "$(id -u)" -eq 0 ] || { echo "slurm_local: run as root (the daemons run as root here)" >&2; exit 1; }
stop
mkdir -p "$D/state" "$D/spool" "$D/log" "$D/munge"
chmod 700 "$D/munge"
if [ ! -f "$D/munge/munge.key" ]; then
  dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 2>/dev/null
  chmod 400 "$D/munge/munge.key"
fi
SOCK="$D/munge/munge.sock"
[ ${#SOCK} -lt 100 ] || { echo "slurm_local: folder path too long for a Unix socket: $SOCK" >&2; exit 1; }

read -r P1 P2 < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
HOST=$(hostname -s)
CPUS=$(nproc)
cat > "$D/slurm.conf" <<EOF
# One-node cluster of scripts/campaign/slurm_local.sh
ClusterName=tva
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$P1
SlurmdPort=$P2
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCK
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=tva Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$D/slurm.conf"

fail() { echo "slurm_local: $1; logs in $D/log" >&2; tail -n 20 "$D"/log/*.log >&2 2>/dev/null || true; stop; exit 1; }
munged --force -S "$SOCK" --key-file="$D/munge/munge.key" --log-file="$D/log/munged.log" \
  --pid-file="$D/munge/munged.pid" --seed-file="$D/munge/munged.seed" || fail "munged did not start"
slurmctld -f "$D/slurm.conf" || fail "slurmctld did not start"
slurmd -f "$D/slurm.conf" || fail "slurmd did not start"
for _ in $(seq 100); do
  if sinfo -h -o "%t" 2>/dev/null | grep -qx "idle"; then
    echo "export SLURM_CONF=$D/slurm.conf"
    exit 0
  fi
  sleep 0.2
done
fail "the node did not become idle within 20 s"
