#!/usr/bin/env bash
# Configures (Release, portable: any x86-64 CPU) and builds kinegen in build/.
# Used by both README commands:
#   tools/build.sh                 everything (tests, benchmarks, Python module)
#   tools/build.sh TARGET...       only these targets and what they need
# Prints the build's progress as a percentage (the full log: build/build.log).
set -euo pipefail
cd "$(dirname "$0")/.."
# A build of a few targets is the main job's: it needs no test-only package.
if [ $# -gt 0 ]; then tools/install-deps.sh main; else tools/install-deps.sh; fi
echo "kinegen: configuring build/ (Release)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
mv build.configure.log build/configure.log
targets=()
for t in "$@"; do targets+=(--target "$t"); done
echo "kinegen: building${*:+ $*} on $(nproc) cores"
# Ninja's [done/total] lines, shown at every 5 %.
if ! cmake --build build -j "$(nproc)" "${targets[@]}" 2>&1 | tee build/build.log | tools/ninja-progress.sh build; then
  echo "kinegen: the build failed; the end of build/build.log:"
  grep -B2 -A20 -m3 "FAILED\|error:" build/build.log | head -80
  exit 1
fi
echo "kinegen: build done"
