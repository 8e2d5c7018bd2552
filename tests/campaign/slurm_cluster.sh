#!/usr/bin/env bash
# A throwaway one-node Slurm cluster for the campaign tests: munged, slurmctld and slurmd run on
# this machine with every file (key, sockets, config, state, spool, logs, pid files) under one
# scratch folder: no configuration, key or state in /etc, /run or /var is used or changed (the
# packages' /etc/slurm/slurm.conf need not exist), and no service manager (systemd, init scripts)
# is needed. Several clusters (other folders) can run side by side: each finds free ports.
#
#   slurm_cluster.sh available   exit 0 when munge's and Slurm's programs are installed, else 1
#   slurm_cluster.sh start DIR   start the cluster in DIR and wait until its node is idle; prints
#                                the line the caller evaluates before using the client commands:
#                                  eval "$(slurm_cluster.sh start DIR)"   # export SLURM_CONF=...
#   slurm_cluster.sh stop DIR    cancel every job, stop slurmd, slurmctld and munged and wait
#                                until they (and the jobs' processes) are gone; idempotent
#
# Clients (sbatch, squeue, sinfo, scontrol, scancel) need only SLURM_CONF=DIR/slurm.conf: the
# config names the controller's address and ports, and its AuthInfo=socket=... tells the munge
# plugin (of the clients and of the daemons) which munged to talk to.
#
# Written for Debian 12 (Slurm 22.05, munge 0.5.15) and for running as root (CI); as another user
# the daemons run as that user (SlurmUser/SlurmdUser are the caller), jobs as that user only.
# Environment: SLURM_CLUSTER_PORT (first port tried for slurmctld, default 6817; slurmd gets the
# next one), SLURM_CLUSTER_TIMEOUT (seconds start waits for the node to be idle, default 60).
set -euo pipefail

# The daemons live in /usr/sbin, which a non-root PATH often lacks.
export PATH="$PATH:/usr/sbin:/sbin"

programs=(munged slurmctld slurmd slurmstepd sbatch squeue sinfo scontrol scancel)

die() { echo "slurm_cluster: $*" >&2; exit 1; }
log() { echo "slurm_cluster: $*" >&2; }

# The daemons are started with SLURM_CLUSTER_DIR=DIR in their environment: that, not a pid file
# alone (stale, pid reused) or a name (other clusters may run on this machine), tells which
# processes are this cluster's. slurmstepd overwrites its environment with its process title
# ("slurmstepd: [6.batch]"); it is known by its working folder, DIR (where slurmd's log is).
# Pure bash where it matters: no process per /proc entry.

