"""Elliptical drop (Monaghan 1994): the particles at t_end against the exact ellipse, and the
semi-major axis error b/b_exact - 1 against time for every run of the convergence study."""
import numpy as np

from ..context import column
from ..document import NotRun

TITLE = "Elliptical drop (Monaghan 1994)"
INTRO = ("A free water disc of radius R = 1 m under the pure strain u = -A\u2080x, v = A\u2080y "
         "(A\u2080 = 100 s\u207b\u00b9), no gravity, stays an ellipse whose semi-axes follow an ODE solved "
         "with GSL; at t = 0.0076 s, b = 1.9445 m and a = 0.5143 m.")


def build(ctx):
    run = ctx.primary_or_not_run("shape against the exact ellipse", "semi-major axis error against time")
    if run is None:
        return
    with ctx.figure("shape", f"Elliptical drop at t = {run.summary.get('t_end', 0):g} s: particles (coloured by "
                    f"pressure) against the exact ellipse (black) and the ellipse of the particles' second moments "
                    f"(red dashed). {run.describe()}.", size=(6.6, 3.8)) as fig:
        snaps = run.snapshots()
        if not snaps:
            raise NotRun("no snapshot in the run folder")
        snap = run.snapshot_near(snaps[-1][0])
        ax = fig.add_subplot(121)
        from ..plots import scatter_snapshot
        sc = scatter_snapshot(ax, snap, scale=1e-6, walls=False)
        fig.colorbar(sc, ax=ax, label="p (MPa)", shrink=0.8)
        th = np.linspace(0, 2 * np.pi, 400)
        a, b = run.metric("semi_minor_axis_exact"), run.metric("semi_major_axis_exact")
        am, bm = run.metric("semi_minor_axis"), run.metric("semi_major_axis")
        ax.plot(a * np.cos(th), b * np.sin(th), "k-", lw=0.8, label="exact")
        ax.plot(am * np.cos(th), bm * np.sin(th), "r--", lw=0.8, label="particles")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend(fontsize=6, loc="lower right")
        ax.set_title(f"a = {am:.4f} (exact {a:.4f}), b = {bm:.4f} (exact {b:.4f}) m")
        # the upper tip, where the error of b shows
        ax2 = fig.add_subplot(122)
        tip = snap["points"][:, 1] > 0.8 * b
        ax2.scatter(snap["points"][tip, 0], snap["points"][tip, 1], s=6, c="#1f77b4", lw=0)
        ax2.plot(a * np.cos(th), b * np.sin(th), "k-", lw=0.8)
        ax2.plot(am * np.cos(th), bm * np.sin(th), "r--", lw=0.8)
        ax2.set_xlim(-0.6 * a, 0.6 * a)
        ax2.set_ylim(0.8 * b, 1.03 * max(b, bm))
        ax2.set_title("the upper tip (y > 0.8 b)")
        ax2.set_xlabel("x (m)")

    series, study = ctx.series_runs("dx")
    where = f"runs of {study.name}" if study else run.describe()
    with ctx.figure("error", f"Elliptical drop: semi-major axis error b/b_exact - 1 against time ({where}; "
                    f"each line states \u0394 and the variant).") as fig:
        ax = fig.add_subplot(111)
        drawn = 0
        for label, r in series:
            b, be, t = column(r.probes, "b"), column(r.probes, "b_exact"), r.probes.get("t")
            if b is None or be is None:
                continue
            ax.plot(t * 1e3, 100 * (b / be - 1), label=label)
            drawn += 1
        if not drawn:
            raise NotRun("no probes.csv with the ellipse_axes columns")
        ax.axhspan(-1, 1, color="#2e8b57", alpha=0.08, label="\u00b11 % (the case's check)")
        ax.set_xlabel("t (ms)")
        ax.set_ylabel("b / b_exact - 1 (%)")
        ax.legend(fontsize=6)
        ax.grid(True, lw=0.3, alpha=0.5)
