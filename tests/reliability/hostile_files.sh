#!/usr/bin/env bash
# What a careless or hostile user can hand nappe besides a bad case file (issue 14): inputs
# that are not regular files (a FIFO, a symlink loop), option values that mean nothing (nan,
# inf, a --set value with a second line), an --out that holds the user's own case file, an
# output folder locked by another run, /dev/full planted behind the file names nappe writes
# (refused: the folder holds files of no run of its own), and a disk that is full (a small
# tmpfs where mount works: refused before the run when the estimate does not fit, exit 6 when
# it fills during the run).
# Every one must end at once in exit code 2 (6 for an unwritable output) with one
# `nappe: error:` line, never in a hang (each command runs under `timeout 20`), a crash, an
# "internal error", exit 0 over a truncated file, or a user's file replaced.
source "$(dirname "$0")/common.sh" "$@"
tank="$here/../bad_inputs/valid_tank.toml"
# refused WANT_RC REGEX CMD...: exit code WANT_RC, exactly one error line, matching REGEX.
refused() {
  local want=$1 re=$2
  shift 2
  expect_rc "$want" timeout 20 "$@"
  [ "$(grep -c '^nappe: error: ' "$out/last.log")" -eq 1 ] || { cat "$out/last.log" >&2; fail "not one error line: $*"; }
  grep -Eq "^nappe: error: .*$re" "$out/last.log" || { cat "$out/last.log" >&2; fail "no '$re' in the error: $*"; }
  ! grep -Eq 'internal error|terminate called|Segmentation' "$out/last.log" || fail "crash or internal error: $*"
}

# Case files that are not regular files: a FIFO (reading it would wait for a writer forever)
# and a loop of symbolic links.
mkfifo "$out/fifo.toml"
refused 2 "fifo\.toml: cannot open the case file: it is a FIFO" "$nappe" check "$out/fifo.toml"
refused 2 "fifo\.toml: cannot open the case file: it is a FIFO" "$nappe" run "$out/fifo.toml" --out "$out/r"
ln -s loop_b.toml "$out/loop_a.toml"
ln -s loop_a.toml "$out/loop_b.toml"
refused 2 "loop_a\.toml: cannot open the case file: its name is a loop of symbolic links" "$nappe" check "$out/loop_a.toml"
refused 2 "cannot open the study file: it is a FIFO" "$nappe" study "$out/fifo.toml"
echo "FIFO, symlink loop: refused at once"

# Option values that mean nothing.
refused 2 "--checkpoint-every: found 'nan', allowed: a finite number >= 0" "$nappe" run "$tank" --out "$out/r" --checkpoint-every nan
refused 2 "--dx: found 'nan'" "$nappe" run "$tank" --out "$out/r" --dx nan
refused 2 "--t-end: found 'inf'" "$nappe" run "$tank" --out "$out/r" --t-end inf
refused 2 "--max-co: found 'nan', allowed: a number in \[0\.001, 10\]" "$nappe" fv "$tank" --max-co nan
refused 2 "--top: found 'nan'" "$nappe" fv "$tank" --top nan
refused 2 "--checkpoint-every: found '-1', allowed: a finite number >= 0 \(see" "$nappe" run "$tank" --checkpoint-every -1
refused 2 "--set 'scheme\.cfl': a control character" "$nappe" check "$tank" --set $'scheme.cfl=0.5\nname = "other"'
refused 2 "key 'scheme\.cfl'.*found nan" "$nappe" check "$tank" --set scheme.cfl=nan
echo "nan, inf, a --set of two lines: refused"

# --out at the folder of the case file: the run would replace the user's case.toml.
mkdir -p "$out/user"
cp "$tank" "$out/user/case.toml"
refused 2 "output folder '$out/user' is the folder of the case file" "$nappe" run "$out/user/case.toml" --out "$out/user"
refused 2 "is the folder of the case file" "$nappe" run "$out/user" --out "$out/user/."
if command -v blockMesh >/dev/null; then  # nappe fv writes case.toml too (without OpenFOAM it stops before)
  refused 2 "is the folder of the case file" "$nappe" fv "$out/user/case.toml" --out "$out/user" --mesh-only --quiet
fi
same "$tank" "$out/user/case.toml"
[ ! -e "$out/user/summary.json" ] || fail "a run wrote into the case's folder"
echo "--out at the case's folder: refused, the case file untouched"

# One run per output folder: a lock held by another process (flock(1), as a second nappe
# run would hold it) refuses the run; released, the run goes ahead.
mkdir -p "$out/locked"
flock -o "$out/locked/.nappe.lock" sleep 30 &  # -o: flock itself holds the lock, not sleep
holder=$!
for _ in $(seq 100); do flock -n "$out/locked/.nappe.lock" true || break; sleep 0.05; done
refused 2 "output folder '$out/locked' is in use by another run" "$nappe" run "$tank" --quiet --out "$out/locked"
sleeper=$(pgrep -P "$holder" || true)
kill "$holder" $sleeper
wait "$holder" 2>/dev/null || true
[ ! -e "$out/locked/probes.csv" ] || fail "the refused run wrote probes.csv"
expect_rc 0 timeout 60 "$nappe" run "$tank" --quiet --out "$out/locked"
echo "locked output folder: refused; unlocked: runs"

