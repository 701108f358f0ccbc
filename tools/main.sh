#!/usr/bin/env bash
# The main job: generate, check and evaluate the TA-40, and measure it.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh >/dev/null
kinegen=build/apps/kinegen/kinegen
out=${1:-out}
mkdir -p "$out"

echo "== 1. Generate the TA-40's kinematics from robots/ta40.yaml"
$kinegen generate robots/ta40.yaml --out "$out/generated"
sed -n '1,22p' "$out/generated/ta40/ta40.hpp"

echo
echo "== 2. Check generated code against the numeric reference"
$kinegen check ta40 --samples 10000

echo
echo "== 3. Evaluate at q = (10, 20, -30, 40, 50, 60) deg"
$kinegen fk ta40 --deg --q 10,20,-30,40,50,60
$kinegen jacobian ta40 --deg --q 10,20,-30,40,50,60

echo
echo "== 4. Error model: which of the 42 error parameters position measurements identify"
$kinegen model ta40 --measure position | tail -1

echo
echo "== 5. Speed against orocos-KDL (same run; full table: build/bench/kinegen_bench)"
build/bench/kinegen_bench --benchmark_filter='ta40|sincos' --benchmark_min_time=0.2 2>/dev/null | sed -n '/^ns per/,$p' | grep -E "ns per|function|ta40|sincos|error model|robot"
