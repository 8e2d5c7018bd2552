#!/usr/bin/env bash
# Smoke test of slurm_cluster.sh, the one-node Slurm cluster the campaign tests run on: start it,
# submit a job array of 4 elements (one output file each) and a job that depends on it (it
# collects the 4 files), wait for both, check the files, stop; then start and stop again in the
# same folder (a restart gets a fresh cluster) and check that no process of the cluster is left.
# Prints how long each part took. Skipped (exit 0, "skipped: ...") only when munge's or Slurm's
# programs are not installed.
set -euo pipefail
cluster=$(cd "$(dirname "$0")" && pwd)/slurm_cluster.sh
export PATH="$PATH:/usr/sbin:/sbin"

if ! reason=$(bash "$cluster" available 2>&1); then
  echo "skipped: $reason"
  exit 0
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/taskframe-slurm.XXXXXX")
chmod 0711 "$scratch"  # munge: clients must be able to reach the socket below it
dir=$scratch/cluster
work=$scratch/work
mkdir -p "$work"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# On any exit: stop the cluster (idempotent), show the logs if something failed, remove the files.
cleanup() {
  local rc=$?
  trap - EXIT
  bash "$cluster" stop "$dir" || rc=1
  if ((rc)); then
    for f in "$dir"/munge/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log "$work"/*.out; do
      [[ -s $f ]] && { echo "---- $f" >&2; tail -n 30 "$f" >&2; }
    done
    timeout 5 squeue >&2 2>/dev/null || true
  fi
  rm -rf "$scratch"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

now_ms() { echo $(($(date +%s%N) / 1000000)); }
seconds_since() { printf '%d.%03d' $((($(now_ms) - $1) / 1000)) $((($(now_ms) - $1) % 1000)); }

# Waits (at most $2 seconds) until every job record of job (or job array) $1 is COMPLETED; fails
# at once when one ended otherwise. No accounting database here (no sacct): scontrol knows the
# finished jobs for MinJobAge seconds.
wait_completed() {
  local id=$1 limit=$2 t0=$SECONDS records states
  while ((SECONDS - t0 < limit)); do
    records=$(timeout 10 scontrol -o show job "$id" 2>/dev/null) || records=""
    states=$(grep -o 'JobState=[A-Z_]*' <<<"$records" | sort | uniq -c | tr -s ' \n' ' ') || true
    if grep -qE 'JobState=(FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)' \
      <<<"$records" || grep -q 'DependencyNeverSatisfied' <<<"$records"; then
      fail "job $id did not complete: $records"
    fi
    # Completed when there are records and all are COMPLETED (a pending array is one record).
    if [[ -n $records ]] && ! grep -v 'JobState=COMPLETED' <<<"$records" | grep -q .; then
      echo "$states"
      return 0
    fi
    sleep 0.5
  done
  fail "job $id not completed after ${limit}s: ${states:-no answer}"
}

# The processes of the cluster still alive: none may be left after stop.
leftovers() {
  local pid
  for pid in $(ps -eo pid=,stat=,comm= |
    awk '$2 !~ /^Z/ && $3 ~ /^(munged|slurmctld|slurmd|slurmstepd|slurmscriptd)$/ { print $1 }') \
    $(pgrep -f -- "$scratch" || true); do
    [[ $pid == "$$" ]] && continue
    [[ $(ps -o stat= -p "$pid" 2>/dev/null) == Z* ]] && continue  # exited, not yet reaped
    # Other clusters may run on this machine: only this cluster's processes count.
    if tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | grep -qF -- "$scratch" ||
      tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qF -- "$scratch" ||
      [[ $(readlink "/proc/$pid/cwd" 2>/dev/null) == "$scratch"* ]]; then
      ps -o pid=,args= -p "$pid" 2>/dev/null
    fi
  done
}

# 1. Start.
t=$(now_ms)
eval "$(bash "$cluster" start "$dir")"
[[ $SLURM_CONF == "$dir/slurm.conf" ]] || fail "start printed SLURM_CONF=$SLURM_CONF"
time_start=$(seconds_since "$t")
sinfo

# 2. A job array of 4 elements, then a job that runs when all 4 completed.
t=$(now_ms)
# shellcheck disable=SC2016  # expanded in the job
array=$(sbatch --parsable --array=1-4 --job-name=element --chdir="$work" \
  --output="$work/element-%A_%a.out" \
  --wrap 'echo "element $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_JOB_ID" > "element_$SLURM_ARRAY_TASK_ID.txt"')
collect=$(sbatch --parsable --dependency="afterok:$array" --job-name=collect --chdir="$work" \
  --output="$work/collect-%j.out" --wrap 'cat element_*.txt > collected.txt')
echo "array job $array, collect job $collect"
# (An assignment, not inside echo: a failing wait then ends the test, set -e.)
states=$(wait_completed "$array" 90)
echo "array: $states"
states=$(wait_completed "$collect" 60)
echo "collect: $states"
time_jobs=$(seconds_since "$t")

for i in 1 2 3 4; do
  [[ $(cat "$work/element_$i.txt") == "element $i of $array" ]] || fail "element_$i.txt is wrong"
done
expected=$(for i in 1 2 3 4; do echo "element $i of $array"; done)
[[ $(sort "$work/collected.txt") == "$expected" ]] ||
  fail "collected.txt is not the 4 elements: $(cat "$work/collected.txt")"

# 3. Stop: nothing of the cluster may be left.
t=$(now_ms)
bash "$cluster" stop "$dir"
time_stop=$(seconds_since "$t")
left=$(leftovers)
[[ -z $left ]] || fail "processes left after stop: $left"

# 4. Restart in the same folder (the stopped cluster's state is cleared), one job, stop twice.
t=$(now_ms)
eval "$(bash "$cluster" start "$dir")"
time_restart=$(seconds_since "$t")
job=$(sbatch --parsable --chdir="$work" --output="$work/again-%j.out" --wrap 'echo again > again.txt')
[[ $job == 1 ]] || fail "the restarted cluster kept the old job ids: job $job"
states=$(wait_completed "$job" 60)
echo "again: $states"
[[ $(cat "$work/again.txt") == again ]] || fail "again.txt is wrong"
t=$(now_ms)
bash "$cluster" stop "$dir"
time_stop2=$(seconds_since "$t")
bash "$cluster" stop "$dir"  # idempotent
left=$(leftovers)
[[ -z $left ]] || fail "processes left after the second stop: $left"

echo "slurm smoke test passed: start ${time_start}s, array of 4 + dependent job ${time_jobs}s," \
  "stop ${time_stop}s, restart ${time_restart}s, stop ${time_stop2}s"
