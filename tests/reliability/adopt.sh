#!/usr/bin/env bash
# `nappe study --adopt DIR`: a run folder under DIR is used instead of a new run when its
# inputs hash is the request's: the resolved case (every default filled in; not the source
# path, the output folder or the thread count) and the solver build that ran it (version and
# commit, from its summary.json). A run of the same case by another build is not adopted, and
# the study says so, naming the folder and both builds; nor is a run of the same case at the
# same dx whose resolved case differs (e.g. made before a key with a default was added): the
# study names the keys (issue 15: "--adopt reused none of the runs, inputs-hash mismatch, cause
# not looked into").
source "$(dirname "$0")/common.sh" "$@"
cp "$here/small_dam_break.toml" "$out/case.toml"
cat >"$out/study.toml" <<'TOML'
name = "adopt_test"
description = "one dx, to be adopted"
case = "case.toml"
metrics = ["max_speed"]
[[axis]]
parameter = "dx"
values = [0.02, 0.04]
TOML
# A run by hand with the study's inputs, from another directory, with another thread count.
(cd / && expect_rc 0 "$nappe" run "$here/small_dam_break.toml" --set discretisation.dx=0.02 --quiet --threads 2 \
  --out "$out/by_hand/a")
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s" --pool "$out/pool" --adopt "$out/by_hand" --dry-run
grep -Eq "dx=0\.02 +completed +reused +a$" "$out/last.log" || { cat "$out/last.log"; fail "the run by hand was not adopted"; }
grep -Eq "dx=0\.04 +pending" "$out/last.log" || { cat "$out/last.log"; fail "dx = 0.04 should be pending"; }
grep -q "not adopted" "$out/last.log" && { cat "$out/last.log"; fail "a reason given where no run of the case exists"; }
echo "a run by hand with the same inputs (another directory, 2 threads): adopted"
# The same folder as if another build had run it: not adopted, and the reason is printed.
mkdir -p "$out/other_build"
cp -r "$out/by_hand/a" "$out/other_build/b"
sed -i 's/"commit": *"[^"]*"/"commit": "0000000"/' "$out/other_build/b/summary.json"
grep -q '"commit": "0000000"' "$out/other_build/b/summary.json" || fail "summary.json has no commit to change"
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s" --pool "$out/pool" --adopt "$out/other_build" --dry-run
grep -Eq "dx=0\.02 +pending" "$out/last.log" || { cat "$out/last.log"; fail "a run by another build was adopted"; }
grep -q "not adopted: .*other_build/b has the same resolved case but was run by nappe [^ ]* (0000000)" \
  "$out/last.log" || { cat "$out/last.log"; fail "no reason given for not adopting other_build/b"; }
echo "the same run by another commit: not adopted, the reason named"
# The same run as if made before a key was added (its default is filled in now, so the resolved
# cases differ): not adopted, and the key is named.
mkdir -p "$out/older_case"
cp -r "$out/by_hand/a" "$out/older_case/c"
sed -i "/^initial_pressure = 'hydrostatic'$/d" "$out/older_case/c/case.toml"
expect_rc 0 "$nappe" study "$out/study.toml" --out "$out/s" --pool "$out/pool" --adopt "$out/older_case" --dry-run
grep -Eq "dx=0\.02 +pending" "$out/last.log" || { cat "$out/last.log"; fail "a run of another resolved case was adopted"; }
grep -q "not adopted: .*older_case/c is this case at this dx, but its resolved case differs in: \[\[water\]\] initial_pressure$" \
  "$out/last.log" || { cat "$out/last.log"; fail "the differing key was not named"; }
echo "the same case without a key that has a default now: not adopted, the key named"
echo "PASS"
