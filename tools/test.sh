#!/usr/bin/env bash
# Builds everything and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# puppeteer-core for the browser checks of the HTML reports (tests/browser), pinned by its lock file.
if command -v npm > /dev/null; then
  (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error > /dev/null) || echo "kinegen: npm ci failed; the browser checks will be skipped"
fi
cd build
# A fresh build has no timings yet: ctest would start the longest tests late and end on them. The committed
# hint (the longest tests' seconds from an earlier run, tests/ctest-costs/test.txt) starts them first;
# ctest then keeps its own timings.
if [ ! -f Testing/Temporary/CTestCostData.txt ]; then
  mkdir -p Testing/Temporary && cp ../tests/ctest-costs/test.txt Testing/Temporary/CTestCostData.txt
fi
ctest --output-on-failure -j "$(nproc)"
