"""Forges a nappe restart file (run/checkpoint.cpp, format version 6) with a VALID checksum:
   forge_restart.py IN OUT WHAT   WHAT: time | negative_step | nan_position | duplicate_id |
                                        negative_density | outside_domain | moved_wall | wall_gate_shift |
                                        list_position |
                                        snapshot_name | next_id | ledger_in | ledger_lost |
                                        dev_beyond_guard | steady_early | outcome_blew_up |
                                        probe_extra | inlet_rows | inlet_velocity
Walks the layout the writer uses (native little-endian), changes one thing, and appends the
FNV-1a checksum of the result, so that only nappe's range checks can refuse it."""
import struct
import sys

src, dst, what = sys.argv[1], sys.argv[2], sys.argv[3]
b = bytearray(open(src, "rb").read()[:-8])  # without the old checksum
assert b[:8] == b"NAPPERST" and struct.unpack_from("<I", b, 8)[0] == 6, "not a version-6 restart file"
pos = 12 + 8  # magic, version, fingerprint
T_AT, STEP_AT = pos, pos + 8
pos += 8 * 20  # t step next_event lost penetrated max_dev dt_min dt_max pairs evaluations list_builds steps_redone,
#   the mass ledger (mass_in mass_out volume_out mass_lost next_id), csv_bytes csv_hash (+n_snap)
n_snap = struct.unpack_from("<Q", b, pos - 8)[0]
snap_name_at = None
for _ in range(n_snap):
    pos += 8
    n = struct.unpack_from("<Q", b, pos)[0]
    snap_name_at = snap_name_at or (pos + 8, n)
    pos += 8 + n
COUNTER = lambda k: 20 + 8 * k  # the k-th 8-byte field of the counters (run/checkpoint.hpp RunCounters)
states = []  # (offset of the count, count): the probes' states (the [steady] and outcome monitors last), then
n_probes = struct.unpack_from("<Q", b, pos)[0]  # the open boundaries'
pos += 8
for _ in range(n_probes):
    states.append((pos, struct.unpack_from("<Q", b, pos)[0]))
    pos += 8 + 8 * states[-1][1]
n_boundaries = struct.unpack_from("<Q", b, pos)[0]  # open boundaries' states
pos += 8
for _ in range(n_boundaries):
    states.append((pos, struct.unpack_from("<Q", b, pos)[0]))
    pos += 8 + 8 * states[-1][1]
field = {}  # name -> (offset of data, count, item size)
for name, size in [("x", 8), ("y", 8), ("u", 8), ("v", 8), ("rho", 8), ("m", 8), ("p", 8), ("nx", 8), ("ny", 8),
                   ("gate_shift", 8), ("kind", 1), ("id", 4), ("penetrated", 1), ("zone", 1), ("list_x", 8), ("list_y", 8)]:
    n = struct.unpack_from("<Q", b, pos)[0]
    field[name] = (pos + 8, n, size)
    pos += 8 + n * size
assert pos == len(b), "layout mismatch"
kind_at = field["kind"][0]
fluid = [i for i in range(field["kind"][1]) if b[kind_at + i] == 0]
wall = [i for i in range(field["kind"][1]) if b[kind_at + i] != 0]
put = lambda f, i, fmt, v: struct.pack_into(fmt, b, field[f][0] + i * field[f][2], v)
if what == "time":
    struct.pack_into("<d", b, T_AT, 1e300)
elif what == "negative_step":
    struct.pack_into("<q", b, STEP_AT, -5)
elif what == "nan_position":
    put("x", fluid[0], "<d", float("nan"))
elif what == "duplicate_id":
    put("id", 1, "<I", struct.unpack_from("<I", b, field["id"][0])[0])
elif what == "negative_density":
    put("rho", fluid[0], "<d", -1000.0)
elif what == "outside_domain":
    put("y", fluid[0], "<d", 1e6)
elif what == "moved_wall":
    put("x", wall[0], "<d", struct.unpack_from("<d", b, field["x"][0] + wall[0] * 8)[0] + 0.5)
elif what == "wall_gate_shift":  # a wall particle seen from farther than the case lets it be
    put("gate_shift", wall[0], "<d", 0.5)
elif what == "list_position":  # the neighbour lists' position of a fluid particle, far outside
    put("list_x", fluid[0], "<d", 1e30)
elif what == "snapshot_name":  # same length, another folder
    at, n = snap_name_at
    b[at:at + n] = (b"../" + b"x" * (n - 3))[:n]
elif what == "next_id":  # 2^32: the next inserted particle would get id 0 again
    struct.pack_into("<Q", b, COUNTER(16), 1 << 32)
elif what == "ledger_in":  # inflow booked in a closed case
    struct.pack_into("<d", b, COUNTER(12), 5.0)
elif what == "ledger_lost":  # mass lost that no particle took
    struct.pack_into("<d", b, COUNTER(15), struct.unpack_from("<d", b, COUNTER(15))[0] + 1.0)
elif what == "dev_beyond_guard":  # a density deviation the guard would have stopped
    struct.pack_into("<d", b, COUNTER(5), 0.5)
elif what == "steady_early":  # the [steady] monitor (second-last probe) says steady at t = 0.001 s
    at, n = states[n_probes - 2]
    struct.pack_into("<d", b, at + 8, 0.001)
elif what == "outcome_blew_up":  # the outcome monitor (last probe) saw a blow-up (Outcome index 1)
    at, n = states[n_probes - 1]
    struct.pack_into("<dd", b, at + 8 + 8 * (5 + 6), 1.0, 0.001)
elif what == "probe_extra":  # one number more in the first probe's state
    at, n = states[0]
    struct.pack_into("<Q", b, at, n + 1)
    b[at + 8 + 8 * n:at + 8 + 8 * n] = struct.pack("<d", 1.0)
elif what == "inlet_rows":  # the first open boundary (an inlet): a billion rows
    at, n = states[n_probes]
    struct.pack_into("<d", b, at + 8, 1e9)
elif what == "inlet_velocity":  # ... and a velocity that is not its q / (N dx)
    at, n = states[n_probes]
    struct.pack_into("<d", b, at + 16, struct.unpack_from("<d", b, at + 16)[0] * 2)
else:
    sys.exit("unknown forgery " + what)
h = 1469598103934665603
for ch in b:
    h = ((h ^ ch) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
open(dst, "wb").write(bytes(b) + struct.pack("<Q", h))
