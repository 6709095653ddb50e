#!/usr/bin/env python3
"""Which run the report's summary page reads each list from (reports/nappe_report/checks.py):
targets from the run at the case's own dx and t_end; coarse checks from the fast test's run,
also when a study has runs closer to the case's spacing (issue 15: with the nightly's weir
study at 1.5 cm, the weir's coarse checks were read from that study run, not from the fast
test's 2 cm, 0.5 s run; the tank's from H/dx = 15 instead of its fast test at H/dx = 30), and not
from a reliability test's shorter scratch run of the same case nested below build/runs-ctest.
The case's wall is the case file's, else the solver's default as the runs state it (summary.json
scheme_families, default first), never a name the report keeps.
    PYTHONPATH=reports /usr/bin/python3 tests/harness/check_summary_runs.py   (tests.cmake sets it)"""
import sys
from types import SimpleNamespace

from nappe_report import checks

WALLS = ["hybrid", "dummy", "dynamic", "lennard_jones"]  # summary.json scheme_families.wall, default first


def run(name, dx, t_end, study=False, wall="hybrid", top_level=True, walls=WALLS):
    return SimpleNamespace(name=name, status="completed", dx=dx, summary={"t_end": t_end}, top_level=top_level,
                           inputs={"hash": "x"} if study else None, scheme=lambda k, w=wall: w if k == "wall" else "",
                           family=lambda k, f=walls: f if k == "wall" else [])


def ctx(dx, t_end, runs):
    return SimpleNamespace(case_file={"discretisation": {"dx": dx}, "time": {"t_end": t_end}}, runs=runs)


def picked(c):
    target = checks.target_run(c)
    fast = checks.fast_run(c, target)
    return (target.name if target else None), (fast.name if fast else None)


failures = []


def expect(what, got, want):
    if got != want:
        failures.append(f"{what}: got {got}, expected {want}")


weir_study = [run(f"study {d}", d, 1.0, study=True) for d in (0.04, 0.02, 0.015, 0.01)]
weir_tests = [run("weir_coarse", 0.02, 0.5), run("weir_10s", 0.02, 10.0), run("weir_paper", 0.01, 1.0)]
expect("weir, nightly", picked(ctx(0.01, 1.0, weir_study + weir_tests))[1], "weir_coarse")
expect("weir, studies only", picked(ctx(0.01, 1.0, weir_study))[1], "study 0.015")
# A reliability test's scratch run of the same case and spacing, shorter, nested below runs-ctest
# (runs-ctest/reliability/lists/weir_coarse, 0.2 s): not the fast test's run.
scratch = [run("reliability/lists/weir_coarse", 0.02, 0.2, top_level=False)]
expect("weir, with a scratch run", picked(ctx(0.01, 1.0, weir_study + weir_tests + scratch))[1], "weir_coarse")
tank_study = [run(f"study {d}", d, 2.0, study=True) for d in (0.04, 0.02, 0.01, 0.005)]
tank_tests = [run("hydrostatic_tank_hybrid", 0.02, 2.0), run("hydrostatic_tank_dummy", 0.02, 2.0, wall="dummy")]
target, fast = picked(ctx(0.02, 2.0, tank_tests + tank_study))
expect("tank target", target, "hydrostatic_tank_hybrid")
expect("tank coarse (its fast test runs at the case's own spacing)", fast, "hydrostatic_tank_hybrid")
expect("front", picked(ctx(0.00365, 0.78, [run("dam_break_front_fast", 0.0073, 0.78),
                                            run("dam_break_front", 0.00365, 0.78)] +
                           [run(f"study {d}", d, 0.78, study=True) for d in (0.0146, 0.0073, 0.00365)]))[1],
       "dam_break_front_fast")
# The default wall comes from the runs: a solver whose default is "dummy" has the dummy run as the
# tank's target and coarse run; the case file's scheme.wall comes before it.
other = ["dummy", "hybrid"]
tank_other = [run("hydrostatic_tank_hybrid", 0.02, 2.0, walls=other),
              run("hydrostatic_tank_dummy", 0.02, 2.0, wall="dummy", walls=other)]
expect("tank, the runs' default wall", picked(ctx(0.02, 2.0, tank_other)), ("hydrostatic_tank_dummy",) * 2)
own = ctx(0.02, 2.0, tank_other)
own.case_file["scheme"] = {"wall": "hybrid"}
expect("tank, the case file's wall", picked(own), ("hydrostatic_tank_hybrid",) * 2)
for f in failures:
    print("FAIL:", f)
print("PASS" if not failures else f"{len(failures)} failed")
sys.exit(1 if failures else 0)
