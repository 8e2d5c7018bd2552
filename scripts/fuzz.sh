#!/usr/bin/env bash
# Builds the fuzz targets (clang-14 + libFuzzer, ASan + UBSan; fuzz/) and runs each for SECONDS
# (default 600), seeded with the files in tasks/ of its kind and tests/fuzz/inputs/<target>/,
# with a dictionary of YAML syntax and every key of the JSON Schemas. Fails on any crash, leak,
# timeout (5 s per input) or out-of-memory (2 GB); the input that did it is left in
# build-fuzz/findings/<target>/: add it to tests/fuzz/inputs/<target>/ once fixed (the normal
# suite replays that folder). Runs as many targets at a time as there are cores; prints
# executions and coverage per target.
#   bash scripts/fuzz.sh [SECONDS] [TARGET ...]     (targets: robot hybrid kinematic time-scaling
#                                                    regulation campaign csv urdf)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(robot hybrid kinematic time-scaling regulation campaign csv urdf)

TASKFRAME_FUZZ=ON bash scripts/setup.sh --packages-only  # the library's packages, clang-14, libFuzzer

# FUZZ_BUILD_DIR: a build of its own (default), or the sanitizer build when that one was configured
# with TASKFRAME_FUZZ=ON and these options (.ci/run): then nothing is compiled again.
build=${FUZZ_BUILD_DIR:-build-fuzz}
CXX=clang++-14 cmake -S . -B "$build" -DTASKFRAME_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_SHARED_LIBS=OFF \
  -DTASKFRAME_WERROR=ON >/dev/null
programs=()
for t in "${targets[@]}"; do programs+=("fuzz_${t//-/_}"); done
cmake --build "$build" --parallel "$(nproc)" --target "${programs[@]}"

# The dictionary: YAML's syntax and every property name of the schemas (they are the keys).
dict=$build/yaml.dict
python3 - "$dict" schema/*.schema.json <<'PY'
import json, sys
keys = set()
def walk(node):
    if isinstance(node, dict):
        for k, v in node.get('properties', {}).items():
            keys.add(k)
        for v in node.values():
            walk(v)
        for v in node.get('enum', []) if isinstance(node.get('enum'), list) else []:
            if isinstance(v, str): keys.add(v)
        if isinstance(node.get('const'), str): keys.add(node['const'])
    elif isinstance(node, list):
        for v in node: walk(v)
for f in sys.argv[2:]:
    walk(json.load(open(f)))
syntax = [': ', '- ', '[', ']', '{', '}', ', ', '&a ', '*a', '!!str ', '---', '...', '#', '|', '>',
          '"', "'", '\n  ', '1e308', '-0', 'nan', '.inf', 'true', 'null', '~', '<<: ']
def escaped(s):  # libFuzzer's dictionary syntax: \\, \" and \xHH
    return ''.join('\\\\' if c == '\\' else '\\"' if c == '"' else c if ' ' <= c <= '~'
                   else '\\x%02X' % ord(c) for c in s)
with open(sys.argv[1], 'w') as out:
    for s in syntax + sorted(keys):
        out.write('"' + escaped(s) + '"\n')
PY

kind_of() { sed -n 's/^kind:[[:space:]]*\([a-z-]*\).*/\1/p' "$1" | head -n1; }
# One target: seeds its corpus, runs, and leaves its exit code in $build/fuzz-TARGET.rc.
fuzz_one() {
  local t=$1 name=${1//-/_} corpus=$build/corpus/$1 findings=$build/findings/$1 rc=0 f
  mkdir -p "$corpus" "$findings"
  # Seeds: the shipped files of this kind (robots for robot), the saved inputs.
  for f in tasks/*.yaml tasks/campaigns/*.yaml; do
    [[ $(kind_of "$f") == "$t" ]] && cp "$f" "$corpus/"
  done
  [[ $t == robot ]] && cp tasks/robots/*.yaml "$corpus/"
  [[ $t == urdf ]] && cp tasks/robots/*.urdf tests/dynamics/data/*.urdf "$corpus/"
  [[ -d tests/fuzz/inputs/$t ]] && cp tests/fuzz/inputs/"$t"/* "$corpus/" 2>/dev/null || true
  [[ $t == csv ]] && printf 't,q1,q2\n0,0,0\n1,0.5,-0.5\n' >"$corpus/seed.csv"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/fuzz_$name" "$corpus" -dict="$dict" -max_total_time="$seconds" -timeout=5 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" \
    >"$build/fuzz-$t.log" 2>&1 || rc=$?
  echo "$rc" >"$build/fuzz-$t.rc"
}

# libFuzzer runs one thread: as many targets at a time as there are cores.
rm -f "$build"/fuzz-*.rc
jobs_max=$(nproc)
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n || true; done
  fuzz_one "$t" &
done
wait

status=0
report=()
for t in "${targets[@]}"; do
  log=$build/fuzz-$t.log
  corpus=$build/corpus/$t
  rc=$(cat "$build/fuzz-$t.rc" 2>/dev/null || echo 1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  if ((rc)); then
    status=1
    report+=("$t: FAILED (exit $rc) after ${execs:-?} executions: see $log and $build/findings/$t/")
    grep -E 'ERROR|SUMMARY|Test unit written' "$log" | head -n 5 >&2 || true
  else
    report+=("$t: ${execs:-?} executions in ${seconds} s, coverage ${cov:-?} edges, ${ft:-?} features, corpus $(ls "$corpus" | wc -l) inputs")
  fi
done
printf 'fuzz: %s\n' "${report[@]}"
exit "$status"
