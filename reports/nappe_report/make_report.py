"""Renders verification-report.pdf from run folders and study folders (files only).

    make_report.py --studies DIR [--studies DIR ...] [--runs DIR ...] --source SRC
                   --out verification-report.pdf [--manifest manifest.json] [--bench FILE ...]
                   [--reference DIR ...]
    make_report.py PATH... --out FILE.pdf [--manifest FILE.json] [--nappe-version V]   (`nappe report`)

--studies: folders holding study folders (study.json; `nappe study --out`), --runs: folders
holding run folders (summary.json; e.g. build/runs-ctest), --source: the source tree (case
folders with their reference data; git commit), --bench: Google Benchmark JSON files
(bench/results.json; the first that exists is used). The manifest lists every section and
figure with its status (ok / not run / failed) and size, and the page count.

Sections: title page; summary of every check; one section per case (setup drawing, the case
module's figures from nappe_report/cases/<case>.py, convergence over Δ with the GCI table,
accuracy against cost); stability (critical CFL); stability maps (map_* studies: the outcome of
each run per pair of method and stress); performance; inputs. Missing inputs make a
section say "not run", an unreadable file (reader.py) "not readable"; nothing stops the report.

With PATHs (run folders, study folders or folders of them; `nappe report`): a report of those
alone, of any case (gather.py): it prints what it read and what it skipped, and why; a section
per case found, each with its run's outcome, checks and cost (run_parts.py) and its studies'
sweep tables and accuracy-against-cost charts (study_parts.py); nothing readable: exit 2, no PDF.
"""
import argparse
import json
import os
import sys

from . import cases, maps, run_parts, sections, study_parts
from .context import CaseContext
from .data import Unreadable, discover, shown
from .document import Report
from .gather import gather

# The source tree: reports/nappe_report/make_report.py -> the top of the repository.
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def arguments(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*", help="run folders, study folders or folders of them (`nappe report`): "
                    "a report of these alone, of any case, saying what was read and skipped")
    ap.add_argument("--studies", action="append", default=[])
    ap.add_argument("--runs", action="append", default=[])
    ap.add_argument("--source", default=SOURCE)
    ap.add_argument("--bench", action="append", default=[])
    ap.add_argument("--reference", action="append", default=[])
    ap.add_argument("--out", default="verification-report.pdf")
    ap.add_argument("--manifest", default=None)
    ap.add_argument("--title", default=None)
    ap.add_argument("--nappe-version", default=None, help="with PATHs: runs of another nappe version are skipped")
    ap.add_argument("--fv-run", default=None, help="a `nappe fv` run folder of the weir: SPH against FV figures")
    ap.add_argument("--fv-run-long", default=None,
                    help="a `nappe fv` weir run to 10 s: against the longest SPH weir run (reservoir pressure at 10 s)")
    ap.add_argument("--fv-steady-run", default=None,
                    help="a `nappe fv` run of one steady-weir head: its point on the rating chart")
    a = ap.parse_args(argv)
    if a.paths and (a.studies or a.runs):
        ap.error("give PATHs or --studies/--runs, not both")
    return a


def nightly_inputs(a):
    """(studies, loose runs, case names) of --studies/--runs: every bundled case has its section."""
    studies, loose = discover(a.studies, a.runs)
    # Loose run folders count only for the project's cases (build/runs-ctest also holds the
    # reliability tests' scratch runs).
    def is_case(name):
        return name in cases.KNOWN or any(os.path.exists(os.path.join(a.source, top, name, "case.toml"))
                                          for top in ("verification", "validation"))
    # FV run folders (`nappe fv`, method "fv-vof") are not SPH runs of the case: the weir's
    # comparison takes them through --fv-run / --fv-run-long.
    loose = [r for r in loose if is_case(r.case_name) and not str(r.summary.get("method", "")).startswith("fv")]
    return studies, loose, list(cases.KNOWN)


def case_sections(rep, a, names, all_runs, studies, user):
    """One section per case; with PATHs (user) also its run's and its studies' parts, and no
    subsection for what the inputs cannot fill."""
    contexts = []
    for k, name in enumerate(names, start=1):
        mod = cases.module_for(name)
        sec = rep.section(f"{k}. {getattr(mod, 'TITLE', None) or name} ({name})")
        ctx = CaseContext(rep, sec, name, [r for r in all_runs if r.case_name == name],
                          [s for s in studies if s.case_name == name], a.source, a.reference,
                          {"fv_run": a.fv_run, "fv_run_long": a.fv_run_long, "fv_steady_run": a.fv_steady_run,
                           "user": user})
        contexts.append(ctx)
        if getattr(mod, "INTRO", None):
            ctx.text(mod.INTRO)
        if ctx.primary is None:
            ctx.text("<b>Not run</b>: no run folder or study of this case was found.")
        rep.guarded(sec, f"{name}: setup", sections.case_generic, ctx)
        rep.guarded(sec, f"{name}: case figures", mod.build, ctx)
        if user and ctx.primary is not None:
            ctx.section = rep.section(f"{k}.0 {name}: outcome, checks and cost of {shown(ctx.primary.folder)}", level=2)
            run_parts.build(ctx, cases.has_own_module(name))
        if not user or any(has(s, "convergence") for s in ctx.studies):
            ctx.section = rep.section(f"{k}.1 {name}: convergence over \u0394", level=2)
            rep.guarded(ctx.section, f"{name}: convergence", sections.case_convergence, ctx)
        if not user or any(has(s, "error") for s in ctx.studies):
            ctx.section = rep.section(f"{k}.2 {name}: accuracy against cost", level=2)
            rep.guarded(ctx.section, f"{name}: accuracy against cost", sections.case_cost, ctx)
        if user and ctx.studies:
            ctx.section = rep.section(f"{k}.3 {name}: the studies' runs", level=2)
            study_parts.build(ctx)
    return contexts


