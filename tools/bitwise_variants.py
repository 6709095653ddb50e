#!/usr/bin/env python3
"""The runs of the bitwise gate (tools/compare_bitwise.sh), derived from a nappe binary's
registries (`nappe keys --json`) and the checkout's case folders, not from a list kept here.

  bitwise_variants.py variants NAPPE CASES    one line per run: name|case|args|requires
  bitwise_variants.py members NAPPE           one line per family member: family=member

The runs:
  1. every bundled case (a folder of CASES with a case.toml) at the arguments of its fast
     ctest (the nappe_case_test entries labelled `fast` in the case's tests.cmake; a case
     without one runs at its own defaults), named after the case. An entry whose ARGS use a
     family's variable (the tank's `--set wall=${wall}`) runs once per member that the
     registry lists, named <prefix>_<member> (the tank's prefix is `tank`);
  2. the special variants below (pieces no bundled case uses at its defaults);
  3. a short hydrostatic_tank run (`--t-end 0.3 --set <key>=<member>`), named
     tank_<family>_<member>, for every member of a family (wall, integrator, kernel, density)
     that no run of 1 and 2 uses: what each run uses is read from `nappe check`'s resolved
     configuration, so that a new member is exercised as soon as the registry lists it.
`requires` names the members a run sets (--set), space-separated: a binary whose registry
lacks one has no result for that run (compare_bitwise.sh reports "new, no reference").
Lines starting with `#` say which run covers each member. Exit 2 when the registry cannot
be read.
"""
import json
import re
import shlex
import subprocess
import sys
import tomllib
from pathlib import Path

FAMILIES = ("wall", "integrator", "kernel", "density")  # the short names --set knows
# Names kept stable (references made before the registry drove the list compare with them).
PREFIX = {"hydrostatic_tank": "tank"}
SHORT_CASE = "hydrostatic_tank"
SHORT_ARGS = "--t-end 0.3"
SPECIAL = [  # name, case, args: pieces no bundled case uses at its defaults (short runs)
    ("tank_delta_sph_wendland", "hydrostatic_tank", "--t-end 0.3 --set density=delta_sph --set kernel=wendland_c2"),
    ("tank_none_cubic_exact", "hydrostatic_tank",
     "--t-end 0.3 --set density=none --set kernel=cubic_spline --set discretisation.kernel_table=false"),
    ("tank_dynamic_visc_pc", "hydrostatic_tank",
     "--t-end 0.3 --set wall=dynamic --set scheme.artificial_viscosity=0.05 --set integrator=predictor_corrector "
     "--set scheme.diffusion_hydrostatic_correction=true"),
    ("drop_symplectic_exact", "elliptical_drop",
     "--t-end 0.002 --set integrator=symplectic --set discretisation.kernel_table=false"),
    ("tank_laminar_dynamic", "hydrostatic_tank", "--t-end 0.3 --set physics.nu=1e-3 --set wall=dynamic"),
    ("tank_laminar_hybrid", "hydrostatic_tank", "--t-end 0.3 --set physics.nu=1e-3"),
]
CASE_ORDER = ("elliptical_drop", "hydrostatic_tank")  # first, as before; then the rest by name


def fail(msg):
    print(f"bitwise_variants: {msg}", file=sys.stderr)
    sys.exit(2)


def registry(nappe):
    """{family: (full key, [members], default)} from `nappe keys --json`."""
    try:
        out = subprocess.run([nappe, "keys", "--json"], capture_output=True, text=True, check=True).stdout
        keys = json.loads(out)
    except (OSError, subprocess.CalledProcessError, json.JSONDecodeError) as e:
        fail(f"{nappe} keys --json: {e}")
    fams = {}
    for f in FAMILIES:
        key, members, default = None, [], None
        for k in keys:
            name = k.get("key", "")
            if k.get("type") == "choice" and " = " in name:
                parent, member = name.split(" = ", 1)
                if "(" not in parent and parent.split(".")[-1] == f:
                    key = key or parent
                    if parent == key and member not in members:
                        members.append(member)
            elif k.get("type") == "string" and "(" not in name and name.split(".")[-1] == f:
                key = key or name
                if name == key:
                    default = k.get("default")
                    # Families read as a plain choice list their members in "allowed" only.
                    for m in (s.strip() for s in k.get("allowed", "").split(",")):
                        if re.fullmatch(r"[A-Za-z0-9_]+", m) and m not in members:
                            members.append(m)
        if not key or not members:
            fail(f"{nappe} keys --json lists no family '{f}' (no choice lines and no allowed list)")
        fams[f] = (key, members, default)
    return fams


