"""Reading what the solver and the harness wrote: run folders and study folders.

A run folder (``nappe run --out DIR``) holds summary.json, probes.csv, case.toml (the
resolved configuration), snapshots.pvd with snapshot_NNNN.vtp, and probe files (rating.csv,
nappe_profile.csv, ...). A study folder (``nappe study``) holds study.json, study.csv and
convergence.json or critical_cfl.json; its rows point at run folders in the run pool.
Nothing here imports or runs the solver: files only.
"""
import csv
import json
import math
import os
import tomllib
import xml.etree.ElementTree as ET

import numpy as np


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_toml(path):
    """A TOML file as a dict; None when it is missing or unreadable."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (OSError, TypeError, tomllib.TOMLDecodeError):
        return None


def read_csv(path):
    """A CSV with a header row (lines starting with # skipped) as {column: np.array}.
    Non-numeric columns stay lists of strings. None when the file is missing or empty."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    except OSError:
        return None
    if len(rows) < 2:
        return None
    head, body = rows[0], [r for r in rows[1:] if len(r) == len(rows[0])]
    out = {}
    for k, name in enumerate(head):
        col = [r[k] for r in body]
        try:
            out[name] = np.array([float(v) if v not in ("", "nan") else math.nan for v in col])
        except ValueError:
            out[name] = col
    return out


def read_vtp(path):
    """An ASCII .vtp of nappe's VTK writer as {"time", "points" (n x 2), <array>: np.array}."""
    root = ET.parse(path).getroot()
    out = {"time": math.nan}
    for da in root.iter("DataArray"):
        name = da.get("Name")
        text = (da.text or "").split()
        if name == "TimeValue":
            out["time"] = float(text[0]) if text else math.nan
    piece = root.find(".//Piece")
    pts = piece.find("Points/DataArray")
    xyz = np.array(pts.text.split(), dtype=float).reshape(-1, 3)
    out["points"] = xyz[:, :2]
    for da in piece.find("PointData"):
        ncomp = int(da.get("NumberOfComponents", "1"))
        vals = np.array(da.text.split(), dtype=float)
        out[da.get("Name")] = vals.reshape(-1, ncomp) if ncomp > 1 else vals
    return out


def shown(path):
    """A folder as the report prints it: its last two components (the study or run-pool folder and
    the run), never the machine's absolute path."""
    parts = [q for q in os.path.normpath(str(path)).split(os.sep) if q]
    return os.path.join(*parts[-2:]) if parts else ""


class Run:
    """One run folder."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.summary = read_json(os.path.join(folder, "summary.json")) or {}
        self.inputs = read_json(os.path.join(folder, "study_inputs.json"))
        self._case = None
        self._probes = None
        self.top_level = True  # discover(): False for a run folder nested below a case test's

    @property
    def ok(self):
        return bool(self.summary)

    @property
    def case_name(self):
        return self.summary.get("case", "?")

    @property
    def status(self):
        return self.summary.get("status", "missing")

    @property
    def dx(self):
        return self.summary.get("dx", math.nan)

    def scheme(self, key, default=""):
        return self.summary.get("scheme", {}).get(key, default)

    def family(self, key):
        """The members of a scheme family (wall, density, integrator, kernel) as the solver
        declares them, its default first (summary.json scheme_families)."""
        return self.summary.get("scheme_families", {}).get(key, [])

    def label(self, key):
        """The solver's one-line description of this run's wall, density or integrator."""
        return self.summary.get("scheme_labels", {}).get(key, "")

    def metric(self, name, default=math.nan):
        v = self.summary.get("metrics", {}).get(name)
        return default if v is None else v

    @property
    def case(self):
        """The resolved case.toml as a dict ({} when unreadable)."""
        if self._case is None:
            self._case = read_toml(os.path.join(self.folder, "case.toml")) or {}
        return self._case

    @property
    def probes(self):
        if self._probes is None:
            self._probes = read_csv(os.path.join(self.folder, "probes.csv")) or {}
        return self._probes

    def file(self, name):
        p = os.path.join(self.folder, name)
        return p if os.path.exists(p) else None

    def snapshots(self):
        """[(time, path)] from snapshots.pvd, in time order."""
        pvd = self.file("snapshots.pvd")
        if not pvd:
            return []
        out = []
        for ds in ET.parse(pvd).getroot().iter("DataSet"):
            path = os.path.join(self.folder, ds.get("file"))
            if os.path.exists(path):
                out.append((float(ds.get("timestep")), path))
        return sorted(out)

    def snapshot_near(self, t):
        snaps = self.snapshots()
        if not snaps:
            return None
        time, path = min(snaps, key=lambda s: abs(s[0] - t))
        return read_vtp(path)

    def variant(self, keys=("wall", "density", "integrator", "kernel")):
        """'wall=hybrid, density=rusanov, ...' plus h/dx: the scheme as a caption states it."""
        parts = [f"{k}={self.scheme(k)}" for k in keys if self.scheme(k)]
        h, dx = self.summary.get("h"), self.summary.get("dx")
        if h and dx:
            parts.append(f"h={h / dx:.3g} dx")
        parts.append(f"CFL {self.scheme('cfl'):g}" if self.scheme("cfl") != "" else "")
        return ", ".join(p for p in parts if p)

    def describe(self):
        """Case, spacing and variant, for figure captions."""
        return (f"{self.case_name}, \u0394 = {self.dx:g} m, t_end = {self.summary.get('t_end', math.nan):g} s, "
                f"{self.variant()}")


class Study:
    """One study folder (study.json, convergence.json, critical_cfl.json)."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.data = read_json(os.path.join(folder, "study.json")) or {}
        self.convergence = read_json(os.path.join(folder, "convergence.json"))
        self.critical = read_json(os.path.join(folder, "critical_cfl.json"))
        self._runs = {}

    name = property(lambda self: self.data.get("study", os.path.basename(self.folder)))
    case_name = property(lambda self: self.data.get("case", "?"))
    mode = property(lambda self: self.data.get("mode", "sweep"))
    rows = property(lambda self: self.data.get("runs", []))
    error = property(lambda self: self.data.get("error", {}) or {})

    def axis_parameters(self):
        return [a["parameter"] for a in self.data.get("axes", [])]

    def run_of(self, row):
        """The Run of a row (folder relative to the study folder), or None."""
        folder = row.get("folder") or ""
        path = folder if os.path.isabs(folder) else os.path.join(self.folder, folder)
        if path not in self._runs:
            self._runs[path] = Run(path) if os.path.exists(os.path.join(path, "summary.json")) else None
        return self._runs[path]

    def runs(self):
        return [r for r in (self.run_of(row) for row in self.rows) if r is not None]


def discover(study_dirs, run_dirs):
    """Studies under study_dirs (any folder holding study.json, two levels deep) and loose run
    folders under run_dirs (any folder holding summary.json, three levels deep)."""
    studies, runs = [], []

    def walk(top, depth, marker):
        found = []
        if not top or not os.path.isdir(top):
            return found
        if os.path.exists(os.path.join(top, marker)):
            return [top]
        if depth == 0:
            return found
        for name in sorted(os.listdir(top)):
            p = os.path.join(top, name)
            if os.path.isdir(p) and name not in ("runs", "pool"):
                found += walk(p, depth - 1, marker)
        return found

    for d in study_dirs:
        studies += [Study(p) for p in walk(d, 2, "study.json")]
    for d in run_dirs:
        for p in walk(d, 3, "summary.json"):
            r = Run(p)
            # A case test's own folder sits right under the runs folder (build/runs-ctest/weir_coarse);
            # deeper ones are the reliability tests' scratch runs (runs-ctest/reliability/lists/...).
            r.top_level = os.path.dirname(os.path.abspath(p)) == os.path.abspath(d)
            runs.append(r)
    return [s for s in studies if s.data], [r for r in runs if r.ok]
