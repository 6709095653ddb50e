# Shared by the reliability tests: `source common.sh NAPPE OUT` sets $nappe and $out (a fresh
# folder) and defines fail/expect helpers.
set -euo pipefail
export OMP_WAIT_POLICY=passive  # no spinning threads on a shared machine
nappe=$1
out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
# expect_rc WANT CMD...: runs CMD (stdout+stderr to $out/last.log), asserts its exit code.
expect_rc() {
  local want=$1 rc=0
  shift
  "$@" >"$out/last.log" 2>&1 || rc=$?
  [ "$rc" -eq "$want" ] || { cat "$out/last.log" >&2; fail "exit code $rc, expected $want: $*"; }
}
# same FILE_A FILE_B: byte-identical files.
same() { cmp -s "$1" "$2" || fail "$1 and $2 differ"; }
