"""Dam break on a dry floor: the surge front Z = z/a against T = t sqrt(2g/a) for every
spacing of the convergence study, against Martin & Moyce (1952) and Koshizuka & Oka (1996)
(data files in the case folder), the relative error per data point, the published MPS front of
Koshizuka & Oka beside ours (a numerical solution of the same problem: how far two particle
methods agree, and how far that one runs from its own experiment), and snapshots."""
import numpy as np

from ..context import column
from ..data import read_csv
from ..document import NotRun

from .snapshots import snapshot_series

TITLE = "Dam break: surge front (Martin & Moyce; Koshizuka & Oka)"
INTRO = ("A water column a \u00d7 2a (a = 0.146 m) released on a dry floor; the front Z(T) against the "
         "digitised experiments.")
DATA = ["martin_moyce_n2_2_a1.125in.csv", "martin_moyce_n2_2_a2.25in.csv", "koshizuka_oka_1996_exp.csv"]
MPS = "koshizuka_oka_1996_mps.csv"  # numerical (MPS), not an experiment
MPS_EXPERIMENT = "koshizuka_oka_1996_exp.csv"


def reference_files(ctx, run):
    names = DATA
    for p in (run.case.get("probe", []) if run else []):
        if p.get("type") == "front" and isinstance(p.get("references"), str):
            names = [n.strip() for n in p["references"].split(",") if n.strip()]
    return [(n, ctx.reference(n)) for n in names]


# The experiment's known biases, with their sources (validation/dam_break_front/case.toml).
BIASES = ("Known biases of the data: the release (an experiment removes its gate or restraint in a "
          "finite time, the simulation at once; a gate lifted at finite speed changes the flow near it, e.g. J. Mar. Sci. Eng. 9 "
          "(2021) 67, doi:10.3390/jmse9010067, 290 tests at gate speeds 0.2-2.5 m/s), and the floor, dry and "
          "not frictionless; the series differ in apparatus, column size and release, and an inviscid Z(T), "
          "which has no length scale, cannot show their differences (the band). Published SPH fronts run ahead of "
          "such data as ours does (Jonsson et al. 2015, Engineering 7, 248-260).")


def experiments_band(ax, series):
    """Grey band: the smallest and largest Z of the data series at each T where two or more
    overlap (linear interpolation in each); returns (T_min, T_max, largest max/min - 1) or None."""
    if len(series) < 2:
        return None
    T = np.unique(np.concatenate([d["T"] for d in series]))
    Z = np.array([[np.interp(t, d["T"], d["Z"]) if d["T"].min() <= t <= d["T"].max() else np.nan for d in series]
                  for t in T])
    both = np.sum(np.isfinite(Z), axis=1) >= 2
    if both.sum() < 2:
        return None
    lo, hi = np.nanmin(Z[both], axis=1), np.nanmax(Z[both], axis=1)
    ax.fill_between(T[both], lo, hi, color="0.8", lw=0, label="spread of the experiments")
    return T[both].min(), T[both].max(), float(np.max(hi / lo - 1))


