"""Sharp-crested weir (the paper's case): snapshots at the paper's times coloured by pressure
with the weir drawn, q(t) and the rating curve against Rehbock, the nappe profile and the
reservoir pressure at the upstream wall against hydrostatics.

Every reference value comes from a file: the paper's figures from validation/weir/paper.toml,
its snapshot times and Rehbock's q at its head from the case file (time.snapshot_times, the
weir_rating probe's q_reference), Rehbock's q and curve from the run (rating.csv,
rehbock_curve.csv, summary.json): the formula is coded once, in the solver."""
import math
import os

import numpy as np

from ..data import read_csv, read_json, shown
from ..document import NotRun
from ..plots import draw_scene
from ..weir_data import paper_figures, rehbock_curve, snapshot_times, weir_probe

from .snapshots import snapshot_series

TITLE = "Sharp-crested weir (Mahdavi & Khorshidi)"
INTRO = ("Water at rest in a reservoir 2.4 m \u00d7 0.6 m released over a plate 0.3 m high; the paper's "
         "figures at t \u2248 1 s (validation/weir/paper.toml) are drawn beside this run's.")


def paper_summary(paper, q_reference):
    """One sentence of the paper's figures, from paper.toml and the case's q_reference."""
    if not paper:
        return "The paper's figures: validation/weir/paper.toml not found."
    s, f = paper.get("sph", {}), paper.get("fv", {})
    return (f"Paper at t = {paper.get('t', 1.0):g} s: the nappe reaches the floor at {s.get('t_impact')} s (SPH) and "
            f"{f.get('t_impact')} s (FV); h\u2080 = {s.get('h0')} m and {f.get('h0')} m; q = {s.get('q')} and "
            f"{f.get('q')} m\u00b2/s; Rehbock at {s.get('h0')} m: {q_reference} m\u00b2/s.")


