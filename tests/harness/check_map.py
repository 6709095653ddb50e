#!/usr/bin/env python3
"""Checks a stability map's study folder (tests/harness/map_fast.toml): every cell holds an
outcome verdict of the allowed set; a failed cell names the time and place its outcome was first
seen; each cell equals its run's summary.json "outcome" verdict; the report's grid, sentence and
table (reports/nappe_report/maps.py) are computed from it and a figure is drawn.
    PYTHONPATH=reports /usr/bin/python3 tests/harness/check_map.py STUDY_FOLDER   (tests.cmake sets it)"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from nappe_report import maps  # noqa: E402
from nappe_report.data import Study  # noqa: E402

ALLOWED = {"stable", "blew_up", "leaked", "penetrated", "lost", "energy_growth", "clumped", "noisy"}


def main(folder):
    s = Study(folder)
    errors = []
    if not maps.is_map(s):
        errors.append("not a two-axis map_* sweep")
    ax_r, ax_c, out, cells = maps.grid(s)
    if len(s.rows) != len(ax_r["values"]) * len(ax_c["values"]):
        errors.append(f"{len(s.rows)} runs for a {len(ax_r['values'])} x {len(ax_c['values'])} grid")
    for row in s.rows:
        o = row.get("outcome")
        if o not in ALLOWED:
            errors.append(f"{row['label']}: outcome {o!r} not one of {sorted(ALLOWED)}")
            continue
        run = s.run_of(row)
        verdict = (run.summary.get("outcome") or {}).get("verdict") if run else None
        if verdict != o:
            errors.append(f"{row['label']}: the map says {o}, the run's summary.json says {verdict}")
        seen = (row.get("first_seen") or {}).get(o)
        if o != "stable" and not (seen and isinstance(seen.get("t"), (int, float))):
            errors.append(f"{row['label']}: {o} without the time it was first seen")
    table = maps.table(s)
    if len(table) != len(ax_r["values"]) + 1:
        errors.append("the critical-values table does not have one line per row of the map")
    if not maps.sentence(s).endswith("."):
        errors.append("no sentence")
    fig = plt.figure(figsize=(6, 2.5))
    maps.map_figure(fig, s)
    png = os.path.join(folder, "map.png")
    fig.savefig(png)
    if os.path.getsize(png) < 2000:
        errors.append("the map figure is empty")
    for r in table:
        print(" | ".join(str(x) for x in r))
    print(maps.sentence(s))
    for e in errors:
        print("FAIL:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
