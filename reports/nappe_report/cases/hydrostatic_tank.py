"""Hydrostatic tank: the pressure profile against rho0 g (eta - y), the drift of the pressure
error and of the speed over time per wall treatment, the four walls at two spacings (table and
a still-water snapshot per wall), and the wall x density table."""
import math

import numpy as np

from ..context import column
from ..document import NotRun
from ..sections import fmt

TITLE = "Hydrostatic tank"
INTRO = ("Water at rest, depth H = 0.6 m, in a tank 1 m wide with walls left, right and below: p = "
         "\u03c1\u2080 g (\u03b7 - y), \u03b7 half a spacing above the top fluid row. The paper judges its "
         "reservoir hydrostatic after 10 s.")


def eta_of(run):
    """Effective free surface: the top fluid row of the first snapshot plus \u0394/2."""
    snaps = run.snapshots()
    if not snaps:
        raise NotRun("no snapshot in the run folder")
    s0 = run.snapshot_near(snaps[0][0])
    return s0["points"][s0["kind"] == 0, 1].max() + 0.5 * run.dx




def metric_cells(m):
    """A study row's tank metrics as table cells: L2 and near-wall pressure error, max speed,
    wall gap, penetrated, lost."""
    return [fmt(m.get("pressure_l2_error"), ".3g"), fmt(m.get("near_wall_pressure_rms"), ".3g"),
            fmt(m.get("max_speed"), ".3g"), fmt(m.get("wall_gap"), ".3g"), fmt(m.get("penetrated"), "g"),
            fmt(m.get("lost"), "g")]


def walls_by_dx(ctx, rho0, g):
    """The walls issue's claim, measured: the four walls at two spacings (a study sweeping wall
    and dx: its table), and the still water at the end of the run, one panel per wall (finest
    spacing), coloured by the pressure error."""
    studies = [s for s in ctx.studies_with("wall") if "dx" in s.axis_parameters()]
    if not studies:
        ctx.not_run("wall x spacing table", "no study sweeping wall and dx has been run")
        ctx.not_run("still water per wall", "no study sweeping wall and dx has been run")
        return
    s = studies[0]
    runs = [(row, s.run_of(row)) for row in s.rows]
    # The walls in the solver's order (its default first), as its runs list them.
    walls = next((r.family("wall") for _, r in runs if r is not None and r.family("wall")), None) or \
        list(dict.fromkeys(row["inputs"].get("wall") for row, _ in runs))  # runs older than scheme_families
    default_wall = walls[0] if walls else ""
    rows = [["wall", "Δ (m)", "H/Δ", "status", "L2 p error", "near-wall rms", "max speed (m/s)",
             "wall gap / Δ", "penetrated", "lost"]]
    for row, r in sorted(runs, key=lambda x: (walls.index(x[0]["inputs"].get("wall", default_wall))
                                               if x[0]["inputs"].get("wall", default_wall) in walls else 9,
                                               -float(x[0]["inputs"].get("dx", 0) or 0))):
        m = row.get("metrics", {})
        dx = r.dx if r else float(row["inputs"].get("dx", math.nan))
        rows.append([row["inputs"].get("wall"), fmt(dx, "g"), fmt(0.6 / dx, ".0f"), row.get("status"),
                     *metric_cells(m)])
    ctx.text(f"The four walls at two spacings ({s.name}; errors over ρ₀ g H; max speed after t = 1 s, "
             "target below 0.01 √(gH) = 0.024 m/s for the hybrid wall):")
    ctx.table(rows)
    finest = {}
    for row, r in runs:
        w = row["inputs"].get("wall")
        if r is not None and r.snapshots() and (w not in finest or r.dx < finest[w].dx):
            finest[w] = r
    shown = [w for w in walls if w in finest]
    with ctx.figure("still_water_per_wall", "Still water at the end of the run per wall treatment "
                    f"({s.name}, finest Δ of the study: "
                    f"{', '.join(f'{w} {finest[w].dx:g} m' for w in shown)}; t_end = "
                    f"{finest[shown[0]].summary.get('t_end', 0) if shown else 0:g} s): fluid particles coloured by "
                    "(p - ρ₀ g (η - y)) / (ρ₀ g H), wall particles grey.",
                    size=(6.6, 4.4)) as fig:
        if not shown:
            raise NotRun("no run of the study wrote a snapshot")
        lim = 0.0
        data = []
        for w in shown:
            r = finest[w]
            snap = r.snapshot_near(r.snapshots()[-1][0])
            eta = eta_of(r)
            err = (snap["pressure"] - rho0 * g * (eta - snap["points"][:, 1])) / (rho0 * g * 0.6)
            f = snap["kind"] == 0
            lim = max(lim, np.percentile(np.abs(err[f]), 99))
            data.append((w, r, snap, err))
        for k, (w, r, snap, err) in enumerate(data):
            ax = fig.add_subplot(2, 2, k + 1)
            xy, f = snap["points"], snap["kind"] == 0
            size = max(0.3, min(4.0, 2500.0 / max(1, f.sum())))
            ax.scatter(xy[~f, 0], xy[~f, 1], s=size * 0.5, c="0.6", lw=0)
            sc = ax.scatter(xy[f, 0], xy[f, 1], s=size, c=100 * err[f], cmap="coolwarm", vmin=-100 * lim,
                            vmax=100 * lim, lw=0)
            ax.set_aspect("equal")
            ax.set_xlim(-0.12, 1.12)
            ax.set_ylim(-0.12, 0.7)
            ax.set_title(f"{w}: L2 {100 * r.metric('pressure_l2_error'):.2g} %, max speed "
                         f"{r.metric('max_speed'):.2g} m/s", fontsize=7)
            ax.tick_params(labelsize=6)
        fig.colorbar(sc, ax=fig.axes, label="pressure error (% of ρ₀ g H)", shrink=0.7)


