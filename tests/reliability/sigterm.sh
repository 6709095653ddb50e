#!/usr/bin/env bash
# SIGTERM (and SIGINT, SIGHUP, SIGXFSZ) stop a run cleanly: the current step ends, restart.bin is written,
# the exit code is 5; --resume then ends bit for bit where the uninterrupted run ends.
# (restart.sh tests the same path deterministically; this one sends real signals, once the run
# has written its first probes.csv row, to a run of 3 s of simulated time: it exits with 77,
# "skipped", only on a machine fast enough to finish that first.)
source "$(dirname "$0")/common.sh" "$@"
case_file="$here/small_dam_break.toml"
run() { "$nappe" run "$case_file" --quiet --threads 2 --t-end 3 --checkpoint-every 10 "$@"; }
for sig in TERM INT HUP XFSZ; do
  dir="$out/$sig"
  rc=0
  # setsid: a job of its own, so that SIGINT is not ignored as in a non-interactive background job.
  setsid "$nappe" run "$case_file" --quiet --threads 2 --t-end 3 --checkpoint-every 10 --out "$dir" >"$out/$sig.log" 2>&1 &
  pid=$!
  for _ in $(seq 600); do [ -s "$dir/probes.csv" ] && break; sleep 0.05; done  # the time loop has begun
  kill -s "$sig" "$pid" 2>/dev/null || true
  wait "$pid" || rc=$?
  cat "$out/$sig.log"
  if [ "$rc" -eq 0 ]; then echo "the run finished before SIG$sig arrived: skipped"; exit 77; fi
  [ "$rc" -eq 5 ] || fail "SIG$sig gave exit code $rc, expected 5"
  grep -q "stopped by SIG$sig" "$out/$sig.log" || fail "no 'stopped by SIG$sig' diagnosis"
  grep -q '"status": "interrupted"' "$dir/summary.json" || fail "summary.json does not say interrupted"
  grep -q '"stop_cause": "signal"' "$dir/summary.json" || fail "summary.json does not give the stop cause (signal)"
  expect_rc 0 run --out "$dir" --resume
done
expect_rc 0 run --out "$out/ref"
for sig in TERM INT HUP XFSZ; do
  same "$out/ref/restart.bin" "$out/$sig/restart.bin"
  same "$out/ref/probes.csv" "$out/$sig/probes.csv"
done
echo "PASS"
