#!/usr/bin/env bash
# The bitwise gate: runs the same set of runs with two nappe binaries and compares probes.csv,
# restart.bin and case.toml byte for byte. For a change that should not change results (a
# speed-up, a restructuring): same everywhere, or the change is not what it says.
#   tools/compare_bitwise.sh OLD_NAPPE NEW_NAPPE WORKDIR      run both, compare
#   tools/compare_bitwise.sh --only NAPPE WORKDIR/old         run one binary only (to compare later)
#   ctest --test-dir build -L bitwise                         the same against the binary of the
#       commit in tests/bitwise/reference_commit, built once into build/bitwise/ (tests/bitwise/gate.sh;
#       tools/update_bitwise_reference.sh moves the reference to HEAD)
# The runs are not listed here: tools/bitwise_variants.py derives them from NEW_NAPPE's
# registries (`nappe keys --json`) and the checkout's case folders: every bundled case at the
# arguments of its fast ctest (the tank once per wall the registry lists), the special variants
# that reach pieces no bundled case uses at its defaults (laminar viscosity, artificial
# viscosity with predictor-corrector, exact kernel evaluation, delta-SPH with Wendland, no
# diffusion with the cubic spline, symplectic on the drop), and a short tank run
# (tank_<family>_<member>, --t-end 0.3) for every wall, integrator, kernel or density treatment
# that none of those uses. So a new member is run as soon as the new binary's registry lists it.
# The list and which run covers each member are printed first.
# Both binaries read the same copy of the case folders (WORKDIR/cases, taken once from this
# checkout), so that case.toml's first line (the case file's path) and the restart file's
# fingerprint of it are the same for both. WORKDIR/old is kept between calls: the runs it lacks
# are added with OLD_NAPPE, and it is run again whole when OLD_NAPPE is not the binary that
# made it (WORKDIR/old/binary.sha256) or WORKDIR is not where it was made (WORKDIR/old/cases.path:
# the path is in every case.toml). WORKDIR/new is run again at every call.
# Prints one line per run: `same`, `DIFFERS` (which files, which parts of restart.bin, the exit
# codes), or `new` (the old binary's registry lacks a member the run sets: no reference, not a
# failure). Exit 1 when any run differs, 2 on a usage or registry error.
# NAPPE_BITWISE_MATCH=REGEX runs (and compares) only the runs whose name matches (grep -E).
# Each run: one thread, OMP_WAIT_POLICY=passive; the whole set takes about 2.5 min per binary
# on one core of this machine (Intel Xeon, 2 vCPUs).
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3
[ -x "$py" ] || py=python3
usage() { sed -n '5,6p' "$0" >&2; exit 2; }

cases_of() { echo "$(dirname "$1")/cases"; }  # $1 a result folder (WORKDIR/old or /new)
copy_cases() {  # $1 WORKDIR/cases, once
  [ -d "$1" ] && return
  mkdir -p "$1"
  for d in "$here"/verification/*/ "$here"/validation/*/; do [ -f "$d/case.toml" ] && cp -r "$d" "$1/"; done
}

# The runs, as name|case|args|requires lines in the array `variants`, listed by binary $1.
list_variants() {
  local out line
  out=$("$py" "$here/tools/bitwise_variants.py" variants "$1" "$2") || { echo "compare_bitwise: no run list from $1" >&2; exit 2; }
  variants=()
  while IFS= read -r line; do
    case $line in
      '#'*) echo "$line" ;;
      *) if [ -z "${NAPPE_BITWISE_MATCH:-}" ] || grep -qE "$NAPPE_BITWISE_MATCH" <<<"${line%%|*}"; then variants+=("$line"); fi ;;
    esac
  done <<<"$out"
  echo "# runs: ${#variants[@]}$([ -n "${NAPPE_BITWISE_MATCH:-}" ] && echo " (NAPPE_BITWISE_MATCH=$NAPPE_BITWISE_MATCH)")"
}

exit_of() {  # $1 folder, $2 run: its exit code, or nothing when it has not run there
  [ -f "$1/exits.txt" ] && grep "^$2: exit " "$1/exits.txt" | tail -n 1 | sed 's/.*: exit //'
}

members_of() { "$py" "$here/tools/bitwise_variants.py" members "$1" 2>/dev/null; }  # family=member lines
lacks() {  # $1 members of a binary (empty: unknown), $2 requires: those $1 lacks
  local m out=""
  [ -n "$1" ] || return 0
  for m in $2; do grep -qxF "$m" <<<"$1" || out="$out $m"; done
  echo "${out# }"
}

