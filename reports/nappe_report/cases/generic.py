"""Any case without its own module: the global observables of its representative run."""
import numpy as np

TITLE = None  # the case name is used
INTRO = "No case-specific figures: the global observables of the representative run."


def build(ctx):
    run = ctx.primary_or_not_run("observables")
    if run is None:
        return
    with ctx.figure("globals", f"Global observables: {run.describe()}") as fig:
        pr = run.probes
        ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
        ax1.plot(pr["t"], pr["kinetic_energy"], label="kinetic")
        ax1.plot(pr["t"], pr["potential_energy"] - pr["potential_energy"][0], label="potential - initial")
        ax1.set_xlabel("t (s)")
        ax1.set_ylabel("energy (J/m)")
        ax1.legend()
        ax2.plot(pr["t"], 100 * np.asarray(pr["max_density_deviation"]))
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("max |\u03c1/\u03c1\u2080 - 1| (%)")
