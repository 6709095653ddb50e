#!/usr/bin/env python3
"""The performance figures of nappe, measured in one script, written to one JSON file.

    /usr/bin/python3 bench/run_benchmarks.py [--build build] [--out bench/results.json]
                                            [--quick] [--no-pysph] [--update-readme]

Everything is timed on this machine in this one run (timing here is noisy, ~30 %: compare
the ratios measured here, not numbers from another day). OMP_WAIT_POLICY=passive throughout.
What it measures, against the targets of the performance issue:

  updates_per_cpu_second   nappe run of PySPH's dam-break geometry (bench/dam_break_pysph.toml)
                           at ~10^5 fluid particles, a fixed number of RK4 steps, 1 and 2
                           threads: RHS evaluations x fluid particles / CPU seconds (the run's
                           own summary.json), and the 1 -> 2 thread speed-up (wall seconds).
  scaling                  the same scene from 10^4 to 10^6 fluid particles (2 threads): CPU
                           seconds per particle update, and peak RSS / particles.
  weir                     `nappe run weir` (validation/weir) at dx = 1 cm and 2 cm over the
                           whole second, 1 and 2 threads: wall seconds, updates per CPU-second,
                           the 1 -> 2 thread speed-up, and the per-phase shares of the run, of
                           its first and of its last fifth (summary.json "phases"). The 1 cm
                           run on two threads is the README main job's run.
  nightly                  with --nightly only: `ctest -L nightly` on both cores, wall seconds
                           and each test's; --nightly-only times it alone and adds it, with its
                           own date and commit, to the results already in --out; --weekly-only
                           the same for `ctest -L weekly` (the long poles), as "weekly".
  pysph                    PySPH's `pysph.examples.dam_break_2d --tf 1.0 --openmp` (installed
                           from Debian if missing: ~1.2 GiB) against nappe on the same scene
                           and dx, both on two threads; PySPH's first run compiles, the second
                           is timed. Wall seconds and the ratio.
  critical_cfl             from `nappe study verification/hydrostatic_tank/study_cfl.toml`.
  micro                    bench/nappe_bench (Google Benchmark): one neighbour rebuild and one
                           right-hand side at 10^4 and 10^5 particles, 1 and 2 threads.

--quick skips the 10^6 point, the weir at 1 cm and PySPH (for a smoke run). --update-readme rewrites
the README's table between the markers <!-- bench:begin --> and <!-- bench:end -->.
"""
import argparse
import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "bench", "dam_break_pysph.toml")
# Targets of the performance issue (docs: bench/README.md).
TARGETS = {
    "updates_per_cpu_second": 4.0e6,
    "weir_main_job_wall_seconds": 30.0,
    "weir_updates_per_cpu_second": 4.0e6,
    "weir_speedup_1cm": 1.8,
    "weir_speedup_2cm": 1.6,
    "thread_speedup": 1.8,
    "scaling_spread": 0.20,
    "bytes_per_particle": 300.0,
    "pysph_ratio": 6.0,
    "nightly_minutes": 45.0,
    "weekly_minutes": 240.0,
}


def env(threads):
    e = dict(os.environ)
    e.update(OMP_WAIT_POLICY="passive", OMP_NUM_THREADS=str(threads))
    return e


def sh(cmd, threads=2, cwd=None, check=True):
    print("+", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, env=env(threads), cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if check and r.returncode != 0:
        sys.exit(f"run_benchmarks: command failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout[-3000:]}")
    return r


def machine():
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "")
    except OSError:
        pass
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout.strip()
    return {"cpu": model, "cores": os.cpu_count(), "os": platform.platform(),
            "date": datetime.datetime.now().isoformat(timespec="seconds"),
            "commit": commit + ("+local changes" if dirty else ""),
            "load_average_at_start": os.getloadavg()[0]}


def nappe_run(nappe, out, threads, dx=None, t_end=None, case=SCENE, extra=()):
    cmd = [nappe, "run", case, "--quiet", "--out", out]
    if dx:
        cmd += ["--dx", repr(dx)]
    if t_end:
        cmd += ["--t-end", repr(t_end)]
    sh(cmd + list(extra), threads)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    n = s["particles"]["fluid"] + s["particles"]["wall"]
    return {"dx": s["dx"], "fluid": s["particles"]["fluid"], "particles": n, "steps": s["steps"],
            "t_end": s["t_end"], "threads": s["threads"], "wall_seconds": s["wall_seconds"],
            "cpu_seconds": s["cpu_seconds"], "rhs_evaluations": s["rhs_evaluations"],
            "particle_updates": s["particle_updates"], "updates_per_cpu_second": s["updates_per_cpu_second"],
            "updates_per_wall_second": s["particle_updates"] / s["wall_seconds"],
            "cpu_seconds_per_update": s["cpu_seconds"] / s["particle_updates"],
            "peak_rss_bytes": s["peak_rss_bytes"], "bytes_per_particle": s["peak_rss_bytes"] / n,
            "neighbour_list_builds": s.get("neighbour_list_builds"), "phases": s.get("phases"),
            "status": s["status"]}


