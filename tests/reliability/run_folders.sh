#!/usr/bin/env bash
# Issue 28, classes 3, 4 and 9 and the --adopt/--quiet/read-only weak spots: who owns a run
# folder. One lock (an flock on DIR/.nappe.lock, opened without following links) for
# `nappe run`, the local study runner and the Slurm tasks; a fresh run refuses a folder that
# holds another run's files unless --force, which moves them into DIR/.previous; a resume
# keeps only its own files; a study never deletes a folder, and one whose lock is held is
# reported "locked", not completed.
source "$(dirname "$0")/common.sh" "$@"
case=$here/small_dam_break.toml
run() { "$nappe" run "$case" --quiet --set discretisation.dx=0.04 "$@"; }
has() { grep -q -- "$1" "$out/last.log" || { cat "$out/last.log"; fail "no '$1' in the output"; }; }

# Class 3: a symlink or hard link planted as the lock is refused; its target is untouched.
echo "keep me" >"$out/precious"
mkdir -p "$out/sym" "$out/hard"
ln -s "$out/precious" "$out/sym/.nappe.lock"
ln "$out/precious" "$out/hard/.nappe.lock"
expect_rc 2 run --out "$out/sym"
has "is a symbolic link: refused"
expect_rc 2 run --out "$out/hard"
has "has another name (a hard link): refused"
[ "$(cat "$out/precious")" = "keep me" ] || fail "the planted lock's target was written"
echo "a planted symlink or hard link as .nappe.lock: refused, the target untouched"

# Class 9: a fresh run into a used folder is refused; --force moves the old files aside.
expect_rc 0 run --out "$out/a"
echo "not this run's" >"$out/a/nappe_profiles.csv"
expect_rc 2 run --out "$out/a"
has "holds the files of another run (case.toml, last_good.vtp\|holds the files of another run (case.toml, nappe_profiles.csv"
expect_rc 0 run --out "$out/a" --force
[ -f "$out/a/.previous/nappe_profiles.csv" ] && [ -f "$out/a/.previous/summary.json" ] || fail ".previous incomplete"
[ ! -e "$out/a/nappe_profiles.csv" ] && [ -f "$out/a/summary.json" ] || fail "the old file is still in the run folder"
echo "a fresh run into a used --out: refused; --force moves the earlier files into .previous"
# A resume keeps its own files (probes.csv, snapshots, the restart file) and moves the others.
NAPPE_STOP_AFTER_STEPS=20 expect_rc 5 run --out "$out/r"
echo "an FV run's" >"$out/r/rating.csv"
expect_rc 0 run --out "$out/r" --resume
[ -f "$out/r/.previous/rating.csv" ] && [ ! -e "$out/r/rating.csv" ] || fail "the resume kept another run's file"
[ -f "$out/r/probes.csv" ] && [ -f "$out/r/snapshot_0000.vtp" ] || fail "the resume lost its own files"
echo "a resume: its own files kept, another run's file moved into .previous"

# Class 4: a study meeting a locked variant folder says so, does not delete it, does not
# report it completed; the lock released, the run is reused.
cat >"$out/study.toml" <<TOML
name = "folders"
case = "$case"
metrics = ["max_speed"]
[[axis]]
parameter = "dx"
values = [0.04, 0.05]
TOML
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s" --jobs 1
has "study: 1 of 2 runs done, [0-9]* CPU-s so far, about [0-9]* CPU-s to go"
has "study: 2 of 2 runs done"
folder=$(ls -d "$out"/s/runs/small_dam_break-* | head -1)
flock -o "$folder/.nappe.lock" sleep 60 >/dev/null 2>&1 &
holder=$!
trap 'kill $(pgrep -P $holder) $holder 2>/dev/null || true' EXIT
for _ in $(seq 100); do flock -n "$folder/.nappe.lock" true || break; sleep 0.05; done
for opt in "" --force; do
  expect_rc 1 "$nappe" study "$out/study.toml" --out "$out/s" --jobs 1 $opt
  has "locked"
  has "is in use by another run"
  [ -f "$folder/summary.json" ] || fail "the study deleted or moved a locked folder ($opt)"
  /usr/bin/python3 -c "
import json, sys
rows = json.load(open('$out/s/study.json'))['runs']
locked = [r for r in rows if r['status'] == 'locked']
assert len(locked) == 1 and locked[0]['exit_code'] == -1, rows
" || fail "study.json does not say locked ($opt)"
done
expect_rc 1 "$nappe" study "$out/study.toml" --out "$out/s" --quiet
grep -q "^nappe study: folders: dx=.*: locked: its run folder is in use" "$out/last.log" ||
  { cat "$out/last.log"; fail "--quiet hid the locked run"; }
