#!/usr/bin/env bash
# The README's main command: installs what is missing (apt), builds, runs the paper's case
# (the sharp-crested weir at dx = 1 cm to t = 1 s) and draws its figures.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export OMP_WAIT_POLICY=passive
build/solver/nappe run weir --out runs/weir --force "$@"  # --force: an earlier run there goes to runs/weir/.previous
/usr/bin/python3 reports/weir_figures.py runs/weir