# Runs binary $1 into folder $2: every run that has no exit code there yet, except those that
# set a member the binary's registry ($3, its members) lacks.
run_all() {
  local bin=$1 dir=$2 members=$3 cases v name case args req
  cases=$(cases_of "$dir")
  mkdir -p "$dir"
  sha256sum "$bin" | cut -d' ' -f1 >"$dir/binary.sha256"
  echo "$cases" >"$dir/cases.path"
  for v in "${variants[@]}"; do
    IFS='|' read -r name case args req <<<"$v"
    [ -n "$(exit_of "$dir" "$name")" ] && continue
    [ -n "$(lacks "$members" "$req")" ] && continue
    rm -rf "${dir:?}/$name"
    # shellcheck disable=SC2086
    OMP_WAIT_POLICY=passive "$bin" run "$cases/$case/case.toml" --quiet --threads 1 --checkpoint-every 1000 --out "$dir/$name" $args \
      >"$dir/$name.log" 2>&1
    echo "$name: exit $?" >>"$dir/exits.txt"
  done
}

if [ "${1:-}" = "--only" ]; then
  [ $# -eq 3 ] || usage
  copy_cases "$(cases_of "$3")"
  list_variants "$2" "$(cases_of "$3")"
  rm -f "$3/exits.txt"; run_all "$2" "$3" "$(members_of "$2")"; exit 0
fi
[ $# -eq 3 ] || usage
old=$1 new=$2 work=$3
for b in "$old" "$new"; do [ -x "$b" ] || { echo "compare_bitwise: $b is not an executable" >&2; exit 2; }; done
copy_cases "$work/cases"
list_variants "$new" "$work/cases"
# The reference's results stand for OLD_NAPPE on these case files (their path is in case.toml).
if [ -f "$work/old/binary.sha256" ] && [ "$(cat "$work/old/binary.sha256")" != "$(sha256sum "$old" | cut -d' ' -f1)" ]; then
  echo "# $work/old was made by another binary than $old: running it again"
  rm -f "$work/old/exits.txt"
elif [ -f "$work/old/cases.path" ] && [ "$(cat "$work/old/cases.path")" != "$(cases_of "$work/old")" ]; then
  echo "# $work/old read the cases at $(cat "$work/old/cases.path"), not $(cases_of "$work/old"): running it again"
  rm -f "$work/old/exits.txt"
fi
old_members=$(members_of "$old")
run_all "$old" "$work/old" "$old_members"
rm -f "$work/new/exits.txt"; run_all "$new" "$work/new" ""

status=0 n_same=0 n_diff=0 n_new=0
for v in "${variants[@]}"; do
  IFS='|' read -r name _ _ req <<<"$v"
  eo=$(exit_of "$work/old" "$name") en=$(exit_of "$work/new" "$name")
  if [ -z "$eo" ]; then
    echo "new      $name: no reference (the old binary's registry has no $(lacks "$old_members" "$req")); new binary: exit $en"
    n_new=$((n_new + 1)); continue
  fi
  diffs=""
  for f in probes.csv restart.bin case.toml; do
    a=$work/old/$name/$f b=$work/new/$name/$f
    if [ -f "$a" ] || [ -f "$b" ]; then cmp -s "$a" "$b" || diffs="$diffs $f"; fi
  done
  [ "$eo" = "$en" ] || diffs="$diffs exit($eo -> $en)"
  if [ -z "$diffs" ]; then
    if [ -f "$work/new/$name/probes.csv" ]; then
      echo "same     $name (probes.csv $(wc -l <"$work/new/$name/probes.csv") rows, restart.bin $(stat -c %s "$work/new/$name/restart.bin" 2>/dev/null || echo 0) bytes$([ "$en" = 0 ] || echo ", exit $en"))"
    else
      echo "same     $name (no output files on either side, exit $en: see $work/new/$name.log)"
    fi
    n_same=$((n_same + 1))
  else
    # Which parts of the restart file (tools/restart_parts.py): a new case key or a new probe
    # changes the fingerprint or the probe states without changing the state.
    parts=$("$py" "$here/tools/restart_parts.py" "$work/old/$name/restart.bin" "$work/new/$name/restart.bin" 2>&1)
    echo "DIFFERS  $name:$diffs (restart.bin parts that differ: $parts)"
    n_diff=$((n_diff + 1)); status=1
  fi
done
echo "bitwise: $n_same same, $n_diff differ, $n_new new without a reference ($work)"
exit $status
