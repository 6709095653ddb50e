#!/usr/bin/env bash
# One head of the steady weir's rating study on the FV side: the study file's fixed keys and
# that head's [axis.with] values (study_rating.toml), run by `nappe fv` at the same dx as the
# SPH run, so both are measured alike; the report draws it on the rating chart. Checks that it
# ran, became steady and closed its volume balance; cd's error is reported, not gated (the SPH
# and FV numbers go to the report and the closing note). Exit 77 (skip) without OpenFOAM.
#   weir_steady_head.sh NAPPE OUT PYTHON STUDY LABEL [NP]
set -euo pipefail
nappe=$1 out=$2 python=$3 study=$4 label=$5 np=${6:-2}
rm -rf "$out"
mkdir -p "$(dirname "$out")"
mapfile -t sets < <("$python" - "$study" "$label" <<'PY'
import sys, tomllib
study = tomllib.load(open(sys.argv[1], "rb"))
axis = study["axis"][0]
k = axis["labels"].index(sys.argv[2])
def toml(v):
    return "[" + ", ".join(toml(x) for x in v) + "]" if isinstance(v, list) else repr(v)
def flat(d, prefix=""):  # time.t_end = 10 reads as {"time": {"t_end": 10}}
    for key, v in d.items():
        yield from flat(v, prefix + key + ".") if isinstance(v, dict) else [(prefix + key, v)]
for key, v in flat(study.get("fixed", {})):
    print(f"--set={key}={toml(v)}")
print(f"--set={axis['parameter']}={toml(axis['values'][k])}")
for key, vs in axis.get("with", {}).items():
    print(f"--set={key}={toml(vs[k])}")
PY
)
case_dir=$(dirname "$study")
rc=0
"$nappe" fv "$case_dir/case.toml" "${sets[@]}" --np "$np" --out "$out" --skip-missing >"$out.log" 2>&1 || rc=$?
tail -40 "$out.log"
[ "$rc" -eq 77 ] && { echo "SKIP: OpenFOAM is not installed"; exit 77; }
[ "$rc" -eq 0 ] || { echo "FAIL: nappe fv exited $rc"; exit 1; }
"$python" - "$out" "$label" <<'PY'
import json, sys
s = json.load(open(f"{sys.argv[1]}/summary.json"))
m = s["metrics"]
print(f"weir_steady_head ({sys.argv[2]}, FV, dx = {s['dx']} m): steady = {m['steady']:.0f} at {m['t_steady']} s, "
      f"h0 = {m['h0']:.4f} m, q = {m['q']:.5f}, q_outlet = {m['q_outlet']:.5f} m^2/s, cd = {m['cd']:.4f}, "
      f"cd/cd_Rehbock - 1 = {100 * m['cd_error_rehbock']:+.2f} %, "
      f"cd/cd_KC - 1 = {100 * m['cd_error_kindsvater_carter']:+.2f} %, balance {m['mass_balance_error']:.1e}, "
      f"{s['cells']} cells, {s['cpu_seconds']:.0f} CPU-s")
assert s["status"] == "completed", s["status"]
assert m["steady"] == 1, "the FV head did not become steady before t_end"
assert abs(m["mass_balance_error"]) < 1e-4, m["mass_balance_error"]
print("weir_steady_head: 1 passed, 0 failed")
PY
