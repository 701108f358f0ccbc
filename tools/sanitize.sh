#!/usr/bin/env bash
# The unit tests under AddressSanitizer, UndefinedBehaviorSanitizer and
# LeakSanitizer, in the sanitizer build (tools/sanitizer-build.sh, build-sanitize/),
# run by .ci/run after the README's test command:
#   tools/sanitize.sh [ctest arguments, default: the unit tests below]
# Leak detection is on, with tools/lsan.supp for the one third-party library
# that keeps memory until exit by design (GiNaC's CLN number tables).
set -euo pipefail
cd "$(dirname "$0")/.."
# The unit tests' executable only: the CLI and demo tests are not run here, and
# the unit tests need neither the command line nor the demo.
tools/sanitizer-build.sh kinegen_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-sanitize
# Left to the README's test command, where they run at full speed (1 400 of the
# 2 000 CPU seconds the whole unit suite takes under the sanitizers, x86-64-v3,
# 2 cores): tests that repeat code the kept ones run under the sanitizers too.
# - the generated and general-6R IK round trips (fixed-size, no heap: 17 robots
#   x 3 families; the IK's remaining tests and the closed-form ones stay);
# - the real-data campaigns (RealArmTerms, SensorFramesRealData: the same
#   solver as the synthetic sensor-frame and joint-term tests);
# - one pose-weight test (EstimatedLevels), TrackerSigmas, one of two compliance tests;
# - the two longest vision tests (rendering, detection and calibration).
# `tools/sanitize.sh -L unit` runs every unit test.
if [ $# -eq 0 ]; then
  slow='GeneratedIk\.(RoundTripsRecoverTheConfiguration|AgreesWithTheRuntimeSolver|NumericSearchFindsNoOtherSolution)'
  slow+='|General6R\.RandomArms|RealArmTerms\.|SensorFramesRealData\.|TrackerSigmas\.'
  slow+='|PoseWeights\.EstimatedLevels|JointTerms\.ComplianceIdentifiedInASensorFrame'
  slow+='|Vision\.CalibrationRecoversRenderedIntrinsicsAndBaseline|Vision\.HandEyeCalibrationRecoversTheCameraMount'
  set -- -L unit -E "$slow"
fi
started=$SECONDS
ctest --output-on-failure -j "$(nproc)" "$@"
echo "kinegen: sanitized unit tests done in $((SECONDS - started)) s"
