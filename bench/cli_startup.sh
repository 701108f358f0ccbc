#!/usr/bin/env bash
# Start-up of the kinegen CLI against a minimal C++ program, side by side:
#   bench/cli_startup.sh [BUILD_DIR] [RUNS]
# Prints the median and the 90th percentile wall time (ms) of each command over
# RUNS runs (default 200), interleaved so that machine noise hits both alike.
set -euo pipefail
build=${1:-build}
runs=${2:-200}
kinegen=$build/apps/kinegen/kinegen
minimal=$build/bench/kinegen_minimal_main
q=0.1,0.2,0.3,0.4,0.5,0.6
declare -A commands=(
  [minimal]="$minimal"
  [fk]="$kinegen fk ta40 --q $q"
  [jacobian]="$kinegen jacobian ta40 --q $q"
  [ik]="$kinegen ik ta40 --xyz 1000,300,-400 --rpy 0,3.1,0"
  [robots]="$kinegen robots"
  [simulate-help]="$kinegen simulate --help"
)
order=(minimal fk jacobian ik robots simulate-help)
declare -A times
for ((i = 0; i < runs; ++i)); do
  for name in "${order[@]}"; do
    start=$(date +%s%N)
    ${commands[$name]} > /dev/null
    end=$(date +%s%N)
    times[$name]+="$(( (end - start) / 1000 )) "
  done
done
printf "%-14s %10s %10s   (%s runs; ms wall time, including the shell's fork/exec)\n" command median p90 "$runs"
for name in "${order[@]}"; do
  sorted=$(tr ' ' '\n' <<< "${times[$name]}" | grep -v '^$' | sort -n)
  count=$(wc -l <<< "$sorted")
  median=$(sed -n "$(( (count + 1) / 2 ))p" <<< "$sorted")
  p90=$(sed -n "$(( (count * 9 + 9) / 10 ))p" <<< "$sorted")
  printf "%-14s %10.2f %10.2f\n" "$name" "$(bc -l <<< "$median / 1000")" "$(bc -l <<< "$p90 / 1000")"
done
