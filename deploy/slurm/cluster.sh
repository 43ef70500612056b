#!/usr/bin/env bash
# A real one-node Slurm cluster on loopback, for the Slurm executor's tests
# and for trying it on a laptop: munged, slurmctld and slurmd from Debian's
# packages, everything they write under one folder, nothing in /etc.
#
#   [CPUS=N] deploy/slurm/cluster.sh up DIR
#                                      start it; prints the SLURM_CONF to export
#   deploy/slurm/cluster.sh down DIR   stop it and remove DIR
#
# The cluster has one node, this machine, with its CPUs (or CPUS) and
# memory, and one partition "debug". With Debian's slurmdbd and
# mariadb-server installed it keeps accounting too (a MariaDB server and
# slurmdbd of its own, under DIR), so sacct works as on a real cluster;
# ACCOUNTING=no leaves them out, and without them sacct has nothing to say
# (finished jobs stay in `squeue --states=all` for MinJobAge, 600 s).
# DIR/log/jobcomp.log records every job that ended either way.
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

# Ends the jobs, stops every daemon of the cluster and removes DIR.
teardown() {
  [[ -d "$dir" ]] || return 0
  export SLURM_CONF="$dir/slurm.conf"
  if [[ -f "$SLURM_CONF" ]] && command -v scancel >/dev/null &&
     [[ -f "$dir/slurmctld.pid" ]]; then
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
  stop_pid "$dir/slurmdbd.pid"
  stop_pid "$dir/mariadb.pid"
  stop_pid "$dir/munged.pid"
  rm -rf "$dir"
}

if [[ "$cmd" == down ]]; then
  teardown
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
# A start that fails stops what it started.
failed_start() {
  echo "the cluster did not come up; logs in $dir/log:" >&2
  tail -n 20 "$dir"/log/*.log >&2 || true
  teardown
}
trap failed_start ERR
chmod 700 "$dir/munge"
user="$(id -un)"
host="$(hostname -s)"
# CPUS=N declares more CPUs than the machine has (tests run jobs side by
# side on a 2-core machine; they share the cores, as processes do).
cpus="${CPUS:-$(nproc)}"
# Slurm counts RealMemory in MiB and refuses a node that reports less.
mem_mib=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))

[[ -f "$dir/munge/munge.key" ]] || mungekey --create --keyfile="$dir/munge/munge.key" --force
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/seed" --force

accounting="${ACCOUNTING:-auto}"
if [[ "$accounting" == auto ]]; then
  if command -v mariadbd >/dev/null && command -v slurmdbd >/dev/null; then
    accounting=yes
  else
    accounting=no
  fi
fi
if [[ "$accounting" == yes ]]; then
  mkdir -p "$dir/mariadb"
  mariadb-install-db --datadir="$dir/mariadb" --user="$user" \
    --auth-root-authentication-method=socket --skip-test-db \
    > "$dir/log/mariadb-install.log" 2>&1
  mariadbd --datadir="$dir/mariadb" --socket="$dir/mariadb.sock" \
    --port=16819 --bind-address=127.0.0.1 --skip-name-resolve \
    --user="$user" --pid-file="$dir/mariadb.pid" \
    --log-error="$dir/log/mariadb.log" 2>>"$dir/log/mariadb.log" &
  for _ in $(seq 100); do
    mariadb --socket="$dir/mariadb.sock" -u root -e 'SELECT 1' >/dev/null 2>&1 && break
    sleep 0.1
  done
  db_pass="$(head -c 12 /dev/urandom | od -An -tx1 | tr -d ' \n')"
  mariadb --socket="$dir/mariadb.sock" -u root -e "
    CREATE USER 'slurm'@'127.0.0.1' IDENTIFIED BY '$db_pass';
    GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';"
  # slurmdbd reads slurmdbd.conf beside SLURM_CONF, and only from its owner.
  cat > "$dir/slurmdbd.conf" <<CONF
AuthType=auth/munge
AuthInfo=socket=${dir}/munge/munge.socket
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=16820
SlurmUser=${user}
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=16819
StorageUser=slurm
StoragePass=${db_pass}
StorageLoc=slurm_acct_db
PidFile=${dir}/slurmdbd.pid
LogFile=${dir}/log/slurmdbd.log
CONF
  chmod 600 "$dir/slurmdbd.conf"
  # AccountingStoragePass names the munge socket for slurmdbd's clients.
  storage="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=16820
AccountingStoragePass=${dir}/munge/munge.socket
JobAcctGatherType=jobacct_gather/linux"
else
  storage="AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none"
fi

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
# The node's CPUs are what this file says (CPUS), not what slurmd counts.
SlurmdParameters=config_overrides
${storage}
JobCompType=jobcomp/filetxt
JobCompLoc=${dir}/log/jobcomp.log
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

if [[ "$accounting" == yes ]]; then
  slurmdbd
  for _ in $(seq 100); do
    sacctmgr --noheader list cluster >/dev/null 2>&1 && break
    sleep 0.1
  done
  sacctmgr --immediate add cluster dynderiv-local >/dev/null
fi
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then
    trap - ERR
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
false  # the node never came up: failed_start
