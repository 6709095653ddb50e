"""What a case module is given: the runs and studies of its case, the representative run, the
case's own folder (reference data sits there), and the report to add figures to."""
import math
import os

from .data import Unreadable, read_toml
from .document import NotRun

SCHEME_KEYS = ("wall", "density", "integrator")


def default_scheme(runs):
    """Each family's default (the first member the solver lists in summary.json)."""
    for r in runs:
        fams = {k: r.family(k) for k in SCHEME_KEYS}
        if all(fams.values()):
            return {k: v[0] for k, v in fams.items()}
    return {}


class CaseContext:
    def __init__(self, report, section, name, runs, studies, source_dir, reference_dirs=(), options=None):
        self.report, self.section, self.name = report, section, name
        self.options = options or {}
        self.runs, self.studies = runs, studies
        self.source_dir = source_dir
        self.case_dir = self._find_case_dir()
        self.reference_dirs = [d for d in [self.case_dir, *reference_dirs] if d]
        self.case_file = self._read_case_file()
        self.primary = self._pick_primary()
        if self.case_dir is None and self.primary is not None:
            self.case_file = self._run_case_file(self.primary)

    # ---- adding to the section ---------------------------------------------------------------
    def figure(self, name, caption, size=(6.6, 3.4)):
        return self.report.figure(self.section, f"{self.name}_{name}", caption, size)

    def text(self, text):
        self.report.text(self.section, text)

    def table(self, rows, widths=None):
        self.report.table(self.section, rows, widths)

    def not_run(self, what, why):
        self.report.not_run(self.section, f"{self.name}: {what}", why)

    def guarded(self, what, fn, *args):
        return self.report.guarded(self.section, f"{self.name}: {what}", fn, *args)

    # ---- finding inputs ------------------------------------------------------------------------
    def _find_case_dir(self):
        for top in ("verification", "validation"):
            d = os.path.join(self.source_dir or "", top, self.name)
            if os.path.exists(os.path.join(d, "case.toml")):
                return d
        return None

    def _read_case_file(self):
        try:
            return (read_toml(os.path.join(self.case_dir, "case.toml")) if self.case_dir else None) or {}
        except Unreadable:
            return {}

    @staticmethod
    def _run_case_file(run):
        """A case that is not in the source tree (a user's own): the resolved case.toml of its
        representative run stands for its case file ({} when unreadable: its checks are then
        read from summary.json alone)."""
        try:
            return run.case
        except Unreadable:
            return {}

    def reference(self, filename):
        """A reference data file: the case folder first, then the other reference folders."""
        for d in self.reference_dirs:
            p = os.path.join(d, filename)
            if os.path.exists(p):
                return p
        return None

    def _pick_primary(self):
        """The run that stands for the case: completed, the case's own scheme, its own Δ (or the
        closest), the longest t_end; ties: the finest."""
        if not self.runs:
            return None
        own = self.case_file
        own_dx = own.get("discretisation", {}).get("dx")
        own_h = own.get("discretisation", {}).get("h_over_dx")
        own_t = own.get("time", {}).get("t_end")
        defaults = default_scheme(self.runs)
        own_scheme = {**defaults, **own.get("scheme", {})}

        def score(r):
            s = 0.0 if r.status == "completed" else 100.0
            s += sum(5.0 for k, v in own_scheme.items() if k in defaults and r.scheme(k) != v)
            if own_h and r.summary.get("h") and r.dx:
                s += 3.0 * (abs(r.summary["h"] / r.dx - own_h) > 1e-6)
            if own_dx and r.dx:
                s += abs(math.log(r.dx / own_dx))
            if own_t and r.summary.get("t_end"):
                s += 0.5 * abs(math.log(r.summary["t_end"] / own_t))
            return (s, r.dx)

        return min(self.runs, key=score)

    def primary_or_not_run(self, *whats):
        """The primary run; without one, each of `whats` is marked not run and None is returned."""
        if self.primary is None:
            for what in whats:
                self.not_run(what, "no run of this case")
        return self.primary

    def need_primary(self):
        if self.primary is None:
            raise NotRun("no run of this case")
        return self.primary

    def studies_with(self, parameter=None, mode="sweep"):
        return [s for s in self.studies if s.mode == mode and (parameter is None or parameter in s.axis_parameters())]

    def series_runs(self, parameter="dx", prefer=None):
        """[(label, run)], study: the runs of the first sweep study of this case that sweeps
        `parameter` (the study named `prefer` first, if given), in table order; else the primary
        run alone (study None)."""
        studies = self.studies_with(parameter)
        # the named study first, then convergence studies, then the simplest (fewest axes)
        studies.sort(key=lambda s: (s.name != prefer, s.convergence is None, len(s.axis_parameters())))
        for s in studies:
            out = [(row["label"], s.run_of(row)) for row in s.rows]
            out = [(label, run) for label, run in out if run is not None]
            if out:
                return out, s
        if self.primary is not None:
            return [(f"\u0394 = {self.primary.dx:g}", self.primary)], None
        return [], None


def column(probes, suffix):
    """The probes.csv column named '<probe>.<suffix>' (the first probe that has it), or None."""
    for k, v in probes.items():
        if k.endswith("." + suffix):
            return v
    return None