def has(study, part):
    """Whether a study has its convergence.json or an error metric; an unreadable one counts (its
    section says so)."""
    try:
        return bool(study.convergence) if part == "convergence" else bool(study.error.get("metric"))
    except Unreadable:
        return True


def is_map(study):
    try:
        return maps.is_map(study)
    except Unreadable:
        return False  # its axes are unreadable: said by the study's own parts


def closing_sections(rep, a, contexts, studies, loose, user):
    """Stability, stability maps, performance, inputs; with PATHs, the first two only when a study
    of theirs is among the inputs, and performance without the solver's own benchmark."""
    if not user or any(s.mode == "critical_cfl" for s in studies):
        sec = rep.section("Stability: critical CFL")
        rep.guarded(sec, "stability", sections.stability, rep, sec, studies)
    if not user or any(is_map(s) for s in studies):
        sec = rep.section("Stability maps: where methods fail")
        rep.guarded(sec, "stability maps", sections.stability_maps, rep, sec, studies)
    benches = None if user else (a.bench or [os.path.join(a.source, "bench", "results.json")])
    sec = rep.section("Performance")
    rep.guarded(sec, "performance", sections.performance, rep, sec, contexts, studies, benches)
    sec = rep.section("Inputs of this report")
    rep.guarded(sec, "inputs", sections.inputs, rep, sec, studies, loose)
    return sec


def main(argv=None):
    a = arguments(argv)
    user = bool(a.paths)
    if user:
        found = gather(a.paths, a.nappe_version)
        for line in found.lines():
            print(line)
        if not found.runs and not found.studies:
            print(f"nappe: error: report: nothing readable in {', '.join(a.paths)} (see 'skipped' above); "
                  "no report written", file=sys.stderr)
            return 2
        studies, loose = found.studies, found.runs
        names = list(dict.fromkeys([r.case_name for r in loose] + [s.case_name for s in studies]))
    else:
        studies, loose, names = nightly_inputs(a)
    all_runs, seen = [], set()
    for r in loose + [r for s in studies for r in s.runs()]:
        if r.folder not in seen:
            seen.add(r.folder)
            all_runs.append(r)
    names += sorted({r.case_name for r in all_runs} - set(names))
    title = a.title or ("nappe: report of " + ", ".join(names) if user else "nappe: verification and validation report")

    try:
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        rep = Report(os.path.splitext(os.path.abspath(a.out))[0] + "_figures")
    except OSError as e:
        print(f"nappe: error: {e.filename or a.out}: cannot write: {e.strerror or e}", file=sys.stderr)
        return 6
    rep.section("Title page", level=0)
    checks_sec = rep.section("Summary of the checks")
    contexts = case_sections(rep, a, names, all_runs, studies, user)
    rep.guarded(checks_sec, "summary of the checks", sections.checks_table, rep, checks_sec, contexts)
    inputs_sec = closing_sections(rep, a, contexts, studies, loose, user)
    if user:
        sections.skipped(rep, inputs_sec, found.skipped)

    try:
        pages = rep.render(a.out, title, sections.title_lines(all_runs, studies, a.source))
        manifest = rep.manifest(a.out)
        if user:
            manifest["inputs"] = {"read": found.read, "skipped": found.skipped}
        if a.manifest:
            with open(a.manifest, "w") as f:
                json.dump(manifest, f, indent=2)
    except OSError as e:  # a full disk, an unwritable folder: exit code 6, as the solver's outputs
        print(f"nappe: error: {e.filename or a.out}: cannot write: {e.strerror or e}", file=sys.stderr)
        return 6
    n_fig = sum(1 for s in manifest["sections"] for f in s["figures"] if f["status"] == "ok")
    n_missing = sum(1 for s in manifest["sections"] for f in s["figures"] if f["status"] != "ok")
    print(f"wrote {a.out}: {pages} pages, {n_fig} figures, {n_missing} not run, not readable or failed "
          f"({len(studies)} studies, {len(all_runs)} runs)")
    return 0