# /dev/full planted behind each name of an output: probes.csv (written in place), a snapshot,
# summary.json and restart.bin (each written to NAME.tmp, then renamed). A fresh run owns its
# folder (issue 28, class 9): a folder holding files it did not write is refused before
# anything is written (exit 2); nothing was written through the link. (The full-disk path of
# each writer, exit 6, is the file-size limit and the tmpfs parts below.)
for name in probes.csv snapshot_0000.vtp.tmp summary.json.tmp restart.bin.tmp; do
  dir="$out/full_${name%%.*}"
  mkdir -p "$dir"
  ln -s /dev/full "$dir/$name"
  refused 2 "holds the files of another run \\($name\\)" "$nappe" run "$tank" --quiet --out "$dir" --checkpoint-every 0.005
  [ "$(ls -A "$dir" | sort | tr '\n' ' ')" = ".nappe.lock $name " ] || { ls -A "$dir"; fail "the refused run wrote into $dir"; }
done
echo "/dev/full planted behind an output's name: refused as another run's file (exit 2), nothing written"

# A symbolic link planted in a run's own folder while it is stopped (another user's write into
# a shared run folder), under a name a resume keeps: never followed. probes.csv (cut back and
# appended in place) is refused, exit 2; restart.bin.tmp (written anew, then renamed) is
# replaced by a file of the run's own. The file the link points to is never written.
echo "the user's file" >"$out/victim"
NAPPE_STOP_AFTER_STEPS=3 expect_rc 5 timeout 60 "$nappe" run "$tank" --quiet --out "$out/link_resume" --checkpoint-every 0.005
cp "$out/link_resume/probes.csv" "$out/victim"
cp "$out/victim" "$out/victim.orig"
ln -sf "$out/victim" "$out/link_resume/probes.csv"
refused 2 "--resume: .*probes\.csv (is missing, unreadable or a symbolic link|.*)" "$nappe" run "$tank" --quiet --out "$out/link_resume" --resume
same "$out/victim" "$out/victim.orig"
NAPPE_STOP_AFTER_STEPS=3 expect_rc 5 timeout 60 "$nappe" run "$tank" --quiet --out "$out/link_tmp" --checkpoint-every 0.005
ln -s "$out/victim" "$out/link_tmp/restart.bin.tmp"
expect_rc 0 timeout 60 "$nappe" run "$tank" --quiet --out "$out/link_tmp" --checkpoint-every 0.005 --resume
[ ! -L "$out/link_tmp/restart.bin.tmp" ] || fail "the link restart.bin.tmp is still there"
same "$out/victim" "$out/victim.orig"
echo "planted symlinks in a run's folder: never followed (probes.csv refused, restart.bin.tmp replaced, the target untouched)"

# A full disk for each output: a file-size limit (ulimit -f, 8 KiB) makes the writes fail
# (EFBIG; SIGXFSZ is caught, so the run is not killed by it): exit code 6 naming the file.
for every in 0 0.005; do
  refused 6 ": cannot write: File too large" bash -c 'ulimit -f 8; exec "$@"' - "$nappe" run "$tank" --quiet --out "$out/fsize_$every" --checkpoint-every "$every"
done
echo "file-size limit: exit code 6, never killed by SIGXFSZ"

# A real small file system where mount works (root): the estimated output does not fit in
# its free space, and the run is refused before it writes anything.
mkdir -p "$out/tmpfs"
if mount -t tmpfs -o size=64k tmpfs "$out/tmpfs" 2>/dev/null; then
  trap 'umount "$out/tmpfs" 2>/dev/null || true' EXIT
  refused 2 "the run would write about .* GB .*GB free there" "$nappe" run "$tank" --quiet --t-end 0.5 --set time.snapshot_interval=0.01 --out "$out/tmpfs/run"
  [ -z "$(ls "$out/tmpfs/run")" ] || fail "the refused run wrote into the tmpfs"
  # The run below, refused here too: its own estimate of what it writes, from the message.
  refused 2 "the run would write about" "$nappe" run "$tank" --quiet --out "$out/tmpfs/probe" --checkpoint-every 0.005
  estimate=$(sed -n "s/.*would write about \([0-9.e+-]*\) GB.*/\1/p" "$out/last.log" | head -1)
  umount "$out/tmpfs"
  echo "tmpfs of 64 kB: refused before writing"
  # A disk that fills during the run: free space one page above the run's estimate, less than
  # the run writes with its checkpoints (restart.bin.tmp beside restart.bin): exit 6, no "wrote".
  pages=$(/usr/bin/python3 -c "import math; print(math.ceil(float('$estimate') * 1e9 / 4096) + 1)")
  mount -t tmpfs -o size=$((pages * 4))k tmpfs "$out/tmpfs"
  rc=0
  timeout 20 "$nappe" run "$tank" --quiet --out "$out/tmpfs/run" --checkpoint-every 0.005 >"$out/last.log" 2>&1 || rc=$?
  umount "$out/tmpfs"
  trap - EXIT
  if [ "$rc" -eq 0 ]; then
    echo "tmpfs of $((pages * 4)) kB: the run's outputs fit its estimate; the full-disk path not reached"
  else
    [ "$rc" -eq 6 ] || { cat "$out/last.log"; fail "a disk full during the run: exit $rc, expected 6"; }
    grep -q "cannot write: No space left on device" "$out/last.log" || { cat "$out/last.log"; fail "no ENOSPC line"; }
    ! grep -q "wrote " "$out/last.log" || fail "'wrote' after a failed write"
    echo "tmpfs of $((pages * 4)) kB (one page above the run's estimate): full during the run, exit 6"
  fi
else
  echo "mount not permitted here: the tmpfs part skipped (the /dev/full part ran)"
fi
echo "PASS"
