"""The report's shared sections: title page lines, the summary of every check, the generic
part of each case section (setup, convergence, accuracy against cost), the stability map,
the performance table and the list of inputs."""
import datetime
import math
import os
import platform
import subprocess

from . import checks, maps, plots
from .document import cm, esc
from .data import Unreadable, read_json, shown


def fmt(v, spec=".4g"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "\u2014"
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return format(v, spec)
    return str(v)


def machine():
    model, cores = "unknown CPU", os.cpu_count()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {cores} cores ({platform.machine()}, Linux {platform.release()})"


def git_commit(source_dir):
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=source_dir or ".", capture_output=True, text=True,
                             timeout=10)
        commit = out.stdout.strip() if out.returncode == 0 else "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=source_dir or ".",
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return commit + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def title_lines(runs, studies, source_dir):
    versions = sorted({r.summary.get("version", "?") for r in runs}) or ["no runs"]
    commits = sorted({r.summary.get("commit", "?") for r in runs})
    threads = sorted({r.summary.get("threads") for r in runs if r.summary.get("threads")})
    return [f"<b>nappe</b> version {esc(', '.join(versions))}",
            f"source commit (git rev-parse HEAD): {esc(git_commit(source_dir))}",
            f"commits the runs were made with: {esc(', '.join(commits) or 'none')}",
            f"date: {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}",
            f"machine: {esc(machine())}",
            f"threads per run: {esc(', '.join(str(t) for t in threads) or 'none')}",
            f"inputs: {len(studies)} studies, {len(runs)} run folders"]


def gci_of(studies, metric):
    """The grid convergence index of the finest triple (GCI_fine, %) and the observed order of
    `metric` from the first dx study that has it, in words; for an error metric (x_error) those of
    the quantity it measures (x, or x_axis, x_star, ...)."""
    base = metric[:-len("_error")] if metric.endswith("_error") else None
    for s in studies:
        try:
            conv = ((s.convergence or {}).get("metrics", {}) or {})
        except Unreadable:  # the study's own convergence section says so
            continue
        names = [metric] + ([m for m in conv if m == base or m.startswith(f"{base}_")] if base else [])
        for name in names:
            for e in conv.get(name, []):
                g = e.get("gci")
                if not g:
                    continue
                gci = g.get("gci_fine")
                what = "" if name == metric else f"{name}: "
                order = f"observed order p = {fmt(g.get('p'), '.3g')}"
                return (f"{what}GCI {100 * gci:.3g} %, {order} ({g.get('type')})" if gci is not None
                        else f"{what}{g.get('type')}, {order}")
    return "\u2014"


def checks_table(rep, sec, contexts):
    """Targets and coarse checks, apart (checks.py)."""
    return checks.checks_table(rep, sec, contexts, gci_of)


def case_generic(ctx):
    """Setup drawing, convergence plots with the GCI table, accuracy against cost."""
    run = ctx.primary
    if run is None:
        ctx.not_run("setup drawing", "no run of this case (the setup is drawn from a run's resolved case.toml)")
    else:
        with ctx.figure("setup", f"Setup: {run.describe()}", size=(6.6, 3.0)) as fig:
            plots.setup_figure(fig, run, boundaries=ctx.options.get("user", False))
    return run


def case_convergence(ctx):
    dx_studies = [s for s in ctx.studies if s.convergence and s.convergence.get("metrics")]
    if not dx_studies:
        ctx.not_run("convergence over \u0394", "no dx study of this case has been run")
        return
    for s in dx_studies:
        rows = [["metric", "variant", "\u0394 (fine..coarse)", "type", "observed order p", "\u03c6_ext (Richardson)",
                 "GCI fine", "GCI coarse", "GCI 2-3", "asympt. ratio", "warnings"]]
        wanted = s.data.get("convergence_metrics") or list(s.convergence["metrics"])
        for metric in wanted:
            entries = s.convergence["metrics"].get(metric, [])
            variant = f"scheme of the study's runs ({s.runs()[0].variant() if s.runs() else '?'})"
            with ctx.figure(f"convergence_{s.name}_{metric}",
                            f"Convergence: {ctx.name}, {metric} against \u0394 ({s.name}; groups: "
                            f"{', '.join(e['group'] or 'all' for e in entries)}; {variant}). Dotted: Richardson "
                            "extrapolation; right: slopes fitted by least squares.", size=(6.6, 2.8)) as fig:
                plots.convergence_figure(fig, s, metric, entries)
            for e in entries:
                g = e.get("gci")
                if not g:
                    rows.append([metric, e["group"] or "all", "", "", "", "", "", "", "", "", e.get("note", "")])
                    continue
                pct = lambda v: fmt(None if v is None else 100 * v, ".3g") + (" %" if v is not None else "")
                rows.append([metric, e["group"] or "all", ", ".join(f"{h:g}" for h in g["h"]), g["type"],
                             fmt(g["p"], ".3g"), fmt(g["phi_ext"], ".6g"), pct(g["gci_fine"]), pct(g["gci_coarse"]),
                             pct(g["gci_23"]), fmt(g["asymptotic_ratio"], ".3g"), "; ".join(g.get("warnings", []))])
        ctx.text(f"<b>Grid convergence index (GCI) of {esc(s.name)}</b> (Roache; Celik et al. 2008 for unequal "
                 "ratios; safety factor F<sub>s</sub> = 1.25): the observed order of convergence p from the three finest "
                 "spacings, the Richardson extrapolation \u03c6_ext, and the GCI, an error band on the finest (GCI fine) "
                 "and the coarser (GCI coarse) value in per cent of it.")
        ctx.table(rows, widths=[2.4 * cm, 2.0 * cm, 1.9 * cm, 1.4 * cm, 0.9 * cm, 1.5 * cm, 1.3 * cm, 1.3 * cm,
                                1.3 * cm, 1.1 * cm, 2.8 * cm])


