"""Figures every case shares: the setup drawing (from the resolved case.toml), particle
snapshots, convergence over Δ with fitted slopes, accuracy against cost (work-precision with
the Pareto front), and the critical-CFL stability map."""
import math

import matplotlib
import numpy as np
from matplotlib.patches import Circle, Polygon, Rectangle

from .document import NotRun

OUTCOME_COLOURS = {"stable": "#2e8b57", "blew_up": "#c0392b", "lost": "#8e44ad", "penetrated": "#e67e22",
                   "leaked": "#922b21", "noisy": "#f4d03f", "clumped": "#a9cce3", "energy_growth": "#f39c12",
                   "stalled": "#5d6d7e", "crashed": "#34495e",
                   "density": "#2980b9", "energy": "#f1c40f", "error": "#7f8c8d", "pending": "#bdc3c7"}


def draw_boundaries(ax, case):
    """The open boundaries ([[boundary]] rect: inlets, outlets, sinks) of a resolved case.toml, green."""
    for b in case.get("boundary", []):
        if isinstance(b.get("rect"), list) and len(b["rect"]) == 4:
            x0, y0, x1, y1 = b["rect"]
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fc="#2e8b57", alpha=0.25, ec="#1e5e3a", hatch="//",
                                   lw=0.8, zorder=4))
            ax.annotate(f"{b.get('name', '?')} ({b.get('type', '?')})", ((x0 + x1) / 2, y1), fontsize=6,
                        color="#1e5e3a", ha="center", xytext=(0, 2), textcoords="offset points")


def draw_scene(ax, case, water=True, probes=True, solid_colour="#9e9e9e"):
    """Solids (grey), water at t = 0 (blue), probes (red) of a resolved case.toml dict."""
    for s in case.get("solid", []):
        if "polygon" in s:
            ax.add_patch(Polygon(s["polygon"], closed=True, fc=solid_colour, ec="k", lw=0.6, zorder=3))
    if water:
        for w in case.get("water", []):
            if "circle" in w:
                cx, cy, r = w["circle"]
                ax.add_patch(Circle((cx, cy), r, fc="#7fb3e6", ec="#1f5f9f", lw=0.6, alpha=0.8))
            elif "polygon" in w:
                ax.add_patch(Polygon(w["polygon"], closed=True, fc="#7fb3e6", ec="#1f5f9f", lw=0.6, alpha=0.8))
    if probes:
        for p in case.get("probe", []):
            pts = []
            if isinstance(p.get("point"), list) and len(p["point"]) == 2:
                pts.append(p["point"])
            if isinstance(p.get("points"), list):
                v = p["points"]
                pts += [v[k:k + 2] for k in range(0, len(v) - 1, 2)]
            for x, y in pts:
                ax.plot(x, y, "o", color="#c0392b", ms=3, zorder=5)
            if isinstance(p.get("region"), list) and len(p["region"]) == 4:
                x0, y0, x1, y1 = p["region"]
                ax.add_patch(Rectangle((x0, y0), x1 - x0, max(y1 - y0, 1e-3), fill=False, ec="#c0392b", ls="--", lw=0.8))
            for key in ("section_x", "gauge_x"):
                if isinstance(p.get(key), (int, float)):
                    ax.axvline(p[key], color="#c0392b", ls=":", lw=0.8)
                    ax.annotate(f"{p['name']}.{key}", (p[key], 0), fontsize=6, color="#c0392b", rotation=90,
                                xytext=(2, 2), textcoords="offset points")


def setup_figure(fig, run, boundaries=False):
    """The scene of a run's case.toml; with `boundaries` (nappe report) its open boundaries too."""
    case = run.case
    if not case:
        raise NotRun("the run folder has no case.toml")
    ax = fig.add_subplot(111)
    draw_scene(ax, case)
    if boundaries:
        draw_boundaries(ax, case)
    ax.autoscale_view()
    if "domain" in case and "box" in case["domain"]:
        x0, y0, x1, y1 = case["domain"]["box"]
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="0.6", ls="--", lw=0.6))
    ax.relim()
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"setup of {case.get('name', '?')}: solids (grey), water at t = 0 (blue), probes (red)"
                 + (", open boundaries (green)" if boundaries and case.get("boundary") else ""))


