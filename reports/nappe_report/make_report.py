"""Renders verification-report.pdf from run folders and study folders (files only).

    make_report.py --studies DIR [--studies DIR ...] [--runs DIR ...] --source SRC
                   --out verification-report.pdf [--manifest manifest.json] [--bench FILE ...]
                   [--reference DIR ...]

--studies: folders holding study folders (study.json; `nappe study --out`), --runs: folders
holding run folders (summary.json; e.g. build/runs-ctest), --source: the source tree (case
folders with their reference data; git commit), --bench: Google Benchmark JSON files
(bench/results.json; the first that exists is used). The manifest lists every section and
figure with its status (ok / not run / failed) and size, and the page count.

Sections: title page; summary of every check; one section per case (setup drawing, the case
module's figures from nappe_report/cases/<case>.py, convergence over Δ with the GCI table,
accuracy against cost); stability (critical CFL); stability maps (map_* studies: the outcome of
each run per pair of method and stress); performance; inputs. Missing inputs make a
section say "not run"; nothing missing stops the report.
"""
import argparse
import json
import os
import traceback

from . import cases, sections
from .context import CaseContext
from .data import discover
from .document import Report, esc

# The source tree: reports/nappe_report/make_report.py -> the top of the repository.
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def guarded(rep, section, what, fn, *args):
    """Runs one part of the report; an exception becomes a 'failed' entry, never a crash."""
    try:
        return fn(*args)
    except Exception as e:  # noqa: BLE001 - the report must always be written
        traceback.print_exc()
        section.figures.append({"name": what, "status": "failed", "reason": f"{type(e).__name__}: {e}", "bytes": 0})
        rep.text(section, f"<b>{esc(what)} failed</b>: {esc(type(e).__name__)}: {esc(e)}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--studies", action="append", default=[])
    ap.add_argument("--runs", action="append", default=[])
    ap.add_argument("--source", default=SOURCE)
    ap.add_argument("--bench", action="append", default=[])
    ap.add_argument("--reference", action="append", default=[])
    ap.add_argument("--out", default="verification-report.pdf")
    ap.add_argument("--manifest", default=None)
    ap.add_argument("--title", default="nappe: verification and validation report")
    ap.add_argument("--fv-run", default=None, help="a `nappe fv` run folder of the weir: SPH against FV figures")
    ap.add_argument("--fv-run-long", default=None,
                    help="a `nappe fv` weir run to 10 s: against the longest SPH weir run (reservoir pressure at 10 s)")
    ap.add_argument("--fv-steady-run", default=None,
                    help="a `nappe fv` run of one steady-weir head: its point on the rating chart")
    a = ap.parse_args(argv)

    studies, loose = discover(a.studies, a.runs)
    # Loose run folders count only for the project's cases (build/runs-ctest also holds the
    # reliability tests' scratch runs).
    def is_case(name):
        return name in cases.KNOWN or any(os.path.exists(os.path.join(a.source, top, name, "case.toml"))
                                          for top in ("verification", "validation"))
    # FV run folders (`nappe fv`, method "fv-vof") are not SPH runs of the case: the weir's
    # comparison takes them through --fv-run / --fv-run-long.
    loose = [r for r in loose if is_case(r.case_name) and not str(r.summary.get("method", "")).startswith("fv")]
    all_runs, seen = [], set()
    for r in loose + [r for s in studies for r in s.runs()]:
        if r.folder not in seen:
            seen.add(r.folder)
            all_runs.append(r)
    names = list(cases.KNOWN)
    names += sorted({r.case_name for r in all_runs} - set(names))

    out_dir = os.path.dirname(os.path.abspath(a.out))
    os.makedirs(out_dir, exist_ok=True)
    rep = Report(os.path.splitext(os.path.abspath(a.out))[0] + "_figures")
    rep.section("Title page", level=0)
    checks_sec = rep.section("Summary of the checks")

    contexts = []
    for k, name in enumerate(names, start=1):
        mod = cases.module_for(name)
        sec = rep.section(f"{k}. {getattr(mod, 'TITLE', None) or name} ({name})")
        ctx = CaseContext(rep, sec, name, [r for r in all_runs if r.case_name == name],
                          [s for s in studies if s.case_name == name], a.source, a.reference,
                          {"fv_run": a.fv_run, "fv_run_long": a.fv_run_long, "fv_steady_run": a.fv_steady_run})
        contexts.append(ctx)
        if getattr(mod, "INTRO", None):
            ctx.text(mod.INTRO)
        if ctx.primary is None:
            ctx.text("<b>Not run</b>: no run folder or study of this case was found.")
        guarded(rep, sec, f"{name}: setup", sections.case_generic, ctx)
        guarded(rep, sec, f"{name}: case figures", mod.build, ctx)
        ctx.section = rep.section(f"{k}.1 {name}: convergence over \u0394", level=2)
        guarded(rep, ctx.section, f"{name}: convergence", sections.case_convergence, ctx)
        ctx.section = rep.section(f"{k}.2 {name}: accuracy against cost", level=2)
        guarded(rep, ctx.section, f"{name}: accuracy against cost", sections.case_cost, ctx)

    guarded(rep, checks_sec, "summary of the checks", sections.checks_table, rep, checks_sec, contexts)
    sec = rep.section("Stability: critical CFL")
    guarded(rep, sec, "stability", sections.stability, rep, sec, studies)
    sec = rep.section("Stability maps: where methods fail")
    guarded(rep, sec, "stability maps", sections.stability_maps, rep, sec, studies)
    benches = a.bench or [os.path.join(a.source, "bench", "results.json")]
    sec = rep.section("Performance")
    guarded(rep, sec, "performance", sections.performance, rep, sec, contexts, studies, benches)
    sec = rep.section("Inputs of this report")
    guarded(rep, sec, "inputs", sections.inputs, rep, sec, studies, loose)

    pages = rep.render(a.out, a.title, sections.title_lines(all_runs, studies, a.source))
    manifest = rep.manifest(a.out)
    if a.manifest:
        with open(a.manifest, "w") as f:
            json.dump(manifest, f, indent=2)
    n_fig = sum(1 for s in manifest["sections"] for f in s["figures"] if f["status"] == "ok")
    n_missing = sum(1 for s in manifest["sections"] for f in s["figures"] if f["status"] != "ok")
    print(f"wrote {a.out}: {pages} pages, {n_fig} figures, {n_missing} not run or failed "
          f"({len(studies)} studies, {len(all_runs)} runs)")
    return 0

