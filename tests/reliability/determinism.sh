#!/usr/bin/env bash
# Determinism: the same inputs give bitwise identical results, run after run, and across
# thread counts (1, 2, 3): every pair sum is a gather, each particle summing its own
# neighbours in the order of the cell-sorted store, so no floating-point sum depends on how
# the particles are split between threads. Compared: restart.bin (the whole final state, in
# full precision), probes.csv and the last snapshot; on a case with walls (small dam break)
# and one without (elliptical drop).
source "$(dirname "$0")/common.sh" "$@"
check_case() {  # check_case NAME ARGS...
  local name=$1
  shift
  for run in 2a 2b 1 3; do
    expect_rc 0 "$nappe" run "$@" --quiet --threads "${run:0:1}" --checkpoint-every 1000 --out "$out/$name-$run"
  done
  for f in restart.bin probes.csv snapshots.pvd; do
    same "$out/$name-2a/$f" "$out/$name-2b/$f"
  done
  local last
  last=$(basename "$(ls "$out/$name-2a"/snapshot_*.vtp | tail -1)")
  same "$out/$name-2a/$last" "$out/$name-2b/$last"
  echo "$name: two runs at 2 threads identical"
  for run in 1 3; do
    for f in restart.bin probes.csv "$last"; do same "$out/$name-2a/$f" "$out/$name-$run/$f"; done
  done
  echo "$name: 1, 2 and 3 threads identical"
}
check_case small_dam_break "$here/small_dam_break.toml"
check_case elliptical_drop elliptical_drop --dx 0.05 --t-end 0.002
echo "PASS"
