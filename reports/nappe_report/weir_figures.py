"""The main job's figures: one PNG per snapshot of a weir run (particles coloured by
pressure, the flume and the plate drawn), and q(t), h0(t) and the rating curve against
Rehbock. Reads the run folder (snapshots, rating.csv, rehbock_curve.csv, summary.json,
case.toml) and the paper's figures (validation/weir/paper.toml).

    /usr/bin/python3 reports/weir_figures.py runs/weir     # writes runs/weir/figures/*.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .data import Run, read_csv, read_vtp  # noqa: E402
from .plots import draw_scene, scatter_snapshot  # noqa: E402
from .weir_data import paper_figures, rehbock_curve, weir_probe  # noqa: E402


def main(run_dir):
    run = Run(run_dir)
    out = os.path.join(run_dir, "figures")
    os.makedirs(out, exist_ok=True)
    dx = run.summary.get("dx", 0)
    written = []
    for t, path in run.snapshots():
        snap = read_vtp(path)
        fig, ax = plt.subplots(figsize=(10, 2.6))
        sc = scatter_snapshot(ax, snap, field="pressure", scale=1e-3, vmin=0, vmax=6.0, walls=False)
        draw_scene(ax, run.case, water=False, probes=False)
        ax.set_aspect("equal")
        ax.set_xlim(-0.05, 6.45)
        ax.set_ylim(-0.05, 0.85)
        ax.set_title(f"weir, t = {t:.2f} s, dx = {dx:g} m, {run.variant()}", fontsize=9)
        fig.colorbar(sc, ax=ax, label="p (kPa)", shrink=0.8)
        name = os.path.join(out, f"weir_t{t:.2f}.png")
        fig.savefig(name, dpi=110, bbox_inches="tight")
        plt.close(fig)
        written.append(name)
    rating = read_csv(run.file("rating.csv") or "")
    if rating:
        paper, q_ref = paper_figures(), weir_probe(run.case).get("q_reference")
        sph, t_paper = paper.get("sph", {}), paper.get("t", 1.0)
        fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(12, 3.4))
        a1.plot(rating["t"], rating["q"], label="q, section integral")
        a1.plot(rating["t"], rating["q_rehbock"], "--", label="Rehbock at the measured h0")
        if q_ref is not None and "h0" in sph:
            a1.axhline(q_ref, color="k", lw=0.6, ls=":", label=f"Rehbock at h0 = {sph['h0']:g} m (paper)")
        a1.set_xlabel("t (s)"); a1.set_ylabel("q (m²/s)"); a1.legend(fontsize=7)
        a2.plot(rating["t"], rating["h0"], label="gauge")
        a2.plot(rating["t"], rating["h0_volume"], label="reservoir volume")
        if "h0" in sph:
            a2.axhline(sph["h0"], color="k", lw=0.6, ls=":", label=f"paper, t = {t_paper:g} s")
        a2.set_xlabel("t (s)"); a2.set_ylabel("h0 (m)"); a2.legend(fontsize=7)
        after = rating["t"] >= 0.3
        a3.plot(rating["h0"][after], rating["q"][after], ".", ms=3, label="SPH, t ≥ 0.3 s")
        curve = rehbock_curve(run)
        if curve is not None:
            a3.plot(*curve, "k-", lw=0.8, label="Rehbock")
        if "h0" in sph and "q" in sph:
            a3.plot([sph["h0"]], [sph["q"]], "rs", label="paper SPH")
        a3.set_xlabel("h0 (m)"); a3.set_ylabel("q (m²/s)"); a3.legend(fontsize=7)
        fig.suptitle(f"weir: discharge and head, dx = {dx:g} m, {run.variant()}", fontsize=9)
        fig.tight_layout()
        name = os.path.join(out, "weir_discharge.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        written.append(name)
    for name in written:
        print(f"  figure {name}")
    if not written:
        print(f"weir_figures: nothing to draw in {run_dir}", file=sys.stderr)
        return 1
    return 0



def cli(argv=None):
    """weir_figures.py RUN_DIR: the usage on stderr and 2 without exactly one argument."""
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    return main(argv[0])
