"""The parts of `nappe report` for a study of any case, from study.json and convergence.json:
the sweep table (one row per run: its label, how it ended, its metrics and cost) and an
accuracy-against-cost chart for each of the study's metrics that has a reference: the exact
value the probe reports beside it (<metric>_exact), else the Richardson extrapolation of its
group (convergence.json phi_ext). The study's own error metric has its chart in the case
section already (sections.case_cost); the convergence plots and the GCI table too."""
import math

from . import plots
from .document import cm
from .sections import fmt

MAX_METRICS = 5  # metric columns of the sweep table


def sweep_table(ctx, study):
    metrics = [m for m in (study.data.get("metrics") or [])][:MAX_METRICS]
    rows = [["run", "status", "outcome", "\u0394 (m)", *metrics, "wall s", "CPU s"]]
    for row in study.rows:
        costs, values = row.get("costs") or {}, row.get("metrics") or {}
        missing = study.missing.get(row.get("label", "?"))
        rows.append([row.get("label", "?"), "skipped: " + missing if missing else row.get("status", "?"),
                     row.get("outcome", ""), fmt(row.get("dx"), "g"), *[fmt(values.get(m), ".4g") for m in metrics],
                     fmt(costs.get("wall_seconds"), ".3g"), fmt(costs.get("cpu_seconds"), ".3g")])
    more = len(study.data.get("metrics") or []) - len(metrics)
    ctx.text(f"<b>Sweep table of {study.name}</b> ({study.mode} over {', '.join(study.axis_parameters()) or '-'}; "
             f"{len(study.rows)} runs{f'; {more} more metrics in study.csv' if more > 0 else ''}):")
    fixed = 16.8 - 2.8 - 1.8 - 1.6 - 1.2 - 2.4
    ctx.table(rows, widths=[2.8 * cm, 1.8 * cm, 1.6 * cm, 1.2 * cm, *[fixed / max(len(metrics), 1) * cm] * len(metrics),
                            1.2 * cm, 1.2 * cm])


def references(study, metric):
    """(what the reference is, {group: value}) for `metric`, or None: the exact value the runs
    report (<metric>_exact), else the Richardson extrapolation per group (convergence.json)."""
    runs = study.runs()
    exact = runs[0].metric(f"{metric}_exact") if runs else math.nan
    if isinstance(exact, (int, float)) and math.isfinite(exact):
        return "exact", {None: exact}
    conv = ((study.convergence or {}).get("metrics") or {}).get(metric) or []
    ext = {e.get("group") or "": (e.get("gci") or {}).get("phi_ext") for e in conv}
    ext = {g: v for g, v in ext.items() if isinstance(v, (int, float)) and math.isfinite(v)}
    return ("Richardson extrapolation \u03c6_ext", ext) if ext else None


def cost_charts(ctx, study):
    """Accuracy against cost of every metric of the study with a reference (not its error metric)."""
    drawn = 0
    for metric in study.data.get("metrics") or []:
        if metric == study.error.get("metric"):
            continue
        ref = references(study, metric)
        if ref is None:
            continue
        what, values = ref

        def error_of(row, metric=metric, values=values):
            v = (row.get("metrics") or {}).get(metric)
            r = values.get(None, values.get(row.get("group") or ""))
            return None if v is None or r is None else v - r

        with ctx.figure(f"cost_{study.name}_{metric}", f"Accuracy against cost: {ctx.name}, {study.name}: "
                        f"|{metric} - reference| against wall seconds (reference: {what}), one curve per variant, "
                        "points labelled by \u0394; ringed: the Pareto front.") as fig:
            plots.work_precision_figure(fig, study, error_of=error_of, what=f"{metric} - reference", reference=what)
        drawn += 1
    return drawn


def build(ctx):
    """Every study of the case: its sweep table and its accuracy-against-cost charts."""
    for s in ctx.studies:
        ctx.guarded(f"sweep table of {s.name}", sweep_table, ctx, s)
        if s.mode == "sweep":
            ctx.guarded(f"accuracy against cost of {s.name}", cost_charts, ctx, s)
