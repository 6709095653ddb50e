#!/usr/bin/python3
"""Output round trip (ctest `vtk_readback`, labels fast;io).

Runs `nappe run elliptical_drop --t-end 0.0008 --out OUT --quiet` (docs/method.md section 8, the free
drop: no walls, no gravity) and reads every output back with independent readers:
  * snapshots.pvd (XML) and each .vtp it lists with VTK's own vtkXMLPolyDataReader: arrays
    velocity (3 components), density, pressure, mass, kind, id; point and vertex counts equal
    summary.json's particles; values finite; fluid density within 2 % of rho0 (the case keeps
    it within ~0.3 %); pressure = Tait(density) (paper eq. 4); ids a permutation; the FieldData
    TimeValue equals the .pvd timestep; the first snapshot at t = 0, the last at t_end;
  * probes.csv: header starts with `t`, one row per output time (k * output_interval and
    t_end), all numeric, the mass column equals the snapshot's sum of masses;
  * summary.json: the keys the report and ctest read.
Run with Debian's Python (/usr/bin/python3, CMake's NAPPE_PYTHON), which has python3-vtk9.
"""
import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

T_END = 0.0008
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL:", msg)
    return cond


def read_vtp(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(str(path))
    r.Update()
    if r.GetErrorCode() != 0 or r.GetOutput() is None:
        raise RuntimeError(f"vtkXMLPolyDataReader could not read {path}")
    return r.GetOutput()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nappe", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    for f in ("snapshots.pvd", "summary.json", "probes.csv"):  # a stale run must not pass
        (out / f).unlink(missing_ok=True)
    for f in out.glob("snapshot_*.vtp"):
        f.unlink()
    cmd = [a.nappe, "run", "elliptical_drop", "--t-end", str(T_END), "--out", str(out), "--quiet", "--force"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    print(res.stdout)
    if not check(res.returncode == 0, f"{' '.join(cmd)} exited {res.returncode}: {res.stderr}"):
        return 1

    # summary.json
    summary = json.loads((out / "summary.json").read_text())
    for key in ("case", "version", "dx", "t_end", "threads", "particles", "steps", "wall_seconds",
                "pair_interactions", "metrics", "checks"):
        check(key in summary, f"summary.json lacks '{key}'")
    check(summary.get("case") == "elliptical_drop", "summary.json case")
    check(math.isclose(summary.get("t_end", -1), T_END, rel_tol=1e-12), "summary.json t_end is not --t-end")
    parts = summary.get("particles", {})
    check({"fluid", "wall"} <= set(parts), "summary.json particles{fluid,wall}")
    check(isinstance(summary.get("metrics"), dict), "metrics is an object")
    check(isinstance(summary.get("checks"), list), "checks is a list")
    check(summary.get("steps", 0) > 0 and summary.get("pair_interactions", 0) > 0, "steps, pair_interactions > 0")
    n_fluid, n_wall = parts.get("fluid", 0), parts.get("wall", 0)
    n_total = n_fluid + n_wall
    check(n_fluid > 1000, f"the drop has {n_fluid} fluid particles")

    resolved = tomllib.loads((out / "case.toml").read_text())
    physics = resolved.get("physics", {})
    rho0 = physics.get("rho0", 1000.0)
    gamma = physics.get("gamma", 7.0)
    c0 = summary.get("scheme", {}).get("c0", physics.get("c0"))
    b0 = rho0 * c0 * c0 / gamma
    interval = resolved.get("time", {}).get("output_interval")
    check(interval is not None and interval > 0, "resolved case.toml has time.output_interval")

    # snapshots.pvd and its .vtp files
    datasets = ET.parse(out / "snapshots.pvd").getroot().findall("./Collection/DataSet")
    check(len(datasets) >= 2, f"snapshots.pvd lists {len(datasets)} data sets")
    times = [float(d.get("timestep")) for d in datasets]
    check(times == sorted(times), "pvd timesteps increase")
    check(times[0] == 0.0 and math.isclose(times[-1], T_END, rel_tol=1e-9), f"pvd times {times}")
    mass_at = {}
    for d, t in zip(datasets, times):
        path = out / d.get("file")
        check(path.exists(), f"{path} listed in the pvd is missing")
        pd = read_vtp(path)
        name = path.name
        n = pd.GetNumberOfPoints()
        check(n == n_total, f"{name}: {n} points, summary says {n_total}")
        check(pd.GetNumberOfVerts() == n, f"{name}: {pd.GetNumberOfVerts()} vertices for {n} points")
        tv = pd.GetFieldData().GetArray("TimeValue")
        if check(tv is not None, f"{name}: no TimeValue field"):
            check(math.isclose(tv.GetValue(0), t, rel_tol=1e-9, abs_tol=1e-15), f"{name}: TimeValue {tv.GetValue(0)} != {t}")
        arrays = {}
        for aname, comps in (("velocity", 3), ("density", 1), ("pressure", 1), ("mass", 1), ("kind", 1), ("id", 1)):
            arr = pd.GetPointData().GetArray(aname)
            if not check(arr is not None, f"{name}: no point array '{aname}'"):
                continue
            check(arr.GetNumberOfComponents() == comps, f"{name}: '{aname}' has {arr.GetNumberOfComponents()} components")
            check(arr.GetNumberOfTuples() == n, f"{name}: '{aname}' has {arr.GetNumberOfTuples()} tuples")
            arrays[aname] = vtk_to_numpy(arr)
            check(np.all(np.isfinite(arrays[aname])), f"{name}: '{aname}' has non-finite values")
        pts = vtk_to_numpy(pd.GetPoints().GetData())
        check(np.all(np.isfinite(pts)) and np.all(pts[:, 2] == 0.0), f"{name}: points finite, z = 0")
        if len(arrays) < 6:
            continue
        kind, rho, p = arrays["kind"], arrays["density"], arrays["pressure"]
        fluid = kind == 0
        check(set(np.unique(kind)) <= {0, 1, 2}, f"{name}: kind values {np.unique(kind)}")
        check(int(fluid.sum()) == n_fluid, f"{name}: {fluid.sum()} fluid particles, summary says {n_fluid}")
        check(np.array_equal(np.sort(arrays["id"]), np.arange(n)), f"{name}: ids are not a permutation of 0..n-1")
        dev = np.max(np.abs(rho[fluid] / rho0 - 1.0))
        check(dev < 0.02, f"{name}: fluid density deviates {dev:.3g} from rho0")
        eos = b0 * ((rho[fluid] / rho0) ** gamma - 1.0)
        check(np.max(np.abs(p[fluid] - eos)) < 1e-6 * b0, f"{name}: pressure is not Tait(density)")
        check(np.all(np.abs(arrays["velocity"][:, 2]) == 0.0), f"{name}: velocity z = 0")
        check(np.all(arrays["mass"] > 0), f"{name}: masses positive")
        mass_at[t] = float(arrays["mass"][fluid].sum())
        print(f"{name}: t = {t:g}, {n} points, max |rho/rho0 - 1| = {dev:.3e}")

    # probes.csv
    with open(out / "probes.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    check(header[0] == "t", f"probes.csv header starts with {header[0]!r}")
    check(len(set(header)) == len(header), "probes.csv column names unique")
    body = rows[1:]
    check(all(len(r) == len(header) for r in body), "probes.csv rows have as many fields as the header")
    values = np.array([[float(v) for v in r] for r in body])
    check(np.all(np.isfinite(values)), "probes.csv values finite")
    want = [0.0] + [k * interval for k in range(1, int(math.floor(T_END / interval + 1e-9)) + 1)]
    if not math.isclose(want[-1], T_END, rel_tol=1e-9):
        want.append(T_END)
    check(len(values) == len(want) and np.allclose(values[:, 0], want, rtol=1e-9, atol=1e-15),
          f"probes.csv times {values[:, 0].tolist()}, expected {want}")
    if "mass" in header:
        mcol = header.index("mass")
        for row in values:
            if row[0] in mass_at:
                check(math.isclose(row[mcol], mass_at[row[0]], rel_tol=1e-9), f"probes.csv mass at t = {row[0]}")
    print("OK" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
