#!/usr/bin/env bash
# libFuzzer runs of kinegen's parsers (tests/fuzz/): builds the harnesses in the
# sanitizer build (tools/sanitizer-build.sh: clang, ASan, UBSan), then runs each
# for SECONDS (default 60), logs in build-sanitize/fuzz/,
# from the committed seed corpus (tests/fuzz/corpus/<harness>/) plus what
# earlier runs found (build-sanitize/fuzz/corpus/<harness>/). Any crash, leak, sanitizer
# report, timeout (10 s per input) or out-of-memory stops the run with the
# reproducer in build-sanitize/fuzz/findings/ and a non-zero exit.
#   tools/fuzz.sh [SECONDS] [HARNESS ...]
# With JOBS=2 two harnesses run at once.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(robot_file measurement_file camera_file calibrated_file)
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
tools/sanitizer-build.sh "${targets[@]}"
. tools/sanitizer-env.sh
mkdir -p build-sanitize/fuzz/findings
run() {
  local h=$1 corpus=build-sanitize/fuzz/corpus/$1
  mkdir -p "$corpus"
  # -fork would survive findings; a finding should fail the run instead.
  build-sanitize/tests/fuzz/fuzz_$h "$corpus" "tests/fuzz/corpus/$h" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -max_len=65536 -artifact_prefix="build-sanitize/fuzz/findings/$h-" -print_final_stats=1 \
    > "build-sanitize/fuzz/$h.log" 2>&1 || { echo "fuzz_$h: FINDING (build-sanitize/fuzz/$h.log, build-sanitize/fuzz/findings/)"; tail -40 "build-sanitize/fuzz/$h.log"; return 1; }
  local execs cov
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-sanitize/fuzz/$h.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "build-sanitize/fuzz/$h.log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "fuzz_$h: ${seconds} s, $execs executions, coverage $cov edges, corpus $(ls "$corpus" | wc -l) files, no finding"
}
status=0
jobs=${JOBS:-1}
pids=()
for h in "${harnesses[@]}"; do
  run "$h" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