def scatter_snapshot(ax, snap, field="pressure", scale=1.0, vmin=None, vmax=None, size=None, walls=True):
    """Particles of one snapshot, fluid coloured by `field` (x scale); wall particles grey."""
    xy, kind = snap["points"], snap["kind"]
    fluid = kind == 0
    n = max(1, fluid.sum())
    s = size if size else max(0.2, min(6.0, 4000.0 / n))
    if walls:
        ax.scatter(xy[~fluid, 0], xy[~fluid, 1], s=s * 0.6, c="0.55", lw=0, zorder=1)
    return ax.scatter(xy[fluid, 0], xy[fluid, 1], s=s, c=snap[field][fluid] * scale, cmap="viridis",
                      vmin=vmin, vmax=vmax, lw=0, zorder=2)


def convergence_figure(fig, study, metric, entries):
    """Left: the metric against Δ per group, with φ_ext. Right: |φ - φ_ext| against Δ (log-log)
    with the fitted slope and reference slopes 1 and 2."""
    ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
    drawn = False
    for k, e in enumerate(entries):
        pts = [(p["dx"], p["value"]) for p in e["points"] if p["value"] is not None and p["status"] == "completed"]
        if not pts:
            continue
        pts.sort()
        dx, v = np.array(pts).T
        label = e["group"] or "all runs"
        line, = ax1.plot(dx, v, "o-", label=label)
        g = e.get("gci")
        if g and g.get("phi_ext") is not None:
            ax1.axhline(g["phi_ext"], color=line.get_color(), ls=":", lw=0.8)
            ref, ref_name = g["phi_ext"], "\u03c6_ext"
        else:
            ref, ref_name = v[0], "finest"
        err = np.abs(v - ref)
        ok = err > 0
        if ok.sum() >= 1:
            p = e.get("fitted_order")
            tag = f"{label}: fitted order {p:.2f}" if p is not None else label
            ax2.loglog(dx[ok], err[ok], "o-", color=line.get_color(), label=f"{tag} (vs {ref_name})")
            drawn = True
    if not drawn:
        raise NotRun(f"no completed spacings with a value of {metric}")
    runs = study.runs()
    exact = runs[0].metric(f"{metric}_exact") if runs else math.nan
    if not math.isnan(exact):  # the probe also reports the exact value: show it
        ax1.axhline(exact, color="k", lw=0.8, label="exact")
    x = np.array(ax2.get_xlim())
    y0 = ax2.get_ylim()[0] * 3
    for order, ls in ((1, "--"), (2, "-.")):
        ax2.loglog(x, y0 * (x / x[0]) ** order, color="0.5", ls=ls, lw=0.7, label=f"order {order}")
    ax1.set_xscale("log")
    ax1.set_xlabel("\u0394 (m)")
    ax1.set_ylabel(metric)
    ax1.legend()
    ax2.set_xlabel("\u0394 (m)")
    ax2.set_ylabel(f"|{metric} - reference|")
    ax2.legend()
    ax1.set_title(f"{study.name}: {metric} against \u0394")
    ax2.set_title("distance to the extrapolated value")


