#!/usr/bin/env python3
"""Compares two restart files (run/checkpoint.cpp, format versions 4 to 6: the same layout; 5
holds more of the [steady] monitor's state, 6 the particles' gate_shift after ny) part by part: the case fingerprint, the run
counters with the mass ledger and the probes.csv length, the VTK series, the probe states (the
[steady] monitor's apart), the open boundaries' states and each particle field. Prints the
parts that differ ("same" when none); exit 1 when any differs. Useful when a change adds a key
to case.toml (the fingerprint differs) and the state itself must not change. Between a
version-4 and a version-5 file the steady monitor's state differs by its layout alone; a version-6
file has one particle field more (particles.gate_shift), which an older file lacks.
    tools/restart_parts.py OLD/restart.bin NEW/restart.bin"""
import struct
import sys

FIELDS = [("x", 8), ("y", 8), ("u", 8), ("v", 8), ("rho", 8), ("m", 8), ("p", 8), ("nx", 8), ("ny", 8),
          ("gate_shift", 8), ("kind", 1), ("id", 4), ("penetrated", 1), ("zone", 1), ("list_x", 8), ("list_y", 8)]


def parts(path):
    b = open(path, "rb").read()[:-8]  # without the checksum
    assert b[:8] == b"NAPPERST", path
    version = struct.unpack_from("<I", b, 8)[0]
    assert version in (4, 5, 6), f"{path}: format version {version}, this script reads 4 to 6"
    pos = 12
    out = {"fingerprint": b[pos:pos + 8]}
    pos += 8
    out["counters"] = b[pos:pos + 8 * 20]  # the counters, the mass ledger, the probes.csv length and hash, the snapshot count
    pos += 8 * 20
    start = pos
    for _ in range(struct.unpack_from("<Q", b, pos - 8)[0]):
        pos += 8
        pos += 8 + struct.unpack_from("<Q", b, pos)[0]
    out["snapshots"] = b[start:pos]
    for section in ("probe_states", "boundary_states"):
        count = struct.unpack_from("<Q", b, pos)[0]
        pos += 8
        states = []
        for _ in range(count):
            n = struct.unpack_from("<Q", b, pos)[0]
            states.append(b[pos + 8:pos + 8 + 8 * n])
            pos += 8 + 8 * n
        out[section] = states
    if out["probe_states"]:  # the [steady] monitor is the second-last probe, the outcome monitor last
        out["steady_state"] = out["probe_states"].pop(-2) if len(out["probe_states"]) > 1 else b""
    for name, size in FIELDS:
        if name == "gate_shift" and version < 6:
            continue
        n = struct.unpack_from("<Q", b, pos)[0]
        out["particles." + name] = b[pos + 8:pos + 8 + n * size]
        pos += 8 + n * size
    assert pos == len(b), f"{path}: layout mismatch"
    return out


def main(old, new):
    a, b = parts(old), parts(new)
    diff = [k for k in {**a, **b} if a.get(k) != b.get(k)]
    print(" ".join(diff) if diff else "same")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