STILL_COLUMNS = [("max_speed", "max speed"), ("rms_speed", "u_rms(t_end)"), ("rms_speed_mean", "mean u_rms"),
                 ("rms_speed_coarse_mean", "mean u_c (0.1 m boxes)"), ("kinetic_energy_decay_rate", "d ln k/dt (1/s)"),
                 ("kinetic_energy_share_interior", "k share interior")]


def still_water(ctx, g, H=0.6):
    """Still water against the spacing (issue 15): the rms speed u_rms (all particles) and the
    coarse rms speed u_c (momentum of 0.1 m boxes) against time per H/dx, over sqrt(g H), and
    the still-water measures of the convergence study's rows (the max speed as information)."""
    studies = [s for s in ctx.studies_with("dx") if len(s.axis_parameters()) == 1]
    studies.sort(key=lambda s: s.name != "hydrostatic_tank_convergence")
    runs = [(row, s.run_of(row)) for s in studies[:1] for row in s.rows]
    runs = [(row, r) for row, r in runs if r is not None and column(r.probes, "rms_speed") is not None]
    if not runs:
        ctx.not_run("still water against the spacing", "no dx study of the tank with the still_water probe has run")
        return
    scale = math.sqrt(g * H)
    with ctx.figure("still_water", f"Hydrostatic tank, still water against the spacing ({studies[0].name}): rms "
                    "speed of all fluid particles u_rms (solid) and of the momentum of 0.1 m boxes u_c (dashed), "
                    "over √(gH), against time after the settling.") as fig:
        ax = fig.add_subplot(111)
        for row, r in sorted(runs, key=lambda x: -x[1].dx):
            t = r.probes.get("t")
            line, = ax.semilogy(t, np.maximum(column(r.probes, "rms_speed") / scale, 1e-9), lw=0.9,
                                label=f"H/Δ = {H / r.dx:.0f}")
            uc = column(r.probes, "rms_speed_coarse")
            if uc is not None:
                ax.semilogy(t, np.maximum(uc / scale, 1e-9), lw=0.8, ls="--", color=line.get_color())
        ax.set_xlabel("t (s)")
        ax.set_ylabel("rms speed / √(gH)")
        ax.legend(fontsize=6)
    rows = [["H/Δ", "status", *[label + " (m/s)" if "speed" in key else label for key, label in STILL_COLUMNS]]]
    for row, r in sorted(runs, key=lambda x: -x[1].dx):
        m = row.get("metrics", {})
        rows.append([fmt(H / r.dx, ".0f"), row.get("status"), *[fmt(m.get(key), ".3g") for key, _ in STILL_COLUMNS]])
    ctx.text("Still-water measures against the spacing (means over t ≥ 1 s; k = u_rms²/2 per unit mass; "
             "the maximum speed is information, not the gate):")
    ctx.table(rows)


