"""What the weir's files say, for the weir's case module (cases/weir.py), the SPH-against-FV
comparison (fv/compare.py) and the main job's figures (weir_figures.py): the weir_rating probe of
a case file, the paper's figures (validation/weir/paper.toml), the paper's snapshot times (the
case file's time.snapshot_times) and Rehbock's curve as the solver wrote it (rehbock_curve.csv).
Files only: the formula is coded once, in the solver."""
import os

from .data import read_csv, read_toml

# validation/weir/paper.toml, for the scripts that are given a run folder only
PAPER_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "validation", "weir", "paper.toml")


def weir_probe(case):
    """The weir_rating probe's table of a case (a resolved case.toml as a dict), {} if none."""
    return next((p for p in case.get("probe", []) if p.get("type") == "weir_rating"), {})


def paper_figures(path=PAPER_FILE):
    """The paper's published figures ({"t", "sph": {...}, "fv": {...}}); {} when the file is missing."""
    return (read_toml(path) if path else None) or {}


def snapshot_times(run):
    """The paper's snapshot times: the case file's time.snapshot_times."""
    return run.case.get("time", {}).get("snapshot_times") or []


def rehbock_curve(run):
    """(h0, q) of Rehbock's curve as the solver wrote it (rehbock_curve.csv), or None."""
    d = read_csv(run.file("rehbock_curve.csv") or "")
    return (d["h0"], d["q_rehbock"]) if d else None
