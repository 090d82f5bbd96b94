#!/usr/bin/env bash
# Starts a private single-node Slurm cluster (munged + slurmctld + slurmd from Debian's
# munge and slurm-wlm) under DIR, for tests and for trying the nightly array script on
# one machine. Nothing system-wide is touched: the config, state, spool, logs, munge key
# and socket all live in DIR, and the ports are free ones picked at start.
#   usage: single_node_slurm.sh start DIR   -> prints "export SLURM_CONF=DIR/slurm.conf"
#          single_node_slurm.sh stop DIR
# Exit 77 (skip) with the reason printed when it cannot start here: not root, the
# packages missing, or the daemons not coming up.
set -euo pipefail
cmd="$1" dir="$2"

skip() { echo "single-node Slurm cannot start: $*" >&2; exit 77; }

if [ "$cmd" = stop ]; then
  for p in slurmd slurmctld munged; do
    if [ -f "$dir/$p.pid" ]; then kill "$(cat "$dir/$p.pid")" 2>/dev/null || true; fi
  done
  # slurmd's job steps (slurmstepd) exit with it; wait for the daemons to be gone.
  for _ in $(seq 50); do
    alive=0
    for p in slurmd slurmctld munged; do
      [ -f "$dir/$p.pid" ] && kill -0 "$(cat "$dir/$p.pid")" 2>/dev/null && alive=1
    done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  exit 0
fi
[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as their user)"
for b in munged mungekey slurmctld slurmd sbatch; do
  command -v "$b" >/dev/null || skip "$b not found (apt-get install slurm-wlm munge)"
done

mkdir -p "$dir"/{state,spool,log}
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port) slurmd_port=$(free_port)
node=$(hostname -s)
cpus=$(nproc)
mem_mb=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024))

# munge: a private key and socket (AuthInfo below points Slurm at it).
mungekey --create --keyfile="$dir/munge.key" --force >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
chmod 600 "$dir/munge.key"
munged --socket="$dir/munge.socket" --key-file="$dir/munge.key" --pid-file="$dir/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" --force ||
  skip "munged did not start ($(tail -1 "$dir/log/munged.log" 2>/dev/null))"

cat > "$dir/slurm.conf" <<CONF
ClusterName=coopsim-test
SlurmctldHost=$node
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$node CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=60 State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -i >/dev/null 2>&1 || skip "slurmctld did not start ($(tail -1 "$dir/log/slurmctld.log" 2>/dev/null))"
slurmd >/dev/null 2>&1 || skip "slurmd did not start ($(tail -1 "$dir/log/slurmd.log" 2>/dev/null))"
for _ in $(seq 100); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
state=$(sinfo -h -o '%T %E' 2>&1 | head -1)
"$0" stop "$dir"
skip "the node did not become idle in 20 s (sinfo: $state; logs in $dir/log)"
