#!/usr/bin/env bash
# The one sanitizer build (build-sanitize/), shared by tools/sanitize.sh (the
# unit tests) and tools/fuzz.sh (the libFuzzer harnesses): clang, AddressSanitizer,
# UndefinedBehaviorSanitizer in the file readers (below; LeakSanitizer at run time), with libFuzzer's
# coverage instrumentation everywhere (fuzzer-no-link: the harnesses need it in
# the parsers; the unit tests run a little slower with it, and are not built twice).
#   tools/sanitizer-build.sh TARGET...
# -O1 and line tables only (-g1): the optimisation level AddressSanitizer's
# documentation recommends, stack traces with file:line, half the compile time of -O2 -g.
# The unit tests' own files at -O0 (they drive the code under test, which keeps -O1).
# KINEGEN_SANITIZE_MARCH=x86-64-v3 builds it for a newer CPU than the portable
# default (code built for a wider vector unit than Debian's libraries, tested with them).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
# UndefinedBehaviorSanitizer only where input is hostile: the readers of robot, measurement, calibrated and
# camera files (core, io, vision), the renderer's pixel arithmetic (sim), the code emitter (generator) and the
# fuzz harnesses. With AddressSanitizer, UBSan doubled every file's compile time (clang 14, -O1: 13.5 s ASan
# alone, 26-29 s both, on calibration/src/calibrate.cpp); ASan, LeakSanitizer and the coverage instrumentation
# stay everywhere.
flags="-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer"
ubsan="core;io;vision;sim;generator"
if [ -n "${KINEGEN_SANITIZE_MARCH:-}" ]; then
  flags="$flags -march=$KINEGEN_SANITIZE_MARCH"
  echo "kinegen: the sanitizer build is for $KINEGEN_SANITIZE_MARCH"
fi
link="-fsanitize=address,undefined"
cmake -S . -B build-sanitize -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$flags" \
  -DKINEGEN_BUILD_FUZZERS=ON -DKINEGEN_UBSAN_COMPONENTS="$ubsan" -DKINEGEN_UNIT_TEST_LEVEL=-O0 -DKINEGEN_BUILD_BENCH=OFF -DKINEGEN_BUILD_PYTHON=OFF \
  -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" -DCMAKE_MODULE_LINKER_FLAGS="$link" > /dev/null
# The generator runs during the build, instrumented too.
. tools/sanitizer-env.sh
export ASAN_OPTIONS=$ASAN_OPTIONS:strict_string_checks=1
started=$SECONDS
targets=()
for t in "$@"; do targets+=(--target "$t"); done
if ! cmake --build build-sanitize -j "$(nproc)" "${targets[@]}" 2>&1 | tee build-sanitize/build.log |
  tools/ninja-progress.sh "sanitizer build" 10; then
  echo "kinegen: the sanitizer build failed; the end of build-sanitize/build.log:"
  grep -B2 -A20 -m3 "FAILED\|error:" build-sanitize/build.log | head -80
  exit 1
fi
echo "kinegen: sanitizer build done in $((SECONDS - started)) s"