def case_cost(ctx):
    studies = [s for s in ctx.studies if s.mode == "sweep" and s.error.get("metric")]
    if not studies:
        ctx.not_run("accuracy against cost", "no study of this case with an error metric has been run")
        return
    for s in studies:
        runs = s.runs()
        threads = sorted({r.summary.get("threads") for r in runs})
        with ctx.figure(f"cost_{s.name}", f"Accuracy against cost: {ctx.name}, {s.name}: |{s.error.get('metric')}| "
                        f"against wall seconds, one curve per variant ({', '.join(s.axis_parameters())}), points "
                        f"labelled by \u0394; threads per run {threads}; ringed: the Pareto front.") as fig:
            front = plots.work_precision_figure(fig, s)
            ctx.text(f"{esc(s.name)}: the Pareto front (cheapest for its accuracy) holds "
                     f"{esc(', '.join(sorted(set(front))))}.")


def stability_maps(rep, sec, studies):
    """The maps where methods fail (reports/nappe_report/maps.py), then the critical CFL of the
    still tank beside the dam break's impact."""
    found = [s for s in studies if maps.is_map(s)]
    if not found:
        rep.not_run(sec, "stability maps", "no map_* study (validation/*/study_map_*.toml) has been run")
    for s in found:
        fixed = ", ".join(f"{k} = {fmt(v, 'g')}" for k, v in (s.data.get("fixed") or {}).items())
        ax_r, ax_c = s.data["axes"]
        rows = len(ax_r["values"])
        with rep.figure(sec, f"map_{s.name}", f"Stability map {esc(s.name)} ({esc(s.case_name)}; {esc(fixed)}): the "
                        f"outcome verdict of each run ({esc(ax_r['parameter'])} against {esc(ax_c['parameter'])}), "
                        f"with the time it was first seen; dashed blue: the paper's choice; thick black: the boundary "
                        f"between stable and failed cells.", size=(6.6, 1.3 + 0.34 * rows)) as fig:
            maps.map_figure(fig, s)
        rep.text(sec, f"<b>{esc(s.name)}</b>: {esc(maps.sentence(s))}")
        rep.table(sec, maps.table(s), widths=[3.6 * cm, 2.6 * cm, 2.6 * cm, 1.9 * cm, 3.6 * cm, 3.6 * cm])
    crit = [s for s in studies if s.mode == "critical_cfl"]
    if crit:
        rep.text(sec, "<b>Critical CFL numbers</b> (largest stable CFL by bisection): the still tank beside the dam "
                      "break's impact (criteria: run = the tank study's own criteria; outcome = the run's outcome "
                      "verdict).")
        rep.table(sec, maps.cfl_comparison(crit), widths=[4.2 * cm, 2.8 * cm, 3.6 * cm, 1.7 * cm, 1.8 * cm, 1.8 * cm,
                                                          1.4 * cm])


