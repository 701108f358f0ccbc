#!/usr/bin/env bash
# The main job: the TA-40 calibrated vision pipeline on the built-in simulated
# subsea site (joint calibration, cameras, hand-eye, SIFT/Hough/RANSAC,
# triangulation, multi-view, IK on the calibrated arm, execution on the true
# arm), with a report in out/demo/report.html. Then the generated code's check.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh >/dev/null
kinegen=build/apps/kinegen/kinegen
out=${1:-out}
mkdir -p "$out"

echo "== The TA-40 pipeline (kinegen demo ta40 --out $out/demo)"
$kinegen demo ta40 --out "$out/demo"

echo
echo "== Generated kinematics checked against the numeric reference"
$kinegen check ta40 --samples 10000