def build(ctx):
    run = ctx.primary_or_not_run("snapshots at the paper's times", "discharge and rating curve", "nappe profile",
                                 "reservoir pressure")
    if run is None:
        return
    g = run.case.get("physics", {}).get("gravity", 9.81)
    probe = weir_probe(run.case)
    w = probe.get("crest", float("nan"))
    paper = paper_figures(ctx.reference("paper.toml"))
    sph, fv = paper.get("sph", {}), paper.get("fv", {})
    t_paper = paper.get("t", 1.0)
    ctx.text(paper_summary(paper, probe.get("q_reference")))
    times = snapshot_times(run)
    with ctx.figure("snapshots", f"Weir: particles coloured by pressure at the paper's times ({', '.join(map(str, times))} s; "
                    f"the nearest snapshot). {run.describe()}.", size=(6.6, 7.5)) as fig:
        snapshot_series(fig, run, times, xlim=(0.8, 4.6), ylim=(-0.05, 0.75), ncols=2)

    series, study = ctx.series_runs("dx")
    with ctx.figure("discharge", f"Weir: discharge per unit width through the crest section against time and "
                    f"Rehbock's q at the measured head (left; {'; '.join(l for l, _ in series)}), and the rating "
                    f"curve q(h\u2080) of the samples after the nappe formed against Rehbock (w = {w:g} m) with the "
                    f"paper's points (right). {run.variant()}.") as fig:
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        drawn = 0
        for label, r in series:
            d = read_csv(r.file("rating.csv") or "")
            if not d:
                continue
            line, = ax1.plot(d["t"], d["q"], lw=0.9, label=f"q, {label}")
            ax1.plot(d["t"], d["q_rehbock"], lw=0.7, ls="--", color=line.get_color())
            after = d["t"] >= max(0.3, r.metric("t_impact", 0.3))
            ax2.plot(d["h0"][after], d["q"][after], ".", ms=2.5, color=line.get_color(), label=label)
            drawn += 1
        if not drawn:
            raise NotRun("no rating.csv in the run folders")
        if "q" in sph:
            ax1.plot([t_paper], [sph["q"]], "k*", ms=6, label=f"paper SPH {sph['q']:g}")
        if "q" in fv:
            ax1.plot([t_paper], [fv["q"]], "kx", ms=5, label=f"paper FV {fv['q']:g}")
        ax1.set_xlabel("t (s)")
        ax1.set_ylabel("q (m\u00b2/s); dashed: Rehbock at h\u2080(t)")
        ax1.legend(fontsize=5.5)
        curve = rehbock_curve(run)
        if curve is None:
            raise NotRun("no rehbock_curve.csv in the run folder (a run of an older nappe)")
        ax2.plot(*curve, "k-", lw=0.8, label="Rehbock")
        if "h0" in sph and "q" in sph:
            ax2.plot([sph["h0"]], [sph["q"]], "k*", ms=6, label="paper SPH")
        if "h0" in fv and "q" in fv:
            ax2.plot([fv["h0"]], [fv["q"]], "kx", ms=5, label="paper FV")
        ax2.set_xlabel("h\u2080 (m)")
        ax2.set_ylabel("q (m\u00b2/s)")
        ax2.legend(fontsize=5.5)
        ax2.set_title(f"t_end: q = {run.metric('q'):.4g}, Rehbock {run.metric('q_rehbock'):.4g} "
                      f"({100 * run.metric('q_error'):+.2g} %)")

    impact_table(ctx, series)

    with ctx.figure("nappe_profile", f"Weir: lower and upper surface of the nappe against x at the probe's times, "
                    f"with the plate (grey). {run.describe()}.", size=(6.6, 3.0)) as fig:
        d = read_csv(run.file("nappe_profiles.csv") or "") or read_csv(run.file("nappe_profile.csv") or "")
        if not d:
            raise NotRun("no nappe_profile.csv in the run folder")
        ax = fig.add_subplot(111)
        draw_scene(ax, run.case, water=False, probes=False)
        times = sorted(set(d["t"])) if "t" in d else [None]
        for t in times:
            k = d["t"] == t if t is not None else slice(None)
            line, = ax.plot(d["x"][k], d["y_upper"][k], lw=0.9, label=f"t = {t:g} s" if t is not None else "t_end")
            ax.plot(d["x"][k], d["y_lower"][k], lw=0.9, ls="--", color=line.get_color())
        ax.set_xlim(np.nanmin(d["x"]) - 0.1, np.nanmax(d["x"]) + 0.05)
        ax.set_ylim(-0.02, 0.7)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend(fontsize=5.5, ncol=2)

    with ctx.figure("reservoir_pressure", f"Weir: pressure of the fluid within 3\u0394 of the upstream wall at "
                    f"t = {run.summary.get('t_end', 0):g} s against \u03c1\u2080 g (\u03b7 - y), \u03b7 the surface "
                    f"there. {run.describe()}.", size=(4.2, 3.4)) as fig:
        snaps = run.snapshots()
        if not snaps:
            raise NotRun("no snapshot in the run folder")
        s = run.snapshot_near(snaps[-1][0])
        x0 = weir_probe(run.case).get("wall_x", 0.0)
        col = (s["kind"] == 0) & (s["points"][:, 0] < x0 + 3 * run.dx)
        if col.sum() < 3:
            raise NotRun("no fluid next to the upstream wall")
        y, p = s["points"][col, 1], s["pressure"][col]
        eta = y.max() + 0.5 * run.dx
        rho0 = run.case.get("physics", {}).get("rho0", 1000.0)
        ax = fig.add_subplot(111)
        ax.plot(p / 1e3, y, ".", ms=3, label="fluid, x < 3\u0394")
        yy = np.linspace(0, eta, 30)
        ax.plot(rho0 * g * (eta - yy) / 1e3, yy, "k-", lw=0.8, label="\u03c1\u2080 g (\u03b7 - y)")
        ax.set_xlabel("p (kPa)")
        ax.set_ylabel("y (m)")
        ax.legend(fontsize=6)
        ax.set_title(f"reservoir_pressure_error = {100 * run.metric('reservoir_pressure_error'):.3g} %")
    fv_against_sph(ctx, run)


def impact_table(ctx, series):
    """t_impact (the main body, holding the reservoir, enters the floor band) beside t_first_contact
    (the first fluid particle or cell there) for each SPH spacing and the FV runs given."""
    rows = [["run", "\u0394 (m)", "t_impact (main body), s", "t_first_contact (first fluid), s"]]
    for label, r in series:
        rows.append([f"SPH {label}", f"{r.dx:g}", fmt_s(r.metric("t_impact")), fmt_s(r.metric("t_first_contact"))])
    for key in ("fv_run", "fv_run_long"):
        fv = ctx.options.get(key)
        s = read_json(os.path.join(fv, "summary.json")) if fv else None
        if s:
            m = s.get("metrics", {})
            rows.append([f"FV ({shown(fv)})", f"{s.get('dx', math.nan):g}", fmt_s(m.get("t_impact")),
                         fmt_s(m.get("t_first_contact"))])
    ctx.text("<b>When the nappe reaches the floor, two definitions.</b> t_impact: the first time a particle of the "
             "body of water that holds the reservoir (particles linked within 1.5 \u0394) is within 1.5 \u0394 of the "
             "floor downstream of the plate; FV: the connected alpha \u2265 0.5 region holding the same point reaches "
             "the band (read from alpha fields every 5 ms). t_first_contact: the first fluid particle (FV: cell with "
             "alpha \u2265 0.5) in the band at all, at fine \u0394 a strand at the jet's tip ahead of the sheet. The "
             f"paper's {paper_figures(ctx.reference('paper.toml')).get('sph', {}).get('t_impact')} s is one of its "
             "snapshot times, good to a few hundredths of a second.")
    ctx.table(rows)
    impact_convergence(ctx, series)


