#!/usr/bin/env bash
# Moves the bitwise gate's reference (tests/bitwise/reference_commit, read by
# `ctest -L bitwise`) to a commit: HEAD, or the one named. The file is tracked, so a new
# reference is a visible change to review and commit: do it after a change whose results are
# meant to differ (and once the gate has shown how they differ), not to make the gate pass.
#   tools/update_bitwise_reference.sh [COMMIT]
set -euo pipefail
cd "$(dirname "$0")/.."
commit=$(git rev-parse --verify "${1:-HEAD}^{commit}")
file=tests/bitwise/reference_commit
old=$(grep -E '^[0-9a-f]{40}$' "$file" 2>/dev/null | head -n 1 || true)
{
  grep '^#' "$file" 2>/dev/null ||
    echo "# The commit whose nappe gives the bitwise gate's reference results (ctest -L bitwise, tests/bitwise/gate.sh). Update it with tools/update_bitwise_reference.sh (writes HEAD) and commit the change."
  echo "$commit"
} >"$file.tmp"
mv "$file.tmp" "$file"
echo "$file: ${old:-none} -> $commit ($(git log -1 --format='%h %s' "$commit" | cut -c1-80))"
if [ -z "${1:-}" ] && ! git diff --quiet HEAD -- . ':!'"$file"; then
  echo "note: the working tree differs from HEAD; the reference is HEAD's committed state, not these changes"
fi
