#!/usr/bin/env python3
"""SPH against finite volumes (OpenFOAM interFoam, `nappe fv`) on the same weir, same axes.

Reads two run folders (files only): an SPH run (`nappe run`: summary.json, rating.csv,
nappe_profiles.csv, snapshots.pvd + snapshot_*.vtp, case.toml) and an FV run (`nappe fv`:
summary.json, rating.csv, nappe_profiles.csv, free_surface.csv, reservoir_pressure.csv,
case.toml). Functions, each drawing one figure into a file and returning its path:

    free_surface(sph, fv, out_dir, times) -> [paths]   one picture per time
    discharge(sph, fv, path, paper)   q(t): section and volume rates, both methods
    head(sph, fv, path, paper)        h0(t) at the gauge and from the reservoir volume
    rating(sph, fv, path)             q against h0, both methods, with Rehbock's curve
    reservoir_pressure(sph, fv, path) p(y) 1.5 dx inside the upstream wall vs hydrostatic
    differences(sph, fv, paper) -> str  a short text of where they differ
    compare(sph, fv, out_dir, times=None, paper=None) -> dict  all of the above

The times default to the SPH run's snapshot times (its case file's time.snapshot_times: the
paper's figures); `paper` (the paper's figures) defaults to validation/weir/paper.toml.
Rehbock's q and curve are the ones the solver wrote (rating.csv, rehbock_curve.csv); the
readers are nappe_report.data's.

Run with Debian's Python (/usr/bin/python3: matplotlib, numpy; vtk only for binary .vtp), as a
module of the nappe_report package (reports/ on the module path):
    PYTHONPATH=reports /usr/bin/python3 -m nappe_report.fv.compare SPH_RUN FV_RUN OUT_DIR
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


from ..data import Run, read_csv, read_vtp  # noqa: E402
from ..reader import first_line  # noqa: E402
from ..document import FIGURE_STYLE  # noqa: E402
from ..weir_data import paper_figures, rehbock_curve, snapshot_times, weir_probe  # noqa: E402

# The report's figure style, also when this module runs on its own (python3 -m nappe_report.fv.compare).
plt.rcParams.update(FIGURE_STYLE)

SPH_STYLE = dict(color="tab:blue", label="SPH")
FV_STYLE = dict(color="tab:red", label="FV (interFoam)")


# ---------------------------------------------------------------- reading the run folders
# Through nappe_report.data (Run, read_csv, read_vtp) and reader.py, as the rest of the report.

def _csv(path):
    """Columns of a CSV file as arrays; {} when the file is missing or empty."""
    return read_csv(path) or {}


def _json(folder):
    """summary.json of a run folder ({} when missing)."""
    return Run(folder).summary


def _case(folder):
    """The resolved case.toml of a run folder ({} when missing)."""
    return Run(folder).case


def _sph_fluid_at(run, t):
    """(time, x, y, p) of the SPH fluid particles in the snapshot nearest to t, or None."""
    snaps = Run(run).snapshots()
    if not snaps:
        return None
    ts, path = min(snaps, key=lambda s: abs(s[0] - t))
    snap = read_vtp(path)
    pts = snap["points"]
    fluid = snap["kind"] == 0 if "kind" in snap else np.ones(len(pts), bool)
    p = snap.get("pressure", np.full(len(pts), np.nan))
    return ts, pts[fluid, 0], pts[fluid, 1], p[fluid]


def _solids(case):
    """Outlines of the case's solids as closed (N x 2) arrays."""
    out = []
    for s in case.get("solid", []):
        if "polygon" in s:
            v = np.array(s["polygon"], dtype=float)
        elif "rect" in s:
            x0, y0, x1, y1 = s["rect"]
            v = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)
        else:
            continue
        out.append(np.vstack([v, v[:1]]))
    return out


def _label(run, s):
    if s.get("method") == "fv-vof":
        return f"FV: \u0394 = {s.get('dx', float('nan')) * 100:g} cm, {s.get('cells', 0)} cells"
    part = s.get("particles", {}).get("fluid", 0)
    return f"SPH: \u0394 = {s.get('dx', float('nan')) * 100:g} cm, {part} particles"


