#!/usr/bin/env python3
"""`nappe report` on a scene that no bundled case has (issue 30): a little tank of this test's
own (still water in a box, a pressure gauge on its wall, [[check]] tables), written here, run,
reported; a study of it over dx, reported; and the bad inputs of issue 30 and issue 28 class 10.

    check_user_report.py NAPPE WORKDIR run|study|bad

run:   the run's report is written (exit 0) and its manifest lists nothing failed; the setup, the
       probe's time series, the snapshots, the outcome, the checks, the metrics and the cost are
       there (figures ok, tables counted), and it read one run and skipped nothing.
study: the same for the study folder: the convergence plot, the GCI table, the sweep table and
       an accuracy-against-cost chart (against the Richardson extrapolation) are there.
bad:   a folder with no runs, a truncated summary.json, a summary.json that is a list: exit 2, no
       PDF, each named with why; a study with half its runs missing, a run of another version
       (loose, and in a study): exit 0 with the rest, each left out named with why; a string
       where a number goes, a ragged probes.csv, a broken .vtp: that part "not readable" naming
       the file, the rest drawn; a `$` (broken mathtext) in a probe's name: drawn; no Python, a
       Python without matplotlib: one `nappe: error:` line, exit 2.
"""
import json
import os
import shutil
import subprocess
import sys

CASE = """name = "little_tank"
description = "still water 0.2 m deep in a 0.6 m box, a gauge on its right wall (tests/harness/check_user_report.py)"
[discretisation]
dx = 0.02
[time]
t_end = 0.3
output_interval = 0.01
snapshot_times = [0.1, 0.2, 0.3]
[[solid]]
name = "box"
polygon = [[-0.06, -0.06], [0.66, -0.06], [0.66, 0.4], [0.6, 0.4], [0.6, 0.0], [0.0, 0.0], [0.0, 0.4], [-0.06, 0.4]]
[[water]]
name = "pool"
rect = [0.0, 0.0, 0.6, 0.2]
[[probe]]
type = "pressure"
name = "gauge"
points = [0.6, 0.04]
average = [0.1, 0.3]
[[check]]
metric = "lost"
profile = "every"
max = 0
label = "no fluid particle leaves the box"
[[check]]
metric = "gauge.p0_mean"
profile = "fast"
min = 1400
max = 1900
label = "mean pressure at the gauge near rho0 g (H + dx/2 - y) = 1670 Pa"
"""
STUDY = """name = "little_tank_dx"
case = "case.toml"
metrics = ["gauge.p0_max", "gauge.p0_mean"]
[[axis]]
parameter = "dx"
values = [0.04, 0.028, 0.02]
[convergence]
metrics = ["gauge.p0_max", "gauge.p0_mean"]
"""

# A probe's name that is broken mathtext (matplotlib would stop at the unknown \bad).
DOLLAR = "g$\\bad{$"
problems = []


def check(cond, what):
    if not cond:
        problems.append(what)
    return cond


def sh(*args, env=None):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, env=env)
    return r.returncode, r.stdout + r.stderr


def report(nappe, out, *paths, env=None):
    """(exit code, output, manifest or None) of `nappe report PATHS --out OUT`."""
    stem = os.path.splitext(out)[0]
    for old in (out, stem + ".json"):
        if os.path.exists(old):
            os.remove(old)
    shutil.rmtree(stem + "_figures", ignore_errors=True)
    rc, text = sh(nappe, "report", *paths, "--out", out, env=env)
    m = os.path.splitext(out)[0] + ".json"
    return rc, text, (json.load(open(m)) if os.path.exists(m) else None)


def figures(m):
    return {f["name"]: f for s in m["sections"] for f in s["figures"]}


def tables(m, part):
    return sum(s["tables"] for s in m["sections"] if part in s["title"])


def nothing_failed(m, what):
    for f in figures(m).values():
        check(f["status"] != "failed", f"{what}: {f['name']} failed: {f.get('reason')}")


def want_ok(m, prefix, what):
    f = next((f for n, f in figures(m).items() if n.startswith(prefix)), None)
    if check(f is not None, f"{what}: no figure {prefix}"):
        check(f["status"] == "ok" and f["bytes"] > 5000, f"{what}: figure {prefix} is {f['status']}: {f.get('reason')}")


def scene(work):
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "case.toml"), "w") as f:
        f.write(CASE)
    with open(os.path.join(work, "study.toml"), "w") as f:
        f.write(STUDY)


