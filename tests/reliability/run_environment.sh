#!/usr/bin/env bash
# What a run takes from its surroundings (issue 28): the environment variables it reads are
# checked like the options (OMP_NUM_THREADS like --threads, NAPPE_STOP_AFTER_STEPS a whole
# number): exit code 2 and one error line naming the variable, before the run folder is made;
# the memory estimate respects the address-space limit (ulimit -v), not only the machine's
# memory (a run past the estimate ends in exit code 2 "out of memory", never a segfault or exit
# 1: tests/unit/test_thread_team.cpp, a chunk's exception); a sink that swallows all the water
# says so.
source "$(dirname "$0")/common.sh" "$@"
tank="$here/../bad_inputs/valid_tank.toml"
refused() {  # refused REGEX CMD...: exit code 2, one error line matching REGEX
  local re=$1
  shift
  expect_rc 2 timeout 60 "$@"
  [ "$(grep -c '^nappe: error: ' "$out/last.log")" -eq 1 ] || { cat "$out/last.log" >&2; fail "not one error line: $*"; }
  grep -Eq "^nappe: error: .*$re" "$out/last.log" || { cat "$out/last.log" >&2; fail "no '$re' in the error: $*"; }
  ! grep -Eq 'internal error|terminate called|Segmentation' "$out/last.log" || fail "crash or internal error: $*"
}
for v in 100000 5000 0 abc; do
  OMP_NUM_THREADS=$v refused "valid_tank\.toml: environment variable OMP_NUM_THREADS: found '$v', allowed: a thread count in \[1, 1024\]" \
    "$nappe" run "$tank" --quiet --out "$out/omp"
  [ ! -e "$out/omp" ] || fail "the refused run made its folder"
done
OMP_NUM_THREADS=100000 expect_rc 0 "$nappe" run "$tank" --quiet --threads 2 --out "$out/omp_threads"  # --threads wins
OMP_NUM_THREADS=2 expect_rc 0 "$nappe" run "$tank" --quiet --out "$out/omp2"
for v in abc 0 -3 12x; do
  NAPPE_STOP_AFTER_STEPS=$v refused "environment variable NAPPE_STOP_AFTER_STEPS: found '$v', allowed: a whole number" \
    "$nappe" run "$tank" --quiet --threads 2 --out "$out/stop"
done
echo "OMP_NUM_THREADS, NAPPE_STOP_AFTER_STEPS: checked"

# The address-space limit: the estimate is against it (refused up front, naming it); the tank at
# dx = 1.2 mm (3.2e5 particles) runs under 400 MB of address space.
lim=(bash -c 'ulimit -v "$0"; exec "$@"')  # lim KB CMD...: CMD under an address-space limit of KB
refused "needs about 3\.22e\+05 particles .* this process may use 0\.238 GiB \(the address-space limit RLIMIT_AS" \
  "${lim[@]}" 250000 "$nappe" check "$tank" --dx 0.0012
refused "needs about .* this process may use .*RLIMIT_AS" "${lim[@]}" 250000 "$nappe" run "$tank" --quiet --threads 2 --dx 0.0012 --t-end 0.0001 --out "$out/as"
expect_rc 0 "${lim[@]}" 400000 "$nappe" run "$tank" --quiet --threads 2 --dx 0.0012 --t-end 0.0001 --out "$out/as"
echo "RLIMIT_AS: in the estimate"

# A sink over all the water: the run completes, with a warning (summary.json, table, stderr).
sed 's/^name = "tank"/name = "drained"/' "$tank" >"$out/drained.toml"
printf '[[boundary]]\ntype = "sink"\nname = "drain"\nrect = [-0.1, 0.0, 1.1, 0.6]\n' >>"$out/drained.toml"
expect_rc 0 "$nappe" run "$out/drained.toml" --quiet --threads 2 --out "$out/drained"
re='the open boundaries took the water out: the domain holds 0\.0 % of its initial fluid mass'
grep -Eq "^  WARNING: $re" "$out/last.log" || { cat "$out/last.log" >&2; fail "no WARNING line in the table"; }
grep -Eq "^nappe: warning: .*drained\.toml: $re" "$out/last.log" || fail "no warning on stderr"
grep -Eq "\"warnings\": \[\s*\"$re" "$out/drained/summary.json" || /usr/bin/python3 - "$out/drained/summary.json" <<'PY' || fail "summary.json has no warning"
import json, sys
w = json.load(open(sys.argv[1]))["warnings"]
assert len(w) == 1 and "took the water out" in w[0], w
PY
echo "a sink over all the water: warned"
# nappe fv: more MPI ranks than the mesh has columns (it is cut in slices along x): refused before
# anything is written (it failed in decomposePar); with or without OpenFOAM installed.
refused "valid_tank\.toml: --np 1000: the FV mesh is cut in slices along x, and it is [0-9]+ columns" \
  "$nappe" fv "$tank" --np 1000 --out "$out/fv_np" --mesh-only --quiet
[ ! -e "$out/fv_np" ] || fail "the refused fv run made its folder"
echo "nappe fv --np beyond the mesh: refused"
echo "PASS"
