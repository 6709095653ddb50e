"""The steady weir (issue 17): the rating curve cd(h0/w) of the rating studies against Rehbock
and Kindsvater-Carter, the table of heads, the time each head needed to become steady, the mass
balance of the open boundaries, and the steady nappe in x/h0, y/h0 against the published
profiles beside the case (validation/weir_steady/nappe_profile_reference.csv).

Every number comes from the runs: cd and both formulas' cd at the measured head from summary.json
(the formulas are coded once, in the solver: solver/probes/measures.cpp), h0(t) from rating.csv,
the mass balance from summary.json's mass_balance, the steady nappe from nappe_profile_steady.csv
(solver/probes/steady_nappe_profile.cpp). A rating study is a sweep study of this case over the
inlet's discharge (boundary[0].q). The FV side (--fv-steady-run: a `nappe fv` run of one head, the
nightly fv.weir_steady_head) has the same metric names in its summary.json."""
import math
import os

import numpy as np

from ..data import Run, read_csv, shown
from ..document import NotRun, cm

TITLE = "Steady sharp-crested weir: rating curve (inlet q, sink downstream)"
INTRO = ("A channel fed by an inlet of prescribed discharge q, the paper's plate (w = 0.3 m) and a sink "
         "below the crest downstream; each run stops when the window means of h\u2080 and q settle "
         "(validation/weir_steady/case.toml). cd = q / ((2/3) \u221a(2g) h\u2080<super>3/2</super>) against Rehbock's "
         "0.611 + 0.075 h\u2080/w and Kindsvater-Carter's Ce = 0.602 + 0.075 h\u2080/w at h\u2080 + 1 mm.")
RATING_AXIS = "boundary[0].q"
SHAPE_AXIS = "solid[0].polygon"
REFERENCE = "nappe_profile_reference.csv"


def crest_of(run):
    """w: the weir_rating probe's crest height in the run's resolved case."""
    return next((p.get("crest") for p in run.case.get("probe", []) if p.get("type") == "weir_rating"), math.nan)


def rating_studies(ctx):
    """The sweep studies over the inlet's discharge, finest h0/dx first (by name: the coarse one last)."""
    return sorted(ctx.studies_with(RATING_AXIS), key=lambda s: ("coarse" in s.name, s.name))


def head(run):
    """One head of a rating: the run's steady metrics as a dict (NaN where missing). An FV run
    keeps steady and t_steady among its metrics, and its balance in volumes."""
    w, h0 = crest_of(run), run.metric("h0")
    fv = run.summary.get("method") == "fv-vof"
    steady = run.metric("steady") == 1 if fv else bool(run.summary.get("steady"))
    t_steady = run.metric("t_steady") if fv else run.summary.get("t_steady")
    mb = {"mass_balance_error": run.metric("mass_balance_error", None)} if fv else run.summary.get("mass_balance") or {}
    return {"run": run, "w": w, "h0": h0, "h0_w": h0 / w, "h0_dx": h0 / run.dx, "cd": run.metric("cd"),
            "cd_rehbock": run.metric("cd_rehbock"), "cd_kc": run.metric("cd_kindsvater_carter"),
            "err_r": run.metric("cd_error_rehbock"), "err_kc": run.metric("cd_error_kindsvater_carter"),
            "steady": steady, "t_steady": t_steady,
            "t_end": run.summary.get("t_end"), "wall": run.summary.get("wall_seconds"),
            "cpu": run.summary.get("cpu_seconds"), "mass_in": mb.get("mass_in"), "mass_out": mb.get("mass_out"),
            "mass_stored": mb.get("mass_stored"), "mass_lost": mb.get("mass_lost"),
            "mb_error": mb.get("mass_balance_error")}


def heads_of(study):
    heads = [head(r) for r in study.runs() if r.status == "completed" and math.isfinite(r.metric("h0"))]
    return sorted(heads, key=lambda h: h["h0_w"])