def test_run(nappe, work):
    scene(work)
    run = os.path.join(work, "run")
    rc, text = sh(nappe, "run", os.path.join(work, "case.toml"), "--out", run, "--quiet", "--threads", "1", "--force")
    if not check(rc == 0, f"nappe run failed ({rc}): {text}"):
        return
    rc, text, m = report(nappe, os.path.join(work, "run-report.pdf"), run)
    if not check(rc == 0 and m is not None, f"nappe report of the run: exit {rc}: {text}"):
        return
    check("read 1 run folder and 0 studies" in text, f"it does not say what it read: {text}")
    check(m["inputs"]["skipped"] == [], f"skipped {m['inputs']['skipped']}")
    check([e["case"] for e in m["inputs"]["read"]] == ["little_tank"], f"read {m['inputs']['read']}")
    nothing_failed(m, "run report")
    for prefix in ("little_tank_setup", "little_tank_globals", "little_tank_probe_gauge", "little_tank_snapshots"):
        want_ok(m, prefix, "run report")
    check(tables(m, "outcome, checks and cost") >= 3, "run report: the checks, metrics or phases table missing")
    check(not any(n.startswith("little_tank") and f["status"] != "ok" for n, f in figures(m).items()),
          f"run report: a part of the case not filled: {[n for n, f in figures(m).items() if f['status'] != 'ok']}")
    check(not any("convergence" in s["title"] for s in m["sections"]), "run report: a convergence section for one run")


def test_study(nappe, work):
    scene(work)
    study = os.path.join(work, "study")
    rc, text = sh(nappe, "study", os.path.join(work, "study.toml"), "--out", study, "--jobs", "2", "--threads", "1",
                  "--quiet", "--force")
    if not check(rc == 0, f"nappe study failed ({rc}): {text}"):
        return
    rc, text, m = report(nappe, os.path.join(work, "study-report.pdf"), study)
    if not check(rc == 0 and m is not None, f"nappe report of the study: exit {rc}: {text}"):
        return
    check([e["kind"] for e in m["inputs"]["read"]] == ["study"] and m["inputs"]["skipped"] == [],
          f"study report read {m['inputs']['read']}, skipped {m['inputs']['skipped']}")
    nothing_failed(m, "study report")
    for prefix in ("little_tank_setup", "little_tank_convergence_little_tank_dx_gauge.p0_max",
                   "little_tank_cost_little_tank_dx_gauge.p0_max"):
        want_ok(m, prefix, "study report")
    check(tables(m, "convergence over") >= 1, "study report: no GCI table")
    check(tables(m, "the studies' runs") >= 1, "study report: no sweep table")


def corrupt(src, dst, edit):
    shutil.copytree(src, dst)
    edit(dst)


def set_summary(key, value):
    def edit(d):
        p = os.path.join(d, "summary.json")
        s = json.load(open(p))
        s[key] = value
        json.dump(s, open(p, "w"))
    return edit


def write(name, text):
    def edit(d):
        with open(os.path.join(d, name)) as f:
            new = text(f.read())
        with open(os.path.join(d, name), "w") as f:
            f.write(new)
    return edit


