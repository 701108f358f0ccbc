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
ctest --output-on-failure -j "$(nproc)"