kill $(pgrep -P $holder) $holder  # flock and its sleep
wait $holder 2>/dev/null || true
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s"
has "completed  reused"
echo "a locked variant folder: 'locked', exit 1, not deleted, named under --quiet; reused once free"
# Two local studies on one pool at once: the first holds the variant's lock while its run runs
# (handed to its `nappe run` child); the second finds it locked, leaves it alone, exits 1; the
# first completes it untouched. (The run takes ~2.5 CPU-s; the second study needs ~0.1 s.)
cat >"$out/slow.toml" <<TOML
name = "slow"
case = "$case"
[[axis]]
parameter = "dx"
values = [0.008]
[fixed]
time.t_end = 0.3
TOML
"$nappe" study "$out/slow.toml" --out "$out/c1" --pool "$out/cpool" --threads 1 >"$out/c1.log" 2>&1 &
first=$!
for _ in $(seq 500); do  # run.log appears once the study holds the lock and has started the run
  ls "$out"/cpool/small_dam_break-*/run.log >/dev/null 2>&1 && break
  sleep 0.02
done
expect_rc 1 "$nappe" study "$out/slow.toml" --out "$out/c2" --pool "$out/cpool"
has "dx=0.008 .* locked"
rc=0
wait $first || rc=$?
[ "$rc" -eq 0 ] || { cat "$out/c1.log"; fail "the first study: exit $rc"; }
grep -Eq "dx=0.008 +completed" "$out/c1.log" || { cat "$out/c1.log"; fail "the first study's run did not complete"; }
[ ! -e "$out"/cpool/small_dam_break-*/.previous ] || fail "the second study touched the running folder"
echo "two studies on one pool at once: the second reports the running variant locked, the first completes it"
# A variant run again (--force) in its folder: the earlier files go to .previous, not deleted.
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s" --force --quiet
[ -f "$folder/.previous/summary.json" ] && [ -f "$folder/summary.json" ] || fail "the study's rerun deleted the earlier run"
echo "a study's rerun of a variant: the earlier run moved into .previous"

# --adopt: a missing folder or a plain file is an error; a symlinked run is adopted (by the
# folder it points to); a summary.json with an edited (non-number) metric is not.
expect_rc 2 "$nappe" study "$out/study.toml" --out "$out/s2" --adopt "$out/nowhere" --dry-run
has "--adopt '$out/nowhere': no such folder"
expect_rc 2 "$nappe" study "$out/study.toml" --out "$out/s2" --adopt "$out/precious" --dry-run
has "not a folder"
mkdir -p "$out/adopt"
ln -s "$folder" "$out/adopt/linked"
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s2" --pool "$out/pool2" --adopt "$out/adopt" --dry-run
has "completed  reused   $(basename "$folder")"
rm "$out/adopt/linked"
cp -r "$folder" "$out/adopt/edited"
sed -i 's/"max_speed": [-0-9.e+]*/"max_speed": "fast"/' "$out/adopt/edited/summary.json"
grep -q '"max_speed": "fast"' "$out/adopt/edited/summary.json" || fail "no metric to edit"
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s2" --pool "$out/pool2" --adopt "$out/adopt" --dry-run
grep -Eq "completed +reused" "$out/last.log" && { cat "$out/last.log"; fail "a run with an edited metric was adopted"; }
echo "--adopt: missing folder and plain file refused (exit 2), a symlinked run adopted, an edited summary not"

# A study folder that cannot be made: exit 6 (an output could not be written), not 1.
echo "a file" >"$out/plain"
expect_rc 6 "$nappe" study "$out/study.toml" --out "$out/plain/study"
has "study folder '$out/plain/study' cannot be made"
if [ "$(id -u)" -ne 0 ]; then  # root writes into a read-only folder: only tried as another user
  mkdir -p "$out/readonly"
  chmod 555 "$out/readonly"
  expect_rc 6 "$nappe" study "$out/study.toml" --out "$out/readonly"
  chmod 755 "$out/readonly"
fi
echo "an unwritable study --out: exit 6"

# `nappe fv` into an SPH run's folder: refused like `nappe run` (needs OpenFOAM).
rc=0
"$nappe" fv "$case" --out "$out/a" --skip-missing --mesh-only >"$out/last.log" 2>&1 || rc=$?
if [ "$rc" -eq 77 ]; then
  echo "nappe fv: OpenFOAM not installed, not tried"
else
  [ "$rc" -eq 2 ] || { cat "$out/last.log"; fail "nappe fv into an SPH run folder: exit $rc"; }
  has "holds the files of another run"
  echo "nappe fv into an SPH run's folder: refused"
fi
echo "PASS"
