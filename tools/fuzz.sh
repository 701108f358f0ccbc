#!/usr/bin/env bash
# libFuzzer runs of kinegen's parsers (tests/fuzz/): builds the harnesses with
# clang, ASan and UBSan in build-fuzz/, then runs each for SECONDS (default 60)
# from the committed seed corpus (tests/fuzz/corpus/<harness>/) plus what
# earlier runs found (build-fuzz/corpus/<harness>/). Any crash, leak, sanitizer
# report, timeout (10 s per input) or out-of-memory stops the run with the
# reproducer in build-fuzz/findings/ and a non-zero exit.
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
tools/install-deps.sh
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DKINEGEN_BUILD_FUZZERS=ON -DKINEGEN_BUILD_TESTS=OFF -DKINEGEN_BUILD_BENCH=OFF -DKINEGEN_BUILD_PYTHON=OFF \
  -DKINEGEN_NATIVE=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p build-fuzz/findings
run() {
  local h=$1 corpus=build-fuzz/corpus/$1
  mkdir -p "$corpus"
  # -fork would survive findings; a finding should fail the run instead.
  build-fuzz/tests/fuzz/fuzz_$h "$corpus" "tests/fuzz/corpus/$h" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -max_len=65536 -artifact_prefix="build-fuzz/findings/$h-" -print_final_stats=1 \
    > "build-fuzz/$h.log" 2>&1 || { echo "fuzz_$h: FINDING (build-fuzz/$h.log, build-fuzz/findings/)"; tail -40 "build-fuzz/$h.log"; return 1; }
  local execs cov
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$h.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "build-fuzz/$h.log" | tail -1 | grep -o '[0-9]*' || echo "?")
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
