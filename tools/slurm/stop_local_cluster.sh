#!/usr/bin/env bash
# Stop the one-node cluster of tools/slurm/start_local_cluster.sh: cancel its jobs, stop slurmd,
# slurmctld and munged (each by the pid in its pid file). Leaves the packages and slurm.conf.
set -euo pipefail

log() { printf 'stop_local_cluster: %s\n' "$*" >&2; }
[ "$(id -u)" -eq 0 ] || { log "error: run as root"; exit 1; }

stop() {  # stop <name> <pid file>: SIGTERM, then wait up to 10 s for the process to exit
  local pid
  [ -s "$2" ] || return 0
  pid=$(cat "$2")
  kill -0 "$pid" 2>/dev/null || return 0
  log "stopping $1 (pid $pid)"
  kill -TERM "$pid"
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  log "error: $1 (pid $pid) still runs after 10 s"
  return 1
}

if [ -s /run/slurm/slurmctld.pid ] && kill -0 "$(cat /run/slurm/slurmctld.pid)" 2>/dev/null; then
  scancel --partition=local 2>/dev/null || true
fi
stop slurmd /run/slurm/slurmd.pid
stop slurmctld /run/slurm/slurmctld.pid
stop munged /run/munge/munged.pid
log "stopped"