def stability(rep, sec, studies):
    crit = [s for s in studies if s.mode == "critical_cfl"]
    if not crit:
        rep.not_run(sec, "stability map", "no study with mode = \"critical_cfl\" has been run")
        return
    for s in crit:
        c = s.critical or {}
        fixed = ", ".join(f"{k} = {fmt(v, 'g')}" for k, v in (s.data.get("fixed") or {}).items())
        if c.get("criteria") == "outcome":
            fails = (f"a trial fails on the run's outcome verdict (blew_up, leaked, penetrated, lost, energy_growth, "
                     f"clumped, noisy), or when |\u03c1/\u03c1<sub>0</sub> - 1| exceeds {c.get('max_density_deviation')}")
        else:
            fails = (f"a trial fails when it blows up, loses a particle, lets one into a wall, lets "
                     f"|\u03c1/\u03c1<sub>0</sub> - 1| exceed {c.get('max_density_deviation')}, or lets the kinetic energy "
                     f"grow (second half over first half of the run above {c.get('energy_growth')})")
        rep.text(sec, f"<b>{esc(s.name)}</b> ({esc(s.case_name)}; {esc(fixed)}): bisection of "
                      f"the CFL number between {c.get('low')} and {c.get('high')} to within {c.get('tolerance')}; "
                      f"{fails}.")
        with rep.figure(sec, f"stability_{s.name}", f"Stability map: {s.case_name}, {s.name}, "
                        f"\u0394 = {fmt((s.data.get('fixed') or {}).get('discretisation.dx'), 'g')} m, variants over "
                        f"{', '.join(s.axis_parameters()) or 'nothing'} (the rest as in the case file): trial outcome "
                        f"per variant and CFL.", size=(6.6, 0.9 + 0.28 * len(c.get('variants', [])))) as fig:
            plots.stability_map_figure(fig, s)
        rows = [["variant", "critical CFL (largest stable)", "smallest failing", "failure mode", "trials", "note"]]
        for v in c.get("variants", []):
            rows.append([v["label"] or "default", fmt(v.get("critical_cfl")), fmt(v.get("failing_cfl")),
                         fmt(v.get("failure_mode")), str(len(v.get("trials", []))), v.get("note", "")])
        rep.table(sec, rows, widths=[4.5 * cm, 2.6 * cm, 2.2 * cm, 2.2 * cm, 1.2 * cm, 5.2 * cm])


def performance_targets(rep, sec, bench):
    """The performance issue's figures against their targets (bench/run_benchmarks.py), and the
    cost per particle update against the particle count."""
    m = bench.get("machine", {})
    rep.text(sec, f"bench/run_benchmarks.py, {esc(m.get('date', ''))}, commit {esc(m.get('commit', '?'))}, "
                  f"{esc(m.get('cpu', ''))}, {esc(m.get('cores', '?'))} cores, load {fmt(m.get('load_average_at_start'), '.1f')} "
                  "at the start (timings on this machine vary by ~30 %; ratios are measured in one run):")
    names = {"updates_per_cpu_second": "particle updates per CPU-second (dam break, ~1e5 fluid, 2 threads)",
             "thread_speedup": "speed-up 1 → 2 threads", "weir_main_job_wall_seconds": "weir 1 cm, t = 1 s, wall s",
             "scaling_spread": "cost per update 1e4 → 1e6: max/min - 1", "bytes_per_particle": "peak RSS / particle (B)",
             "pysph_ratio": "PySPH dam_break_2d wall / nappe wall (2 threads)"}
    rows = [["figure", "measured", "target", "met"]]
    for k, v in bench["verdicts"].items():
        rows.append([names.get(k, k), fmt(v.get("value"), ".3g"), ("≥ " if v.get("better") == "higher" else "≤ ")
                     + fmt(v.get("target"), ".3g"), {True: "yes", False: "MISS", None: "not measured"}[v.get("met")]])
    rep.table(sec, rows, widths=[8 * cm, 3 * cm, 3 * cm, 2.5 * cm])
    sc = bench.get("scaling") or []
    if sc:
        with rep.figure(sec, "performance_scaling", "Cost per particle update (CPU seconds per fluid particle per RHS "
                        "evaluation) and memory per particle against the number of particles: PySPH's dam-break "
                        "geometry (bench/dam_break_pysph.toml), ~40 RK4 steps, 2 threads.") as fig:
            ax1, ax2 = fig.add_subplot(121), fig.add_subplot(122)
            n = [p["particles"] for p in sc]
            ax1.semilogx(n, [1e9 * p["cpu_seconds_per_update"] for p in sc], "o-")
            ax1.set_xlabel("particles (fluid + wall)")
            ax1.set_ylabel("CPU ns per particle update")
            ax1.set_ylim(bottom=0)
            ax2.semilogx(n, [p["bytes_per_particle"] for p in sc], "o-")
            ax2.axhline(400, color="k", ls="--", lw=0.7, label="target 400 B")
            ax2.set_xlabel("particles (fluid + wall)")
            ax2.set_ylabel("peak RSS / particle (B)")
            ax2.legend(fontsize=6)


def performance(rep, sec, contexts, studies, bench_files):
    if bench_files is not None:  # None: the report of a user's runs, not of the solver (nappe report)
        solver_benchmarks(rep, sec, bench_files)
    run_throughput(rep, sec, contexts, studies)


