#!/usr/bin/env bash
# The reports in a real browser: runs the demo (quick) and a calibration with
# --report into BUILD/browser_test
# and opens each report.html in headless Chromium (check_report.mjs): every image
# loads, no console error, and the key figures (from each report.json)
# are in the page text. Skipped (exit 77) with the reason when Chromium, Node.js
# or puppeteer-core (tools/test.sh installs it with npm ci) is missing.
# With-view: each report must also embed the 3D view (kinegen view), started.
#   tests/browser/browser_test.sh BUILD_DIR [with-view|without-view]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$1"
view=()
[ "${2:-}" = with-view ] && view=(--text "The arm in 3D")
. "$here/preflight.sh"
out="$build/browser_test"
preflight "$out"
"$build/apps/kinegen/kinegen" demo ta40 --quick --out "$out/demo" > "$out/demo.log"
node "$here/check_report.mjs" "$out/demo/report.html" --json "$out/demo/report.json" \
  --figure joint_calibration.nominal_rms_mm:2 --figure joint_calibration.calibrated_rms_mm:3 \
  --figure correspondence.inliers:0 --figure points.count:0 \
  --text "IK solutions" --text "tool lands" "${view[@]}" --screenshot "$out/demo.png"
# The calibration report (kinegen calibrate --report) of a simulated TA-40 campaign with held-out poses.
k="$build/apps/kinegen/kinegen"
"$k" simulate ta40 --noise 0.05 --poses 60 --out "$out/fit.csv" --truth-out "$out/truth.yaml" > /dev/null
"$k" simulate ta40 --noise 0.05 --poses 30 --seed 5 --truth-in "$out/truth.yaml" --out "$out/held.csv" > /dev/null
"$k" calibrate ta40 --measurements "$out/fit.csv" --validation "$out/held.csv" --report "$out/calibration" > /dev/null
node "$here/check_report.mjs" "$out/calibration/report.html" --json "$out/calibration/report.json" \
  --figure fit.calibrated.rms:4g --figure validation.nominal.rms:4g --figure validation.calibrated.rms:4g \
  --text "Identified parameters" --text "ISO 9283" --text "revolute-axis" "${view[@]}" --screenshot "$out/calibration.png"