def t_for_steps(dx, steps):
    """Simulated time of about `steps` RK4 steps of the scene at spacing dx (CFL 1, c0 = 10 sqrt(2 g 2))."""
    c0 = 10.0 * (2 * 9.81 * 2.0) ** 0.5
    return steps * dx / c0


def dx_for_fluid(n):
    return (2.0 / n) ** 0.5  # the 1 m x 2 m column


def micro(build):
    exe = os.path.join(build, "bench", "nappe_bench")
    if not os.path.exists(exe):
        return None
    out = []
    for t in (1, 2):
        r = sh([exe, "--benchmark_format=json", "--benchmark_min_time=1", "--benchmark_repetitions=3",
                "--benchmark_report_aggregates_only=true"], t)
        data = json.loads(r.stdout[r.stdout.index("{"):])
        for b in data["benchmarks"]:
            if b.get("aggregate_name") == "median":
                b["threads"] = t
                out.append(b)
    return {"context": data["context"], "benchmarks": out}


def pysph(work, nappe):
    py = "/usr/bin/python3"
    probe = subprocess.run([py, "-c", "import pysph"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if probe.returncode != 0:
        print("python3-pysph is missing: installing it from Debian (~1.2 GiB)", flush=True)
        sudo = [] if os.geteuid() == 0 else ["sudo"]
        r = subprocess.run(sudo + ["apt-get", "install", "-y", "python3-pysph"], env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))
        if r.returncode != 0:
            return {"status": "not run: apt-get install python3-pysph failed"}
    times = []
    for k in range(2):  # the first run compiles its Cython; the second is timed
        d = os.path.join(work, f"pysph{k}")
        t0 = time.monotonic()
        r = sh([py, "-m", "pysph.examples.dam_break_2d", "--tf", "1.0", "--openmp", "-d", d, "--disable-output"], 2,
               cwd=work, check=False)
        times.append(time.monotonic() - t0)
        if r.returncode != 0:
            return {"status": f"not run: PySPH failed ({r.returncode}): {r.stdout[-500:]}"}
    m = re.search(r"[Nn]o\. of particles:?\s*(\d+)", r.stdout) or re.search(r"(\d+)\s+particles", r.stdout)
    ours = nappe_run(nappe, os.path.join(work, "nappe_pysph_scene"), 2)
    return {"status": "measured", "command": "python3 -m pysph.examples.dam_break_2d --tf 1.0 --openmp",
            "pysph_first_run_seconds": times[0], "pysph_wall_seconds": times[1],
            "pysph_particles": int(m.group(1)) if m else 3938,
            "pysph_particles_from": "its output" if m else "the performance issue (not found in its output)",
            "nappe": ours, "nappe_wall_seconds": ours["wall_seconds"],
            "ratio": times[1] / ours["wall_seconds"]}


def weir(nappe, work, dx):
    """The weir over the whole second at spacing dx, 1 and 2 threads."""
    one = nappe_run(nappe, os.path.join(work, f"weir{dx}_1"), 1, dx, case="weir")
    two = nappe_run(nappe, os.path.join(work, f"weir{dx}_2"), 2, dx, case="weir")
    return {"dx": dx, "one_thread": one, "two_threads": two, "speedup": one["wall_seconds"] / two["wall_seconds"]}


def nightly(build, label="nightly"):
    t0 = time.monotonic()
    r = sh(["ctest", "--test-dir", build, "-L", label, "-j2"], 2, check=False)
    tests = [{"name": m.group(1), "status": m.group(2), "seconds": float(m.group(3))}
             for m in re.finditer(r"Test\s+#\d+: (\S+) \.*\s*(\S+(?: \S+)?)\s+([0-9.]+) sec", r.stdout)]
    return {"wall_seconds": time.monotonic() - t0, "returncode": r.returncode, "tests": tests, "tail": r.stdout[-2000:]}


def critical_cfl(nappe, work):
    out = os.path.join(work, "cfl")
    sh([nappe, "study", os.path.join(ROOT, "verification", "hydrostatic_tank", "study_cfl.toml"), "--out", out,
        "--jobs", "2"], 1)
    with open(os.path.join(out, "critical_cfl.json")) as f:
        data = json.load(f)
    return data


def verdicts(res):
    v = {}
    def put(name, value, target, better):
        ok = None if value is None else (value >= target if better == "higher" else value <= target)
        v[name] = {"value": value, "target": target, "met": ok, "better": better}
    upd = res.get("updates", {})
    put("updates_per_cpu_second", upd.get("two_threads", {}).get("updates_per_cpu_second"), TARGETS["updates_per_cpu_second"], "higher")
    put("thread_speedup", upd.get("speedup"), TARGETS["thread_speedup"], "higher")
    w = res.get("weir_main_job")
    put("weir_main_job_wall_seconds", w["wall_seconds"] if w else None, TARGETS["weir_main_job_wall_seconds"], "lower")
    put("weir_updates_per_cpu_second", w["updates_per_cpu_second"] if w else None, TARGETS["weir_updates_per_cpu_second"], "higher")
    wr = res.get("weir", {})
    put("weir_speedup_1cm", wr.get("1cm", {}).get("speedup"), TARGETS["weir_speedup_1cm"], "higher")
    put("weir_speedup_2cm", wr.get("2cm", {}).get("speedup"), TARGETS["weir_speedup_2cm"], "higher")
    for label in ("nightly", "weekly"):
        n = res.get(label)
        put(f"{label}_minutes", n["wall_seconds"] / 60 if n else None, TARGETS[f"{label}_minutes"], "lower")
        if n and not sitting_whole(n):  # a lower bound with a failure in it is not a target met
            v[f"{label}_minutes"]["met"] = False
    sc = res.get("scaling", [])
    if sc:
        costs = [p["cpu_seconds_per_update"] for p in sc]
        put("scaling_spread", max(costs) / min(costs) - 1.0, TARGETS["scaling_spread"], "lower")
        big = max(sc, key=lambda p: p["particles"])
        put("bytes_per_particle", big["bytes_per_particle"], TARGETS["bytes_per_particle"], "lower")
    p = res.get("pysph", {})
    put("pysph_ratio", p.get("ratio"), TARGETS["pysph_ratio"], "higher")
    return v


def readme_table(res):
    v = res["verdicts"]
    m = res["machine"]
    def fmt(name, f):
        x = v[name]["value"]
        return "not measured" if x is None else f(x)
    def mark(name):
        met = v[name]["met"]
        return "" if met is None else (" (met)" if met else " (**miss**)")
    upd = res.get("updates", {})
    rows = [
        ("particle updates per CPU-second, dam break, %s fluid particles, 2 threads" %
         f"{upd.get('two_threads', {}).get('fluid', 0):,}", fmt("updates_per_cpu_second", lambda x: f"{x / 1e6:.2f} × 10⁶") +
         mark("updates_per_cpu_second") + (f"; 1 thread {upd['one_thread']['updates_per_cpu_second'] / 1e6:.2f} × 10⁶" if upd else ""),
         "≥ 4 × 10⁶"),
        ("speed-up 1 → 2 threads (wall, same run)", fmt("thread_speedup", lambda x: f"{x:.2f}") + mark("thread_speedup"), "≥ 1.8"),
        ("weir, Δ = 1 cm, t = 1 s, both cores (the main job's run)",
         fmt("weir_main_job_wall_seconds", lambda x: f"{x:.0f} s") + mark("weir_main_job_wall_seconds"), "≤ 30 s (stretch 20 s)"),
        ("weir, Δ = 1 cm, t = 1 s: particle updates per CPU-second, 2 threads",
         fmt("weir_updates_per_cpu_second", lambda x: f"{x / 1e6:.2f} × 10⁶") + mark("weir_updates_per_cpu_second"),
         "≥ 4 × 10⁶ (stretch 6 × 10⁶)"),
        ("weir, speed-up 1 → 2 threads (wall), Δ = 1 cm / Δ = 2 cm",
         fmt("weir_speedup_1cm", lambda x: f"{x:.2f}") + mark("weir_speedup_1cm") + " / " +
         fmt("weir_speedup_2cm", lambda x: f"{x:.2f}") + mark("weir_speedup_2cm"), "≥ 1.8 / ≥ 1.6"),
        ("weir, Δ = 1 cm, 2 threads: share of the pair loop / lists / wall pressure, first → last fifth of the run",
         weir_shares(res), "reported"),
        ("weir, Δ = 2 cm, 1 thread: CPU per particle update of the pair loop / lists / wall pressure, first → last fifth",
         weir_ns_per_update(res), "reported"),
        ("CPU time per update, 10⁴ → 10⁶ particles: (max/min − 1)",
         fmt("scaling_spread", lambda x: f"{100 * x:.0f} %") + mark("scaling_spread"), "≤ 20 %"),
        ("peak RSS / particles (largest run)", fmt("bytes_per_particle", lambda x: f"{x:.0f} B") + mark("bytes_per_particle"), "≤ 300 B"),
        ("PySPH dam_break_2d to t = 1 s, wall (PySPH / nappe), 2 threads",
         fmt("pysph_ratio", lambda x: f"{x:.1f}× ({res['pysph']['pysph_wall_seconds']:.1f} s / {res['pysph']['nappe_wall_seconds']:.1f} s)")
         + mark("pysph_ratio"), "≥ 6×"),
    ] + [(f"{label} test set (`ctest -L {label}`, both cores)",
           ("> " if not sitting_whole(res.get(label, {})) else "") +
           fmt(f"{label}_minutes", lambda x: f"{x:.0f} min") + mark(f"{label}_minutes") + nightly_sitting(res, label)
           if res.get(label) else f"not measured (run with --{label}-only)",
           f"≤ {TARGETS[label + '_minutes']:.0f} min") for label in ("nightly", "weekly")]
    cfl = res.get("critical_cfl")
    if cfl:
        rows.append(("largest stable CFL (tank, hybrid wall): rk4 / predictor-corrector / symplectic",
                     " / ".join(str(round(x, 2)) if x else "-" for x in cfl_values(cfl)) + "; defaults 1.0 / 0.8 / 0.7", "reported"))
    lines = [f"Measured by `bench/run_benchmarks.py` on {m['date'][:10]}, commit {m['commit']}, {m['cpu']}, "
             f"{m['cores']} cores (load {m['load_average_at_start']:.1f} at the start):", "",
             "| figure | measured | target |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(lines)


def weir_shares(res):
    """Pair loop / lists / wall pressure shares of the 1 cm weir on two threads, first -> last fifth."""
    w = res.get("weir_main_job") or {}
    ph = w.get("phases") or {}
    if "start" not in ph or "end" not in ph:
        return "not measured"
    def part(win):
        sh_ = ph[win]["share"]
        return " / ".join(f"{100 * sh_[k]:.0f} %" for k in ("pair_loop", "lists", "wall_pressure"))
    return f"{part('start')} → {part('end')}"


def weir_ns_per_update(res):
    """CPU ns per particle update of the pair loop / lists / wall pressure (the loop thread's CPU,
    exact on one thread), first -> last fifth of the 2 cm weir on one thread, with the pairs per
    update: where the cost that grows over the run grows."""
    w = ((res.get("weir") or {}).get("2cm") or {}).get("one_thread") or {}
    ph = w.get("phases") or {}
    if "start" not in ph or "end" not in ph or "thread_cpu_seconds" not in ph["start"]:
        return "not measured"
    def part(win):
        p = ph[win]
        upd = p["updates_per_cpu_second"] * p["cpu_seconds"]
        c = p["thread_cpu_seconds"]
        return " / ".join(f"{1e9 * c[k] / upd:.0f}" for k in ("pair_loop", "lists", "wall_pressure")) + \
            f" ns ({p['pairs_per_update']:.1f} pairs)"
    return f"{part('start')} → {part('end')}"


def cfl_values(cfl):
    """Critical CFL of the hybrid wall per integrator (rk4, predictor_corrector, symplectic)."""
    by_label = {v["label"]: v.get("critical_cfl") for v in cfl.get("variants", [])}
    return [by_label.get(f"wall=hybrid, integrator={i}") for i in ("rk4", "predictor_corrector", "symplectic")]


def sitting_whole(n):
    """Whether a sitting (res["nightly"] or res["weekly"]) ran every test to its end, none
    failed and none was stopped by hand (its "stopped" entry says which and why)."""
    failed = any(t["status"] != "Passed" for t in n.get("tests", []))
    return n.get("complete", True) and not n.get("stopped") and not failed


def nightly_sitting(res, label="nightly"):
    """Where the nightly (or weekly) was timed in a sitting of its own (--nightly-only,
    --weekly-only): when, on what; and whether it was stopped before its end (then its time is a
    lower bound)."""
    n = res[label]
    m = n.get("machine")
    if not m:
        return ""
    failed = sum(1 for t in n.get("tests", []) if t["status"] != "Passed")
    stopped = "" if n.get("complete", True) else f", stopped with {n['tests_not_run']} of {n['tests_total']} tests not run: a lower bound"
    if n.get("stopped"):
        stopped += f"; stopped by hand: {n['stopped']}"
    return f" (its own sitting: {m['date'][:16].replace('T', ' ')}, commit {m['commit']}, {failed} failed{stopped})"


def write_readme(table):
    p = os.path.join(ROOT, "README.md")
    with open(p) as f:
        text = f.read()
    new = re.sub(r"(<!-- bench:begin -->\n).*?(\n<!-- bench:end -->)", lambda m: m.group(1) + table + m.group(2),
                 text, flags=re.S)
    with open(p, "w") as f:
        f.write(new)
    print(f"updated {p}")


def nightly_only(a, label):
    with open(a.out) as f:
        res = json.load(f)
    stamp = machine()
    res[label] = nightly(a.build, label)
    res[label]["machine"] = stamp
    res["targets"] = TARGETS
    write_results(res, a)


def write_results(res, a):
    """The verdicts and the README table from `res`, all written to --out (and the README)."""
    res["verdicts"] = verdicts(res)
    res["readme_table"] = readme_table(res)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(res, f, indent=1)
    print(res["readme_table"])
    print(f"wrote {a.out}")
    if a.update_readme:
        write_readme(res["readme_table"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results.json"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-pysph", action="store_true")
    ap.add_argument("--update-readme", action="store_true")
    ap.add_argument("--nightly", action="store_true", help="also time `ctest -L nightly` (an hour or more)")
    ap.add_argument("--nightly-only", action="store_true",
                    help="time `ctest -L nightly` alone and add it, with its own date and commit, to the results in --out")
    ap.add_argument("--weekly-only", action="store_true",
                    help="time `ctest -L weekly` alone and add it, with its own date and commit, to the results in --out")
    a = ap.parse_args()
    if a.nightly_only or a.weekly_only:
        return nightly_only(a, "nightly" if a.nightly_only else "weekly")
    nappe = os.path.join(a.build, "solver", "nappe")
    if not os.path.exists(nappe):
        sys.exit(f"run_benchmarks: {nappe} not found: build first (tools/build.sh)")
    work = tempfile.mkdtemp(prefix="nappe-bench-")
    res = {"machine": machine(), "targets": TARGETS}

    # 1. Updates per CPU-second at ~1e5 fluid particles, 1 and 2 threads: 40 RK4 steps.
    dx = dx_for_fluid(1.0e5)
    t = t_for_steps(dx, 40)
    one = nappe_run(nappe, os.path.join(work, "upd1"), 1, dx, t)
    two = nappe_run(nappe, os.path.join(work, "upd2"), 2, dx, t)
    res["updates"] = {"one_thread": one, "two_threads": two, "speedup": one["wall_seconds"] / two["wall_seconds"]}

    # 2. Scaling from 1e4 to 1e6 fluid particles (2 threads): 40 steps at 1e5 and above, more
    # below (4e6 particle-steps at least: a run of a fraction of a second is mostly noise).
    res["scaling"] = []
    for n in ([1e4, 3e4, 1e5, 3e5] + ([] if a.quick else [1e6])):
        d = dx_for_fluid(n)
        steps = max(40, int(4e6 / n))
        res["scaling"].append(nappe_run(nappe, os.path.join(work, f"scale{int(n)}"), 2, d, t_for_steps(d, steps)))

    # 3. The weir over the whole second at 2 cm and (not --quick) 1 cm, 1 and 2 threads; the 1 cm
    # run on two threads is the main job's.
    res["weir"] = {"2cm": weir(nappe, work, 0.02)}
    if not a.quick:
        res["weir"]["1cm"] = weir(nappe, work, 0.01)
        res["weir_main_job"] = res["weir"]["1cm"]["two_threads"]

    # 4. PySPH side by side.
    res["pysph"] = {"status": "not run (--quick or --no-pysph)"} if (a.quick or a.no_pysph) else pysph(work, nappe)

    if a.nightly:
        res["nightly"] = nightly(a.build)

    # 5. Critical CFL per integrator (the stability study), 6. micro-benchmarks.
    res["critical_cfl"] = critical_cfl(nappe, work)
    mic = micro(a.build)
    if mic:
        res["context"] = mic["context"]
        res["benchmarks"] = mic["benchmarks"]
    write_results(res, a)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
