"""The parts of `nappe report` for one run, read from its files only, for any case: the outcome
and stability verdict, the checks of its [[check]] tables and its metrics (summary.json), the
cost (wall, CPU, updates per CPU-second, the phases); and for a case without its own module the
probes' time series (probes.csv) and the snapshots at its snapshot times."""
import math

from .cases.snapshots import snapshot_series
from .checks import FAIL, FAIL_UNGATED, PASS
from .document import NotRun, cm, esc
from .sections import fmt

MAX_PANELS = 8  # columns of one probe drawn in one figure


def outcome(ctx, run):
    """How the run ended (status), the outcome verdict and each detector's first sighting."""
    sm = run.summary
    oc = sm.get("outcome") or {}
    verdict = oc.get("verdict", "not recorded")
    ended = run.status + (f" ({sm['stop_cause']})" if sm.get("stop_cause") else "")
    steady = {True: f"; steady at t = {fmt(sm.get('t_steady'), '.4g')} s", False: "; not steady by t_end",
              None: ""}[sm.get("steady")]
    ctx.text(f"<b>Outcome of {esc(run.case_name)}</b>: the run {esc(ended)}; stability verdict <b>{esc(verdict)}</b> "
             f"(solver/stability: the most severe detector that fired){esc(steady)}.")
    if sm.get("diagnosis"):
        ctx.text(f"Diagnosis: {esc(sm['diagnosis'])}")
    for w in sm.get("warnings") or []:
        ctx.text(f"<b>Warning</b>: {esc(w)}")
    rows = [["detector", "first seen: t (s)", "x (m)", "y (m)", "particle", "value"]]
    for name, seen in (oc.get("first_seen") or {}).items():
        if isinstance(seen, dict):
            rows.append([name, fmt(seen.get("t"), ".4g"), fmt(seen.get("x"), ".3g"), fmt(seen.get("y"), ".3g"),
                         fmt(seen.get("particle")), fmt(seen.get("value"), ".3g")])
    if len(rows) > 1:
        ctx.table(rows, widths=[3.2 * cm, 2.6 * cm, 2 * cm, 2 * cm, 2 * cm, 2.4 * cm])
    elif oc:
        ctx.text("No detector fired.")


def checks(ctx, run):
    """The checks summary.json evaluated: the [[check]] tables of the run's case.toml."""
    entries = run.summary.get("checks") or []
    if entries:
        rows = [["check", "label", "value", "bound", "result"]]
        for c in entries:
            result = PASS if c.get("pass") else FAIL if c.get("gated", True) else FAIL_UNGATED
            rows.append([c.get("name", "?"), c.get("label", ""), fmt(c.get("value"), ".4g"),
                         fmt(c.get("tolerance")), result])
        n_pass = sum(1 for c in entries if c.get("pass"))
        ctx.text(f"<b>Checks</b> ([[check]] tables of the case, evaluated by the solver): {n_pass} of {len(entries)} "
                 "pass.")
        ctx.table(rows, widths=[3.4 * cm, 7.2 * cm, 1.8 * cm, 2.4 * cm, 2.2 * cm])
    else:
        ctx.not_run("checks", "the case declares no [[check]] that applies to this run")


def metrics(ctx, run):
    """Every metric of summary.json, in two columns."""
    metrics = run.summary.get("metrics") or {}
    if metrics:
        rows = [["metric", "value", "metric", "value"]]
        items = sorted(metrics.items())
        half = (len(items) + 1) // 2
        for left, right in zip(items[:half], items[half:] + [("", None)]):
            rows.append([left[0], fmt(left[1], ".5g"), right[0], fmt(right[1], ".5g") if right[0] else ""])
        ctx.text(f"<b>Metrics</b> (summary.json, {len(metrics)}):")
        ctx.table(rows, widths=[5.2 * cm, 3.3 * cm, 5.2 * cm, 3.3 * cm])


