"""The inputs of `nappe report PATH...`: each path a run folder (summary.json), a study folder
(study.json) or a folder of them (three levels deep), of any case, bundled or not. Says what it
read and what it skipped, and why: a folder with neither, a summary.json or study.json that is
unreadable (reader.py), a run of another nappe version, an FV run, a study's runs that are not
there."""
import os

from .data import Run, Study, Unreadable, find_folders, shown

DEPTH = 3


class Inputs:
    def __init__(self):
        self.runs, self.studies = [], []
        self.read, self.skipped = [], []  # manifest entries: {"path", "kind", ...} / {"path", "why"}
        self._seen = set()

    def skip(self, path, why):
        self.skipped.append({"path": shown(path), "why": why})

    def lines(self):
        """What was read and skipped, one line each, as the command prints them."""
        n, k = len(self.runs), len(self.studies)
        out = [f"read {n} run folder{'' if n == 1 else 's'} and {k} stud{'y' if k == 1 else 'ies'}"]
        out += [f"  {e['kind']:5} {e['path']}: {e['what']}" for e in self.read]
        if self.skipped:
            out.append(f"skipped {len(self.skipped)}:")
            out += [f"  {e['path']}: {e['why']}" for e in self.skipped]
        return out


def other_version(run, version):
    v = run.summary.get("version")
    if version and v != version:
        return (f"made by nappe {v} (commit {run.summary.get('commit', '?')}), this is nappe {version}: "
                "its files may not mean what this report reads (run it again)")
    return None


def add_run(inp, run, version):
    why = run.problem or other_version(run, version)
    if why is None and str(run.summary.get("method", "")).startswith("fv"):
        why = "an FV run (nappe fv): the report puts one beside the weir's SPH runs only (make_report.py --fv-run)"
    if why:
        inp.skip(run.folder, why)
        return
    inp.runs.append(run)
    inp.read.append({"path": shown(run.folder), "kind": "run", "case": run.case_name,
                     "what": f"{run.case_name}, {run.status}, \u0394 = {run.dx:g} m, t_end = "
                             f"{run.summary.get('t_end'):g} s"})


def add_study(inp, study, version):
    if study.problem:
        inp.skip(study.folder, study.problem)
        return
    study.vet = lambda run: other_version(run, version)  # a run of another version is left out, and said
    runs = study.runs()
    for label, why in study.missing.items():
        inp.skip(os.path.join(study.folder, label), f"run of study {study.name}: {why}")
    if not runs:
        inp.skip(study.folder, f"none of its {len(study.rows)} runs is readable")
        return
    for r in runs:
        inp._seen.add(r.folder)
    inp.studies.append(study)
    try:
        over = ", ".join(study.axis_parameters()) or "-"
    except Unreadable as e:  # an axis without a readable parameter: said here, and by its parts
        over = f"? ({e})"
    inp.read.append({"path": shown(study.folder), "kind": "study", "case": study.case_name,
                     "what": f"{study.case_name}, {study.mode} over {over}, {len(runs)} of {len(study.rows)} runs"})


def gather(paths, version=None):
    """The runs and studies under `paths` (Inputs), each checked."""
    inp = Inputs()
    run_folders = []
    for p in paths:
        if not os.path.exists(p):
            inp.skip(p, "no such file or folder")
            continue
        if not os.path.isdir(p):
            if os.path.basename(p) in ("summary.json", "study.json"):
                p = os.path.dirname(os.path.abspath(p))
            else:
                inp.skip(p, "not a folder (give a run folder, a study folder or a folder of them)")
                continue
        studies = find_folders(p, DEPTH, "study.json")
        runs = [f for f in find_folders(p, DEPTH, "summary.json") if f not in studies]
        if not studies and not runs:
            inp.skip(p, f"no run folder (summary.json) or study folder (study.json) in it, {DEPTH} levels deep")
        for f in studies:
            add_study(inp, Study(f), version)
        run_folders += runs
    for f in run_folders:
        run = Run(f)
        if run.folder not in inp._seen:
            inp._seen.add(run.folder)
            add_run(inp, run, version)
    return inp
