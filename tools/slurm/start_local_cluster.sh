#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for running the workflow through profiles/slurm
# without a real cluster (CI, or a lab trying the profile before using its cluster).
#
#   sudo tools/slurm/start_local_cluster.sh     # install if missing, configure, start, wait
#   sudo tools/slurm/stop_local_cluster.sh      # stop the daemons again
#
# Idempotent: a second call checks that everything runs and the node is idle, and returns.
# What it sets up (Debian 12 packages slurm-wlm 22.05 and munge, no systemd needed):
#   - munged (authentication between the SLURM commands and daemons), key from the package;
#   - slurmctld (the controller) and slurmd (the compute node), both on this host, loopback only;
#   - one node with this machine's CPUs and memory (as `slurmd -C` reports them), one partition;
#   - no accounting database: the snakemake SLURM executor plugin reads job states with
#     `squeue`, which sees a finished job for MinJobAge seconds (300 here), so sacct/slurmdbd
#     are not needed (profiles/slurm sets `slurm-status-command: squeue`).
# Environment: SLURM_LOCAL_WAIT_S (default 120) is how long to wait for the node to be idle [s].
set -euo pipefail

WAIT_S=${SLURM_LOCAL_WAIT_S:-120}
CONF_DIR=/etc/slurm
CONF="$CONF_DIR/slurm.conf"
START=$(date +%s.%N)

log() { printf 'start_local_cluster: %s\n' "$*" >&2; }
die() { log "error: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || die "run as root (it installs packages and starts system daemons)"

# ---- packages ---------------------------------------------------------------------------------
missing=()
for pkg in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]} (apt-get)"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# ---- slurm.conf: one node, this machine -------------------------------------------------------
HOST=$(hostname -s)
getent hosts "$HOST" >/dev/null || die "hostname '$HOST' does not resolve (add it to /etc/hosts)"
# "NodeName=<host> CPUs=.. Boards=.. SocketsPerBoard=.. CoresPerSocket=.. ThreadsPerCore=..
#  RealMemory=<MB>": exactly what slurmd will report, so the node never registers as invalid.
NODE_LINE=$(slurmd -C | head -n 1)
case "$NODE_LINE" in NodeName=*) ;; *) die "unexpected 'slurmd -C' output: $NODE_LINE" ;; esac

mkdir -p "$CONF_DIR" /run/slurm /var/lib/slurm/slurmctld /var/lib/slurm/slurmd /var/log/slurm
chown slurm:slurm /run/slurm /var/lib/slurm/slurmctld /var/log/slurm

NEW_CONF=$(cat <<EOF
# Written by tools/slurm/start_local_cluster.sh: a one-node cluster on $HOST.
ClusterName=local
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=slurm
AuthType=auth/munge
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldPidFile=/run/slurm/slurmctld.pid
SlurmdPidFile=/run/slurm/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
# No cgroups (containers often lack them): track job processes through /proc, no CPU binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
# No accounting database; finished jobs stay visible to squeue for MinJobAge [s].
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MinJobAge=300
# Schedule CPUs and memory as consumable resources: jobs share the node.
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
MpiDefault=none
$NODE_LINE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
)
if [ ! -f "$CONF" ] || [ "$(cat "$CONF")" != "$NEW_CONF" ]; then
  log "writing $CONF"
  printf '%s\n' "$NEW_CONF" > "$CONF.tmp" && mv "$CONF.tmp" "$CONF"
  CONF_CHANGED=1
else
  CONF_CHANGED=0
fi

# ---- munge ------------------------------------------------------------------------------------
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /run/munge /var/lib/munge /var/log/munge
  chown munge:munge /run/munge /var/lib/munge /var/log/munge
  chmod 0755 /run/munge
  if [ ! -s /etc/munge/munge.key ]; then
    log "creating /etc/munge/munge.key"
    mungekey --create --keyfile=/etc/munge/munge.key
    chown munge:munge /etc/munge/munge.key && chmod 0400 /etc/munge/munge.key
  fi
  log "starting munged"
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge >/dev/null || die "munged does not answer (see /var/log/munge/munged.log)"
fi

# ---- slurmctld and slurmd ---------------------------------------------------------------------
running() {  # a daemon is running if its pid file names a live process
  [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null
}
if running /run/slurm/slurmctld.pid && [ "$CONF_CHANGED" -eq 1 ]; then
  log "configuration changed: scontrol reconfigure"
  scontrol reconfigure
fi
if ! running /run/slurm/slurmctld.pid; then
  log "starting slurmctld"
  /usr/sbin/slurmctld
fi
for _ in $(seq 100); do scontrol ping 2>/dev/null | grep -q "is UP" && break; sleep 0.2; done
scontrol ping | grep -q "is UP" || die "slurmctld does not answer (see /var/log/slurm/slurmctld.log)"
if ! running /run/slurm/slurmd.pid; then
  log "starting slurmd"
  /usr/sbin/slurmd
fi

# ---- wait for the node ------------------------------------------------------------------------
state=""
for _ in $(seq $((WAIT_S * 2))); do
  state=$(sinfo -h -n "$HOST" -o %T 2>/dev/null | head -n 1)
  case "$state" in
    idle|mixed|allocated) break ;;
    drained|drain*|down*) scontrol update NodeName="$HOST" State=RESUME 2>/dev/null || true ;;
  esac
  sleep 0.5
done
case "$state" in
  idle|mixed|allocated) ;;
  *) die "node $HOST is '$state' after ${WAIT_S} s (see /var/log/slurm/slurmd.log)" ;;
esac
ELAPSED=$(awk -v a="$START" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
log "node $HOST is $state ($(sinfo -h -n "$HOST" -o '%c CPUs, %m MB')); ready after ${ELAPSED} s"
