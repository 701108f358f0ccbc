#!/usr/bin/env bash
# The unit tests under AddressSanitizer and LeakSanitizer (UndefinedBehaviorSanitizer
# in the file readers: tools/sanitizer-build.sh), in the sanitizer build
# (build-sanitize/), run by .ci/run after the README's test command:
#   tools/sanitize.sh              the unit tests below, in two shards of one process each
#   tools/sanitize.sh CTEST_ARGS   ctest with these arguments instead (`-L unit`: every unit test, one per process)
# Leak detection is on, with tools/lsan.supp for the one third-party library
# that keeps memory until exit by design (GiNaC's CLN number tables).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/sanitizer-build.sh kinegen_tests kinegen-gen
. tools/sanitizer-env.sh
# The unit tests also check that no C string function reads past a string's end.
export ASAN_OPTIONS=$ASAN_OPTIONS:strict_string_checks=1
cd build-sanitize
started=$SECONDS
if [ $# -gt 0 ]; then
  ctest --output-on-failure -j "$(nproc)" "$@"
  echo "kinegen: sanitized tests done in $((SECONDS - started)) s"
  exit 0
fi
# Left to the README's test command, where they run at full speed: tests that repeat code the kept ones run
# under the sanitizers too (gtest filter patterns).
# - the IK round trips (generated, spherical-wrist, parallel-axes and general 6R: fixed-size, no heap) and the
#   numeric IK from random starts over every arm (the IK's other tests and the closed-form ones stay);
# - the real-data campaigns (the same solvers as the synthetic sensor-frame, joint-term, socket, IK and
#   cross-validation tests);
# - the four longest vision tests (rendering, SIFT matching and calibration: 6 to 8 min each under ASan) and the
#   camera solves of a fixed board and of unknown feature points (their refusals, the touch cases and the loop
#   from pixels run the same solver);
# - campaigns whose code a cheaper test of the same family runs: one or two of each of the pose-weight,
#   compliance, socket, cross-validation, planning, Monte Carlo and 6-D measurement tests, the read-back of
#   calibrations with terms on the 8-joint mobile arm, the joint-term robot's large terms and the two-hand tree;
#   the loop on a dozen postures against its reference models (LoopCalibration runs the loop's solve), the fixed
#   points' deviations over noise draws (TreeContacts runs the solve) and the loss chosen by sessions;
# - measured one by one under the sanitizers (67, 21, 21 and 17 s): the fixed points' registration row (the
#   other registration rows and CalibrationRuns.FixedPoints run its code), the TA-40's 6-D sensor frames (the
#   Puma's run them), several points per pose scored in sensor frames (their world-frame scoring and the three
#   sensor series' cross-validation stay) and the instrument frame's deviations over noise draws (TreeCalibration
#   solves that tree).
slow=(
  '*GeneratedIk*.RoundTripsRecoverTheConfiguration*' '*GeneratedIk*.AgreesWithTheRuntimeSolver*'
  '*GeneratedIk*.NumericSearchFindsNoOtherSolution*' '*AnalyticIk.RoundTripRecoversTheConfiguration*'
  '*ParallelAxes*.RoundTripsRecover*' '*General6R*.RandomArms*' '*NumericIk*.SolvesReachableTargetsFromRandomStarts*'
  '*RealArmTerms*' '*SensorFramesRealData*' '*MukcaSockets*' '*CalibratedIk.RealUr10*' '*RealCrossValidation*'
  '*TrackerSigmas*'
  '*Vision.CalibrationRecoversRenderedIntrinsicsAndBaseline*' '*Vision.HandEyeCalibrationRecoversTheCameraMount*'
  '*Vision.RenderedStereoMatchesAreCorrect*' '*Vision.RenderingIsDeterministic*'
  '*CameraArm.StereoViewsOfAFixedBoard*' '*CameraArm.StereoViewsOfNaturalFeatures*'
  '*PoseWeights.EstimatedLevels*' '*PoseWeights.EstimatedInASensorFrame*'
  '*JointTerms.ComplianceIdentifiedInASensorFrame*' '*JointTerms.ComplianceIdentifiedFromASaggingArm*'
  '*FixedPoints.TwoSocketsFiftyMillimetresApart*' '*FixedPoints.RefusesWhatTheContactsContradict*'
  '*CrossValidation.FixedPointsAreHeldOutOnePlacementAtATime*' '*CrossValidation.SessionsOfOneArmRecommendTheFullModel*'
  '*Plans.AChainAndFixedPoints*' '*Calibration.Puma560PoseMeasurements*'
  '*NoisyTa40.NormalizedEstimationErrorIsChiSquare*' '*NoisyTa40.PlannedPosesGiveLowerUncertainty*'
  '*CalibratedReadBack.ReproducesTheReportedFit/mobile_arm_compliance*' '*CalibratedReadBack.ReproducesTheReportedFit/mobile_arm_harmonics*'
  '*CalibratedReadBack.ReproducesTheReportedFit/mobile_arm_all*' '*CalibratedReadBack.ReproducesTheReportedFit/mobile_arm_auto*'
  '*CalibratedReadBack.ReproducesTheReportedFit/mdh_prismatic_all*' '*CalibratedReadBack.ReproducesTheReportedFit/mdh_prismatic_auto*'
  '*JointTermsRobot.LargeTerms*' '*TreeCalibration.TwoHandsAtSharedFixedPoints*'
  '*LoopFewPostures*' '*TreeUncertainty.TheFixedPointsDeviations*' '*CrossValidation.TheRobustLossIsChosen*'
  '*RegistrationBaseline.FixedPointsStoreTheToolPointAlone*' '*SensorFrames.ConvergeFromAnyRelativePoseWithOneFramePerSeries/ta40_pose*'
  '*CrossValidation.SeveralPointsPerPoseAreScoredEachAndTogetherInSensorFrames*'
  '*TreeUncertainty.TheInstrumentsFrameDeviationsAreItsSpreadOverNoiseDraws*'
)
filter="-$(IFS=:; echo "${slow[*]}")"
# Two shards, each one process (gtest's sharding): a sanitized process costs about 0.35 CPU-s to start and to
# check for leaks at exit, which one process per test paid 580 times (a fifth of the run).
mkdir -p sanitize
rm -f sanitize/shard*.log
# LeakSanitizer's stop-the-world tracer sometimes crashes at exit ("Tracer caught signal 11", google/sanitizers#1353
# and #1170): every test has passed and no leak is reported, LSan itself failed. CI saw it twice in a row on the
# same shard, so a run again of the same process is not enough: such a shard is run again as its two halves, two
# processes of other contents (shard I of N is shards I and I+N of 2N), down to eighths. Any other failure, or a
# tracer crash in an eighth, fails at once.
tracer_crash_only() {
  local log=$1
  grep -q 'Tracer caught signal' "$log" || return 1
  grep -q '^\[  PASSED  \]' "$log" || return 1
  grep -q '^\[  FAILED  \]' "$log" && return 1
  grep -qE 'ERROR: (Address|Leak|UndefinedBehavior)Sanitizer|runtime error:' "$log" && return 1
  return 0
}
#   run_shard N I: the tests of shard I of N, with their leak check; 0 when they and the check passed.
run_shard() {
  local n=$1 i=$2 log=sanitize/shard$1-$2.log
  if GTEST_TOTAL_SHARDS=$n GTEST_SHARD_INDEX=$i timeout 2400 tests/kinegen_tests --gtest_filter="$filter" \
    --gtest_brief=1 > "$log" 2>&1; then
    grep -h '^\[  PASSED  \]' "$log" | sed "s/^/kinegen: shard $i of $n: /" || true
    return 0
  fi
  if tracer_crash_only "$log" && [ "$n" -lt 8 ]; then
    echo "kinegen: LeakSanitizer's tracer crashed after shard $i of $n passed (no leak reported); running its halves"
    run_shard $((2 * n)) "$i" &
    local first=$!
    local failed=0
    run_shard $((2 * n)) $((i + n)) || failed=1
    wait "$first" || failed=1
    return $failed
  fi
  echo "kinegen: sanitized shard $i of $n failed ($PWD/$log):"
  tail -200 "$log"
  return 1
}
status=0
run_shard 2 0 &
first=$!
run_shard 2 1 || status=1
wait "$first" || status=1
# The unit tests that are programs of their own: the sanitized generator's refusal of a wrong name.
ctest --output-on-failure -R "^Generator\\.ExpectedNameIsChecked$" || status=1
[ "$status" -eq 0 ] || exit 1
echo "kinegen: sanitized unit tests done in $((SECONDS - started)) s"
