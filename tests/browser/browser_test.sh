#!/usr/bin/env bash
# The reports in a real browser: runs the demo (quick) into BUILD/browser_test
# and opens its report.html in headless Chromium (check_report.mjs): every image
# loads, no console error, and the demo's key figures (from its report.json)
# are in the page text. Skipped (exit 77) with the reason when Chromium, Node.js
# or puppeteer-core (tools/test.sh installs it with npm ci) is missing.
#   tests/browser/browser_test.sh BUILD_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$1"
for tool in node "${CHROMIUM:-/usr/bin/chromium}"; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool is not installed (Debian: chromium, nodejs)"; exit 77; }
done
[ -d "$here/node_modules/puppeteer-core" ] || { echo "SKIPPED: run 'npm ci' in tests/browser (tools/test.sh does)"; exit 77; }
out="$build/browser_test"
rm -rf "$out"
mkdir -p "$out"
"$build/apps/kinegen/kinegen" demo ta40 --quick --out "$out/demo" > "$out/demo.log"
node "$here/check_report.mjs" "$out/demo/report.html" --json "$out/demo/report.json" \
  --figure joint_calibration.nominal_rms_mm:2 --figure joint_calibration.calibrated_rms_mm:3 \
  --figure correspondence.inliers:0 --figure points.count:0 \
  --text "IK solutions" --text "tool lands" --screenshot "$out/demo.png"
