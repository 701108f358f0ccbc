#!/usr/bin/env bash
# The CLI says which batch level it uses (kinegen --version, robots --json),
# KINEGEN_ISA lowers it, and a level above the CPU's is refused with a note.
#   isa_env_test.sh KINEGEN_CLI
set -euo pipefail
kinegen=$1
level() { python3 -c 'import json,sys; print(json.load(sys.stdin)["build"]["batch_kernels"])'; }
cpu=$("$kinegen" robots --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["build"]["cpu"])')
used=$("$kinegen" robots --json | level)
[ "$used" = "$cpu" ] || { echo "batch level $used, expected the CPU's $cpu"; exit 1; }
got=$(KINEGEN_ISA=baseline "$kinegen" robots --json | level)
[ "$got" = baseline ] || { echo "KINEGEN_ISA=baseline gave $got"; exit 1; }
"$kinegen" --version | grep -q "batch kernels: $cpu" || { echo "kinegen --version does not name the level $cpu"; exit 1; }
KINEGEN_ISA=baseline "$kinegen" --version | grep -q "batch kernels: baseline (2 configurations per call)"
KINEGEN_ISA=sse9 "$kinegen" --version | grep -q "not a level"
if [ "$cpu" != avx512 ]; then
  KINEGEN_ISA=avx512 "$kinegen" --version | grep -q "asks for more than this CPU has"
fi
# The same numbers at every level this CPU has.
q=tmp_isa_q.csv
python3 - > "$q" <<'PY'
import random
random.seed(3)
print("q1,q2,q3,q4,q5,q6")
for _ in range(53):
    print(",".join(f"{random.uniform(-1.5, 1.5):.6f}" for _ in range(6)))
PY
# (the last bits may differ: each level's SLEEF rounds on its own; 1e-12 of the reach)
for what in fk jacobian; do
  KINEGEN_ISA=baseline "$kinegen" $what ta40 --configurations "$q" > tmp_isa_baseline.csv
  for l in avx2 avx512; do
    [ "$cpu" = baseline ] && continue
    [ "$l" = avx512 ] && [ "$cpu" != avx512 ] && continue
    KINEGEN_ISA=$l "$kinegen" $what ta40 --configurations "$q" > tmp_isa_$l.csv
    python3 - tmp_isa_baseline.csv tmp_isa_$l.csv <<'PY'
import csv, sys
a = list(csv.reader(open(sys.argv[1]))); b = list(csv.reader(open(sys.argv[2])))
assert a[0] == b[0] and len(a) == len(b) == 54, "headers or row counts differ"
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
assert worst <= 1e-12 * 2163, f"{sys.argv[2]}: {worst} from the baseline"
PY
  done
done
# The single fk (the joint trigonometry's dispatched width) at every level.
for l in baseline avx2 avx512; do
  [ "$l" = avx2 ] && [ "$cpu" = baseline ] && continue
  [ "$l" = avx512 ] && [ "$cpu" != avx512 ] && continue
  KINEGEN_ISA=$l "$kinegen" fk ta40 --q 0.1,0.2,0.3,0.4,0.5,0.6 --json > tmp_isa_single_$l.json
done
python3 - tmp_isa_single_*.json <<'PY'
import json, sys
poses = [json.load(open(f)) for f in sys.argv[1:]]
first = poses[0]
for p in poses[1:]:
    assert p.keys() == first.keys()
    for k in first:
        if isinstance(first[k], list):
            a = [x for row in first[k] for x in (row if isinstance(row, list) else [row])]
            b = [x for row in p[k] for x in (row if isinstance(row, list) else [row])]
            assert max(abs(x - y) for x, y in zip(a, b)) <= 1e-12 * 2163, k
PY
rm -f tmp_isa_*.csv tmp_isa_*.json
rm -f "$q"
echo "batch level $used; KINEGEN_ISA lowers it; fk batches agree at every level"