def family_sets(args, fams):
    """{family: member} that args set with --set (short or full key)."""
    toks = shlex.split(args)
    out = {}
    for i, t in enumerate(toks):
        if t == "--set" and i + 1 < len(toks) and "=" in toks[i + 1]:
            k, v = toks[i + 1].split("=", 1)
            for f, (key, _, _) in fams.items():
                if k in (f, key):
                    out[f] = v
    return out


def fast_entries(tests_cmake):
    """[(ctest name, ARGS text)] of the nappe_case_test calls labelled fast."""
    text = re.sub(r"#[^\n]*", "", tests_cmake.read_text())
    entries = []
    for m in re.finditer(r"nappe_case_test\s*\(", text):
        depth, i = 1, m.end()
        while i < len(text) and depth:
            depth += {"(": 1, ")": -1}.get(text[i], 0)
            i += 1
        toks = shlex.split(text[m.end():i - 1])
        fields, cur = {}, None
        for t in toks:
            if t in ("NAME", "CASE", "LABELS", "TIMEOUT", "ARGS"):
                cur = t
                fields.setdefault(t, [])
            elif cur:
                fields[cur].append(t)
        labels = ";".join(fields.get("LABELS", [])).split(";")
        if "fast" in labels:
            entries.append(((fields.get("NAME") or ["?"])[0], " ".join(fields.get("ARGS", []))))
    return entries


def case_variants(cases, fams):
    dirs = sorted((d for d in Path(cases).iterdir() if (d / "case.toml").is_file()),
                  key=lambda d: (CASE_ORDER.index(d.name) if d.name in CASE_ORDER else len(CASE_ORDER), d.name))
    out = []
    for d in dirs:
        entries = fast_entries(d / "tests.cmake") if (d / "tests.cmake").is_file() else []
        if not entries:
            out.append((d.name, d.name, ""))
            continue
        for n, (test, args) in enumerate(entries):
            var = re.search(r"\$\{(\w+)\}", args)
            if var and var.group(1) in fams:
                for m in fams[var.group(1)][1]:
                    out.append((f"{PREFIX.get(d.name, d.name)}_{m}", d.name, args.replace(var.group(0), m)))
            elif var:
                fail(f"{d / 'tests.cmake'}: fast entry {test} uses ${{{var.group(1)}}}, not a family")
            else:
                out.append((d.name if n == 0 else test, d.name, args))
    return out


def resolved(nappe, cases, case, args):
    """The resolved configuration a run uses (nappe check with its --dx and --set), or None."""
    toks, keep = shlex.split(args), []
    for i, t in enumerate(toks):
        if t in ("--dx", "--set") and i + 1 < len(toks):
            keep += [t, toks[i + 1]]
    r = subprocess.run([nappe, "check", str(Path(cases) / case / "case.toml"), *keep], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    try:
        return tomllib.loads(r.stdout)
    except tomllib.TOMLDecodeError:
        return None


def lookup(cfg, key):
    for part in key.split("."):
        if not isinstance(cfg, dict) or part not in cfg:
            return None
        cfg = cfg[part]
    return cfg if isinstance(cfg, str) else None


def variants(nappe, cases):
    fams = registry(nappe)
    runs = case_variants(cases, fams) + SPECIAL
    names = [r[0] for r in runs]
    if len(set(names)) != len(names):
        fail(f"two runs of the same name: {sorted(n for n in names if names.count(n) > 1)}")
    used = {f: {} for f in fams}  # family -> member -> the first run that sets it, else uses it
    for name, case, args in runs:
        for f, m in family_sets(args, fams).items():
            used[f].setdefault(m, name)
    for name, case, args in runs:
        cfg = resolved(nappe, cases, case, args)
        sets = family_sets(args, fams)
        for f, (key, _, default) in fams.items():
            m = (lookup(cfg, key) if cfg else None) or sets.get(f) or default
            used[f].setdefault(m, name)
    for f, (key, members, _) in fams.items():
        for m in members:
            if m not in used[f]:
                name = f"tank_{f}_{m}"
                runs.append((name, SHORT_CASE, f"{SHORT_ARGS} --set {key}={m}"))
                used[f][m] = name + " (new: no run above uses it)"
        print(f"# {f} ({key}): " + ", ".join(f"{m} <- {used[f][m]}" for m in members))
    for name, case, args in runs:
        req = " ".join(f"{f}={m}" for f, m in family_sets(args, fams).items())
        print(f"{name}|{case}|{args}|{req}")


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "variants":
        variants(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "members":
        for f, (_, members, _) in registry(sys.argv[2]).items():
            for m in members:
                print(f"{f}={m}")
    else:
        fail("usage: bitwise_variants.py variants NAPPE CASES | members NAPPE")


if __name__ == "__main__":
    main()
