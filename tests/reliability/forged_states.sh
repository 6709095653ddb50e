#!/usr/bin/env bash
# A restart file's contents beyond the particles are validated too (issue 28, class 5): the
# counters, the mass ledger and next_id (run/restart_validation.hpp), each probe's and open
# boundary's state (its state_problem, then the round trip load -> save unchanged: run/
# run_setup.cpp), the [steady] verdict. Forged files with a valid checksum (forge_restart.py)
# are refused with exit code 2 and one error line naming what is wrong, before any output is
# touched; a file far larger than the case's restart could be is refused by its size, at once.
source "$(dirname "$0")/common.sh" "$@"
nappe=$(readlink -f "$nappe") out=$(readlink -f "$out")
py=/usr/bin/python3
dam="$here/small_dam_break.toml"
weir="$here/../../validation/weir_steady"
refused() {  # refused CASE DIR REGEX [ARGS...]: --resume is refused with one error line matching REGEX
  local case_arg=$1 dir=$2 re=$3
  shift 3
  cp "$dir/probes.csv" "$out/probes.before"
  expect_rc 2 timeout 60 "$nappe" run "$case_arg" --quiet --threads 2 --out "$dir" --resume "$@"
  [ "$(grep -c '^nappe: error: ' "$out/last.log")" -eq 1 ] || { cat "$out/last.log" >&2; fail "not one error line"; }
  grep -Eq "^nappe: error: .*: --resume: .*restart\.bin: refused: $re" "$out/last.log" ||
    { cat "$out/last.log" >&2; fail "no '$re' refusal"; }
  same "$dir/probes.csv" "$out/probes.before"  # nothing touched
}
forge() {  # forge CASE DIR WHAT REGEX [ARGS...]
  local case_arg=$1 dir=$2 what=$3 re=$4
  shift 4
  cp "$dir.good/restart.bin" "$dir/restart.bin"
  "$py" "$here/forge_restart.py" "$dir.good/restart.bin" "$dir/restart.bin" "$what"
  refused "$case_arg" "$dir" "$re" "$@"
  echo "forged ($what): refused"
}

# A closed case: the dam break stopped at step 100.
NAPPE_STOP_AFTER_STEPS=100 expect_rc 5 "$nappe" run "$dam" --quiet --threads 2 --out "$out/c"
cp -r "$out/c" "$out/c.good"
forge "$dam" "$out/c" next_id "next particle id 4294967296 is not in \[[0-9]+, [0-9]+\] .*no open boundary"
forge "$dam" "$out/c" ledger_in "its mass ledger books inflow or outflow \(in 5, out 0\) in a case without open"
forge "$dam" "$out/c" ledger_lost "its mass ledger does not close"
forge "$dam" "$out/c" dev_beyond_guard "extremes no run reaches \(max density deviation 0\.5 of at most"
forge "$dam" "$out/c" steady_early "the state of probe 'steady': steady at t = 0\.001 s"
forge "$dam" "$out/c" outcome_blew_up "the state of probe 'outcome': a sighting of 'blew_up' at t = 0\.001 s"
forge "$dam" "$out/c" probe_extra "the state of probe 'still': 2 numbers in a layout this probe does not write"
cp "$out/c.good/restart.bin" "$out/c/restart.bin"
expect_rc 0 "$nappe" run "$dam" --quiet --threads 2 --out "$out/c" --resume  # the real one resumes

# A restart file of 3 GB (sparse: nothing is read): refused by its size before it is read.
truncate -s 3G "$out/c/restart.bin"
start=$(date +%s)
expect_rc 2 timeout 60 "$nappe" run "$dam" --quiet --threads 2 --out "$out/c" --resume
grep -Eq "restart\.bin: cannot open the restart file: it holds 3221225472 bytes, more than the [0-9]+ allowed" \
  "$out/last.log" || { cat "$out/last.log" >&2; fail "the 3 GB file was not refused by its size"; }
[ $(($(date +%s) - start)) -lt 5 ] || fail "the 3 GB file took more than 5 s to refuse"
echo "3 GB restart file: refused by its size at once"

# An open case (an inlet and a sink): the inlet's state.
wrun() { "$nappe" run "$weir" --quiet --threads 2 --dx 0.02 --t-end 0.2 --set steady.window=0.05 --set steady.min_time=0.1 "$@"; }
NAPPE_STOP_AFTER_STEPS=30 expect_rc 5 wrun --out "$out/w"
cp -r "$out/w" "$out/w.good"
forge "$weir" "$out/w" inlet_rows "the state of boundary 'pump': 1000000000 rows; the buffer holds 1 to [0-9]+" --dx 0.02 --t-end 0.2 --set steady.window=0.05 --set steady.min_time=0.1
forge "$weir" "$out/w" inlet_velocity "the state of boundary 'pump': velocity .* m/s, not q / \(N dx\)" --dx 0.02 --t-end 0.2 --set steady.window=0.05 --set steady.min_time=0.1
forge "$weir" "$out/w" ledger_lost "its mass ledger does not close" --dx 0.02 --t-end 0.2 --set steady.window=0.05 --set steady.min_time=0.1
cp "$out/w.good/restart.bin" "$out/w/restart.bin"
expect_rc 0 wrun --out "$out/w" --resume

# ... and the states real runs write are taken back: a case of each stateful probe type, stopped
# with its probes' memory filled (impact and pressure series, first contact, jet rows, the weir's
# samples, still water), resumes.
for spec in "validation/dam_break_pressure 0.02 150" "validation/weir 0.02 900" "verification/hydrostatic_tank 0.05 150"; do
  set -- $spec
  name=$(basename "$1")
  NAPPE_STOP_AFTER_STEPS=$3 expect_rc 5 "$nappe" run "$here/../../$1" --quiet --threads 2 --dx "$2" --t-end 0.5 --out "$out/$name"
  expect_rc 0 "$nappe" run "$here/../../$1" --quiet --threads 2 --dx "$2" --t-end 0.5 --out "$out/$name" --resume
done
echo "real restarts of every stateful probe type: resumed"
echo "PASS"
