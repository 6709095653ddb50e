"""The one reader of the files a run or a study wrote (summary.json, probes.csv, case.toml,
snapshots, probe CSVs, study.json, convergence.json, critical_cfl.json). Every read of the
report goes through it, and it trusts no type: what does not match the file's schema below is
Unreadable, with a message that names the file and the key or line and says what is wrong.

A JSON or TOML file is checked against its schema as it is read: a wrong type at the top (a
summary.json that is a list) makes the whole file Unreadable; a wrong type below (a string
where a number goes) leaves the rest readable, and reading that one key raises Unreadable
(`Checked`), so that only the part of the report that needs it says "not readable". A CSV
with a row of the wrong length, or a column of numbers with a word in it, and a .vtp that does
not parse or whose arrays do not fit its points, are Unreadable whole. A missing file is not
unreadable: the readers return None, and the report says what it did not find.
"""
import csv
import json
import math
import os
import tomllib
import xml.etree.ElementTree as ET

import numpy as np


class Unreadable(Exception):
    """A file that is there but not what it should be; the message names it and what is wrong."""


def shown(path):
    """A path as the report prints it: its last two components, never the machine's absolute path."""
    parts = [q for q in os.path.normpath(str(path)).split(os.sep) if q]
    return os.path.join(*parts[-2:]) if parts else ""


# ---- schemas ---------------------------------------------------------------------------------
class Leaf:
    def __init__(self, name, test):
        self.name, self.test = name, test


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


NUM = Leaf("a number", _is_number)
NUM_OR_NULL = Leaf("a number or null", lambda v: v is None or _is_number(v))
STR = Leaf("a string", lambda v: isinstance(v, str))
STR_OR_NULL = Leaf("a string or null", lambda v: v is None or isinstance(v, str))
BOOL = Leaf("true or false", lambda v: isinstance(v, bool))
ANY = Leaf("anything", lambda v: True)
SCALAR = Leaf("a number, a string or true/false", lambda v: isinstance(v, (int, float, str)))
POINT = [NUM]


class Maybe:
    """A schema or null."""

    def __init__(self, schema):
        self.schema = schema


CHECK = {"name": STR, "label": STR, "value": NUM_OR_NULL, "pass": BOOL, "gated": BOOL, "unit": STR}
SUMMARY = {"case": STR, "version": STR, "commit": STR, "status": STR, "method": STR, "stop_cause": STR,
           "diagnosis": STR, "dx": NUM, "h": NUM, "t_end": NUM, "threads": NUM,
           "particles": {"*": NUM}, "scheme": {"cfl": NUM, "c0": NUM, "*": SCALAR}, "scheme_labels": {"*": STR},
           "scheme_families": {"*": [STR]}, "steps": NUM, "dt_min": NUM, "dt_max": NUM,
           "rhs_evaluations": NUM, "wall_seconds": NUM, "cpu_seconds": NUM, "pair_interactions": NUM,
           "particle_updates": NUM, "updates_per_cpu_second": NUM, "peak_rss_bytes": NUM,
           "phases": {"seconds": {"*": NUM_OR_NULL}, "share": {"*": NUM_OR_NULL}, "*": ANY},
           "metrics": {"*": NUM_OR_NULL}, "checks": [CHECK],
           "outcome": {"verdict": STR, "first_seen": {"*": ANY}, "*": ANY}, "warnings": [STR],
           "mass_balance": {"*": NUM_OR_NULL}, "steady": BOOL, "t_steady": NUM_OR_NULL}
# The keys a run cannot be placed without (its case, how it ended, its spacing and end time):
# a run whose summary.json has one of them wrong is skipped, not drawn in part.
SUMMARY_IDENTITY = ("case", "status", "dx", "t_end", "h", "scheme", "version")
STUDY_ROW = {"label": STR, "folder": STR, "status": STR, "group": STR, "outcome": STR, "dx": NUM_OR_NULL,
             "error": NUM_OR_NULL, "costs": {"*": NUM_OR_NULL}, "metrics": {"*": NUM_OR_NULL}, "*": ANY}
STUDY = {"study": STR, "case": STR, "mode": STR, "runs": [STUDY_ROW],
         "axes": [{"parameter": STR, "values": [ANY], "labels": [STR], "*": ANY}],
         "error": {"metric": STR_OR_NULL, "label": STR_OR_NULL, "reference": ANY, "*": ANY}, "fixed": {"*": ANY},
         "metrics": [STR], "convergence_metrics": [STR], "reused": NUM, "elapsed_seconds": NUM,
         "sum_run_wall_seconds": NUM}
GCI = {"h": [NUM], "type": STR, "p": NUM_OR_NULL, "phi_ext": NUM_OR_NULL, "gci_fine": NUM_OR_NULL,
       "gci_coarse": NUM_OR_NULL, "gci_23": NUM_OR_NULL, "asymptotic_ratio": NUM_OR_NULL, "warnings": [STR],
       "*": ANY}