def pct(v, spec="+.1f"):
    return "\u2014" if v is None or not math.isfinite(v) else f"{100 * v:{spec}} %"


def num(v, spec=".4g"):
    return "\u2014" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def build(ctx):
    studies = [(s, heads_of(s)) for s in rating_studies(ctx)]
    studies = [(s, h) for s, h in studies if h]
    fv = fv_head(ctx)
    if not studies:
        ctx.not_run("rating curve", "no rating study of weir_steady (validation/weir_steady/study_rating*.toml, "
                    "nightly) has been run")
        ctx.not_run("time to steady", "no rating study has been run")
    else:
        rating_figure(ctx, studies, fv)
        heads_table(ctx, studies)
        steady_time_figure(ctx, studies)
    fv_table(ctx, studies, fv)
    shapes = crest_shape_table(ctx)
    mass_balance_table(ctx, studies)
    nappe_figure(ctx, studies, shapes)
    ctx.text("The accuracy against cost of the rating studies (|cd/cd<sub>Rehbock</sub> - 1| against the wall "
             "seconds of each head) and the convergence at the middle head follow in the subsections below.")


def fv_head(ctx):
    """The FV head (--fv-steady-run) as head() gives it, or None."""
    folder = ctx.options.get("fv_steady_run")
    run = Run(folder) if folder and os.path.exists(os.path.join(folder, "summary.json")) else None
    return head(run) if run and math.isfinite(run.metric("cd")) else None


def rating_figure(ctx, studies, fv):
    caption = ("Steady weir: rating curve, cd against h\u2080/w, one series per rating study (" +
               "; ".join(f"{s.name}: h\u2080/\u0394 \u2248 {np.median([h['h0_dx'] for h in hs]):.3g}"
                         for s, hs in studies) +
               "), with Rehbock's and Kindsvater-Carter's cd at each run's measured head (the solver's values, joined "
               "by lines), the 2 % band about Rehbock (the target) and the FV run of one head (star) where there is "
               "one; open symbols: not steady by t_end.")
    with ctx.figure("rating", caption, size=(6.6, 3.4)) as fig:
        ax = fig.add_subplot(111)
        every = sorted((h for _, hs in studies for h in hs), key=lambda h: h["h0_w"])
        x = np.array([h["h0_w"] for h in every])
        r = np.array([h["cd_rehbock"] for h in every])
        ax.plot(x, r, "k-", lw=0.9, label="Rehbock (0.611 + 0.075 h\u2080/w)")
        ax.fill_between(x, 0.98 * r, 1.02 * r, color="0.85", lw=0, label="Rehbock \u00b1 2 %")
        ax.plot(x, [h["cd_kc"] for h in every], "k--", lw=0.9, label="Kindsvater-Carter")
        for k, (s, hs) in enumerate(studies):
            steady = [h for h in hs if h["steady"]]
            res = np.median([h["h0_dx"] for h in hs])
            line, = ax.plot([h["h0_w"] for h in steady], [h["cd"] for h in steady], "osD^v"[k % 5] + "-", ms=4,
                            lw=0.8, label=f"SPH, {s.name} (h\u2080/\u0394 \u2248 {res:.2g})")
            late = [h for h in hs if not h["steady"]]
            if late:
                ax.plot([h["h0_w"] for h in late], [h["cd"] for h in late], "osD^v"[k % 5], ms=5, mfc="none",
                        color=line.get_color(), label=f"{s.name}: not steady by t_end")
        if fv:
            ax.plot([fv["h0_w"]], [fv["cd"]], "k*" if fv["steady"] else "w*", mec="k", ms=9,
                    label=f"FV (interFoam), \u0394 = {fv['run'].dx:g} m (h\u2080/\u0394 \u2248 {fv['h0_dx']:.2g})")
        ax.set_xlabel("h\u2080 / w")
        ax.set_ylabel("cd")
        ax.legend(fontsize=6)
        ax.grid(True, lw=0.3, alpha=0.5)


