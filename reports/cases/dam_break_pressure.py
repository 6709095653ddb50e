"""Dam break against a wall: the pressure p* = p/(rho g H) at P1 (y = 0.16 m on the right wall)
against t* = t sqrt(g/H) for every spacing of the convergence study, against Buchner (2002),
and snapshots of the impact."""
from nappe_report.data import read_csv
from nappe_report.document import NotRun

from .snapshots import snapshot_series

TITLE = "Dam break: impact pressure (Buchner 2002)"
INTRO = ("A column 2H \u00d7 H (H = 0.6 m) runs along a dry floor and hits the right wall; the pressure at "
         "y = 0.16 m against the experiment: impact at t* \u2248 2.45-2.5, plateau p* \u2248 0.51-0.56, "
         "second peak \u2248 0.87-0.89 at t* \u2248 5.8.")


def build(ctx):
    run = ctx.primary_or_not_run("pressure at P1 against Buchner", "snapshots")
    if run is None:
        return
    series, study = ctx.series_runs("dx")
    probe = next((p for p in run.case.get("probe", []) if p.get("type") == "impact_pressure"), {})
    name, ref = probe.get("name", "P1"), probe.get("reference", "buchner_2002_P1.csv")
    with ctx.figure("pressure", f"Dam break: p* = p/(\u03c1gH) at {name} against t* = t\u221a(g/H), simulation "
                    f"(smoothed over 0.05 t*; {study.name + ': ' if study else ''}"
                    f"{'; '.join(l for l, _ in series)}; {run.variant()}) against Buchner (2002), markers. "
                    "Shaded: the plateau window 3.5 \u2264 t* \u2264 5.2.") as fig:
        ax = fig.add_subplot(111)
        drawn = 0
        for label, r in series:
            d = read_csv(r.file(f"{name}_series.csv") or "")
            if not d:
                continue
            y = d.get("p_star_filtered", d["p_star"])
            ax.plot(d["t_star"], y, lw=0.8, label=f"SPH, {label}")
            drawn += 1
        if not drawn:
            raise NotRun(f"no {name}_series.csv in the run folders")
        path = ctx.reference(ref)
        data = read_csv(path) if path else None
        if data:
            ax.plot(data["t_star"], data["p_star"], "o", ms=2.5, mfc="none", color="k", label="Buchner (2002) P1")
        ax.axvspan(3.5, 5.2, color="0.85", alpha=0.5, zorder=0)
        ax.set_xlabel("t* = t \u221a(g/H)")
        ax.set_ylabel("p* = p / (\u03c1 g H)")
        ax.set_xlim(0, max(7.0, ax.get_xlim()[1] * 0 + 7.0))
        ax.legend(fontsize=6)
        ax.set_title(f"impact t* = {run.metric('impact_time_star'):.3g}, plateau p* = "
                     f"{run.metric('plateau_pressure_star'):.3g} (data {run.metric('plateau_pressure_star_data'):.3g})")

    times = run.case.get("time", {}).get("snapshot_times") or [0.3, 0.6, 0.9, 1.2]
    with ctx.figure("snapshots", f"Dam break against a wall: particles coloured by pressure at t = "
                    f"{', '.join(f'{t:g}' for t in times)} s. {run.describe()}.", size=(6.6, 5.0)) as fig:
        snapshot_series(fig, run, times, ncols=2)
