#!/usr/bin/env bash
# The commit a binary names (nappe --version, summary.json, the inputs hash of its runs) is the
# one its source tree is at when it is built, not when cmake configured: cmake/version.cmake,
# run at every build, on a scratch git repository: a new commit and an uncommitted change show
# in version.cpp; an unchanged tree leaves the file untouched (nothing recompiles). Then the
# built binary against its own source tree.
# Usage: version_commit.sh CMAKE SOURCE_DIR NAPPE SCRATCH
set -euo pipefail
cmake=$1 src=$2 nappe=$3 out=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v git >/dev/null || { echo "no git: skipped"; exit 77; }
rm -rf "$out" && mkdir -p "$out/repo"
g() { git -C "$out/repo" -c user.name=test -c user.email=test@example.org "$@"; }
gen() { "$cmake" -DSRC="$out/repo" -DIN="$src/solver/version.cpp.in" -DOUT="$out/version.cpp" -DVERSION=9.9.9 \
  -P "$src/cmake/version.cmake"; }
commit_in() { grep -o 'kGitCommit = "[^"]*"' "$out/version.cpp" | cut -d'"' -f2; }
g init -q && echo a >"$out/repo/f" && g add f && g commit -qm one
gen
[ "$(commit_in)" = "$(g rev-parse --short HEAD)" ] || fail "first commit: $(commit_in)"
grep -q 'kVersion = "9.9.9"' "$out/version.cpp" || fail "no version"
touch -d '2000-01-01' "$out/version.cpp"
gen
[ "$(date -r "$out/version.cpp" +%Y)" = 2000 ] || fail "unchanged tree: version.cpp rewritten"
echo b >"$out/repo/f"
gen
[ "$(commit_in)" = "$(g rev-parse --short HEAD)-dirty" ] || fail "uncommitted change: $(commit_in)"
g commit -qam two
gen
[ "$(commit_in)" = "$(g rev-parse --short HEAD)" ] || fail "second commit: $(commit_in), HEAD $(g rev-parse --short HEAD)"
echo "version.cmake: a new commit and an uncommitted change show; an unchanged tree rewrites nothing"
# The binary under test was built from this tree as it is now (ctest runs after the build).
if head=$(git -C "$src" rev-parse --short HEAD 2>/dev/null); then
  git -C "$src" diff --quiet HEAD -- || head="$head-dirty"
  "$nappe" --version | grep -qF "($head)" || fail "$("$nappe" --version) is not built from $src at $head (rebuild?)"
  echo "nappe --version names the source tree's commit: $head"
fi
echo "PASS"
