# Sourced by the browser tests: skips the test (exit 77) with the reason when
# Node.js, Chromium or puppeteer-core (tools/test.sh installs it with npm ci) is
# missing, and makes a fresh output folder: preflight OUT_DIR.
preflight() {
  for tool in node "${CHROMIUM:-/usr/bin/chromium}"; do
    command -v "$tool" > /dev/null || { echo "SKIPPED: $tool is not installed (Debian: chromium, nodejs)"; exit 77; }
  done
  [ -d "$here/node_modules/puppeteer-core" ] || { echo "SKIPPED: run 'npm ci' in tests/browser (tools/test.sh does)"; exit 77; }
  rm -rf "$1"
  mkdir -p "$1"
}