def heads_table(ctx, studies):
    rows = [["study", "head", "h\u2080/w", "h\u2080/\u0394", "cd", "cd Rehbock", "error vs Rehbock",
             "error vs K-C", "steady", "t_steady (s)", "wall s", "CPU s"]]
    for s, hs in studies:
        for h in hs:
            r = h["run"]
            label = next((row["label"] for row in s.rows if s.run_of(row) is r), shown(r.folder))
            rows.append([s.name, label.split("=")[-1].strip(), num(h["h0_w"], ".3f"), num(h["h0_dx"], ".3g"),
                         num(h["cd"], ".4f"), num(h["cd_rehbock"], ".4f"), pct(h["err_r"]), pct(h["err_kc"]),
                         "yes" if h["steady"] else "NO", num(h["t_steady"] if h["steady"] else None, ".3g"),
                         num(h["wall"], ".0f"), num(h["cpu"], ".0f")])
    miss = [h for _, hs in studies for h in hs if not abs(h["err_r"]) < 0.02]
    ctx.text(f"<b>The heads of the rating studies.</b> Target (issue 17): |cd/cd<sub>Rehbock</sub> - 1| &lt; 2 % at "
             f"every head at h\u2080/\u0394 \u2265 20, each head steady. {len(miss)} of "
             f"{sum(len(hs) for _, hs in studies)} heads miss the 2 % (at whatever h\u2080/\u0394 they ran).")
    ctx.table(rows, widths=[3.2 * cm, 1.6 * cm, 1.1 * cm, 1.1 * cm, 1.2 * cm, 1.3 * cm, 1.5 * cm, 1.5 * cm,
                            1.1 * cm, 1.3 * cm, 1.1 * cm, 1.1 * cm])


def steady_time_figure(ctx, studies):
    caption = ("Steady weir: the time each head needed to become steady (left: t_steady against h\u2080/w per "
               "rating study; crosses at t_end: not steady) and the head at the gauge over the run divided by its "
               f"steady value (right, {studies[0][0].name}; ticks at t_steady), from rating.csv.")
    with ctx.figure("steady_time", caption, size=(6.6, 2.9)) as fig:
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        for s, hs in studies:
            ok = [h for h in hs if h["steady"]]
            line, = ax1.plot([h["h0_w"] for h in ok], [h["t_steady"] for h in ok], "o-", ms=4, label=s.name)
            late = [h for h in hs if not h["steady"]]
            ax1.plot([h["h0_w"] for h in late], [h["t_end"] for h in late], "x", color=line.get_color(), ms=6)
        ax1.set_xlabel("h\u2080 / w")
        ax1.set_ylabel("t_steady (s)")
        ax1.set_ylim(bottom=0)
        ax1.legend(fontsize=6)
        drawn = 0
        for h in studies[0][1]:
            d = read_csv(h["run"].file("rating.csv") or "")
            if not d:
                continue
            line, = ax2.plot(d["t"], d["h0"] / h["h0"], lw=0.8, label=f"h\u2080/w = {h['h0_w']:.2f}")
            if h["steady"]:
                ax2.axvline(h["t_steady"], color=line.get_color(), lw=0.6, ls=":")
            drawn += 1
        if not drawn:
            raise NotRun("no rating.csv in the rating study's run folders")
        ax2.set_ylim(0.8, 1.2)
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("h\u2080(t) / steady h\u2080")
        ax2.legend(fontsize=5.5)