def build(ctx):
    run = ctx.primary_or_not_run("front against the experiments", "snapshots")
    if run is None:
        return
    series, study = ctx.series_runs("dx")
    spread = None
    with ctx.figure("front", f"Dam break: surge front Z = z/a against T = t\u221a(2g/a), simulation "
                    f"({study.name + ': ' if study else ''}{'; '.join(l for l, _ in series)}; "
                    f"{run.variant()}) against the experiments (markers). Right: Z_sim/Z_data - 1 of "
                    f"{run.describe()}.") as fig:
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        drawn = 0
        for label, r in series:
            T, Z = column(r.probes, "T"), column(r.probes, "Z")
            if T is None or Z is None:
                continue
            ax1.plot(T, Z, lw=0.9, label=f"SPH, {label}")
            drawn += 1
        if not drawn:
            raise NotRun("no probes.csv with the front probe's columns")
        refs = [(name, read_csv(path) if path else None) for name, path in reference_files(ctx, run)]
        for (name, d), mk in zip(refs, "osd^v"):
            if d:
                ax1.plot(d["T"], d["Z"], mk, ms=3, mfc="none", color="k", label=name.replace(".csv", ""))
        spread = experiments_band(ax1, [d for _, d in refs if d])
        mps = read_csv(ctx.reference(MPS) or "")
        if mps:
            ax1.plot(mps["T"], mps["Z"], "k--", lw=1.0, label="MPS, Koshizuka & Oka 1996 (numerical)")
        ax1.set_xlabel("T = t \u221a(2g/a)")
        ax1.set_ylabel("Z = z/a")
        ax1.legend(fontsize=5.5)
        vs = read_csv(run.file("front_vs_data.csv") or "")
        if vs:
            for name in sorted(set(vs["series"])):
                k = np.array([s == name for s in vs["series"]])
                ax2.plot(vs["T"][k], 100 * vs["rel_error"][k], "o-", ms=3, lw=0.6, label=name)
            ax2.axhline(0, color="k", lw=0.6)
            ax2.legend(fontsize=5.5)
        ax2.set_xlabel("T")
        ax2.set_ylabel("Z_sim / Z_data - 1 (%)")
        ax2.set_title(f"front_rms_error = {100 * run.metric('front_rms_error'):.3g} %")
    if spread is not None:
        ctx.text(f"The experiments disagree among themselves: where two or more series overlap (T = "
                 f"{spread[0]:.2g}-{spread[1]:.2g}), the largest over the smallest Z, less 1, reaches "
                 f"{100 * spread[2]:.1f} % (the grey band). " + BIASES)

    mps_paragraph(ctx, series)

    times = run.case.get("time", {}).get("snapshot_times") or [0.1, 0.2, 0.3, 0.4]
    with ctx.figure("snapshots", f"Dam break: particles coloured by pressure at t = "
                    f"{', '.join(f'{t:g}' for t in times)} s. {run.describe()}.", size=(6.6, 4.4)) as fig:
        snapshot_series(fig, run, times, ncols=2)


def relative(T, Z, ref_T, ref_Z):
    """rms and mean of Z(T)/Z_ref - 1 at the reference's points with 0.5 <= T within both ranges."""
    k = (ref_T >= 0.5) & (ref_T <= min(T.max(), ref_T.max()))
    if k.sum() < 2:
        return None
    e = np.interp(ref_T[k], T, Z) / ref_Z[k] - 1
    return float(np.sqrt(np.mean(e * e))), float(np.mean(e)), int(k.sum())


def mps_paragraph(ctx, series):
    """Our fronts against the published MPS front, and that front against its own experiment."""
    mps, exp = read_csv(ctx.reference(MPS) or ""), read_csv(ctx.reference(MPS_EXPERIMENT) or "")
    if not mps:
        ctx.not_run("front against the published MPS front", f"{MPS} not found beside the case")
        return
    parts, finest = [], None
    for label, r in series:
        T, Z = column(r.probes, "T"), column(r.probes, "Z")
        d = relative(T, Z, mps["T"], mps["Z"]) if T is not None and Z is not None else None
        if d:
            parts.append(f"{label}: rms {100 * d[0]:.1f} %, mean {100 * d[1]:+.1f} %")
            finest = d  # the series runs coarse to fine
    own = relative(mps["T"], mps["Z"], exp["T"], exp["Z"]) if exp else None
    if not parts:
        return
    agree = finest[0] < 0.03 and own is not None and own[1] > 0.05
    verdict = (" At the finest spacing the two particle methods agree within 3 % while the MPS front runs ahead of "
               "its experiment: the gap to the data is then what the inviscid problem leaves out (the release, the "
               "floor), not this solver's discretisation." if agree else
               " The two particle methods do not agree within 3 % here, or the MPS front does not run ahead of its "
               "experiment: no conclusion is drawn.")
    ctx.text("<b>Against a published numerical front.</b> Koshizuka & Oka's MPS result for their own experiment "
             f"(dashed; {MPS}, PySPH's digitisation) is an inviscid particle solution of the same problem. Our front "
             f"against it (Z/Z<sub>MPS</sub> - 1 at its points, T ≥ 0.5): {'; '.join(parts)}." +
             (f" The MPS front against the experiment it was published with: rms {100 * own[0]:.1f} %, mean "
              f"{100 * own[1]:+.1f} % ({own[2]} points)." if own else "") + verdict)
