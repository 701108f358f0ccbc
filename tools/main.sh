#!/usr/bin/env bash
# The main job: the TA-40 calibrated vision pipeline on the built-in simulated
# subsea site (joint calibration, cameras, hand-eye, SIFT/Hough/RANSAC,
# triangulation, multi-view, IK on the calibrated arm, execution on the true
# arm), with a report in out/demo/report.html. Then the generated code's check.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
# Only what this job runs: the CLI and the helper the demo runs in (not the
# calibration helper, the generator, tests, benchmarks, fuzzers or the Python module).
tools/build.sh kinegen kinegen-vision
echo "kinegen: set-up and build took $((SECONDS - start)) s"
kinegen=build/apps/kinegen/kinegen
out=${1:-out}
mkdir -p "$out"

echo "== The TA-40 pipeline (kinegen demo ta40 --out $out/demo)"
$kinegen demo ta40 --out "$out/demo"

echo
echo "== Generated kinematics checked against the numeric reference"
$kinegen check ta40 --samples 10000
echo
echo "main job done in $((SECONDS - start)) s"