def fv_table(ctx, studies, fv):
    """The FV head beside the SPH run of the same head (the nearest h0/w in the finest rating study)."""
    if not fv:
        ctx.not_run("FV (interFoam) head of the steady weir", "no `nappe fv` run of a steady-weir head was given "
                    "(--fv-steady-run; the nightly fv.weir_steady_head writes one)")
        return
    rows = [["method", "\u0394 (m)", "h\u2080/w", "h\u2080/\u0394", "h\u2080 (m)", "cd", "cd Rehbock",
             "error vs Rehbock", "error vs K-C", "steady", "t_steady (s)", "balance", "CPU s"]]
    twins = [min(studies[0][1], key=lambda h: abs(h["h0_w"] - fv["h0_w"]))] if studies else []
    for name, h in [("SPH", t) for t in twins] + [("FV (interFoam)", fv)]:
        rows.append([name, f"{h['run'].dx:g}", num(h["h0_w"], ".3f"), num(h["h0_dx"], ".3g"), num(h["h0"], ".4f"),
                     num(h["cd"], ".4f"), num(h["cd_rehbock"], ".4f"), pct(h["err_r"]), pct(h["err_kc"]),
                     "yes" if h["steady"] else "NO", num(h["t_steady"] if h["steady"] else None, ".3g"),
                     num(h["mb_error"], ".1e"), num(h["cpu"], ".0f")])
    ctx.text("<b>The same head by finite volumes.</b> `nappe fv` writes the scene for interFoam: a flow-rate inlet "
             "whose depth follows the level (variableHeightFlowRateInletVelocity, variableHeightFlowRate), the sink "
             "as an outlet at atmospheric pressure, the same probes, and the same steady rule between segments. "
             "Its balance is of water volume, closed to the solvers' tolerances rather than to round-off.")
    ctx.table(rows, widths=[2.4 * cm, 1.1 * cm, 1.1 * cm, 1.1 * cm, 1.2 * cm, 1.2 * cm, 1.3 * cm, 1.5 * cm,
                            1.5 * cm, 1.1 * cm, 1.3 * cm, 1.2 * cm, 1.1 * cm])


def mass_balance_table(ctx, studies):
    """summary.json's mass_balance of the case's run and of every head: kg per metre of width since t = 0;
    the error is (stored - (in - out - lost)) / (initial + in)."""
    runs = ([("representative run", ctx.primary)] if ctx.primary else []) + [(s.name, h["run"]) for s, hs in studies
                                                                              for h in hs]
    rows = [["run", "\u0394 (m)", "mass in", "mass out", "mass lost", "mass stored", "mass_balance_error", "target"]]
    for name, r in runs:
        mb = r.summary.get("mass_balance")
        if not mb:
            continue
        e = mb.get("mass_balance_error")
        rows.append([f"{name}: {shown(r.folder)}", f"{r.dx:g}", num(mb.get("mass_in")), num(mb.get("mass_out")),
                     num(mb.get("mass_lost")), num(mb.get("mass_stored")), num(e, ".2e"),
                     "met" if e is not None and abs(e) < 1e-9 else "MISS"])
    if len(rows) == 1:
        ctx.not_run("mass balance", "no run of weir_steady with a mass_balance in summary.json")
        return
    ctx.text("<b>Mass balance of the open boundaries</b> (summary.json mass_balance, kg per metre of width since "
             "t = 0): mass stored = mass in - mass out - mass lost; mass_balance_error = (stored - (in - out - lost)) / "
             "(initial mass + mass in); target |error| &lt; 1e-9 (issue 17).")
    ctx.table(rows, widths=[5.6 * cm, 1.1 * cm, 1.6 * cm, 1.6 * cm, 1.4 * cm, 1.6 * cm, 2.0 * cm, 1.2 * cm])