def pareto(points):
    """Indices of the non-dominated (cost, error) points: nothing both cheaper and more accurate."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def work_precision_figure(fig, study, error_of=None, what=None, reference=None):
    """|error| against wall seconds, one curve per variant group, points labelled by Δ; the
    Pareto front over all points is ringed and joined. The error is the study's error metric
    (study.json's row error), or error_of(row) named `what` against `reference`."""
    metric = what or study.error.get("metric")
    if not metric:
        raise NotRun("the study names no error metric")
    error_of = error_of or (lambda row: row.get("error"))
    ax = fig.add_subplot(111)
    groups, pts, labels, failed = {}, [], [], []
    for row in study.rows:
        e, cost = error_of(row), (row.get("costs") or {}).get("wall_seconds")
        outcome = row.get("outcome") or ("stable" if row.get("status") == "completed" else row.get("status"))
        if outcome not in (None, "stable", "pending") and cost:
            failed.append((cost, None if e is None else abs(e), outcome))  # marked, not dropped
        if row.get("status") != "completed" or e is None or not cost:
            continue
        groups.setdefault(row.get("group") or "all runs", []).append((cost, abs(e), row.get("dx", math.nan)))
    if not groups:
        raise NotRun(f"no completed runs with {metric}")
    cmap = matplotlib.colormaps["tab20" if len(groups) > 10 else "tab10"]
    for k, (g, p) in enumerate(groups.items()):
        p.sort()
        c, e, d = np.array(p).T
        e = np.maximum(e, 1e-16)
        line, = ax.loglog(c, e, "-", marker="osD^v<>ph*"[k % 10], label=g, ms=4, color=cmap(k % cmap.N))
        for ci, ei, di in zip(c, e, d):
            ax.annotate(f"\u0394={di:g}", (ci, ei), fontsize=6, xytext=(3, 3), textcoords="offset points",
                        color=line.get_color())
            pts.append((ci, ei))
            labels.append(g)
    mark_failed_runs(ax, failed, max(e for _, e in pts))
    front = pareto(pts)
    fc, fe = np.array([pts[i] for i in front]).T
    ax.step(fc, fe, where="post", color="k", lw=0.8, ls="--", label="Pareto front")
    ax.scatter(fc, fe, s=60, facecolors="none", edgecolors="k", lw=0.9, zorder=5)
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel(f"|{(None if what else study.error.get('label')) or metric}|")
    ax.set_title(f"{study.name}: accuracy against cost (reference: {reference or study.error.get('reference', '?')})")
    if len(groups) > 4:
        ax.legend(fontsize=5.5, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.legend(fontsize=6)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    return [labels[i] for i in front]


def mark_failed_runs(ax, failed, top):
    """Runs whose outcome verdict is not stable (stability/outcome.hpp): a red cross at their
    cost and error, or at the top of the axis (above every error) when they have no error."""
    for k, (cost, e, outcome) in enumerate(failed):
        y = e if e is not None else 2.0 * top
        ax.scatter([cost], [max(y, 1e-16)], marker="x", s=40, color="#c0392b", lw=1.2, zorder=6,
                   label="outcome not stable" if k == 0 else None)
        ax.annotate(outcome, (cost, max(y, 1e-16)), fontsize=5.5, color="#c0392b", xytext=(3, -7),
                    textcoords="offset points")


def stability_map_figure(fig, study):
    """Variant (rows) against CFL (x), each trial coloured by its outcome; the critical CFL (the
    largest stable value tried) is marked with a bar."""
    crit = (study.critical or {}).get("variants", [])
    if not crit:
        raise NotRun("no critical_cfl.json")
    ax = fig.add_subplot(111)
    seen = set()
    for k, v in enumerate(crit):
        for t in v["trials"]:
            o = t["outcome"]
            ax.scatter(t["cfl"], k, s=28, color=OUTCOME_COLOURS.get(o, "k"), label=o if o not in seen else None,
                       zorder=3, edgecolors="k", lw=0.3)
            seen.add(o)
        if v.get("critical_cfl") is not None:
            ax.plot([v["critical_cfl"]] * 2, [k - 0.35, k + 0.35], color="k", lw=1.5)
            ax.annotate(f"{v['critical_cfl']:.3g} ({v.get('failure_mode') or 'stable'})", (v["critical_cfl"], k),
                        xytext=(4, 5), textcoords="offset points", fontsize=6)
    ax.set_yticks(range(len(crit)))
    ax.set_yticklabels([v["label"] or "default" for v in crit], fontsize=6)
    ax.set_xlabel("CFL number C_n (\u0394t = C_n min(h/c, h/|u|))")
    ax.set_title(f"{study.name}: outcome of each trial; bar: critical CFL (largest stable) and the failure mode above it")
    ax.legend(fontsize=6, loc="lower center", bbox_to_anchor=(0.5, 1.08), ncol=8, frameon=False)
    ax.grid(True, axis="x", which="both", lw=0.3, alpha=0.5)
    ax.set_ylim(-0.7, len(crit) - 0.3)
