#!/usr/bin/env bash
# The portable build on a CPU without AVX (.ci/run, after the README's test command):
# installs build/ into a temporary prefix, builds examples/consumer against it,
# and runs the installed CLI (fk, jacobian, ik, model, simulate, calibrate,
# validate on a small campaign) and the consumer natively and under
# `qemu-x86_64 -cpu Nehalem` (SSE4.2, no AVX), comparing every number.
# The CLI's helpers run under qemu directly (qemu-user does not follow exec).
#   tools/portable-check.sh [BUILD_DIR]     (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
command -v qemu-x86_64 > /dev/null || {
  echo "kinegen: installing qemu-user"
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends qemu-user > /dev/null
}
work=$(mktemp -d /tmp/kinegen-portable.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S examples/consumer -B "$work/consumer" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/consumer" > "$work/consumer.log" || { cat "$work/consumer.log"; exit 1; }

bin=$work/prefix/bin/kinegen
helper=$(ls -d "$work"/prefix/libexec/kinegen)/kinegen-calibration
old() { qemu-x86_64 -cpu Nehalem "$@" 2> >(grep -v "TCG doesn't support" >&2); }
cd "$work"
"$bin" plan-poses ta40 --count 30 --seed 4 --out poses.csv > /dev/null
"$bin" simulate ta40 --configurations poses.csv --noise 0.05 --seed 5 --truth-out truth.yaml --out meas.csv > /dev/null
"$bin" plan-poses ta40 --count 12 --seed 8 --out held.csv > /dev/null
# Held-out measurements of the same hidden arm.
"$bin" simulate ta40 --configurations held.csv --truth-in truth.yaml --noise 0.05 --seed 9 --out holdout.csv > /dev/null

# run NAME COMMAND...: the same command natively and on the old CPU; stdout compared number by number.
checks=0
run() {
  local name=$1
  shift
  "$@" > "$name.native" 2> "$name.native.err" || { echo "$name failed natively:"; cat "$name.native.err"; exit 1; }
  old "$@" > "$name.nehalem" 2> "$name.nehalem.err" || { echo "$name failed under qemu -cpu Nehalem:"; cat "$name.nehalem.err"; exit 1; }
  python3 - "$name" <<'PY'
import re, sys
name = sys.argv[1]
number = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
a, b = open(name + ".native").read(), open(name + ".nehalem").read()
# Timings are the only numbers allowed to differ.
strip = lambda t: re.sub(r"\d+(\.\d+)? ?(ms|s)\b", "T", t)
a, b = strip(a), strip(b)
x, y = [float(v) for v in number.findall(a)], [float(v) for v in number.findall(b)]
if number.sub("#", a) != number.sub("#", b) or len(x) != len(y) or not x:
    sys.exit(f"{name}: the outputs differ in their text ({len(x)} and {len(y)} numbers)")
worst = max(abs(u - v) / max(1.0, abs(u)) for u, v in zip(x, y))
# glibc's libm and Ceres' BLAS pick their own kernels per CPU: the last bits may differ.
limit = 1e-9 if name in ("fk", "jacobian", "fk_batch", "ik", "consumer") else 1e-6
print(f"{name:10s} {len(x):5d} numbers, largest relative difference {worst:.2e} (allowed {limit:.0e})")
sys.exit(0 if worst <= limit else 1)
PY
  checks=$((checks + 1))
}
run fk "$bin" fk ta40 --q 0.1,0.2,0.3,0.4,0.5,0.6 --json
run jacobian "$bin" jacobian ta40 --q 0.1,0.2,0.3,0.4,0.5,0.6 --json
run fk_batch "$bin" fk ta40 --configurations poses.csv
run ik "$bin" ik ta40 --xyz 1000,300,-400 --rpy 0,3.1,0 --json
run model "$bin" model ta40 --measure position --json
run calibrate "$helper" calibrate ta40 --measurements meas.csv --out cal.yaml --json
run validate "$helper" validate ta40 --calibration cal.yaml --measurements holdout.csv --json
run consumer "$work/consumer/consumer" 0.3 -0.4 0.05 0.9 -0.6 0.7
old "$bin" --version | grep "batch kernels"
echo "$checks passed, 0 failed: the portable build gives the same numbers on a CPU without AVX"
