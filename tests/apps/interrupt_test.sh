#!/usr/bin/env bash
# An interrupted run leaves no temporary behind (issue 29 item 7): SIGTERM,
# SIGINT and SIGHUP while `simulate` writes a large CSV (its hidden temporary
# beside the output), and SIGTERM while `check` builds a robot file's code (its
# scratch directory, and the compiler it runs). Usage: interrupt_test.sh KINEGEN ROBOT_FILE
set -uo pipefail
kinegen=$1 robot_file=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export TMPDIR=$dir/tmp
mkdir -p "$TMPDIR"
fail() { echo "FAIL: $*"; exit 1; }

for signal in TERM INT HUP; do
  caught=""
  for attempt in 1 2 3 4 5 6; do
    "$kinegen" simulate ta40 --poses 200000 --noise 0.01 --seed "$attempt" --out "$dir/big.csv" > /dev/null 2>&1 &
    pid=$!
    # The temporary exists only while the CSV is written: wait for it, then signal.
    while kill -0 "$pid" 2> /dev/null && ! compgen -G "$dir/.big.csv.*" > /dev/null; do sleep 0.002; done
    if compgen -G "$dir/.big.csv.*" > /dev/null && kill -"$signal" "$pid" 2> /dev/null; then
      wait "$pid"
      rc=$?
      # Exit 0: the write finished between the look and the signal (a loaded machine); try again.
      if [ "$rc" -ne 0 ]; then caught=yes; break; fi
      left=$(compgen -G "$dir/.big.csv.*")
      [ -z "$left" ] || fail "SIG$signal: simulate finished but left $left"
      rm -f "$dir/big.csv"
      continue
    fi
    wait "$pid"
    rm -f "$dir/big.csv"
  done
  [ -n "$caught" ] || fail "SIG$signal: never caught simulate while its temporary existed (6 attempts)"
  [ "$rc" -ge 128 ] || fail "SIG$signal: simulate exited $rc, not by the signal"
  left=$(compgen -G "$dir/.big.csv.*")
  [ -z "$left" ] || fail "SIG$signal left $left"
  echo "SIG$signal during simulate's write: exit $rc, no temporary left"
  rm -f "$dir/big.csv"
done

"$kinegen" check "$robot_file" --samples 10 > "$dir/check.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  compgen -G "$TMPDIR/kinegen-check-*/build" > /dev/null && break
  sleep 0.05
done
compgen -G "$TMPDIR/kinegen-check-*" > /dev/null || fail "check made no scratch directory in TMPDIR: $(cat "$dir/check.log")"
sleep 1  # cmake (and then the compiler) at work
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -ge 128 ] || fail "check exited $rc, not by the signal"
# kinegen ends only once its child's process group has; a grandchild that its
# parent's death orphaned may still be on its way out: give it 10 s.
for _ in $(seq 1 200); do
  [ -z "$(ls -A "$TMPDIR")" ] && ! pgrep -f "$TMPDIR" > /dev/null && break
  sleep 0.05
done
[ -z "$(ls -A "$TMPDIR")" ] || fail "check left $(ls -A "$TMPDIR")"
if pgrep -f "$TMPDIR" > /dev/null; then fail "check left processes running: $(pgrep -af "$TMPDIR")"; fi
echo "SIGTERM during check: exit $rc, scratch directory removed, no process left"
