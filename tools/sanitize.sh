#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the unit tests
# (build-sanitize/), run by .ci/run after the README's test command:
#   tools/sanitize.sh [ctest arguments, default: -L unit]
# Leak detection is on, with tools/lsan.supp for the one third-party library
# that keeps memory until exit by design (GiNaC's CLN number tables).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
# The generator runs during the build, instrumented too: the options apply from here on.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# KINEGEN_SANITIZE_MARCH=x86-64-v3 builds it for a newer CPU than the portable
# default (code built for a wider vector unit than Debian's libraries, tested
# with them). .ci/run does not set it: that build has not been through the
# whole unit suite yet.
if [ -n "${KINEGEN_SANITIZE_MARCH:-}" ]; then
  flags="$flags -march=$KINEGEN_SANITIZE_MARCH"
  echo "kinegen: the sanitized unit tests are built for $KINEGEN_SANITIZE_MARCH"
fi
# -O1 and line tables only (-g1): half the compile time of -O2 -g, the optimisation
# level AddressSanitizer's documentation recommends, and stack traces keep file:line.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DKINEGEN_BUILD_BENCH=OFF \
  -DKINEGEN_BUILD_PYTHON=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" > /dev/null
# The unit tests' executable only: the CLI and demo tests are not run here, and
# the unit tests need neither the command line nor the demo.
cmake --build build-sanitize -j "$(nproc)" --target kinegen_tests
cd build-sanitize
# Left to the README's test command:
# - the real-data joint-term tests (RealArmTerms: 30 and 50 s normally, many minutes under ASan);
# - the two longest vision tests (1 to 3 min each at -O1 under ASan): the shorter
#   vision tests run the same rendering, detection and calibration code.
if [ $# -eq 0 ]; then
  set -- -L unit -E 'RealArmTerms\.|Vision.CalibrationRecoversRenderedIntrinsicsAndBaseline|Vision.HandEyeCalibrationRecoversTheCameraMount'
fi
ctest --output-on-failure -j "$(nproc)" "$@"