def triple_type(values):
    """How the finest three of `values` (coarse to fine) behave: the ratio R = (f1 - f2) / (f2 - f3)
    of successive changes, f1 the finest (Roache's convergence ratio): monotone (0 < R < 1),
    oscillatory (R < 0), divergent (R >= 1); None for fewer than three finite values."""
    f = [v for v in values if v is not None and math.isfinite(v)]
    if len(f) < 3:
        return None, math.nan
    f3, f2, f1 = f[-3:]
    if f2 == f3:
        return "no change", math.nan
    r = (f1 - f2) / (f2 - f3)
    return ("oscillatory" if r < 0 else "monotone" if r < 1 else "divergent"), r


def impact_convergence(ctx, series):
    """Whether the two impact times converge over the spacings of the series, and why not: the
    finest triple's convergence ratio from the runs, the mechanism from the case file's evidence
    (validation/weir/case.toml, issue 15)."""
    if len(series) < 3:
        ctx.not_run("impact times against the spacing", "fewer than three spacings of the weir have run")
        return
    ordered = sorted(series, key=lambda x: -x[1].dx)
    words = []
    for metric in ("t_impact", "t_first_contact"):
        kind, r = triple_type([run.metric(metric) for _, run in ordered])
        if kind:
            words.append(f"{metric} {kind} (R = {r:.2g})" if math.isfinite(r) else f"{metric} {kind}")
    ctx.text(f"<b>Do the impact times converge?</b> Over the three finest spacings ({', '.join(f'{r.dx:g}' for _, r in ordered[-3:])} m; "
             f"convergence ratio R of successive changes, fine over coarse): {'; '.join(words)}. Neither definition is a "
             "converged figure at these spacings: what of the nappe enters the floor band first is the sheet's "
             "leading edge, which is one or two particles thick at every Δ (2.5 and 3.6 neighbours within 1.5 "
             "Δ at 1 and 0.75 cm, 8 in the bulk), so its thickness, and the time it lands, shrink with Δ; "
             "the FV side's connected alpha region moves the same way (about -15 ms per halving of the cell, "
             "validation/weir/case.toml). The paper's 0.28 s is itself a snapshot time, good to a few hundredths "
             "of a second; the check (0.26-0.30 s) is on t_impact.")


def fmt_s(v):
    return "not measured" if v is None or not math.isfinite(v) else f"{v:.4f}"


def fv_against_sph(ctx, run):
    """SPH against the finite-volume runs (nappe_report/fv/compare.py), when the report is given them:
    the 1 s run against the case's run (the paper's figures 3-9 side by side), and the 10 s run
    against the longest SPH weir run (the reservoir pressure at 10 s)."""
    compare_pair(ctx, run, ctx.options.get("fv_run"), "fv", "SPH against finite volumes",
                 "make_report.py --fv-run FOLDER")
    long_fv = ctx.options.get("fv_run_long")
    longest = max((r for r in ctx.runs if r.status == "completed"), key=lambda r: r.summary.get("t_end", 0), default=None)
    if long_fv and longest is not None and longest.summary.get("t_end", 0) >= 5.0:
        compare_pair(ctx, longest, long_fv, "fv_long", "SPH against finite volumes over 10 s", "")
    else:
        ctx.not_run("SPH against finite volumes over 10 s",
                    "no FV run to 10 s given (make_report.py --fv-run-long FOLDER)" if not long_fv
                    else "no SPH weir run of 5 s or longer")


def compare_pair(ctx, run, fv, tag, what, how):
    if not fv:
        ctx.not_run(what, f"no FV run given ({how})")
        return
    try:
        from ..fv import compare
        # The paper's times that both runs reached (a short FV run, such as the fast pipeline
        # test's, is compared at its own end).
        reached = min(run.summary.get("t_end", 0.0), (read_json(os.path.join(fv, "summary.json")) or {}).get("t_end", 0.0))
        times = [t for t in snapshot_times(run) if t <= reached + 1e-9] or [reached]
        res = compare.compare(run.folder, fv, os.path.join(ctx.report.figure_dir, tag), times=times,
                              paper=paper_figures(ctx.reference("paper.toml")))
    except Exception as e:  # the comparison never stops the report
        ctx.not_run(what, f"{type(e).__name__}: {e}")
        return
    ctx.text(f"<b>{what}</b> (SPH: {run.describe()}; FV: {shown(fv)}). " + res.get("text", ""))
    for k, v in res.items():
        for i, path in enumerate(v if isinstance(v, list) else [v] if k != "text" else []):
            ctx.report.image(ctx.section, f"weir_{tag}_{k}_{i}", path,
                             f"Weir, SPH ({run.describe()}) against FV ({shown(fv)}): {k.replace('_', ' ')}.")
