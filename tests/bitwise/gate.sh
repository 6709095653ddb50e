#!/usr/bin/env bash
# The bitwise gate as a ctest (bitwise.gate, label `bitwise`; tests/bitwise/tests.cmake):
# builds the nappe of the commit in tests/bitwise/reference_commit once into
# OUT/ref-<commit>/ (a shared clone of this repository in src/, the `nappe` target alone in
# build/, configured like the calling build: the same generator, compiler, build type, flags
# and NAPPE_NATIVE / NAPPE_SANITIZE, passed as CONFIGURE_ARGS), then runs
# tools/compare_bitwise.sh REFERENCE_NAPPE NEW_NAPPE OUT/work and fails when any run differs.
# Kept between calls: the reference build (rebuilt only when the commit or the configuration
# changes) and OUT/work/old, the reference's results (run again when the reference binary
# changes, and from scratch with OUT/work when the checkout's case folders are no longer the
# ones OUT/work/cases was copied from). So the first call builds (~5.5 CPU-minutes: about
# 3 min on two idle cores, 9 min beside another build) and runs both binaries (~2.5 min each
# on one core); later calls run the new binary only.
#   gate.sh SOURCE_DIR NEW_NAPPE OUT CMAKE [CONFIGURE_ARGS...]
# NAPPE_BITWISE_JOBS: the build's parallel jobs (default: nproc).
set -uo pipefail
[ $# -ge 4 ] || { echo "usage: gate.sh SOURCE_DIR NEW_NAPPE OUT CMAKE [CONFIGURE_ARGS...]" >&2; exit 2; }
src=$1 new=$2 out=$3 cmake=$4
shift 4
fail() { echo "bitwise gate: $*"; exit 1; }

ref_file=$src/tests/bitwise/reference_commit
commit=$(grep -E '^[0-9a-f]{40}$' "$ref_file" 2>/dev/null | head -n 1)
[ -n "$commit" ] || fail "$ref_file has no line with a 40-hex commit"
git -C "$src" cat-file -e "$commit^{commit}" 2>/dev/null || fail "commit $commit ($ref_file) is not in $src: fetch it"
ref=$out/ref-$commit
echo "reference: $commit ($ref_file)"

# The reference's source: a clone sharing this repository's objects (its own .git, so that the
# binary names its commit and this repository's worktree list is untouched).
if [ ! -d "$ref/src/.git" ] || [ "$(git -C "$ref/src" rev-parse HEAD 2>/dev/null)" != "$commit" ]; then
  rm -rf "$ref"
  mkdir -p "$ref"
  git clone -q --shared --no-checkout "$src" "$ref/src" || fail "could not clone $src into $ref/src"
  git -C "$ref/src" -c advice.detachedHead=false checkout -q "$commit" || fail "could not check out $commit in $ref/src"
fi

# Configured once per configuration; the nappe target built (a no-op when up to date).
config="$cmake $*"
if [ ! -f "$ref/build/bitwise_config.txt" ] || [ "$(cat "$ref/build/bitwise_config.txt")" != "$config" ]; then
  rm -rf "$ref/build"
  start=$SECONDS
  "$cmake" -S "$ref/src" -B "$ref/build" "$@" >"$ref/configure.log" 2>&1 ||
    fail "configuring the reference failed (see $ref/configure.log)"
  echo "$config" >"$ref/build/bitwise_config.txt"
  echo "reference configured in $((SECONDS - start)) s"
fi
start=$SECONDS
"$cmake" --build "$ref/build" --target nappe -j "${NAPPE_BITWISE_JOBS:-$(nproc)}" >"$ref/build.log" 2>&1 ||
  fail "building the reference failed (see $ref/build.log)"
echo "reference built in $((SECONDS - start)) s"
old=$(find "$ref/build" -name nappe -type f -perm -u+x | head -n 1)
[ -n "$old" ] || fail "no nappe binary under $ref/build"
echo "reference binary: $old ($("$old" --version))"
echo "new binary: $new ($("$new" --version))"

# The case folders the runs read: a copy that no longer matches the checkout makes the work
# folder (and the reference's results in it) stale.
fresh=$(mktemp -d)
trap 'rm -rf "$fresh"' EXIT
for d in "$src"/verification/*/ "$src"/validation/*/; do [ -f "$d/case.toml" ] && cp -r "$d" "$fresh/"; done
if [ -d "$out/work/cases" ] && ! diff -rq "$fresh" "$out/work/cases" >/dev/null; then
  echo "the case folders changed since $out/work was made: starting it again"
  rm -rf "$out/work"
fi

start=$SECONDS
bash "$src/tools/compare_bitwise.sh" "$old" "$new" "$out/work"
status=$?
echo "runs and comparison: $((SECONDS - start)) s"
exit $status