# ---------------------------------------------------------------- figures

def free_surface(sph, fv, out_dir, times, xlim=(-0.1, 6.5), ylim=(-0.1, 0.9)):
    """One picture per time: SPH fluid particles and the FV alpha = 0.5 contour, the solids
    drawn; the SPH snapshot nearest to each time is used (its time is in the title)."""
    os.makedirs(out_dir, exist_ok=True)
    fs = _csv(os.path.join(fv, "free_surface.csv"))
    case = _case(fv) or _case(sph)
    # Times past both runs' ends are left out.
    t_max = max(_json(r).get("t_end", 0) for r in (sph, fv))
    paths = []
    for t in [t for t in times if t <= t_max + 1e-9]:
        fig, ax = plt.subplots(figsize=(9, 1.9))
        for v in _solids(case):
            ax.fill(v[:, 0], v[:, 1], color="0.75", lw=0)
        title = [f"t = {t:g} s"]
        sp = _sph_fluid_at(sph, t)
        if sp is not None:
            ts, x, y, _ = sp
            ax.scatter(x, y, s=0.3, color=SPH_STYLE["color"], lw=0, rasterized=True)
            if abs(ts - t) > 1e-6:
                title.append(f"SPH snapshot at {ts:g} s")
        else:
            title.append("no SPH snapshots")
        if fs:
            ft = np.unique(fs["t"])
            if len(ft):
                tf = ft[np.argmin(abs(ft - t))]
                k = fs["t"] == tf
                seg = np.stack([np.column_stack([fs["x0"][k], fs["y0"][k]]), np.column_stack([fs["x1"][k], fs["y1"][k]])], 1)
                ax.add_collection(LineCollection(seg, colors=FV_STYLE["color"], linewidths=0.9))
                if abs(tf - t) > 1e-6:
                    title.append(f"FV fields at {tf:g} s")
        ax.plot([], [], "o", ms=3, **SPH_STYLE)
        ax.plot([], [], "-", **FV_STYLE)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
        ax.set_title("; ".join(title), fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=7, loc="upper right")
        p = os.path.join(out_dir, f"free_surface_{t:g}.png")
        fig.savefig(p, dpi=160, bbox_inches="tight")
        plt.close(fig)
        paths.append(p)
    return paths


