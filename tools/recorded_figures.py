#!/usr/bin/env python3
"""Recorded figures: the regression gates of a case whose validation target is a known miss.

A known miss stays a FAIL in the report (its number, never hidden); the nightly gates the figure
against its recorded value instead, so a change of the solver that moves it fails the night
while the known miss does not. The record is one file beside the case, recorded.json, written
by this command with the commit it was taken at, so an update is a visible, reviewed change.

  recorded_figures.py record NAPPE CASE_DIR METRIC... [--dx DX] [--runs N]
      Runs the case N times (default 5) as its nightly test does, one thread each, with
      gravity perturbed by k * 1e-10 (relative; k = -(N-1)/2 .. (N-1)/2): a perturbation at
      the level of a reordered sum, which is what a change that is not meant to move a result
      does. The spread of each metric over those runs is its run-to-run spread; the recorded
      tolerance is 3 x spread, at least 1e-6 of the value. Writes CASE_DIR/recorded.json.
  recorded_figures.py check RUN_DIR CASE_DIR
      Compares the run's summary.json metrics with CASE_DIR/recorded.json: exit 0 when every
      recorded figure is within its tolerance, 1 (naming each figure) when one is not, 2 when a
      file is missing or unreadable.
"""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys
import tempfile

RELATIVE_PERTURBATION = 1e-10
SPREAD_FACTOR = 3.0
RELATIVE_FLOOR = 1e-6


def fail(msg, code=2):
    print(f"recorded_figures: error: {msg}", file=sys.stderr)
    sys.exit(code)


def read_json(path):
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    if not isinstance(data, dict):
        fail(f"{path}: expected a JSON object")
    return data


def metric_of(summary, path, name):
    value = summary.get("metrics", {}).get(name) if isinstance(summary.get("metrics"), dict) else None
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        fail(f"{path}: metric '{name}' is missing or not a finite number")
    return float(value)


def git_commit(folder):
    try:
        out = subprocess.run(["git", "-C", folder, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        return out.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def record(args):
    case_dir = os.path.abspath(args.case_dir)
    gravity = 9.81
    values = {m: [] for m in args.metrics}
    runs = []
    with tempfile.TemporaryDirectory(prefix="nappe-record-") as tmp:
        for i in range(args.runs):
            k = i - (args.runs - 1) / 2
            g = gravity * (1 + k * RELATIVE_PERTURBATION)
            out = os.path.join(tmp, f"run{i}")
            cmd = [args.nappe, "run", case_dir, "--quiet", "--threads", "1", "--out", out,
                   "--set", f"physics.gravity={g!r}"]
            if args.dx:
                cmd += ["--dx", str(args.dx)]
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode not in (0, 3):  # 3: a check failed (--strict is not passed; kept for safety)
                fail(f"{' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()[:400]}")
            summary = read_json(os.path.join(out, "summary.json"))
            runs.append({"gravity": g})
            for m in args.metrics:
                values[m].append(metric_of(summary, out, m))
            print(f"run {i + 1}/{args.runs}: g = {g!r}: " + ", ".join(f"{m} = {values[m][-1]:.9g}" for m in args.metrics))
    figures = {}
    for m, v in values.items():
        centre = v[(len(v) - 1) // 2]
        spread = max(v) - min(v)
        figures[m] = {"value": centre, "tolerance": max(SPREAD_FACTOR * spread, RELATIVE_FLOOR * abs(centre)),
                      "spread": spread, "values": v}
    rec = {
        "case": os.path.basename(case_dir.rstrip("/")),
        "commit": git_commit(case_dir),
        "date": datetime.date.today().isoformat(),
        "command": "tools/recorded_figures.py record NAPPE " + " ".join(
            [os.path.relpath(case_dir)] + args.metrics + ([f"--dx {args.dx}"] if args.dx else []) + [f"--runs {args.runs}"]),
        "how": (f"{args.runs} runs, one thread, gravity x (1 + k {RELATIVE_PERTURBATION:g}), k centred on 0: value = the "
                f"unperturbed run's, spread = max - min over the runs, tolerance = max({SPREAD_FACTOR:g} x spread, "
                f"{RELATIVE_FLOOR:g} x |value|)"),
        "figures": figures,
    }
    path = os.path.join(case_dir, "recorded.json")
    with open(path, "w") as f:
        json.dump(rec, f, indent=1)
        f.write("\n")
    print(f"wrote {path}")


def check(args):
    rec_path = os.path.join(args.case_dir, "recorded.json")
    rec = read_json(rec_path)
    figures = rec.get("figures")
    if not isinstance(figures, dict) or not figures:
        fail(f"{rec_path}: no figures")
    sum_path = os.path.join(args.run_dir, "summary.json")
    summary = read_json(sum_path)
    bad = 0
    for name, fig in figures.items():
        try:
            value, tol = float(fig["value"]), float(fig["tolerance"])
        except (KeyError, TypeError, ValueError):
            fail(f"{rec_path}: figure '{name}' needs a numeric value and tolerance")
        got = metric_of(summary, sum_path, name)
        ok = abs(got - value) <= tol
        bad += not ok
        print(f"{'PASS' if ok else 'FAIL'} {name} = {got:.9g}, recorded {value:.9g} +- {tol:.3g} "
              f"(commit {rec.get('commit', '?')}, {rec.get('date', '?')})")
    if bad:
        print(f"recorded_figures: {bad} figure(s) moved from their record: a change of the solver moved them; if "
              "meant, run the record command in recorded.json and commit the new record", file=sys.stderr)
        sys.exit(1)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("record")
    r.add_argument("nappe")
    r.add_argument("case_dir")
    r.add_argument("metrics", nargs="+")
    r.add_argument("--dx", type=float)
    r.add_argument("--runs", type=int, default=5)
    c = sub.add_parser("check")
    c.add_argument("run_dir")
    c.add_argument("case_dir")
    args = p.parse_args()
    if args.cmd == "record":
        if args.runs < 3:
            fail("--runs: at least 3 runs are needed for a spread")
        record(args)
    else:
        check(args)


if __name__ == "__main__":
    main()