CONVERGENCE = {"metrics": {"*": [{"group": STR, "points": [{"dx": NUM, "value": NUM_OR_NULL, "status": STR,
                                                           "wall_seconds": NUM_OR_NULL, "*": ANY}],
                                  "gci": Maybe(GCI),
                                  "fitted_order": NUM_OR_NULL, "note": STR, "*": ANY}]}, "*": ANY}
CRITICAL = {"variants": [{"label": STR, "critical_cfl": NUM_OR_NULL, "failing_cfl": NUM_OR_NULL,
                          "trials": [{"cfl": NUM, "outcome": STR, "*": ANY}], "*": ANY}], "*": ANY}
PROBE = {"name": STR, "type": STR, "point": POINT, "points": POINT, "region": POINT, "section_x": NUM,
         "gauge_x": NUM, "*": ANY}
CASE_CHECK = {"metric": STR, "label": STR, "profile": STR, "reference": NUM, "tolerance": NUM, "rel_tolerance": NUM,
              "min": NUM, "max": NUM, "only_wall": [STR], "*": ANY}
CASE = {"name": STR, "solid": [{"polygon": [POINT], "*": ANY}],
        "water": [{"polygon": [POINT], "circle": POINT, "rect": POINT, "*": ANY}],
        "probe": [PROBE], "boundary": [{"name": STR, "type": STR, "rect": POINT, "*": ANY}], "domain": {"box": POINT, "*": ANY},
        "time": {"t_end": NUM, "snapshot_times": POINT, "*": ANY}, "check": [CASE_CHECK]}


def _found(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f"the string {v[:40]!r}"
    if isinstance(v, (int, float)):
        return f"the number {v:g}"
    return "a list" if isinstance(v, list) else "an object"


class Wrong(Exception):
    pass


def _whole(read):
    """A dict method that reads the whole object: it reads the wrong keys too (Checked)."""
    def method(self):
        if self.bad:
            raise Unreadable(next(iter(self.bad.values())))
        return read(self)
    return method


class Checked(dict):
    """A JSON/TOML object whose keys of the wrong type are held apart: reading one raises
    Unreadable with the file, the key and what was found."""

    def __init__(self, items, bad):
        super().__init__(items)
        self.bad = bad

    def __getitem__(self, key):
        if key in self.bad:
            raise Unreadable(self.bad[key])
        return super().__getitem__(key)

    def get(self, key, default=None):
        if key in self.bad:
            raise Unreadable(self.bad[key])
        return super().get(key, default)

    def __bool__(self):  # an object whose keys are all wrong is not an empty one
        return bool(self.bad) or len(self) > 0

    items, values, keys, __iter__ = (_whole(dict.items), _whole(dict.values), _whole(dict.keys),
                                     _whole(dict.__iter__))

    def problems(self):
        """Every wrong key at any depth, in words."""
        out = list(self.bad.values())
        for v in dict.values(self):
            out += _problems(v)
        return out


def _problems(v):
    if isinstance(v, Checked):
        return v.problems()
    if isinstance(v, list):
        return [p for x in v for p in _problems(x)]
    return []


def check(value, schema, file, where=""):
    """`value` against `schema` (a Leaf, {key: schema} with "*" for any other key, or [schema]):
    the value, objects as Checked; a wrong type raises Wrong with the message."""
    key = where or "(top)"
    if isinstance(schema, Maybe):
        return None if value is None else check(value, schema.schema, file, where)
    if isinstance(schema, dict):
        if not isinstance(value, dict):
            raise Wrong(f"{file}: key '{key}': found {_found(value)}, expected an object")
        items, bad = {}, {}
        for k, v in value.items():
            try:
                items[k] = check(v, schema.get(k, schema.get("*", ANY)), file, f"{where}.{k}" if where else str(k))
            except Wrong as e:
                bad[k] = str(e)
        return Checked(items, bad)
    if isinstance(schema, list):
        if not isinstance(value, list):
            raise Wrong(f"{file}: key '{key}': found {_found(value)}, expected a list")
        return [check(v, schema[0], file, f"{where}[{i}]") for i, v in enumerate(value)]
    if not schema.test(value):
        raise Wrong(f"{file}: key '{key}': found {_found(value)}, expected {schema.name}")
    return value


def _checked(data, schema, path):
    try:
        return check(data, schema, shown(path))
    except Wrong as e:
        raise Unreadable(str(e)) from None


# ---- the readers -----------------------------------------------------------------------------
def read_json(path, schema=ANY):
    """A JSON file checked against `schema`; None when it is missing."""
    try:
        with open(path) as f:
            text = f.read()
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError) as e:
        raise Unreadable(f"{shown(path)}: cannot be read ({e})") from None
    try:
        data = json.loads(text)
    except ValueError as e:
        why = "empty" if not text.strip() else f"not valid JSON, truncated or edited? ({e})"
        raise Unreadable(f"{shown(path)}: {why}") from None
    return _checked(data, schema, path)