def _series_plot(sph, fv, path, cols, ylabel, ref=None):
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for run, style in ((sph, SPH_STYLE), (fv, FV_STYLE)):
        r = _csv(os.path.join(run, "rating.csv"))
        if not r:
            continue
        s = _json(run)
        for col, ls, what in cols:
            if col in r:
                ax.plot(r["t"], r[col], ls, color=style["color"], lw=1.2, label=f"{_label(run, s)}: {what}")
    if ref is not None:
        ax.axhline(ref[0], color="0.3", lw=0.8, ls=":", label=ref[1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=160, bbox_inches="tight")
    plt.close(fig)
    return path


def _paper_ref(paper, key):
    """(value, legend) of the paper's SPH figure `key` for a horizontal line, or None."""
    v = (paper_figures() if paper is None else paper).get("sph", {}).get(key)
    return None if v is None else (v, f"paper's SPH at {paper.get('t', 1.0):g} s: {v:g}")


def discharge(sph, fv, path, paper=None):
    """q(t) through the crest section and from the downstream volume, both methods."""
    return _series_plot(sph, fv, path, [("q", "-", "section"), ("q_volume", "--", "volume rate"),
                                        ("q_rehbock", ":", "Rehbock(h0)")], "q (m\u00b2/s)",
                        ref=_paper_ref(paper, "q"))


def head(sph, fv, path, paper=None):
    """h0(t) at the gauge and from the reservoir's volume, both methods."""
    return _series_plot(sph, fv, path, [("h0", "-", "gauge"), ("h0_volume", "--", "reservoir volume")],
                        "h\u2080 (m)", ref=_paper_ref(paper, "h0"))


def rating(sph, fv, path, paper=None):
    """q against h0 for both methods over their runs, with Rehbock's curve (as the solver wrote
    it) and Rehbock's q at the paper's head (the case's q_reference)."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    curve = None
    for run, style in ((sph, SPH_STYLE), (fv, FV_STYLE)):
        r = _csv(os.path.join(run, "rating.csv"))
        if not r:
            continue
        s = _json(run)
        ax.plot(r["h0"], r["q"], ".", ms=2.5, color=style["color"], label=_label(run, s))
        m = s.get("metrics", {})
        if m.get("h0") is not None and m.get("q") is not None:
            ax.plot([m["h0"]], [m["q"]], "o", mfc="none", ms=8, color=style["color"])
        curve = curve or rehbock_curve(Run(run))
    if curve is not None:
        ax.plot(*curve, "k-", lw=0.9, label="Rehbock")
    h_paper = (paper_figures() if paper is None else paper).get("sph", {}).get("h0")
    q_ref = (weir_probe(_case(fv)) or weir_probe(_case(sph))).get("q_reference")
    if h_paper is not None and q_ref is not None:
        ax.plot([h_paper], [q_ref], "k+", ms=9, label=f"paper: Rehbock at {h_paper:g} m")
    ax.set_xlabel("h\u2080 (m)")
    ax.set_ylabel("q (m\u00b2/s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=160, bbox_inches="tight")
    plt.close(fig)
    return path


def _sph_wall_column(sph):
    """y, p of the SPH fluid particles in the last snapshot within dx/2 of wall_x + 1.5 dx."""
    snaps = Run(sph).snapshots()
    if not snaps:
        return None
    s = _json(sph)
    wall_x = weir_probe(_case(sph)).get("wall_x", 0.0)
    dx = s.get("dx", 0.01)
    t, x, y, p = _sph_fluid_at(sph, snaps[-1][0])
    k = abs(x - (wall_x + 1.5 * dx)) < 0.5 * dx
    o = np.argsort(y[k])
    return t, y[k][o], p[k][o]


def reservoir_pressure(sph, fv, path):
    """p(y) on the column 1.5 dx inside the upstream wall at the end of both runs, and
    rho0 g (eta - y) with eta the FV surface on that column."""
    case = _case(fv) or _case(sph)
    rho0 = case.get("physics", {}).get("rho0", 1000.0)
    g = case.get("physics", {}).get("gravity", 9.81)
    fig, ax = plt.subplots(figsize=(4.2, 4))
    eta = None
    rp = os.path.join(fv, "reservoir_pressure.csv")
    if os.path.exists(rp):
        head_line = first_line(rp)
        r = _csv(rp)
        try:
            eta = float(head_line.split("eta =")[1].split()[0])
            t_fv = float(head_line.split("t =")[1].split()[0])
        except (IndexError, ValueError):
            t_fv = float("nan")
        if r:
            k = r["y"] <= (eta + 0.05 if eta is not None and math.isfinite(eta) else np.inf)  # the water and a little air
            ax.plot(r["p"][k], r["y"][k], "-", color=FV_STYLE["color"], label=f"FV at {t_fv:g} s")
    sp = _sph_wall_column(sph)
    if sp is not None:
        t, y, p = sp
        ax.plot(p, y, ".", ms=3, color=SPH_STYLE["color"], label=f"SPH at {t:g} s")
        if eta is None and len(y):
            eta = y.max() + 0.5 * _json(sph).get("dx", 0.01)
    if eta is not None and math.isfinite(eta):
        yy = np.linspace(0, eta, 50)
        ax.plot(rho0 * g * (eta - yy), yy, "k:", lw=1, label=f"\u03c1\u2080 g (\u03b7 \u2212 y), \u03b7 = {eta:.3f} m")
    ax.set_xlabel("p (Pa)")
    ax.set_ylabel("y (m)")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=160, bbox_inches="tight")
    plt.close(fig)
    return path


# ---------------------------------------------------------------- the text

def _profile_gap(sph, fv):
    """Mean |difference| of the nappe's upper and lower surfaces at the last common profile
    time (FV columns matched to the nearest SPH bin), or None."""
    a, b = _csv(os.path.join(sph, "nappe_profiles.csv")), _csv(os.path.join(fv, "nappe_profiles.csv"))
    if not a or not b or not len(a.get("t", [])) or not len(b.get("t", [])):
        return None
    common = sorted(set(np.round(a["t"], 6)) & set(np.round(b["t"], 6)))
    if not common:
        return None
    t = common[-1]
    ka, kb = np.round(a["t"], 6) == t, np.round(b["t"], 6) == t
    xa = a["x"][ka]
    du, dl = [], []
    for x, lo, up in zip(b["x"][kb], b["y_lower"][kb], b["y_upper"][kb]):
        i = np.argmin(abs(xa - x))
        du.append(abs(a["y_upper"][ka][i] - up))
        dl.append(abs(a["y_lower"][ka][i] - lo))
    return t, float(np.mean(du)), float(np.mean(dl)), len(du)


Q_UNIT = " m\u00b2/s"


def comparable(s, f):
    """Whether two runs' figures may be set against each other: the same spacing and end time.
    Runs that differ in either are at different states (window means over other times, another
    resolution): their differences are not shown."""
    return (abs(float(s.get("dx", 0)) - float(f.get("dx", 0))) <= 1e-12
            and abs(float(s.get("t_end", 0)) - float(f.get("t_end", 0))) <= 1e-9)


def _num(v, spec, scale=1.0, unit=""):
    """A value as text; 'not measured' where the run has none (never 'nan')."""
    if v is None or not math.isfinite(float(v)):
        return "not measured"
    return f"{float(v) * scale:{spec}}{unit}"


def _diff(a, b, same, spec, how):
    """'(difference)' in words, or 'not comparable' / 'not measured'."""
    if not same:
        return "not comparable"
    if a is None or b is None or not (math.isfinite(a) and math.isfinite(b)) or (how == "rel" and b == 0):
        return "none (a value is not measured)"
    return f"{(a / b - 1) * 100:{spec}} %" if how == "rel" else f"{(a - b) * 1000:{spec}} ms"


def differences(sph, fv, paper=None):
    """A short text, one sentence per quantity, of where SPH and FV agree and differ. Between runs of
    another spacing or end time every difference reads 'not comparable'. paper: the paper's figures
    (default: validation/weir/paper.toml)."""
    paper = paper_figures() if paper is None else paper
    s, f = _json(sph), _json(fv)
    ms, mf = s.get("metrics", {}), f.get("metrics", {})
    ps, pf = paper.get("sph", {}), paper.get("fv", {})
    same = comparable(s, f)

    def val(m, k):
        v = m.get(k)
        return float("nan") if v is None else float(v)

    out = [f"SPH ({_label(sph, s)}, t_end {s.get('t_end')} s) against FV ({_label(fv, f)}, t_end {f.get('t_end')} s)."]
    if not same:
        out.append("The two runs differ in resolution or end time: their values are listed, but they are not at the "
                   "same state and their differences are not comparable.")
    for key, what in (("t_impact", "main body (nappe)"), ("t_first_contact", "first fluid")):
        a, b = val(ms, key), val(mf, key)
        if key == "t_first_contact" and not (math.isfinite(a) or math.isfinite(b)):
            continue
        out.append(f"The {what} reaches the floor ({key}): SPH {_num(a, '.3f', unit=' s')}, FV "
                   f"{_num(b, '.3f', unit=' s')}, difference {_diff(a, b, same, '+.0f', 'abs')}"
                   + (f" (paper: {ps.get('t_impact')} s and {pf.get('t_impact')} s)." if key == "t_impact" else "."))
    h_s, h_f = val(ms, "h0"), val(mf, "h0")
    out.append(f"Head over the crest h0 = {_num(h_s, '.4f', unit=' m')} (SPH) and {_num(h_f, '.4f', unit=' m')} (FV) "
               f"({_diff(h_s, h_f, same, '+.1f', 'rel')}); from the reservoir volume {_num(val(ms, 'h0_volume'), '.4f')} "
               f"and {_num(val(mf, 'h0_volume'), '.4f', unit=' m')}.")
    q_s, q_f = val(ms, "q"), val(mf, "q")
    out.append(f"Discharge through the crest q = {_num(q_s, '.4f')} (SPH) and {_num(q_f, '.4f', unit=Q_UNIT)} (FV) "
               f"({_diff(q_s, q_f, same, '+.1f', 'rel')}); from the downstream volume {_num(val(ms, 'q_volume'), '.4f')} "
               f"and {_num(val(mf, 'q_volume'), '.4f', unit=Q_UNIT)}.")
    if same:  # percentages of each method's own state, only where the states are the same
        out.append(f"The two discharge estimates differ by {_num(val(ms, 'q_methods_difference'), '+.1f', 100, ' %')} "
                   f"in SPH and {_num(val(mf, 'q_methods_difference'), '+.1f', 100, ' %')} in FV. Against Rehbock at "
                   f"each method's own h0: {_num(val(ms, 'q_error'), '+.1f', 100, ' %')} (SPH) and "
                   f"{_num(val(mf, 'q_error'), '+.1f', 100, ' %')} (FV) (paper at {paper.get('t', 1.0):g} s: SPH "
                   f"{ps.get('q')}, FV {pf.get('q')}{Q_UNIT}; Rehbock at {ps.get('h0')} m: "
                   f"{weir_probe(_case(sph)).get('q_reference')}{Q_UNIT}).")
        out.append(f"Reservoir pressure at the upstream wall departs from hydrostatic by "
                   f"{_num(val(ms, 'reservoir_pressure_error'), '.2f', 100, ' %')} (SPH, L2 over rho0 g H) and "
                   f"{_num(val(mf, 'reservoir_pressure_error'), '.2f', 100, ' %')} (FV).")
    else:
        out.append("The discharge estimates' agreement, q against Rehbock and the reservoir pressure are each "
                   "method's own figures at its own end: not set side by side here.")
    gap = _profile_gap(sph, fv)
    if gap and same:
        t, du, dl, n = gap
        out.append(f"The nappe's upper and lower surfaces at t = {t:g} s differ by {du * 100:.1f} and {dl * 100:.1f} cm on "
                   f"average over {n} columns.")
    threads, ranks = s.get('threads', 1), f.get('np', 1)
    out.append(f"Cost: SPH {s.get('steps', 0)} steps, {s.get('cpu_seconds', 0):.0f} CPU-s ({threads} "
               f"thread{'s' if threads != 1 else ''}); FV {f.get('steps', 0)} steps, {f.get('cpu_seconds', 0):.0f} "
               f"CPU-s ({ranks} rank{'s' if ranks != 1 else ''}).")
    return " ".join(out)


def compare(sph, fv, out_dir, times=None, paper=None):
    """Every figure and the text; returns {'free_surface': [paths], 'discharge': path, ...,
    'text': str}. times: the SPH run's snapshot times by default; paper: paper.toml's figures
    by default."""
    os.makedirs(out_dir, exist_ok=True)
    times = snapshot_times(Run(sph)) if times is None else times
    paper = paper_figures() if paper is None else paper
    return {
        "free_surface": free_surface(sph, fv, out_dir, times),
        "discharge": discharge(sph, fv, os.path.join(out_dir, "discharge.png"), paper),
        "head": head(sph, fv, os.path.join(out_dir, "head.png"), paper),
        "rating": rating(sph, fv, os.path.join(out_dir, "rating.png"), paper),
        "reservoir_pressure": reservoir_pressure(sph, fv, os.path.join(out_dir, "reservoir_pressure.png")),
        "text": differences(sph, fv, paper),
    }


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    res = compare(*sys.argv[1:4])
    print(res["text"])
    for k, v in res.items():
        if k != "text":
            print(k, v)