def solver_benchmarks(rep, sec, bench_files):
    bench = next((read_json(p) for p in bench_files if p and os.path.exists(p)), None)
    if bench and bench.get("verdicts"):
        performance_targets(rep, sec, bench)
    else:
        rep.not_run(sec, "performance figures", "no bench/results.json (run /usr/bin/python3 bench/run_benchmarks.py)")
    if bench and bench.get("benchmarks"):
        ctx = bench.get("context", {})
        rep.text(sec, f"Micro-benchmarks (bench/results.json, Google Benchmark; {esc(ctx.get('date', ''))}, "
                      f"{esc(ctx.get('num_cpus', '?'))} CPUs at {esc(ctx.get('mhz_per_cpu', '?'))} MHz):")
        rows = [["benchmark", "real time", "CPU time", "iterations", "counters"]]
        for b in bench["benchmarks"]:
            counters = {k: v for k, v in b.items() if k not in ("name", "run_name", "run_type", "repetitions",
                        "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
                        "family_index", "per_family_instance_index", "aggregate_name", "aggregate_unit")}
            rows.append([b.get("name"), f"{fmt(b.get('real_time'))} {b.get('time_unit', '')}",
                         f"{fmt(b.get('cpu_time'))} {b.get('time_unit', '')}", fmt(b.get("iterations")),
                         ", ".join(f"{k} {fmt(v, '.3g')}" for k, v in counters.items())])
        rep.table(sec, rows, widths=[5 * cm, 2.2 * cm, 2.2 * cm, 1.8 * cm, 6.6 * cm])
    else:
        rep.not_run(sec, "micro-benchmark table", "no bench/results.json (run nappe_bench with "
                    "--benchmark_out=bench/results.json --benchmark_out_format=json)")


def run_throughput(rep, sec, contexts, studies):
    rows = [["case / study", "\u0394 (m)", "fluid + wall", "steps", "wall s", "CPU s", "threads",
             "updates / CPU s", "peak RSS"]]
    seen = set()
    candidates = [(c.name, c.primary) for c in contexts if c.primary]
    for s in studies:
        runs = [r for r in s.runs() if r.status == "completed"]
        if runs:
            candidates.append((s.name, max(runs, key=lambda r: r.summary.get("particles", {}).get("fluid", 0))))
    for name, r in candidates:
        if r.folder in seen:
            continue
        seen.add(r.folder)
        p, sm = r.summary.get("particles", {}), r.summary
        rows.append([name, f"{r.dx:g}", f"{p.get('fluid', 0)} + {p.get('wall', 0)}", fmt(sm.get("steps")),
                     fmt(sm.get("wall_seconds"), ".3g"), fmt(sm.get("cpu_seconds"), ".3g"), fmt(sm.get("threads")),
                     fmt(sm.get("updates_per_cpu_second"), ".3g"), f"{sm.get('peak_rss_bytes', 0) / 2**20:.0f} MiB"])
    rep.text(sec, "Throughput of the runs (the representative run of each case and the largest run of each study); "
                  "an update is one fluid particle through one right-hand-side evaluation.")
    if len(rows) > 1:
        rep.table(sec, rows, widths=[4.4 * cm, 1.3 * cm, 2.2 * cm, 1.3 * cm, 1.3 * cm, 1.3 * cm, 1.2 * cm, 2.2 * cm,
                                     1.6 * cm])
    else:
        rep.not_run(sec, "run throughput table", "no completed run")


def inputs(rep, sec, studies, runs):
    rows = [["study", "case", "mode", "runs", "reused", "elapsed s", "sum of run wall s", "folder"]]
    for s in studies:
        d = s.data
        rows.append([s.name, s.case_name, s.mode, str(len(s.rows)), fmt(d.get("reused")), fmt(d.get("elapsed_seconds"), ".3g"),
                     fmt(d.get("sum_run_wall_seconds"), ".3g"), shown(s.folder)])
    rep.table(sec, rows, widths=[4 * cm, 2.6 * cm, 1.6 * cm, 1 * cm, 1.1 * cm, 1.4 * cm, 1.8 * cm, 4.3 * cm])
    loose = [["run folder", "case", "status", "\u0394", "t_end", "scheme"]]
    for r in runs:
        loose.append([shown(r.folder), r.case_name, r.status, f"{r.dx:g}", fmt(r.summary.get("t_end"), "g"), r.variant()])
    if len(loose) > 1:
        rep.text(sec, "Run folders given directly (not through a study):")
        rep.table(sec, loose, widths=[6.5 * cm, 2.4 * cm, 1.5 * cm, 1.2 * cm, 1.1 * cm, 5.1 * cm])


def skipped(rep, sec, entries):
    """What `nappe report` was given and did not read, and why (gather.py)."""
    if not entries:
        rep.text(sec, "Nothing given was skipped.")
        return
    rep.text(sec, f"<b>Skipped</b> ({len(entries)}): given, or named by a study, and not read.")
    rep.table(sec, [["path", "why"]] + [[e["path"], e["why"]] for e in entries], widths=[5 * cm, 11.8 * cm])