def cost(ctx, run):
    """Wall, CPU, updates per CPU-second and the phases."""
    sm, p = run.summary, run.summary.get("particles") or {}
    ctx.text(f"<b>Cost</b>: {fmt(sm.get('wall_seconds'), '.3g')} s wall, {fmt(sm.get('cpu_seconds'), '.3g')} s CPU on "
             f"{fmt(sm.get('threads'))} threads; {fmt(p.get('fluid'))} fluid + {fmt(p.get('wall'))} wall particles, "
             f"{fmt(sm.get('steps'))} steps, {fmt(sm.get('updates_per_cpu_second'), '.3g')} particle updates per "
             f"CPU-second (an update: one fluid particle through one right-hand side), peak memory "
             f"{fmt((sm.get('peak_rss_bytes') or math.nan) / 2**20, '.0f')} MiB.")
    phases = sm.get("phases") or {}
    seconds, share = phases.get("seconds") or {}, phases.get("share") or {}
    if not seconds:
        ctx.not_run("phases", "summary.json has no phases")
        return
    rows = [["phase", "wall s", "share"]]
    for name, s in sorted(seconds.items(), key=lambda kv: -(kv[1] or 0)):
        rows.append([name, fmt(s, ".3g"), fmt(None if share.get(name) is None else 100 * share[name], ".1f") + " %"])
    ctx.table(rows, widths=[5 * cm, 2.5 * cm, 2.5 * cm])


def probe_series(ctx, run):
    """One figure per probe of probes.csv: each of its columns against t."""
    pr = run.probes
    if "t" not in pr:
        ctx.not_run("probe time series", "no probes.csv (or no column t) in the run folder")
        return
    probes = {}
    for col in pr:
        if "." in col and not isinstance(pr[col], list):
            probes.setdefault(col.split(".", 1)[0], []).append(col)
    if not probes:
        ctx.not_run("probe time series", "probes.csv has no probe column (<probe>.<quantity>)")
    for name, cols in probes.items():
        shown_cols = cols[:MAX_PANELS]
        more = f"; {len(cols) - len(shown_cols)} more columns in probes.csv" if len(cols) > len(shown_cols) else ""
        ncols = 1 if len(shown_cols) == 1 else 2
        nrows = (len(shown_cols) + ncols - 1) // ncols
        with ctx.figure(f"probe_{name}", f"Probe {name}: its columns of probes.csv against t ({run.describe()}){more}.",
                        size=(6.6 if ncols == 2 else 4.4, 0.6 + 1.5 * nrows)) as fig:
            for k, col in enumerate(shown_cols):
                ax = fig.add_subplot(nrows, ncols, k + 1)
                ax.plot(pr["t"], pr[col], lw=0.8)
                ax.set_title(col, fontsize=7)
                ax.tick_params(labelsize=6)
                if k >= len(shown_cols) - ncols:
                    ax.set_xlabel("t (s)")


def snapshots(ctx, run):
    """The snapshots at the case's snapshot times (time.snapshot_times), else four of the run's."""
    times = (run.case.get("time") or {}).get("snapshot_times") or []
    if not times:
        snaps = run.snapshots()
        times = [snaps[k][0] for k in sorted({round(i * (len(snaps) - 1) / 3) for i in range(4)})] if snaps else []
    if not times:
        ctx.not_run("snapshots", "no snapshot in the run folder (time.snapshot_times, time.snapshot_interval)")
        return
    with ctx.figure("snapshots", f"Snapshots: {run.describe()}; fluid particles coloured by pressure, solids grey.",
                    size=(6.6, 6.0)) as fig:
        if not snapshot_series(fig, run, times):
            raise NotRun("no snapshot near the snapshot times")


def build(ctx, own_module):
    """The run parts of the case's representative run; probes and snapshots when the case has no
    module of its own (`own_module` False): a case module draws its own."""
    run = ctx.primary
    if run is None:
        return
    for part in ((outcome, checks, metrics, cost) + (() if own_module else (probe_series, snapshots))):
        ctx.guarded(part.__name__.replace("_", " "), part, ctx, run)
