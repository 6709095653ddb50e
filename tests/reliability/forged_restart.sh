#!/usr/bin/env bash
# A restart file is validated, not only check-summed (run/restart_validation.hpp): forged
# files whose checksum is valid (forge_restart.py rewrites it) are refused with exit code 2,
# each naming what is wrong; so are a deleted snapshot and an edited probes.csv. And the
# configuration's fingerprint is of the contents: the same case file by another path, or
# copied elsewhere, resumes.
source "$(dirname "$0")/common.sh" "$@"
nappe=$(readlink -f "$nappe") out=$(readlink -f "$out")  # the relative-path resume runs in another folder
case_file="$here/small_dam_break.toml"
py=/usr/bin/python3
run() { "$nappe" run "$1" --quiet --threads 2 --out "$2" "${@:3}"; }
refused() {  # refused DIR REGEX: --resume is refused with one error line matching REGEX
  expect_rc 2 timeout 60 "$nappe" run "$case_file" --quiet --threads 2 --out "$1" --resume
  [ "$(grep -c '^nappe: error: ' "$out/last.log")" -eq 1 ] || { cat "$out/last.log" >&2; fail "not one error line"; }
  grep -Eq "^nappe: error: .*small_dam_break\.toml: --resume: .*restart\.bin: refused: $2" "$out/last.log" ||
    { cat "$out/last.log" >&2; fail "no '$2' refusal"; }
}
NAPPE_STOP_AFTER_STEPS=100 expect_rc 5 run "$case_file" "$out/c"
cp -r "$out/c" "$out/good"

forge() {  # forge WHAT REGEX
  cp "$out/good/restart.bin" "$out/c/restart.bin"
  "$py" "$here/forge_restart.py" "$out/good/restart.bin" "$out/c/restart.bin" "$1"
  refused "$out/c" "$2"
  echo "forged ($1): refused"
}
forge time "time t = 1e\+300 s is outside \[0, t_end = 0\.1 s\]"
forge negative_step "negative counters \(step -5"
forge nan_position "particle [0-9]+ has a non-finite field"
forge duplicate_id "particle id [0-9]+ appears twice"
forge negative_density "particle [0-9]+ has a non-finite field or a density <= 0"
forge outside_domain "fluid particle [0-9]+ at \(.*\) m is outside the domain"
forge moved_wall "wall particle [0-9]+ is not where the case puts it"
forge wall_gate_shift "wall particle [0-9]+ is not where the case puts it"
forge list_position "particle [0-9]+: its neighbour-list position \(1e\+30, .*\) m is outside the domain"
forge snapshot_name "snapshot entry 0 \('\.\./x+' at t = 0 s\) is not one this run writes"
cp "$out/good/restart.bin" "$out/c/restart.bin"

# Outputs changed since the checkpoint.
rm "$out/c/snapshot_0001.vtp"
refused "$out/c" ".*its snapshot .*snapshot_0001\.vtp is gone"
cp "$out/good/snapshot_0001.vtp" "$out/c/"
sed -i '3s/^0\.0/9.9/' "$out/c/probes.csv"
refused "$out/c" ".*probes\.csv was changed since the checkpoint"
cp "$out/good/probes.csv" "$out/c/"
echo "deleted snapshot, edited probes.csv: refused"

# The fingerprint is of the contents: an absolute path, a relative one and a copy elsewhere
# are the same configuration (each resumes a copy of the stopped run to the end).
cp -r "$out/good" "$out/abs"
expect_rc 0 run "$(readlink -f "$case_file")" "$out/abs" --resume
cp -r "$out/good" "$out/rel"
(cd "$here" && expect_rc 0 run ./small_dam_break.toml "$out/rel" --resume)
mkdir -p "$out/moved"
cp "$case_file" "$out/moved/renamed.toml"
cp -r "$out/good" "$out/mv"
expect_rc 0 run "$out/moved/renamed.toml" "$out/mv" --resume
same "$out/abs/probes.csv" "$out/rel/probes.csv"
same "$out/abs/probes.csv" "$out/mv/probes.csv"
echo "resumed by an absolute path, a relative path, a moved copy: accepted, the same results"
# ... and the untouched original still resumes.
expect_rc 0 run "$case_file" "$out/c" --resume
same "$out/abs/probes.csv" "$out/c/probes.csv"
echo "PASS"
