#!/usr/bin/env bash
# The FV side of the steady weir end to end, coarse (Delta = 2 cm, h0/Delta = 5; ~20 s): `nappe
# fv` writes the inlet (a flow rate whose depth follows the level) and the outlet under the
# nappe, runs interFoam in segments of the [steady] window and stops when h0 and q have settled.
# Checks: the mesh has both patches, the run became steady before t_end, the water's volume
# balance closes to the solver's tolerance, the outlet passes the inlet's q within 5 % and the
# summary has the SPH's metric names. A coarse check: cd is not held to Rehbock here (the
# nightly head at h0/Delta = 20 is). Exit 77 (skip) without OpenFOAM.
#   weir_steady_pipeline.sh NAPPE OUT PYTHON
set -euo pipefail
nappe=$1 out=$2 python=${3:-/usr/bin/python3}
rm -rf "$out"
mkdir -p "$(dirname "$out")"
rc=0
"$nappe" fv weir_steady --dx 0.02 --out "$out" --skip-missing >"$out.log" 2>&1 || rc=$?
cat "$out.log"
[ "$rc" -eq 77 ] && { echo "SKIP: OpenFOAM is not installed"; exit 77; }
[ "$rc" -eq 0 ] || { echo "FAIL: nappe fv exited $rc"; exit 1; }
grep -q "^Mesh OK." "$out/openfoam/log.checkMesh" || { echo "FAIL: checkMesh did not say Mesh OK."; exit 1; }
"$python" - "$out" <<'PY'
import json, re, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
m = s["metrics"]
need = ["h0", "q", "q_outlet", "cd", "cd_rehbock", "cd_kindsvater_carter", "cd_error_rehbock",
        "cd_error_kindsvater_carter", "approach_velocity_head", "steady", "t_steady", "mass_balance_error",
        "volume_in", "volume_out", "volume_stored"]
missing = [k for k in need if k not in m]
assert not missing, f"summary.json lacks metrics {missing}"
boundary = open(f"{d}/openfoam/constant/polyMesh/boundary").read()
for patch in ("inlet", "outlet"):
    n = re.search(patch + r"\s*\{[^}]*nFaces\s+(\d+)", boundary)
    assert n and int(n.group(1)) > 10, f"patch {patch} missing or empty"
assert m["steady"] == 1 and m["t_steady"] < s["t_end"], ("not steady", m["steady"], m["t_steady"])
assert abs(m["mass_balance_error"]) < 1e-4, ("volume balance", m["mass_balance_error"])
q_in = 0.0594  # the case's inlet q
assert abs(m["q_outlet"] / q_in - 1) < 0.05, ("outlet q", m["q_outlet"])
assert 0.05 < m["h0"] < 0.15 and m["cd"] > 0, (m["h0"], m["cd"])
print(f"weir_steady_pipeline: steady at {m['t_steady']:.2f} s, h0 = {m['h0']:.4f} m, cd = {m['cd']:.4f} "
      f"({100 * m['cd_error_rehbock']:+.1f} % on Rehbock, coarse), balance {m['mass_balance_error']:.1e}")
print("weir_steady_pipeline: 1 passed, 0 failed")
PY
