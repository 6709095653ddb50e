#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs the fast test set
# (unit tests and quick physics, `ctest -L fast`), then the unit tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer. Exit code non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export OMP_WAIT_POLICY=passive
ctest --test-dir build -L fast --output-on-failure -j"$(nproc)"
if [ -x tests/reliability/asan.sh ]; then
  tests/reliability/asan.sh
fi
