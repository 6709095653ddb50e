#!/usr/bin/env python3
"""The house's rules (docs/design.md), checked over the solver's own includes.

Every folder of solver/ is a room on a floor; a file may include its own room and the rooms
on lower floors, never a room on its own floor or above (an arrow running back up). The
files at solver/'s top (registry.hpp, key_decl.hpp, type_list.hpp, version.hpp) are the base,
floor 0. The physics (kernels, particles, physics, walls, integrators) sits below the case
model, so that it knows nothing of a case, a file, the command line or the harness. Prints
one line per broken rule (file, line, the include, the rule) and exits 1 when any is broken;
a room the table does not know is an error too, so that a new room is placed on a floor on
purpose.

    tools/check_house.py [SOLVER_DIR]   check (default: solver/ beside this script's folder)
    tools/check_house.py --self-test    plant each kind of broken rule in a scratch tree and
                                        check that each is reported (the check can fail)
"""
import os
import re
import sys

# Lowest first. Rooms on one line share a floor and may not include each other.
FLOORS = [
    ["base"],           # registry, key declarations, type lists, version
    ["kernels", "exec"],  # smoothing kernels; the thread team and the phase clock
    ["particles"],      # the particle store, the cell sort and neighbour lists
    ["physics"],        # the scheme's terms and the pair loop
    ["walls", "integrators"],
    ["model"],          # the case as data: Case, CaseError, polygons, thresholds
    ["io"],             # file utilities: checked writes, VTK, limits
    ["boundaries"],     # open boundaries
    ["geometry"],       # the scene: polygons to particles
    ["probes"],         # measurements
    ["stability"],      # outcome detectors
    ["input"],          # the case file: reader, validation, resolved writer
    ["run"],            # the time loop, checkpoints, summaries
    ["fv"],             # the same scene in OpenFOAM
    ["harness"],        # studies
    ["app"],            # the command line
]
FLOOR = {room: k for k, rooms in enumerate(FLOORS) for room in rooms}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def room_of(rel):
    """The room of a path relative to solver/: its first folder, or base for a top file."""
    return rel.split("/")[0] if "/" in rel else "base"


def broken_rules(solver):
    found = []
    for dirpath, _, names in os.walk(solver):
        for name in sorted(names):
            if not name.endswith((".hpp", ".cpp", ".h")):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, solver).replace(os.sep, "/")
            room = room_of(rel)
            if room not in FLOOR:
                found.append(f"{rel}: room '{room}' is on no floor of tools/check_house.py (place it in FLOORS)")
                continue
            with open(path, encoding="utf-8") as f:
                for line_no, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    inc = m.group(1)
                    if not os.path.exists(os.path.join(solver, inc)):
                        continue  # a generated file (version.cpp.in) or a system header in quotes
                    target = room_of(inc)
                    if target == room:
                        continue
                    why = None
                    if target not in FLOOR:
                        why = f"room '{target}' is on no floor"
                    elif FLOOR[target] == FLOOR[room]:
                        why = f"'{room}' and '{target}' share a floor and may not include each other"
                    elif FLOOR[target] > FLOOR[room]:
                        why = f"an arrow up: '{room}' (floor {FLOOR[room]}) includes '{target}' (floor {FLOOR[target]})"
                    if why:
                        found.append(f"{rel}:{line_no}: #include \"{inc}\": {why}")
    return found


def self_test():
    """Each kind of broken rule, planted in a scratch tree, must be found; a sound tree passes."""
    import tempfile
    plants = {
        "physics/term.hpp": '#include "model/case.hpp"\n',        # an arrow up
        "walls/w.cpp": '#include "integrators/i.hpp"\n',           # sideways, same floor
        "attic/a.hpp": "",                                           # a room on no floor
        "run/r.cpp": '#include "physics/term.hpp"\n#include "base.hpp"\n',  # sound
    }
    with tempfile.TemporaryDirectory() as tmp:
        for rel, text in {**plants, "model/case.hpp": "", "integrators/i.hpp": "", "base.hpp": ""}.items():
            os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
            with open(os.path.join(tmp, rel), "w", encoding="utf-8") as f:
                f.write(text)
        found = broken_rules(tmp)
    expected = ["physics/term.hpp:1:", "walls/w.cpp:1:", "attic/a.hpp:"]
    missing = [e for e in expected if not any(f.startswith(e) for f in found)]
    extra = [f for f in found if not any(f.startswith(e) for e in expected)]
    for f in found:
        print("planted:", f)
    if missing or extra:
        print(f"self-test: FAILED (not found: {missing}; reported but sound: {extra})")
        return 1
    print(f"self-test: passed ({len(expected)} planted breaks found, the sound file passed)")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    here = os.path.dirname(os.path.abspath(__file__))
    solver = argv[1] if len(argv) > 1 else os.path.join(here, "..", "solver")
    found = broken_rules(os.path.normpath(solver))
    for f in found:
        print(f)
    rooms = sum(len(r) for r in FLOORS)
    print(f"house: {rooms} rooms on {len(FLOORS)} floors, {len(found)} broken rule(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
