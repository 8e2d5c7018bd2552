#!/usr/bin/env bash
# `taskframe sweep FILE --slurm` on a real one-node Slurm cluster (slurm_cluster.sh): a 4-sample
# campaign of the cylinder task as a job array of 4 elements and its dependent collect job; the
# collected results.csv must equal a local `taskframe sweep` of the same campaign (every column
# but the ones that measure the machine: wall and CPU times, real-time factors, µs per step).
# Skipped (exit 0, "skipped: ...") only when munge's or Slurm's programs are not installed.
#   slurm_sweep_test.sh TASKFRAME SOURCE_DIR
set -euo pipefail
exe=$1
source_dir=$2
cluster=$(cd "$(dirname "$0")" && pwd)/slurm_cluster.sh
export PATH="$PATH:/usr/sbin:/sbin"

if ! reason=$(bash "$cluster" available 2>&1); then
  echo "skipped: $reason"
  exit 0
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/taskframe-slurm-sweep.XXXXXX")
chmod 0711 "$scratch"  # munge: clients must be able to reach the socket below it
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
cleanup() {
  local rc=$?
  trap - EXIT
  bash "$cluster" stop "$scratch/cluster" || rc=1
  if ((rc)); then
    for f in "$scratch"/slurm/slurm/*.out "$scratch"/cluster/slurmctld.log; do
      [[ -s $f ]] && { echo "---- $f" >&2; tail -n 20 "$f" >&2; }
    done
  fi
  rm -rf "$scratch"
  exit "$rc"
}
trap cleanup EXIT

cat >"$scratch/campaign.yaml" <<YAML
kind: campaign
name: slurm-test
base: $source_dir/tasks/cylinder_slide.yaml
design: grid
vary:
  path.speed: {values: [0.08, 0.1, 0.12, 0.15]}
YAML

eval "$(bash "$cluster" start "$scratch/cluster")"
"$exe" sweep "$scratch/campaign.yaml" --slurm --jobs 4 --out "$scratch/slurm"
grep -q '^#SBATCH --array=1-4$' "$scratch/slurm/job.sbatch" || fail "job.sbatch has no --array=1-4"

# Wait (bounded) until the queue is empty: the array, then the collect job.
for ((i = 0; i < 600; ++i)); do
  [[ -z $(squeue --noheader 2>/dev/null) ]] && break
  sleep 0.5
done
[[ -z $(squeue --noheader) ]] || fail "jobs still queued after 300 s: $(squeue --noheader)"
[[ -f $scratch/slurm/results.csv ]] || fail "the collect job wrote no results.csv"
for a in 1 2 3 4; do
  grep -q "shard $a/4 done" "$scratch/slurm/slurm/shard-$a.out" || fail "shard $a did not finish"
done

"$exe" sweep "$scratch/campaign.yaml" --jobs 2 --out "$scratch/local" >/dev/null 2>&1 || true
python3 - "$scratch/slurm/results.csv" "$scratch/local/results.csv" <<'PY'
import csv, re, sys
machine = re.compile(r'(^timing\.|real_time_factor|_us$|wall|cpu_time)')
def rows(path):
    with open(path) as f:
        return [{k: v for k, v in r.items() if not machine.search(k)} for r in csv.DictReader(f)]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == 4, f'{len(a)} rows from the cluster'
assert a == b, 'the cluster and the local run differ'
assert all(r['exit'] != '' for r in a), 'a sample did not run'
print(f'slurm sweep: {len(a)} samples, {len(a[0])} columns equal to the local run')
PY
