#!/usr/bin/env bash
# Issue 13's envelope campaign, CI's bounded subset: shard 1 of 25 of
# tasks/campaigns/cylinder_envelope.yaml (samples 1, 26, 51, …: 20 Latin-hypercube samples spread
# over the whole envelope), run by `taskframe sweep` and judged by the base file's expectations
# on Bullet's ground truth. No sample may be refused (exit 2) or crash (exit 3); at least MIN_OK
# of the 20 must meet every target. MIN_OK is the figure measured last (16 when the subset was
# added, 17 with the integral held as a wrench and the mass fit, 18 with the curves' speed
# limit, 20 with the touch's clamped blend, the hold through impacts and the rigid normal's
# derived K_I): a regression of the controller or the plant turns it red, and
# docs/hybrid-control.md, "The envelope campaign", says which samples still miss and why.
#   envelope_subset_test.sh TASKFRAME SOURCE_DIR
set -euo pipefail
exe=$1
source_dir=$2
min_ok=20
out=$(mktemp -d "${TMPDIR:-/tmp}/taskframe-envelope.XXXXXX")
trap 'rm -rf "$out"' EXIT
set +e
"$exe" sweep "$source_dir/tasks/campaigns/cylinder_envelope.yaml" --shard 1/25 --out "$out" \
  --jobs "$(nproc)"
rc=$?
set -e
# Exit 0: every sample met its targets; 1: some did not; anything else is a broken campaign.
((rc == 0 || rc == 1)) || { echo "FAIL: sweep exit $rc" >&2; exit 1; }
python3 - "$out" "$min_ok" <<'PY'
import json, os, sys
out, min_ok = sys.argv[1], int(sys.argv[2])
records = []
for name in sorted(os.listdir(os.path.join(out, "samples"))):
    with open(os.path.join(out, "samples", name, "record.json")) as f:
        records.append(json.load(f))
ok = [r for r in records if r["ok"]]
broken = [r for r in records if r["exit"] not in (0, 1)]
print(f"{len(ok)} of {len(records)} samples met every target (at least {min_ok} required)")
for r in records:
    if not r["ok"]:
        print(f"  sample {r['sample']}: exit {r['exit']}: {r['reason']}")
if len(records) != 20:
    sys.exit(f"FAIL: {len(records)} samples, expected 20")
if broken:
    sys.exit("FAIL: refused or crashed samples")
if len(ok) < min_ok:
    sys.exit(f"FAIL: {len(ok)} < {min_ok}")
PY
