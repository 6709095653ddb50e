#!/usr/bin/env bash
# Without OpenFOAM, `nappe fv` says how to install it and exits 2; with --skip-missing, 77.
#   missing_openfoam.sh NAPPE
set -uo pipefail
nappe=$1
hide=(env -u WM_PROJECT_DIR NAPPE_OPENFOAM_BASHRC=/nonexistent/bashrc PATH=/nonexistent)
"${hide[@]}" "$nappe" fv weir --dx 0.04 >/tmp/nappe_fv_missing.$$ 2>&1; rc=$?
out=$(cat /tmp/nappe_fv_missing.$$); rm -f /tmp/nappe_fv_missing.$$
echo "$out"
[ "$rc" -eq 2 ] || { echo "FAIL: exit code $rc, expected 2"; exit 1; }
grep -q "apt-get install -y openfoam" <<<"$out" || { echo "FAIL: no install hint"; exit 1; }
"${hide[@]}" "$nappe" fv weir --dx 0.04 --skip-missing >/dev/null 2>&1; rc=$?
[ "$rc" -eq 77 ] || { echo "FAIL: --skip-missing gave $rc, expected 77"; exit 1; }
echo "missing_openfoam: 1 passed, 0 failed"
