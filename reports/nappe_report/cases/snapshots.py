"""A series of snapshots at chosen times, particles coloured by pressure, solids drawn
(shared by the dam-break and weir modules; not a case)."""
import numpy as np

from ..document import NotRun
from ..plots import draw_scene, scatter_snapshot

TITLE = None


def snapshot_series(fig, run, times, xlim=None, ylim=None, ncols=2, field="pressure", scale=1e-3, unit="kPa"):
    snaps = run.snapshots()
    if not snaps:
        raise NotRun("no snapshot in the run folder")
    picked = []
    for t in times:
        ts, path = min(snaps, key=lambda s: abs(s[0] - t))
        if abs(ts - t) <= 0.02 + 0.05 * t and (ts, path) not in picked:
            picked.append((ts, path))
    if not picked:
        raise NotRun(f"no snapshot near the times {times}")
    from ..data import read_vtp
    data = [read_vtp(p) for _, p in picked]
    vmax = max(np.percentile(d[field][d["kind"] == 0] * scale, 99) for d in data)
    nrows = (len(data) + ncols - 1) // ncols
    # Size the figure to the panels: equal aspect, so the height follows the shown region.
    pts = np.concatenate([d["points"][d["kind"] == 0] for d in data])
    x0, x1 = xlim or (pts[:, 0].min(), pts[:, 0].max())
    y0, y1 = ylim or (pts[:, 1].min(), pts[:, 1].max())
    m = 0.03 * max(x1 - x0, y1 - y0)
    xlim, ylim = xlim or (x0 - m, x1 + m), ylim or (y0 - m, y1 + m)
    x0, x1, y0, y1 = *xlim, *ylim
    panel_w = 5.6 / ncols
    fig.set_size_inches(6.6, 0.5 + nrows * (0.35 + panel_w * (y1 - y0) / max(x1 - x0, 1e-9)))
    for k, (d, (ts, _)) in enumerate(zip(data, picked)):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        sc = scatter_snapshot(ax, d, field=field, scale=scale, vmin=0, vmax=vmax, walls=False)
        draw_scene(ax, run.case, water=False, probes=False)
        ax.set_aspect("equal")
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_title(f"t = {ts:.3g} s", fontsize=7)
        ax.tick_params(labelsize=6)
    fig.colorbar(sc, ax=fig.axes, label=f"{field} ({unit})", shrink=0.6)
    return [ts for ts, _ in picked]