def build(ctx):
    run = ctx.primary_or_not_run("pressure profile", "drift per wall", "wall x density table")
    if run is None:
        return
    phys = run.case.get("physics", {})
    rho0, g = phys.get("rho0", 1000.0), phys.get("gravity", 9.81)
    with ctx.figure("pressure_profile", f"Hydrostatic tank at t = {run.summary.get('t_end', 0):g} s: particle "
                    f"pressure against height, and \u03c1\u2080 g (\u03b7 - y). {run.describe()}.") as fig:
        eta = eta_of(run)
        snap = run.snapshot_near(run.snapshots()[-1][0])
        y, p, kind = snap["points"][:, 1], snap["pressure"], snap["kind"]
        H = eta - 0.5 * run.dx - y[kind == 0].min() + run.dx  # about the water depth
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        yy = np.linspace(min(y.min(), 0), eta, 50)
        ax1.plot(p[kind == 0] / 1e3, y[kind == 0], ".", ms=2, label="fluid")
        w = (kind > 0) & (p != 0)  # wall particles that see fluid (the others carry p = 0)
        ax1.plot(p[w] / 1e3, y[w], "x", ms=2, color="0.5", label="wall (interface, dummy)")
        ax1.plot(rho0 * g * (eta - yy) / 1e3, yy, "k-", lw=0.8, label="\u03c1\u2080 g (\u03b7 - y)")
        ax1.set_xlabel("p (kPa)")
        ax1.set_ylabel("y (m)")
        ax1.legend(fontsize=6)
        f = kind == 0
        ax2.plot(100 * (p[f] - rho0 * g * (eta - y[f])) / (rho0 * g * H), y[f], ".", ms=2)
        ax2.axvline(0, color="k", lw=0.6)
        ax2.set_xlabel("(p - \u03c1\u2080 g (\u03b7 - y)) / (\u03c1\u2080 g H) (%)")
        ax2.set_title(f"pressure_l2_error = {100 * run.metric('pressure_l2_error'):.3g} %")

    series, study = ctx.series_runs("wall", prefer="hydrostatic_tank_long")
    where = f"{study.name}: " if study else ""
    with ctx.figure("drift", f"Hydrostatic tank, drift per wall treatment ({where}"
                    f"{'; '.join(sorted({f'Δ = {r.dx:g} m' for _, r in series}))}, density treatment as "
                    "labelled): pressure error and largest speed against time.") as fig:
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        if len(series) > 6:  # a wall x density study: the paper's density treatment only
            series = [(label, r) for label, r in series if r.scheme("density") == "rusanov"]
        drawn = 0
        for label, r in series:
            e, v, t = column(r.probes, "pressure_l2_error"), column(r.probes, "max_speed"), r.probes.get("t")
            if e is None or t is None:
                continue
            tag = f"{r.scheme('wall')}/{r.scheme('density')}" + ("" if r.status == "completed" else f" ({r.status})")
            line, = ax1.plot(t, 100 * e, label=tag, lw=0.9)
            if v is not None:
                ax2.semilogy(t, np.maximum(v, 1e-6), color=line.get_color(), lw=0.9)
            drawn += 1
        if not drawn:
            raise NotRun("no probes.csv with the hydrostatic probe's columns")
        H = 0.6
        ax2.axhline(0.01 * math.sqrt(g * H), color="k", ls="--", lw=0.7, label="0.01 \u221a(gH)")
        ax1.set_xlabel("t (s)")
        ax1.set_ylabel("L2 pressure error / (\u03c1\u2080 g H) (%)")
        ax1.legend(fontsize=6)
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("largest fluid speed (m/s)")
        ax2.legend(fontsize=6)

    walls_by_dx(ctx, rho0, g)
    still_water(ctx, g)

    walls = [s for s in ctx.studies_with("wall") if "density" in s.axis_parameters()]
    if not walls:
        ctx.not_run("wall x density table", "no study sweeping wall and density has been run")
        return
    s = walls[0]
    rows = [["wall", "density", "status", "L2 p error", "near-wall rms", "max speed (m/s)", "wall gap / \u0394",
             "penetrated", "lost"]]
    for row in s.rows:
        m = row.get("metrics", {})
        rows.append([row["inputs"].get("wall"), row["inputs"].get("density"), row.get("status"),
                     *metric_cells(m)])
    r0 = s.runs()[0] if s.runs() else None
    ctx.text(f"Wall \u00d7 density treatment ({s.name}; \u0394 = {r0.dx if r0 else '?'} m, t_end = "
             f"{r0.summary.get('t_end') if r0 else '?'} s):")
    ctx.table(rows)
