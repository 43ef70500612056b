#!/usr/bin/env bash
# A real one-node Slurm cluster on loopback, for the Slurm executor's tests
# and for trying it on a laptop: munged, slurmctld and slurmd from Debian's
# packages, everything they write under one folder, nothing in /etc.
#
#   deploy/slurm/cluster.sh up DIR     start it; prints the SLURM_CONF to export
#   deploy/slurm/cluster.sh down DIR   stop it and remove DIR
#
# The cluster has one node, this machine, with its CPUs and memory, and one
# partition "debug". No accounting daemon (slurmdbd needs a MariaDB server):
# finished jobs are reported by the job-completion log (jobcomp/filetxt),
# which the executor reads where squeue no longer knows a job.
set -euo pipefail

cmd="${1:-}"
dir="${2:-}"
if [[ -z "$cmd" || -z "$dir" ]]; then
  echo "usage: $0 up|down DIR" >&2
  exit 2
fi

stop_pid() {
  local f="$1"
  [[ -f "$f" ]] || return 0
  local pid
  pid="$(cat "$f")"
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$f"
}

if [[ "$cmd" == down ]]; then
  [[ -d "$dir" ]] || exit 0
  export SLURM_CONF="$dir/slurm.conf"
  if [[ -f "$SLURM_CONF" ]] && command -v scancel >/dev/null; then
    # The jobs end first (SIGTERM, then SIGKILL after KillWait), while
    # slurmd is there to deliver the signals; a step left behind by a
    # stopped slurmd would run on with nothing to stop it.
    scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 150); do
      [[ -z "$(squeue --noheader --states=RUNNING,COMPLETING,PENDING \
                 --format=%i 2>/dev/null)" ]] && break
      sleep 0.2
    done
    scancel --full --quiet --signal=KILL --user="$(id -un)" 2>/dev/null || true
  fi
  stop_pid "$dir/slurmd.pid"
  stop_pid "$dir/slurmctld.pid"
  stop_pid "$dir/munged.pid"
  rm -rf "$dir"
  exit 0
fi
if [[ "$cmd" != up ]]; then
  echo "unknown command '$cmd': use up or down" >&2
  exit 2
fi

for tool in munged mungekey slurmctld slurmd sinfo; do
  if ! command -v "$tool" >/dev/null; then
    echo "$tool is missing: apt-get install munge slurmctld slurmd slurm-client" >&2
    exit 1
  fi
done

mkdir -p "$dir"/{spool/ctld,spool/d,log,munge}
dir="$(cd "$dir" && pwd)"
chmod 700 "$dir/munge"
user="$(id -un)"
host="$(hostname -s)"
cpus="$(nproc)"
# Slurm counts RealMemory in MiB and refuses a node that reports less.
mem_mib=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))

[[ -f "$dir/munge/munge.key" ]] || mungekey --create --keyfile="$dir/munge/munge.key" --force
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/seed" --force

# Ports away from Slurm's defaults, so a system cluster can run beside it.
cat > "$dir/slurm.conf" <<CONF
ClusterName=dynderiv-local
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=${user}
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${dir}/munge/munge.socket
StateSaveLocation=${dir}/spool/ctld
SlurmdSpoolDir=${dir}/spool/d
SlurmctldPidFile=${dir}/slurmctld.pid
SlurmdPidFile=${dir}/slurmd.pid
SlurmctldLogFile=${dir}/log/slurmctld.log
SlurmdLogFile=${dir}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=${dir}/log/jobcomp.log
JobAcctGatherType=jobacct_gather/none
# Time limits in whole minutes are too coarse for tests: OverTimeLimit 0
# and KillWait 10 s give a job its limit and then SIGTERM, SIGKILL 10 s later.
KillWait=10
OverTimeLimit=0
MinJobAge=600
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} RealMemory=${mem_mib} State=UNKNOWN
PartitionName=debug Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
echo "the node did not come up; logs in $dir/log:" >&2
tail -n 20 "$dir"/log/*.log >&2 || true
exit 1
