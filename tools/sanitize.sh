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
. tools/sanitizer-env.sh
# The unit tests also check that no C string function reads past a string's end.
export ASAN_OPTIONS=$ASAN_OPTIONS:strict_string_checks=1
cd build-sanitize
# Left to the README's test command, where they run at full speed (2 620 of the
# 3 330 CPU seconds the whole unit suite took under the sanitizers, x86-64-v3):
# tests that repeat code the kept ones run under the sanitizers too.
# - the IK round trips (generated, spherical-wrist, parallel-axes and general
#   6R: fixed-size, no heap) and the numeric IK from random starts over every arm (the
#   IK's other tests and the closed-form ones stay);
# - the real-data campaigns (RealArmTerms, SensorFramesRealData: the same
#   solver as the synthetic sensor-frame and joint-term tests);
# - one pose-weight test (EstimatedLevels), TrackerSigmas, one of two compliance tests;
# - the four longest vision tests (rendering, SIFT matching and calibration:
#   6 to 8 min each under ASan; the other vision tests run the same code).
# `tools/sanitize.sh -L unit` runs every unit test.
if [ $# -eq 0 ]; then
  slow='GeneratedIk\.(RoundTripsRecoverTheConfiguration|AgreesWithTheRuntimeSolver|NumericSearchFindsNoOtherSolution)'
  slow+='|AnalyticIk\.RoundTripRecoversTheConfiguration|ParallelAxes\.RoundTripsRecover'
  slow+='|General6R\.RandomArms|NumericIk\.SolvesReachableTargetsFromRandomStarts|RealArmTerms\.|SensorFramesRealData\.|TrackerSigmas\.'
  slow+='|PoseWeights\.EstimatedLevels|JointTerms\.ComplianceIdentifiedInASensorFrame'
  # The simulated socket and camera campaigns (about 140 sanitized CPU-s; run clean under the sanitizers by hand,
  # tools/sanitize.sh -R 'FixedPoints|CameraArm'): their refusals and identifiability stay in.
  slow+='|FixedPoints\.TwoSocketsFiftyMillimetresApart|CameraArm\.StereoViewsOfAFixedBoard'
  slow+='|Vision\.CalibrationRecoversRenderedIntrinsicsAndBaseline|Vision\.HandEyeCalibrationRecoversTheCameraMount'
  slow+='|Vision\.RenderedStereoMatchesAreCorrect|Vision\.RenderingIsDeterministic'
  # A check of the release build's objects (the README's test command runs it):
  # clang at -O1 keeps some inline templates of the AVX2 file out of line, as
  # weak symbols that only that file's Batch<4> types instantiate.
  slow+='|BatchKernels\.IsaFilesDefineNoSharedSymbols'
  set -- -L unit -E "$slow"
fi
started=$SECONDS
ctest --output-on-failure -j "$(nproc)" "$@"
echo "kinegen: sanitized unit tests done in $((SECONDS - started)) s"
