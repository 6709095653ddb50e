"""The summary page: every check a case file declares, in two lists that are never mixed.

Targets: the checks with profile = "target" (and the invariants, profile = "every") evaluated
on the run at the case's own spacing and end time (its case.toml's dx and t_end, its own
scheme), each pass, FAIL or not run; the headline counts these. Coarse checks: the checks
with profile = "fast" (and the invariants) evaluated on the fast test's run (fast_run). The profile is
read from the case file, never inferred from a run's spacing."""
import math

from .document import Markup, cm

PASS = Markup('<font color="#1e7b34"><b>pass</b></font>')
FAIL = Markup('<font color="#c0392b"><b>FAIL</b></font>')
FAIL_UNGATED = Markup('<font color="#c0392b"><b>FAIL</b></font> (known miss, not gated)')
NOT_RUN = Markup('<font color="#a04000">not run</font>')


def _same(a, b, rel=1e-6):
    return a is not None and b is not None and abs(a - b) <= rel * max(abs(a), abs(b))


def own_configuration(ctx):
    """(dx, t_end) the case file states."""
    cf = ctx.case_file
    return cf.get("discretisation", {}).get("dx"), cf.get("time", {}).get("t_end")


def own_wall(ctx):
    """The case's wall: its case file's scheme.wall, else the solver's default wall as the runs
    state it (the first of summary.json's scheme_families.wall); None when neither says (runs
    older than scheme_families): then no wall is preferred."""
    wall = ctx.case_file.get("scheme", {}).get("wall")
    if wall is None:
        wall = next((r.family("wall")[0] for r in ctx.runs if r.family("wall")), None)
    return wall


def target_run(ctx):
    """The completed run at the case's own dx and t_end with the case's own scheme, or None."""
    dx, t_end = own_configuration(ctx)
    own = [r for r in ctx.runs if r.status == "completed" and _same(r.dx, dx) and _same(r.summary.get("t_end"), t_end)]
    if not own:
        return None
    scheme = ctx.case_file.get("scheme", {})
    wall = own_wall(ctx)
    own.sort(key=lambda r: (r.scheme("wall") != wall, any(r.scheme(k) != v for k, v in scheme.items() if k != "wall")))
    return own[0]


def fast_run(ctx, target):
    """The run the coarse checks are read from: the fast test's. Among the case tests' runs (run
    folders that no study made, e.g. build/runs-ctest; those right under it first, not the
    reliability tests' scratch runs nested deeper), the case's wall at the closest spacing
    coarser than its own, the shortest of them (weir_coarse to 0.5 s, not weir_10s at the same
    spacing); where no case test runs coarser (the tank's fast test runs at the case's own
    spacing), the target run. Without case-test runs, study runs stand in (the closest coarser
    spacing); the run column names the run either way."""
    dx, _ = own_configuration(ctx)
    wall = own_wall(ctx)
    usable = [r for r in ctx.runs if r.status == "completed" and dx and (wall is None or r.scheme("wall") == wall)]
    tests = [r for r in usable if r.inputs is None]
    own = [r for r in tests if getattr(r, "top_level", True)]  # not the reliability tests' scratch runs
    pool = own or tests or usable
    coarser = [r for r in pool if r.dx > dx * (1 + 1e-6)]
    if coarser:
        return min(coarser, key=lambda r: (abs(math.log(r.dx / dx)), r.summary.get("t_end", 0)))
    return target


def declared(ctx, profiles):
    """The case file's checks whose profile is in `profiles`, in file order."""
    return [c for c in ctx.case_file.get("check", []) if c.get("profile") in profiles]


def evaluated(run, check):
    """The summary.json entry of `check` in `run` (matched by metric and label), or None."""
    if run is None:
        return None
    for c in run.summary.get("checks", []):
        if c.get("name") == check.get("metric") and c.get("label", "") == check.get("label", ""):
            return c
    return None


def verdict(entry):
    if entry is None:
        return NOT_RUN
    if entry.get("pass"):
        return PASS
    return FAIL if entry.get("gated", True) else FAIL_UNGATED


def bounds(check):
    if "reference" in check:
        tol = check.get("tolerance") or f"{check.get('rel_tolerance')} relative"
        return f"{check['reference']:g} \u00b1 {tol}"
    lo, hi = check.get("min"), check.get("max")
    return f"[{lo:g}, {hi:g}]" if lo is not None and hi is not None else (f"\u2265 {lo:g}" if lo is not None
                                                                         else f"\u2264 {hi:g}")


def run_text(run):
    return "\u2014" if run is None else f"\u0394 = {run.dx:g} m, t_end = {run.summary.get('t_end', math.nan):g} s, " \
                                         f"{run.scheme('wall')}"


def check_rows(contexts, profiles, pick_run, gci_of, counts):
    """Rows of one list; counts[verdict] += 1 per check."""
    rows = [["case", "check", "value", "bound", "result", "GCI (grid convergence index), observed order", "run"]]
    for ctx in contexts:
        checks = declared(ctx, profiles)
        run = pick_run(ctx)
        if not checks:
            rows.append([ctx.name, "(the case file declares none)", "", "", "", "", ""])
            continue
        for c in checks:
            wall_only = c.get("only_wall")
            e = evaluated(run, c)
            v = verdict(e)
            if e is None and run is not None and wall_only and run.scheme("wall") not in wall_only:
                note = f"not run (applies to {', '.join(wall_only)})"
            else:
                note = None
            counts[{PASS: "pass", FAIL: "fail", FAIL_UNGATED: "fail", NOT_RUN: "not run"}[v]] += 1
            value = "\u2014" if e is None or e.get("value") is None else format(e["value"], ".4g")
            rows.append([ctx.name, f"{c.get('metric')}: {c.get('label', '')}", value, bounds(c),
                         Markup(note) if note else v, gci_of(ctx.studies, c.get("metric")),
                         run_text(run) if run is not None else "no run at the case's own \u0394 and t_end"])
    return rows


def checks_table(rep, sec, contexts, gci_of):
    widths = [2.9 * cm, 5.5 * cm, 1.3 * cm, 1.7 * cm, 1.4 * cm, 2.6 * cm, 2.5 * cm]
    targets = {"pass": 0, "fail": 0, "not run": 0}
    rows = check_rows(contexts, ("target", "every"), target_run, gci_of, targets)
    n = sum(targets.values())
    rep.text(sec, f"<b>Targets: {targets['pass']} of {n} pass, {targets['fail']} fail, {targets['not run']} not run.</b> "
                  "Every check with profile \"target\" (the case's figure of merit at its own spacing) or \"every\" "
                  "(an invariant) in the case files, evaluated on the run at the case's own \u0394 and end time with its "
                  "own scheme; a case without such a run among the inputs has its targets marked not run. A known miss "
                  "that the case file does not gate is a FAIL here all the same.")
    rep.table(sec, rows, widths=widths)
    coarse = {"pass": 0, "fail": 0, "not run": 0}
    rows = check_rows(contexts, ("fast", "every"), lambda ctx: fast_run(ctx, target_run(ctx)), gci_of, coarse)
    rep.text(sec, f"<b>Coarse checks (not targets): {coarse['pass']} pass, {coarse['fail']} fail, {coarse['not run']} "
                  "not run.</b> The loose bounds (profile \"fast\") and the invariants, evaluated on the fast test's run "
                  "(the case test at the closest spacing coarser than the case's own, the shortest there; the target "
                  "run where the fast test runs at the case's own spacing; a study's run where no case test ran). "
                  "They catch a broken scheme; they do not say that a target is met.")
    rep.table(sec, rows, widths=widths)
    return targets, coarse

