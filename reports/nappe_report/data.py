"""Reading what the solver and the harness wrote: run folders and study folders.

A run folder (``nappe run --out DIR``) holds summary.json, probes.csv, case.toml (the
resolved configuration), snapshots.pvd with snapshot_NNNN.vtp, and probe files (rating.csv,
nappe_profile.csv, ...). A study folder (``nappe study``) holds study.json, study.csv and
convergence.json or critical_cfl.json; its rows point at run folders in the run pool.
Nothing here imports or runs the solver: files only.
"""
import math
import os

from .reader import (CASE, CONVERGENCE, CRITICAL, STUDY, SUMMARY, SUMMARY_IDENTITY, Checked, Unreadable, read_csv,
                     read_json, read_pvd, read_toml, read_vtp, shown)

__all__ = ["Run", "Study", "discover", "read_csv", "read_json", "read_toml", "read_vtp", "shown", "Unreadable"]

# A study is placed by these keys of its study.json: one of them wrong and it is skipped.
STUDY_IDENTITY = ("study", "case", "mode", "runs", "axes")


def _identity_problems(data, keys):
    """What is wrong with `keys` of a Checked object (and inside those that are objects)."""
    out = [data.bad[k] for k in keys if k in data.bad]
    return out + [p for k in keys if isinstance(dict.get(data, k), Checked) for p in dict.get(data, k).problems()]


def _read_whole(path, schema, keys):
    """(data, problem): the file checked, or {} and why it cannot be used (missing included)."""
    try:
        data = read_json(path, schema)
    except Unreadable as e:
        return {}, str(e)
    if data is None:
        return {}, f"no {os.path.basename(path)}"
    bad = _identity_problems(data, keys)
    return (data, None) if not bad else ({}, bad[0])


class Run:
    """One run folder."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        # problem: why this folder cannot be reported (its summary.json missing or unreadable)
        self.summary, self.problem = _read_whole(os.path.join(folder, "summary.json"), SUMMARY, SUMMARY_IDENTITY)
        try:
            self.inputs = read_json(os.path.join(folder, "study_inputs.json"))
        except Unreadable:
            self.inputs = {}  # there: the run was made by a study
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
            self._case = read_toml(os.path.join(self.folder, "case.toml"), CASE) or {}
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
        for t, name in read_pvd(pvd):
            path = os.path.join(self.folder, name)
            if os.path.exists(path):
                out.append((t, path))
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
        self.data, self.problem = _read_whole(os.path.join(folder, "study.json"), STUDY, STUDY_IDENTITY)
        self._files = {}
        self._runs = {}
        self.vet = None     # run -> why it is left out (another version, ...) or None; set by the caller
        self.missing = {}   # label -> why its run is not there

    def _optional(self, name, schema):
        """A file of the study that may be absent (None); unreadable, reading it raises."""
        if name not in self._files:
            try:
                self._files[name] = (read_json(os.path.join(self.folder, name), schema), None)
            except Unreadable as e:
                self._files[name] = (None, str(e))
        data, problem = self._files[name]
        if problem:
            raise Unreadable(problem)
        return data

    convergence = property(lambda self: self._optional("convergence.json", CONVERGENCE))
    critical = property(lambda self: self._optional("critical_cfl.json", CRITICAL))

    name = property(lambda self: self.data.get("study", os.path.basename(self.folder)))
    case_name = property(lambda self: self.data.get("case", "?"))
    mode = property(lambda self: self.data.get("mode", "sweep"))
    rows = property(lambda self: self.data.get("runs", []))
    error = property(lambda self: self.data.get("error", {}) or {})

    def axis_parameters(self):
        return [a["parameter"] for a in self.data.get("axes", [])]

    def run_of(self, row):
        """The Run of a row (folder relative to the study folder), or None."""
        try:
            label, folder = str(row.get("label", "?")), row.get("folder") or ""
        except Unreadable as e:
            self.missing[f"row {self.rows.index(row)}"] = str(e)
            return None
        path = os.path.normpath(folder if os.path.isabs(folder) else os.path.join(self.folder, folder))
        if path not in self._runs:
            run = Run(path)
            why = run.problem or (self.vet(run) if self.vet else None)
            if why:
                self.missing[label] = why
            self._runs[path] = None if why else run
        return self._runs[path]

    def runs(self):
        return [r for r in (self.run_of(row) for row in self.rows) if r is not None]


def find_folders(top, depth, marker):
    """The folders holding `marker` at or below `top`, `depth` levels deep (not below one that
    holds it, nor in a study's run pool: folders named runs or pool)."""
    if not top or not os.path.isdir(top):
        return []
    if os.path.exists(os.path.join(top, marker)):
        return [top]
    if depth == 0:
        return []
    found = []
    for name in sorted(os.listdir(top)):
        p = os.path.join(top, name)
        if os.path.isdir(p) and name not in ("runs", "pool"):
            found += find_folders(p, depth - 1, marker)
    return found


def discover(study_dirs, run_dirs):
    """Studies under study_dirs (any folder holding study.json, two levels deep) and loose run
    folders under run_dirs (any folder holding summary.json, three levels deep)."""
    studies, runs = [], []
    for d in study_dirs:
        studies += [Study(p) for p in find_folders(d, 2, "study.json")]
    for d in run_dirs:
        for p in find_folders(d, 3, "summary.json"):
            r = Run(p)
            # A case test's own folder sits right under the runs folder (build/runs-ctest/weir_coarse);
            # deeper ones are the reliability tests' scratch runs (runs-ctest/reliability/lists/...).
            r.top_level = os.path.dirname(os.path.abspath(p)) == os.path.abspath(d)
            runs.append(r)
    return [s for s in studies if s.data], [r for r in runs if r.ok]
