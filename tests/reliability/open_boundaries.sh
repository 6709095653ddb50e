#!/usr/bin/env bash
# Open boundaries change the particle count every few steps (an inlet inserts, a sink removes):
# the results stay bitwise identical at 1 and 2 threads, a run stopped and resumed ends bit for
# bit where the uninterrupted one ends (restart.bin, probes.csv, every snapshot, the metrics),
# the count does change (probes.csv, the snapshots) and the mass balance closes to round-off.
# The coarse steady weir (dx = 2 cm) to t = 1 s, with a short [steady] window.
source "$(dirname "$0")/common.sh" "$@"
case_dir="$here/../../validation/weir_steady"
run() { "$nappe" run "$case_dir" --quiet --dx 0.02 --t-end 1.0 --set steady.window=0.25 --set steady.min_time=0.9 "$@"; }
# summary.json without what measures the machine (the phases' times among it) or the threads.
metrics() {
  /usr/bin/python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
for k in ("wall_seconds", "cpu_seconds", "peak_rss_bytes", "updates_per_cpu_second", "threads", "phases"):
    s.pop(k, None)
print(json.dumps(s, indent=1, sort_keys=True))' "$1/summary.json"
}

expect_rc 0 run --threads 2 --checkpoint-every 0.3 --out "$out/ref"
expect_rc 0 run --threads 1 --checkpoint-every 0.3 --out "$out/one"
for f in restart.bin probes.csv snapshots.pvd; do same "$out/ref/$f" "$out/one/$f"; done
for f in "$out"/ref/snapshot_*.vtp; do same "$f" "$out/one/$(basename "$f")"; done
echo "1 and 2 threads identical"

NAPPE_STOP_AFTER_STEPS=700 expect_rc 5 run --threads 2 --checkpoint-every 0.3 --out "$out/a"
expect_rc 0 run --threads 2 --checkpoint-every 0.3 --out "$out/a" --resume
same "$out/ref/restart.bin" "$out/a/restart.bin"
same "$out/ref/probes.csv" "$out/a/probes.csv"
same "$out/ref/snapshots.pvd" "$out/a/snapshots.pvd"
for f in "$out"/ref/snapshot_*.vtp; do same "$f" "$out/a/$(basename "$f")"; done
diff <(metrics "$out/ref") <(metrics "$out/a") >&2 || fail "summary.json of the resumed run differs"
echo "stop at step 700 + resume: identical"

# A run that stops when steady (on the gauge, with tolerances no reading exceeds, so that it
# stops at min_time = 0.6 s: the mechanism, not the physics): stopped before, resumed, it stops at
# the same time with the same files; resuming the finished run only reports it again.
steady_run() {
  run --set 'steady.metrics=["weir.h0_gauge"]' --set steady.min_time=0.6 --set steady.tolerance=1 \
    --set steady.fluctuation=1e9 --set steady.storage=1e9 --threads 2 --checkpoint-every 0.3 "$@"
}
expect_rc 0 steady_run --out "$out/s"
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['steady'] is True and j['t_steady'] == 0.6 and j['metrics']['t_reached'] == 0.6, (j['steady'], j['t_steady'])" "$out/s/summary.json" || fail "the run did not stop when steady"
NAPPE_STOP_AFTER_STEPS=500 expect_rc 5 steady_run --out "$out/s2"
expect_rc 0 steady_run --out "$out/s2" --resume
expect_rc 0 steady_run --out "$out/s2" --resume
for f in restart.bin probes.csv snapshots.pvd; do same "$out/s/$f" "$out/s2/$f"; done
diff <(metrics "$out/s") <(metrics "$out/s2") >&2 || fail "summary.json of the resumed steady run differs"
echo "steady stop at t = 0.6 s, stopped and resumed: identical"

# The fluid count (probes.csv column 2) takes more than one value, and so do the snapshots' sizes.
counts=$(cut -d, -f2 "$out/ref/probes.csv" | tail -n +2 | sort -u | wc -l)
[ "$counts" -gt 10 ] || fail "the fluid count took only $counts values: no insertion or removal?"
sizes=$(grep -ho 'NumberOfPoints="[0-9]*"' "$out"/ref/snapshot_*.vtp | sort -u | wc -l)
[ "$sizes" -gt 1 ] || fail "every snapshot has the same number of points"
grep -q 'Name="zone"' "$out/ref/snapshot_0000.vtp" || fail "the snapshots carry no zone array"
/usr/bin/python3 - "$out/ref/summary.json" <<'PY' || fail "mass balance"
import json, sys
j = json.load(open(sys.argv[1]))
b = j["mass_balance"]
print("mass balance:", b)
assert b["mass_in"] > 0 and b["mass_out"] > 0, "nothing came in or went out"
assert abs(b["mass_balance_error"]) < 1e-12, b["mass_balance_error"]
PY
echo "PASS"