def bad_nothing_readable(nappe, run, bad):
    """A folder with no runs, a truncated summary.json, one that is a list: exit 2, no PDF, each
    named with why."""
    os.makedirs(os.path.join(bad, "empty", "nothing"))
    corrupt(run, os.path.join(bad, "truncated"), write("summary.json", lambda s: s[: len(s) // 2]))
    corrupt(run, os.path.join(bad, "list"), write("summary.json", lambda s: "[" + s + "]"))
    names = ("empty", "truncated", "list")
    rc, text, m = report(nappe, os.path.join(bad, "nothing.pdf"), *[os.path.join(bad, n) for n in names])
    check(rc == 2 and m is None and not os.path.exists(os.path.join(bad, "nothing.pdf")),
          f"nothing readable: exit {rc} (expected 2, no PDF)")
    check("nappe: error: report: nothing readable" in text, f"nothing readable: message: {text}")
    said = {line.split(": ", 1)[0].strip(): line for line in text.splitlines() if ": " in line}  # path: why
    for name, says in zip(names, ("no run folder (summary.json) or study folder", "summary.json: not valid JSON",
                                  "summary.json: key '(top)': found a list")):
        check(says in said.get(f"{os.path.basename(bad)}/{name}", ""), f"{name}: not said ({says}): {text}")


def bad_parts(nappe, run, bad):
    """Class 10: each file wrong in one way, each run its own case (its section): that part not
    readable, naming the file, the rest drawn; a `$` label drawn. And a run of another version
    beside them: skipped, and said."""
    cases = {"metric_string": (set_summary("metrics", {"gauge.p0_max": "high"}), "metrics", "summary.json"),
             "ragged_probes": (write("probes.csv", lambda s: s + "1,2\n"), "probe series", "probes.csv: line"),
             "broken_vtp": (write("snapshot_0001.vtp", lambda s: s[:300]), "snapshots", "snapshot_0001.vtp"),
             "dollar_label": (write("probes.csv", lambda s: s.replace("gauge.", DOLLAR + ".", 1)), None, None)}
    for name, (edit, _, _) in cases.items():
        corrupt(run, os.path.join(bad, "class10", name), lambda d, e=edit, n=name: (e(d), set_summary("case", n)(d)))
    corrupt(run, os.path.join(bad, "class10", "old"), set_summary("version", "0.0.1"))
    rc, text, m = report(nappe, os.path.join(bad, "class10.pdf"), os.path.join(bad, "class10"))
    if not check(rc == 0 and m is not None, f"class10: exit {rc}: {text}"):
        return
    why = {e["path"]: e["why"] for e in m["inputs"]["skipped"]}
    check(list(why) == ["class10/old"] and "made by nappe 0.0.1" in why["class10/old"], f"class10: skipped {why}")
    check(sorted(e["case"] for e in m["inputs"]["read"]) == sorted(cases), f"class10: read {m['inputs']['read']}")
    nothing_failed(m, "class10")
    figs = figures(m)
    for name, (_, part, says) in cases.items():
        check(figs.get(f"{name}_setup", {}).get("status") == "ok", f"class10 {name}: setup not drawn")
        if part is None:
            continue
        f = next((f for n, f in figs.items() if n.startswith(name) and part in n), None)
        check(f is not None and f["status"] == "not readable" and says in f.get("reason", ""),
              f"class10 {name}: {part} is {f}")
    check(figs.get(f"dollar_label_probe_{DOLLAR}", {}).get("status") == "ok", "class10: the $ label not drawn")


def bad_studies(nappe, study, bad):
    """A study with half its runs missing, and one with a run of another version: reported with
    the rest, the ones left out named with why."""
    half, old = os.path.join(bad, "half_study"), os.path.join(bad, "old_study")
    shutil.copytree(study, half)
    shutil.copytree(study, old)
    rows = json.load(open(os.path.join(half, "study.json")))["runs"]
    for row in rows[: len(rows) // 2 + 1]:
        shutil.rmtree(os.path.join(half, row["folder"]))
    set_summary("version", "0.0.1")(os.path.join(old, rows[-1]["folder"]))
    rc, text, m = report(nappe, os.path.join(bad, "studies.pdf"), half, old)
    if not check(rc == 0 and m is not None, f"studies: exit {rc}: {text}"):
        return
    nothing_failed(m, "studies")
    missing = [e for e in m["inputs"]["skipped"] if e["path"].startswith("half_study") and "no summary.json" in e["why"]]
    check(len(missing) == len(rows) // 2 + 1, f"half study: skipped {m['inputs']['skipped']}")
    other = [e for e in m["inputs"]["skipped"] if e["path"].startswith("old_study")]
    check(len(other) == 1 and "made by nappe 0.0.1" in other[0]["why"], f"old study: skipped {other}")
    what = {e["path"]: e["what"] for e in m["inputs"]["read"]}
    check(f"{len(rows) - len(missing)} of {len(rows)} runs" in what.get("bad/half_study", "")
          and f"{len(rows) - 1} of {len(rows)} runs" in what.get("bad/old_study", ""), f"studies: read {what}")


def bad_python(nappe, run, bad):
    """No Python, and a Python without matplotlib: one error line, exit 2."""
    bare = os.path.join(bad, "python-bare")
    with open(bare, "w") as f:
        f.write("#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n")  # -S: no site packages (no numpy, matplotlib)
    os.chmod(bare, 0o755)
    for python, says in (("/nonexistent/python3", "no Python at /nonexistent/python3"), (bare, "cannot import")):
        rc, text, m = report(nappe, os.path.join(bad, "nopython.pdf"), run, env={**os.environ, "NAPPE_PYTHON": python})
        check(rc == 2 and text.startswith("nappe: error: report:") and says in text and text.count("\n") == 1,
              f"NAPPE_PYTHON={python}: exit {rc}: {text}")


def test_bad(nappe, work):
    # The run and the study of the two tests above (ctest fixtures), corrupted in copies.
    top = os.path.dirname(work)
    run, study = os.path.join(top, "run", "run"), os.path.join(top, "study", "study")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    if check(os.path.exists(os.path.join(run, "summary.json")), f"no run in {run} (test report.user_run)"):
        bad_nothing_readable(nappe, run, work)
        bad_parts(nappe, run, work)
        bad_python(nappe, run, work)
    if check(os.path.exists(os.path.join(study, "study.json")), f"no study in {study} (test report.user_study)"):
        bad_studies(nappe, study, work)


def main():
    nappe, work, what = sys.argv[1:4]
    {"run": test_run, "study": test_study, "bad": test_bad}[what](nappe, os.path.join(work, what))
    for p in problems:
        print("PROBLEM:", p)
    print(f"check_user_report {what}: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
