#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the unit tests
# (build-sanitize/), run by .ci/run after the README's test command:
#   tools/sanitize.sh [ctest arguments, default: -L unit]
# Leak detection is off: GiNaC's libcln keeps 26 bytes alive at exit by design
# (a static table), which LeakSanitizer would report on every run.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
# The generator runs during the build, instrumented too: the options apply from here on.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINEGEN_BUILD_BENCH=OFF \
  -DKINEGEN_BUILD_PYTHON=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" > /dev/null
cmake --build build-sanitize -j "$(nproc)"
cd build-sanitize
if [ $# -eq 0 ]; then set -- -L unit; fi
ctest --output-on-failure -j "$(nproc)" "$@"
