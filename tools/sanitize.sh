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
  # The read-back of calibrations with joint terms on the 8-joint mobile arm and with every or automatic terms
  # (about 490 sanitized CPU-s): the same read-back code runs sanitized in its cheaper cases (the YAML arm's
  # compliance, the URDF arm without terms, a file that does not reproduce its fit).
  slow+='|CalibratedReadBack\.ReproducesTheReportedFit/(mobile_arm_(compliance|harmonics|all|auto)|mdh_prismatic_(all|auto))'
  # More real-data campaigns (the Pandas' sockets, the real UR10's calibrated IK: the simulated UR5 and TA-40
  # cases run the same IK code), the joint-term robot's large-term IK (its four other tests stay) and the two-hand
  # tree solve (the three-link markers case runs the same multi-chain solver): about 200 sanitized CPU-s.
  slow+='|MukcaSockets|CalibratedIk\.RealUr10|JointTermsRobot\.LargeTerms|TreeCalibration\.TwoHandsAtSharedFixedPoints'
  # The camera solve with unknown feature points (150 features, 40 stereo poses: about 120 sanitized CPU-s; its
  # refusals, the board and touch cases of CameraArm and the loop from pixels run the same solver sanitized) and two
  # Monte Carlo repeats of the TA-40 solve (chi-square of the estimation error, planned against random poses).
  slow+='|CameraArm\.StereoViewsOfNaturalFeatures|NoisyTa40\.(NormalizedEstimationErrorIsChiSquare|PlannedPosesGiveLowerUncertainty)'
  # Cross-validation by session: the real UR10's four series (real data, about 230 sanitized CPU-s) and the socket
  # placements' (about 100 s); the simulated sessions and the term choice over three series run the same code sanitized.
  slow+='|RealCrossValidation\.|CrossValidation\.FixedPointsAreHeldOutOnePlacementAtATime'
  set -- -L unit -E "$slow"
fi
# LeakSanitizer's stop-the-world tracer sometimes crashes at exit in a process
# with many threads ("Tracer caught signal 11", google/sanitizers#1353): the
# test has passed and no leak is reported, LSan itself failed. Only when every
# failed test passed its assertions and shows that crash, and no sanitizer
# report, are the failed tests run once more; any other failure fails at once.
tracer_crash_only() {
  local log=Testing/Temporary/LastTest.log failed name block
  failed=$(cut -d: -f2- Testing/Temporary/LastTestsFailed.log 2>/dev/null) || return 1
  [ -n "$failed" ] || return 1
  while IFS= read -r name; do
    block=$(awk -v t="Testing: $name" 'substr($0, length($0) - length(t) + 1) == t {on = 1} on {print} on && /<end of output>/ {exit}' "$log")
    grep -q 'Tracer caught signal' <<<"$block" || return 1
    grep -q '\[  PASSED  \] 1 test' <<<"$block" || return 1
    grep -qE 'ERROR: (Address|Leak|UndefinedBehavior)Sanitizer|runtime error:' <<<"$block" && return 1
  done <<<"$failed"
  return 0
}
# As tools/test.sh: the longest sanitized tests first on a fresh build (tests/ctest-costs/sanitize.txt).
if [ ! -f Testing/Temporary/CTestCostData.txt ]; then
  mkdir -p Testing/Temporary && cp ../tests/ctest-costs/sanitize.txt Testing/Temporary/CTestCostData.txt
fi
started=$SECONDS
if ! ctest --output-on-failure -j "$(nproc)" "$@"; then
  tracer_crash_only || exit 1
  echo "kinegen: LeakSanitizer's tracer crashed after a passing test (no leak reported); running the failed tests again"
  ctest --output-on-failure --rerun-failed
fi
echo "kinegen: sanitized unit tests done in $((SECONDS - started)) s"
