#!/usr/bin/env python3
"""nappe_report.fv.compare (reports/nappe_report/fv/compare.py) on tiny runs: a 0.05 s SPH weir
(run here) against the FV pipeline test's run folder; every figure is drawn and the text names
every quantity. Exit 77 (skip) when the FV run folder is missing (OpenFOAM not installed).
    PYTHONPATH=reports check_compare.py NAPPE FV_RUN OUT   (tests.cmake sets PYTHONPATH)
"""
import json
import os
import shutil
import subprocess
import sys

from nappe_report.fv import compare

nappe, fv, out = sys.argv[1:4]
if not os.path.exists(os.path.join(fv, "summary.json")):
    print("SKIP: no FV run folder (fv.weir_pipeline skipped?)")
    sys.exit(77)
sph = os.path.join(out, "sph")
subprocess.run([nappe, "run", "weir", "--dx", "0.04", "--t-end", "0.05", "--quiet", "--force", "--out", sph], check=True,
               stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
res = compare.compare(sph, fv, os.path.join(out, "figures"), times=[0.02, 0.05])
files = res["free_surface"] + [res[k] for k in ("discharge", "head", "rating", "reservoir_pressure")]
missing = [f for f in files if not os.path.getsize(f) > 1000]
assert len(res["free_surface"]) == 2 and not missing, (res, missing)
for word in ("floor", "h0", "Discharge", "Rehbock", "pressure", "Cost"):
    assert word in res["text"], (word, res["text"])
assert "nan" not in res["text"].lower(), res["text"]
# The same SPH run said to end at another time: every difference reads "not comparable", and no
# percentage of either run's state is printed.
other = os.path.join(out, "sph_other_end")
shutil.rmtree(other, ignore_errors=True)
shutil.copytree(sph, other)
with open(os.path.join(other, "summary.json")) as f:
    summary = json.load(f)
summary["t_end"] = 0.04
with open(os.path.join(other, "summary.json"), "w") as f:
    json.dump(summary, f)
text = compare.differences(other, fv)
assert "not comparable" in text and "%" not in text and "nan" not in text.lower(), text
print(res["text"])
print("check_compare: 1 passed, 0 failed")