def read_toml(path, schema=ANY):
    """A TOML file checked against `schema`; None when it is missing."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise Unreadable(f"{shown(path)}: not a readable TOML file ({e})") from None
    return _checked(data, schema, path)


def _number(v):
    return math.nan if v in ("", "nan") else float(v)


def read_csv(path):
    """A CSV with a header row (lines starting with # skipped) as {column: np.array}; a column
    with no number in it stays a list of strings. None when the file is missing or has no row."""
    try:
        with open(path, newline="") as f:
            lines = [(n, line) for n, line in enumerate(f, start=1) if not line.startswith("#")]
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError) as e:
        raise Unreadable(f"{shown(path)}: cannot be read ({e})") from None
    try:
        rows = [(n, r) for (n, _), r in zip(lines, csv.reader(line for _, line in lines))]
    except csv.Error as e:
        raise Unreadable(f"{shown(path)}: not a readable CSV file ({e})") from None
    if len(rows) < 2:
        return None
    head = rows[0][1]
    for n, r in rows[1:]:
        if len(r) != len(head):
            raise Unreadable(f"{shown(path)}: line {n} has {len(r)} fields, its header {len(head)}")
    out = {}
    for k, name in enumerate(head):
        col = [(n, r[k]) for n, r in rows[1:]]
        parsed, words = [], []
        for n, v in col:
            try:
                parsed.append(_number(v))
            except ValueError:
                parsed.append(None)
                words.append((n, v))
        if not words:
            out[name] = np.array(parsed)
        elif all(p is None or math.isnan(p) for p in parsed):  # a column of words (a label, a status)
            out[name] = [v for _, v in col]
        else:
            n, v = words[0]
            raise Unreadable(f"{shown(path)}: line {n}, column '{name}': found {v[:40]!r}, expected a number")
    return out


class Fields(dict):
    """The arrays of one snapshot; a missing one is Unreadable, naming the file."""

    def __init__(self, path, items):
        super().__init__(items)
        self.path = path

    def __missing__(self, key):
        raise Unreadable(f"{shown(self.path)}: no point array '{key}'")


def _xml_root(path, what):
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise Unreadable(f"{shown(path)}: not a readable {what} ({e})") from None


def read_vtp(path):
    """An ASCII .vtp of nappe's VTK writer as {"time", "points" (n x 2), <array>: np.array}."""
    where, root = shown(path), _xml_root(path, "VTK file")
    out = {"time": math.nan}
    try:
        for da in root.iter("DataArray"):
            if da.get("Name") == "TimeValue":
                text = (da.text or "").split()
                out["time"] = float(text[0]) if text else math.nan
        piece = root.find(".//Piece")
        pts = piece.find("Points/DataArray") if piece is not None else None
        if pts is None:
            raise Unreadable(f"{where}: no <Piece> with <Points>")
        n = int(piece.get("NumberOfPoints", "-1"))
        xyz = np.array((pts.text or "").split(), dtype=float)
        if n < 0 or xyz.size != 3 * n:
            raise Unreadable(f"{where}: {xyz.size} point coordinates for NumberOfPoints = {n}")
        out["points"] = xyz.reshape(-1, 3)[:, :2]
        for da in piece.find("PointData") if piece.find("PointData") is not None else []:
            ncomp = int(da.get("NumberOfComponents", "1"))
            vals = np.array((da.text or "").split(), dtype=float)
            if ncomp < 1 or vals.size != n * ncomp:
                raise Unreadable(f"{where}: point array '{da.get('Name')}' has {vals.size} values for {n} points "
                                 f"x {ncomp}")
            out[da.get("Name")] = vals.reshape(-1, ncomp) if ncomp > 1 else vals
    except ValueError as e:
        raise Unreadable(f"{where}: a value that is not a number ({e})") from None
    return Fields(path, out)


def first_line(path):
    """The first line of a text file (a CSV's comment header), '' when it is empty."""
    try:
        with open(path) as f:
            return f.readline()
    except (OSError, UnicodeDecodeError) as e:
        raise Unreadable(f"{shown(path)}: cannot be read ({e})") from None


def read_pvd(path):
    """[(time, file)] of a snapshots.pvd, as written (the files relative to its folder)."""
    where, root = shown(path), _xml_root(path, "VTK collection")
    out = []
    for ds in root.iter("DataSet"):
        try:
            t = float(ds.get("timestep"))
        except (TypeError, ValueError):
            raise Unreadable(f"{where}: a DataSet whose timestep is {ds.get('timestep')!r}, expected a number") \
                from None
        if not ds.get("file"):
            raise Unreadable(f"{where}: a DataSet without a file")
        out.append((t, ds.get("file")))
    return out