def crest_shape_table(ctx):
    """The crest shapes of the crest-shape study (a sweep over solid[0].polygon): [(label, run)]."""
    out = []
    for s in ctx.studies_with(SHAPE_AXIS):
        out += [(row["label"], s.run_of(row)) for row in s.rows if s.run_of(row) is not None]
    if not out:
        ctx.not_run("crest shapes", "the crest-shape study (validation/weir_steady/study_crest_shape.toml, nightly) "
                    "has not been run")
        return out
    rows = [["crest", "\u0394 (m)", "h\u2080/w", "cd", "error vs Rehbock", "error vs K-C", "steady", "t_steady (s)",
             "lower nappe peak y/h\u2080 at x/h\u2080"]]
    for label, r in out:
        h = head(r)
        rows.append([label.split("=")[-1].strip(), f"{r.dx:g}", num(h["h0_w"], ".3f"), num(h["cd"], ".4f"),
                     pct(h["err_r"]), pct(h["err_kc"]), "yes" if h["steady"] else "NO",
                     num(h["t_steady"] if h["steady"] else None, ".3g"),
                     f"{num(r.metric('lower_nappe_peak_over_h0'), '.3f')} at "
                     f"{num(r.metric('lower_nappe_peak_x_over_h0'), '.3f')}"])
    ctx.text("<b>Two crest shapes</b> at the case's head and spacing: the paper's plate (flat top 0.03 m) and the "
             "ISO 1438 sharp crest (vertical upstream face, crest one \u0394 wide, 45\u00b0 bevel downstream).")
    ctx.table(rows, widths=[3.2 * cm, 1.1 * cm, 1.2 * cm, 1.2 * cm, 1.7 * cm, 1.7 * cm, 1.1 * cm, 1.5 * cm, 3.6 * cm])
    return out


def nappe_figure(ctx, studies, shapes):
    ref = read_csv(ctx.reference(REFERENCE) or "")
    finest = studies[0][1] if studies else []
    runs = ([ctx.primary] if ctx.primary else []) + [r for _, r in shapes] + [h["run"] for h in finest]
    crest = {r.folder: label.split("=")[-1].strip() + ", " for label, r in shapes}
    caption = ("Steady weir: the nappe's lower (solid) and upper (dashed) surface averaged over the last steady "
               "window, x/h\u2080 from the crest's upstream edge, y/h\u2080 above the crest (nappe_profile_steady.csv), "
               f"against the published profiles in validation/weir_steady/{REFERENCE} (black: Montes 1992's lower "
               "nappe, a potential-flow curvature analysis; WES 1977's upper profile, a design chart; not "
               "measurements, see the file's header).")
    with ctx.figure("nappe_profile", caption, size=(6.6, 3.4)) as fig:
        ax = fig.add_subplot(111)
        drawn = 0
        for r in {r.folder: r for r in runs}.values():  # each run once, in order
            d = read_csv(r.file("nappe_profile_steady.csv") or "")
            if not d:
                continue
            h0 = r.metric("nappe_profile_h0")
            low = d["x_over_h0"] - 0.5 * r.dx / h0 >= -1e-9  # bins wholly past the edge: upstream, the floor
            line, = ax.plot(d["x_over_h0"][low], d["y_lower_over_h0"][low], lw=0.9,
                            label=f"{crest.get(r.folder, '')}\u0394 = {r.dx:g} m, h\u2080/w = {h0 / crest_of(r):.2f}")
            ax.plot(d["x_over_h0"], d["y_upper_over_h0"], lw=0.9, ls="--", color=line.get_color())
            drawn += 1
        if not drawn:
            raise NotRun("no run of this case has written nappe_profile_steady.csv" if runs else "no run of this case")
        if ref:
            for surface, style in (("lower", "k-"), ("upper", "k--")):
                k = np.array([s == surface for s in ref["surface"]])
                ax.plot(ref["x_over_h"][k], ref["y_over_h"][k], style, lw=1.6, alpha=0.6,
                        label=f"{'Montes 1992, lower' if surface == 'lower' else 'WES 1977, upper'}")
        else:
            ctx.not_run("nappe reference profiles", f"{REFERENCE} not found beside the case")
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_xlim(-2.0, 3.0)
        ax.set_ylim(-2.5, 1.3)
        ax.set_aspect("equal")
        ax.set_xlabel("x / h\u2080 (from the crest's upstream edge)")
        ax.set_ylabel("y / h\u2080 (above the crest)")
        ax.legend(fontsize=5.5, ncol=2)