# True when PID is alive (zombies count as gone: kill -0 succeeds on them).
alive() {
  local stat
  [[ $1 =~ ^[0-9]+$ ]] && read -r stat 2>/dev/null <"/proc/$1/stat" || return 1
  stat=${stat##*) }
  [[ ${stat:0:1} != [ZX] ]]
}

# True when PID's environment has the entry $2 and, if given, an entry starting with $3.
env_has() {
  local kv m2=0 m3=0
  [[ -n ${3:-} ]] || m3=1
  while IFS= read -r -d '' kv; do
    [[ $kv == "$2" ]] && m2=1
    [[ -n ${3:-} && $kv == "$3"* ]] && m3=1
    ((m2 && m3)) && return 0
  done 2>/dev/null <"/proc/$1/environ"
  return 1
}

owned_alive() { alive "$1" && env_has "$1" "SLURM_CLUSTER_DIR=$dir"; }

# Every live process of DIR's cluster: the daemons (marked), slurmstepd (working in DIR), the jobs
# (their environment has SLURM_CONF=DIR/slurm.conf and a SLURM_JOB_ID) and all their descendants.
cluster_pids() {
  local p pid stat ppid comm
  local -A parent=() mine=()
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [[ $pid == "$$" || $pid == "$BASHPID" ]] && continue
    alive "$pid" || continue
    read -r stat 2>/dev/null <"$p/stat" || continue
    stat=${stat##*) }
    ppid=${stat#* }
    parent[$pid]=${ppid%% *}
    read -r comm 2>/dev/null <"$p/comm" || continue
    if env_has "$pid" "SLURM_CLUSTER_DIR=$dir" ||
      env_has "$pid" "SLURM_CONF=$dir/slurm.conf" SLURM_JOB_ID= ||
      { [[ $comm == slurmstepd ]] && [[ $(readlink "$p/cwd" 2>/dev/null) == "$dir" ]]; }; then
      mine[$pid]=1
    fi
  done
  local changed=1
  while ((changed)); do
    changed=0
    for pid in "${!parent[@]}"; do
      [[ -z ${mine[$pid]:-} && -n ${mine[${parent[$pid]}]:-} ]] && { mine[$pid]=1; changed=1; }
    done
  done
  for pid in "${!mine[@]}"; do echo "$pid"; done
}

# Sends SIGNAL to PIDS, then waits up to SECONDS for them to be gone; returns 1 if some remain.
signal_and_wait() {
  local sig=$1 secs=$2 pid left
  shift 2
  (($#)) || return 0
  kill "-$sig" "$@" 2>/dev/null || true
  for ((i = 0; i < secs * 10; i++)); do
    left=0
    for pid in "$@"; do alive "$pid" && left=1; done
    ((left)) || return 0
    sleep 0.1
  done
  return 1
}

# pid of daemon NAME (its pid file in DIR), empty when it is not running.
daemon_pid() {
  local pid
  pid=$(cat "$dir/$1.pid" 2>/dev/null) || return 0
  owned_alive "$pid" && echo "$pid"
  return 0
}

tail_logs() {
  local f
  for f in "$dir"/munge/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log "$dir"/*.out; do
    [[ -s $f ]] || continue
    echo "---- last lines of $f" >&2
    tail -n 25 "$f" >&2
  done
}

# True when something listens on 127.0.0.1:PORT.
port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

cmd_available() {
  local missing=() p
  for p in "${programs[@]}"; do command -v "$p" >/dev/null || missing+=("$p"); done
  command -v mungekey >/dev/null || command -v dd >/dev/null || missing+=("mungekey or dd")
  if ((${#missing[@]})); then
    echo "slurm_cluster: not installed: ${missing[*]} (Debian: apt-get install slurm-wlm munge)" >&2
    return 1
  fi
}

cmd_stop() {
  [[ -d $dir ]] || return 0
  local pid
  # Cancel the jobs first, while slurmctld is up, so slurmd ends their steps itself.
  if [[ -f $dir/slurm.conf && -n $(daemon_pid slurmctld) ]]; then
    export SLURM_CONF=$dir/slurm.conf
    local jobs
    jobs=$(timeout 10 squeue -h -o %F 2>/dev/null | sort -u | tr '\n' ' ') || true
    if [[ -n ${jobs// /} ]]; then
      # shellcheck disable=SC2086  # one word per job id
      timeout 10 scancel $jobs 2>/dev/null || true
      for ((i = 0; i < 100; i++)); do
        [[ -z $(timeout 5 squeue -h -t running,completing -o %A 2>/dev/null) ]] && break
        sleep 0.1
      done
    fi
  fi
  # slurmd, then slurmctld (SIGTERM: clean shutdown, state saved), then anything of the cluster
  # still alive (slurmstepd or job processes whose slurmd could not end them), then munged, which
  # the others need until they are gone.
  for d in slurmd slurmctld; do
    pid=$(daemon_pid "$d")
    [[ -z $pid ]] && continue
    signal_and_wait TERM 20 "$pid" || signal_and_wait KILL 5 "$pid" || die "$d ($pid) does not stop"
  done
  mapfile -t strays < <(cluster_pids "$dir" | grep -vxF "$(daemon_pid munge/munged)" || true)
  if ((${#strays[@]})); then
    log "killing leftover processes: ${strays[*]}"
    signal_and_wait KILL 5 "${strays[@]}" || die "processes ${strays[*]} do not stop"
  fi
  pid=$(daemon_pid munge/munged)
  if [[ -n $pid ]]; then
    signal_and_wait TERM 10 "$pid" || signal_and_wait KILL 5 "$pid" || die "munged ($pid) does not stop"
  fi
  rm -f "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munge/munged.pid
}

cmd_start() {
  cmd_available || exit 1
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd -P)  # absolute: the config and the daemons' arguments use it
  # Always a fresh cluster: a DIR holding an earlier (stopped) cluster of this script is cleared,
  # so no stale slurmctld state (jobs, node states) survives; anything else in DIR is refused.
  if [[ -e $dir/.slurm_cluster ]]; then
    [[ -z $(cluster_pids "$dir") ]] || die "a cluster is running in $dir: stop it first"
    rm -rf "$dir"/{munge,state,spool,slurm.conf,cgroup.conf,plugstack.conf,*.log,*.out,*.pid}
  elif [[ -n $(ls -A "$dir") ]]; then
    die "$dir is not empty: give start a new or empty folder"
  fi
  touch "$dir/.slurm_cluster"

  # munged: clients reach its socket only if every folder above it is searchable by all (munged
  # refuses to start otherwise), and it refuses a key readable by others or folders writable by
  # group/others (without the sticky bit). DIR itself becomes 0711 (mktemp -d makes 0700).
  chmod 0711 "$dir"
  local up=$dir
  while up=$(dirname "$up") && [[ $up != / ]]; do
    [[ $(stat -c %A "$up") == ?????????[xt] ]] || die "munge needs $up searchable by all (chmod o+x)"
  done
  mkdir -m 0755 "$dir/munge"
  local key=$dir/munge/munge.key
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$key" >/dev/null
  else
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  fi
  chmod 0400 "$key"
  local socket=$dir/munge/munge.socket
  # munged forks into the background itself; its stdio goes to a file so that a caller reading
  # our output (ctest, $(...)) does not wait for the daemons to close it.
  SLURM_CLUSTER_DIR=$dir munged --socket="$socket" --key-file="$key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    </dev/null >"$dir/munged.out" 2>&1 || { tail_logs; die "munged does not start"; }

  # The node as slurmd sees it (its name is what slurmd will look for in slurm.conf, the short
  # host name), with the CPU topology and memory it detects: a node configured with more than
  # slurmd finds is drained.
  local node_line node
  node_line=$(env -u SLURM_CONF slurmd -C 2>/dev/null | head -n1)
  [[ $node_line == NodeName=* ]] || { cmd_stop; die "slurmd -C failed: $node_line"; }
  node=${node_line%% *}
  node=${node#NodeName=}

  # Two free ports (other clusters may run here): slurmctld's, and the next one for slurmd.
  local port=${SLURM_CLUSTER_PORT:-6817}
  while port_in_use "$port" || port_in_use $((port + 1)); do
    port=$((port + 2))
    ((port < ${SLURM_CLUSTER_PORT:-6817} + 200)) || { cmd_stop; die "no free port pair"; }
  done

  mkdir -p "$dir/state" "$dir/spool"
  : >"$dir/plugstack.conf"  # no SPANK plugins (not the host's /etc/slurm/plugstack.conf)
  local user
  user=$(id -un)
  cat >"$dir/slurm.conf" <<EOF
# One-node test cluster, written by slurm_cluster.sh: everything lives in $dir.
ClusterName=taskframe
# Addresses given explicitly: the host name need not resolve.
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
# No cgroups (none usable in containers): processes tracked through /proc, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Schedule as soon as a job is submitted or ends (the default waits up to 3 s each time).
SchedulerParameters=batch_sched_delay=0
# A node that was down comes back by itself once slurmd registers.
ReturnToService=2
# Short timeouts: the cluster comes up and shuts down fast. Finished jobs stay visible to
# squeue/scontrol for MinJobAge seconds (there is no accounting database for sacct).
SlurmctldTimeout=30
SlurmdTimeout=30
MessageTimeout=10
TCPTimeout=5
InactiveLimit=0
KillWait=5
Waittime=0
MinJobAge=600
$node_line NodeAddr=127.0.0.1 NodeHostname=$node State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

  # Both daemonize; their stdio goes to files in DIR. SLURM_CLUSTER_DIR marks them (above).
  export SLURM_CONF=$dir/slurm.conf
  SLURM_CLUSTER_DIR=$dir slurmctld -f "$SLURM_CONF" </dev/null >"$dir/slurmctld.out" 2>&1 ||
    { tail_logs; cmd_stop; die "slurmctld does not start"; }
  SLURM_CLUSTER_DIR=$dir slurmd -f "$SLURM_CONF" </dev/null >"$dir/slurmd.out" 2>&1 ||
    { tail_logs; cmd_stop; die "slurmd does not start"; }

  # Wait for the node to register and be idle.
  local timeout=${SLURM_CLUSTER_TIMEOUT:-60} state="" t0=$SECONDS d
  while ((SECONDS - t0 < timeout)); do
    # A daemon gone (its pid file is written just after it forks: give it 5 s) will not come.
    for d in munge/munged slurmctld slurmd; do
      [[ -n $(daemon_pid "$d") ]] || ((SECONDS - t0 < 5)) ||
        { tail_logs; cmd_stop; die "${d#munge/} exited"; }
    done
    state=$(timeout 5 sinfo -h -N -n "$node" -o %T 2>/dev/null) || state=""
    [[ $state == idle ]] && break
    sleep 0.5
  done
  if [[ $state != idle ]]; then
    timeout 5 scontrol show node "$node" >&2 2>/dev/null || true
    tail_logs
    cmd_stop
    die "node $node is not idle after ${timeout}s (state: ${state:-no answer})"
  fi
  log "cluster up in $((SECONDS - t0))s: node $node, slurmctld port $port, files in $dir"
  echo "export SLURM_CONF=$dir/slurm.conf"
}

usage() { die "usage: slurm_cluster.sh available | start DIR | stop DIR"; }

case ${1:-} in
  available) (($# == 1)) || usage; cmd_available ;;
  start) (($# == 2)) || usage; dir=$2; cmd_start ;;
  stop)
    (($# == 2)) || usage
    dir=$2
    [[ -d $dir ]] && dir=$(cd "$dir" && pwd -P)
    cmd_stop
    ;;
  *) usage ;;
esac
