#!/usr/bin/env bash
# What a careless or hostile user can hand nappe besides a bad case file (issue 14): inputs
# that are not regular files (a FIFO, a symlink loop), option values that mean nothing (nan,
# inf, a --set value with a second line), an --out that holds the user's own case file, an
# output folder locked by another run, and outputs that cannot be written (a full disk,
# simulated by /dev/full behind the file names nappe writes; a small tmpfs where mount works).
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

# A symbolic link planted under each name an output is written to (another user's write into
# a shared run folder): never followed. probes.csv (written in place) is refused, exit code 6;
# a temporary file (NAME.tmp, then renamed: a snapshot, summary.json, restart.bin) is replaced
# by a file of the run's own. The file the link points to is never written.
echo "the user's file" >"$out/victim"
cp "$out/victim" "$out/victim.orig"
for name in probes.csv snapshot_0000.vtp.tmp summary.json.tmp restart.bin.tmp; do
  dir="$out/link_${name%%.*}"
  mkdir -p "$dir"
  ln -s "$out/victim" "$dir/$name"
  if [ "$name" = probes.csv ]; then
    refused 6 "probes\.csv: cannot write: it is a symbolic link" "$nappe" run "$tank" --quiet --out "$dir" --checkpoint-every 0.005
  else
    expect_rc 0 timeout 60 "$nappe" run "$tank" --quiet --out "$dir" --checkpoint-every 0.005
    [ ! -L "$dir/$name" ] || fail "the link $name is still there"
  fi
  same "$out/victim" "$out/victim.orig"
done
# ... and a resume whose probes.csv became a link (the cut and the appends would land in it).
NAPPE_STOP_AFTER_STEPS=3 expect_rc 5 timeout 60 "$nappe" run "$tank" --quiet --out "$out/link_resume" --checkpoint-every 0.005
cp "$out/link_resume/probes.csv" "$out/victim"
cp "$out/victim" "$out/victim.orig"
ln -sf "$out/victim" "$out/link_resume/probes.csv"
refused 2 "--resume: .*probes\.csv (is missing, unreadable or a symbolic link|.*)" "$nappe" run "$tank" --quiet --out "$out/link_resume" --resume
same "$out/victim" "$out/victim.orig"
echo "planted symlinks: never followed (probes.csv refused, temporary files replaced, the target untouched)"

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
  umount "$out/tmpfs"
  trap - EXIT
  echo "tmpfs of 64 kB: refused before writing"
else
  echo "mount not permitted here: the tmpfs part skipped (the /dev/full part ran)"
fi
echo "PASS"
