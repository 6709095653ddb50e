"""Dam break against a wall: the pressure p* = p/(rho g H) at P1 (y = 0.2 H = 0.12 m on the right
wall) against t* = t sqrt(g/H) for every spacing of the convergence study, against Buchner
(2002), the plateau along the whole wall, and snapshots of the impact."""
from ..data import read_csv
from ..document import NotRun

from .snapshots import snapshot_series

TITLE = "Dam break: impact pressure (Buchner 2002)"
INTRO = ("A column 2H \u00d7 H (H = 0.6 m) runs along a dry floor and hits the right wall; the pressure at "
         "y = 0.2 H = 0.12 m against the experiment: impact at t* \u2248 2.45-2.5, plateau p* \u2248 0.51-0.56, "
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

    wall_profile(ctx, run, series)

    times = run.case.get("time", {}).get("snapshot_times") or [0.3, 0.6, 0.9, 1.2]
    with ctx.figure("snapshots", f"Dam break against a wall: particles coloured by pressure at t = "
                    f"{', '.join(f'{t:g}' for t in times)} s. {run.describe()}.", size=(6.6, 5.0)) as fig:
        snapshot_series(fig, run, times, ncols=2)


def wall_profile(ctx, run, series):
    """The plateau along the whole right wall: the mean p* over the plateau window at each height of
    the `wall` pressure probe (metrics wall.p<k>_mean), one curve per spacing, the data's plateau at P1."""
    probe = next((p for p in run.case.get("probe", []) if p.get("type") == "pressure" and p.get("average")), None)
    if probe is None:
        ctx.not_run("plateau along the wall", "the case's wall pressure probe has no averaging window")
        return
    ys = probe["points"][1::2]
    rho0, g = run.case.get("physics", {}).get("rho0", 1000.0), run.case.get("physics", {}).get("gravity", 9.81)
    H = next((p.get("height") for p in run.case.get("probe", []) if p.get("type") == "impact_pressure"), None) or 0.6
    with ctx.figure("wall_profile", "Dam break: the plateau along the right wall, mean p* over 3.5 \u2264 t* \u2264 5.2 "
                    f"against the height y/H ({probe.get('name')} probe; {'; '.join(l for l, _ in series)}), and "
                    "Buchner's P1 plateau at y = 0.2 H.", size=(4.4, 3.4)) as fig:
        ax = fig.add_subplot(111)
        drawn = 0
        for label, r in series:
            v = [r.metric(f"{probe.get('name')}.p{k}_mean") for k in range(len(ys))]
            if all(x != x for x in v):  # all NaN
                continue
            ax.plot([x / (rho0 * g * H) for x in v], [y / H for y in ys], "o-", ms=3, lw=0.8, label=f"SPH, {label}")
            drawn += 1
        if not drawn:
            raise NotRun("no run with the wall probe's means")
        ax.plot([run.metric("plateau_pressure_star_data")], [0.2], "k*", ms=8, label="Buchner (2002) P1, plateau")
        ax.set_xlabel("mean p* over the plateau window")
        ax.set_ylabel("y / H")
        ax.legend(fontsize=6)
