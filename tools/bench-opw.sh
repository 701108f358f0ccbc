#!/usr/bin/env bash
# The ABB IRB 2400 against opw_kinematics (issue 40; docs/benchmarks.md, "IRB 2400 against
# opw_kinematics"). opw_kinematics is header-only and not a Debian package; it is no part of
# kinegen, so this script takes its include directory and keeps nothing of it in the tree:
#
#   git clone https://github.com/Jmeyer1292/opw_kinematics /tmp/opw          # outside the tree
#   tools/bench-opw.sh /tmp/opw/include [BUILD_DIR] [BENCHMARK_ARGS...]      (default build/)
#
# It configures BUILD_DIR with -DKINEGEN_OPW_INCLUDE=DIR (the build's own flags: Release,
# portable, no -march=native unless the build was configured with it), builds
# kinegen_bench_opw (bench/bench_opw.cpp: kinegen's generated ik() of
# tests/io/files/abb_irb2400.urdf and opw_kinematics::inverse of makeIrb2400_10 in one
# translation unit, so the same flags on both sides) and runs it. Before timing it checks
# that opw's forward() equals kinegen's FK on every target and that every opw solution is
# among kinegen's (exit 1 otherwise). The last line gives the ratios of the median CPU times of
# five interleaved repetitions, same run.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ] || [ ! -f "$1/opw_kinematics/opw_kinematics.h" ]; then
  echo "usage: tools/bench-opw.sh OPW_INCLUDE_DIR [BUILD_DIR] [BENCHMARK_ARGS...]" >&2
  echo "  OPW_INCLUDE_DIR must hold opw_kinematics/opw_kinematics.h (given: ${1:-nothing})" >&2
  exit 2
fi
include=$(cd "$1" && pwd)
build=${2:-build}
shift $(( $# >= 2 ? 2 : 1 ))
log=$(mktemp /tmp/kinegen-opw-configure.XXXXXX)
trap 'rm -f "$log"' EXIT
cmake -S . -B "$build" -DKINEGEN_OPW_INCLUDE="$include" > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build "$build" --target kinegen_bench_opw
# Five repetitions, interleaved, their medians compared: the machine may be shared.
"$build/bench/kinegen_bench_opw" --benchmark_min_time=0.5 --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true "$@"
