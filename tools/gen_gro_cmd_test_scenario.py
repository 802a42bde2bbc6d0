#!/usr/bin/env python3
"""Writes the command-test scenario hil/scenarios/gro-obc-commands.json: the GRO OBC ground-command test over
the bus (issue 5:
"a command test that sends every App. D command with a valid value, an out-of-range value and a malformed
frame, and checks the acknowledgements and that rejected commands changed nothing"). GRO-D-R1, R3, R5,
R6, R7.

For every row of the dictionary fsw/gro/obc/cmd/gro_cmd_dict.tsv (read by tools/pil/gro_cmd_dict.py, the one
reader of the TSV), in order (D001-D187, then A001...):
  parametric rows   below the minimum and above the maximum (R*4: the neighbouring float32 of the float32
                    limit; R*8: the neighbouring double), or two values outside the allowed set; for R*4 and
                    R*8 a NaN (and every fourth R*4 row an Inf) as raw frames; the maximum itself (accepted,
                    the limit is inclusive); a valid value that differs from the one in effect (accepted)
  fixed rows        the command with CMD_VALUE != 0 (RESERVED), then the command (accepted)
  every row         every third row a short frame (BAD_LENGTH), then a frame with a wrong CMD_TYPE
                    (WRONG_TYPE)
then unknown opcodes, zero-length and two-byte frames, and the R*8 sequence faults (second half without a
first half, a staged half dropped by another frame or by a short frame, a second half with the wrong
sequence number or opcode, a first half restaged).

The expected acknowledgement of every frame (status, and ACK_VALUE = the value of the command's primary
variable in effect after the frame, in the ack encoding of fsw/icd/gro.dbc) comes from an independent model
in this file: the variables (var, elem) with the TSV's boot values ("Y"/"P" fixed rows, parametric
defaults, 0 otherwise), the fixed values and side_effects column, and the frame rules of the GND_CMD /
OBC_CMD_ACK comments in gro.dbc and gro_cmd.h. It does not read the generated C table and shares nothing
with its generator (tools/gen_gro_cmd_table.py) but the TSV reader, which returns the rows as written: every
meaning (opcodes, wire types, ranges, boot values, side effects) is worked out here again. The one
node-side writes the model knows of: EPHEM clears EPH_LOAD_PEND, ATTEST ATT_LOAD_PEND, ATT_INIT_PEND and
DBC_PATCH_PEND at the next STEP (gro_obc.c apply_variables). A rejected frame's ack carrying the value in effect before it proves it changed nothing.

Mode commands (the variable ACADMDG: STAND .. VELCON, MODE) are ground requests to MODECON (GRO-D-R4, issue 14):
the model keeps the ACAD mode (SM from the first MODECON cycle at tick 0, GRO-5.2.4.6-R4) and the pending
request; a request Table 5-7 does not allow from the current mode (written out again below from the seed's
printed matrix), for the current mode (R12) or outside 1..7 (THRCOM, ORBCON, D-121) is acknowledged NOT_ALLOWED
with the pending request (or 0) in effect; a second accepted request before the MODECON cycle replaces the first
(SUPERSEDED, D-122). MODECON runs in the even ticks (every 256 ms, Table 5-5) after that tick's commands: the
pending request takes effect and ACADMDG returns to 0 (R14). The scenario checks the effect: the modes
OBC_TLM_MODE shows, in order, and MODECON's refused / cancelled counters.

Frames go out at most FRAMES_PER_TICK per 128 ms tick (an R*8 pair is never split), in script order, each
dictionary row from a new tick. Epoch, orbit, attitude and sensor settings are copied from
gro-obc-sensing.json: re-run after changing it or the dictionary.

    .venv/bin/python tools/gen_gro_cmd_test_scenario.py [--check]

--check exits 1 when the committed scenario differs from what this script would write.
"""
import argparse
import datetime
import json
import math
import os
import re
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from tools.pil import icd  # noqa: E402
from tools.pil.gro_cmd_dict import PATH as TSV, read_rows  # noqa: E402

BASE = os.path.join(ROOT, "hil", "scenarios", "gro-obc-sensing.json")
OUT = os.path.join(ROOT, "hil", "scenarios", "gro-obc-commands.json")

GND_CMD_ID = 0x050
WIRE = {"Byte": 1, "L1": 2, "I4": 3, "R4": 4, "R8": 5}
R8_LO = 6
TICK_S = 0.128
FIRST_TICK = 2            # commands start at t = 0.256 s
FRAMES_PER_TICK = 4
MARGIN_TICKS = 40         # > 2 OBC_CMD_COUNT periods (every 16 ticks) after the last command
SIDE_RE = re.compile(r"([a-z_][a-z0-9_]*)\[(\d+)\]:(Byte|L1|I4|R4|R8)=(-?[\d.eE+-]+)")
SIDE_CTYPE = {"Byte": "u8", "L1": "bool", "I4": "i32", "R4": "f32", "R8": "f64"}
UNKNOWN_OPCODES = [0, 188, 199, 200, 300, 999, 65535]

# Valid values chosen per command where the generic choice would be meaningless: a complete, valid
# TDRS-East element set for the EPHSEL..EPHLOAD sequence (geosynchronous, epoch = the scenario epoch), so
# that EPHEM takes it.
VALID = {"EPHSEL": 1, "EPHA": 42164.17, "EPHE": 0.0002, "EPHI": 0.001, "EPHRAAN": 0.5, "EPHARGP": 0.3,
         "EPHM0": 1.2}
SCLK_EPOCH_JD = icd.gro_sclk_epoch_jd()  # TCON epoch 1957-09-01 0h (gro.dbc SCLK)


# ----------------------------------------------------------------------------- encodings
def f32(x):
    """x rounded to float32 (as a Python float)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def f32_bits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def f32_of_bits(b):
    return struct.unpack("<f", struct.pack("<I", b & 0xFFFFFFFF))[0]


def f32_next(x, up):
    """The neighbouring float32 of float32 x (towards +inf if up)."""
    b = f32_bits(x)
    if x == 0.0:
        return f32_of_bits(1) if up else -f32_of_bits(1)
    if (x > 0.0) == up:
        return f32_of_bits(b + 1)
    return f32_of_bits(b - 1)


def i32_bits(i):
    return int(i) & 0xFFFFFFFF


def frame(opcode, seq, wire, value_bits, dlc=8):
    return list(struct.pack("<HBBI", opcode & 0xFFFF, seq & 0xFF, wire & 0xFF, value_bits & 0xFFFFFFFF))[:dlc]


def ack_statuses():
    """ACK_STATUS codes from the VAL_ table of OBC_CMD_ACK in gro.dbc: name -> code."""
    st = icd.choices("gro", "OBC_CMD_ACK", "ACK_STATUS")
    if not st:
        raise SystemExit("gen_gro_cmd_test_scenario: gro.dbc has no ACK_STATUS value table in OBC_CMD_ACK")
    return st


ST = ack_statuses()


# ----------------------------------------------------------------------------- dictionary
def read_dictionary(path=TSV):
    """The dictionary rows (tools/pil/gro_cmd_dict.py) with what the model needs worked out from the cells:
    opcode (Dnnn -> nnn, Annn -> 200 + nnn, gro.dbc GND_CMD), wire type, range, allowed set, fixed value,
    side effects."""
    rows = []
    for r in read_rows(path):
        n = int(r["id"][1:])
        r = dict(r)
        r["opcode"] = n if r["id"][0] == "D" else 200 + n
        r["elem"] = int(r["elem"])
        r["wire"] = WIRE[r["type"]]
        r["param"] = r["kind"] == "param"
        r["lo"] = float(r["min"]) if r["min"] else None
        r["hi"] = float(r["max"]) if r["max"] else None
        r["allowed_set"] = [float(x) for x in r["allowed"].split(",")] if r["allowed"] else []
        r["fixed_value"] = float(r["value"]) if r["value"] else None
        r["sides"] = [(m.group(1), int(m.group(2)), SIDE_CTYPE[m.group(3)], float(m.group(4)))
                      for m in SIDE_RE.finditer(r["side_effects"])]
        rows.append(r)
    return rows


# Seed Table 5-7 (lines 6210-6222), the ground's letters G: FROM mode -> the modes it may request (D-120 reads
# the garbled SM row; the ground's cells are the same either way).
GROUND_TABLE_57 = {1: {2, 3, 4, 5, 6}, 2: {1, 3, 4, 5, 6}, 3: {1, 2, 4, 5, 6}, 4: {1, 2, 3, 5, 6},
                   5: {1, 2, 3, 4, 6}, 6: {1, 2, 3, 4, 5, 7}, 7: {1, 5, 6}}
MODE_VAR = ("acadmdg", 0)


# ----------------------------------------------------------------------------- the independent model
class Model:
    """The command variables and the decoder rules of the GND_CMD interface (gro.dbc, gro_cmd.h)."""

    def __init__(self, rows):
        self.by_opcode = {r["opcode"]: r for r in rows}
        self.ctype = {}
        self.val = {}
        for r in rows:
            self.ctype[(r["var"], r["elem"])] = r["ctype"]
            for v, e, ct, _ in r["sides"]:
                self.ctype.setdefault((v, e), ct)
        for k in self.ctype:
            self.val[k] = 0.0  # no boot value given: 0
        for r in rows:  # App. D "(default)" fixed rows (Y) and project boot decisions (P); parametric defaults
            k = (r["var"], r["elem"])
            if not r["param"] and r["default"] in ("Y", "P"):
                self.val[k] = self._stored(k, r["fixed_value"])
            elif r["param"] and r["default"]:
                self.val[k] = self._stored(k, float(r["default"]))
        self.side_written = set()  # (var, elem) last written as another command's side effect (GRO-D-R6)
        self.pending = None        # staged R*8 first half: (opcode, seq, hi)
        self.accepted = self.rejected = self.aborted = 0
        self.mode = 1              # ACADMD: SM from the first MODECON cycle (tick 0)
        self.modes = [1]           # the modes entered, in order
        self.mode_refused = self.mode_cancelled = 0

    def _stored(self, k, x):
        ct = self.ctype[k]
        if ct == "f32":
            return f32(x)
        if ct == "bool":
            return 1.0 if x > 0.5 else 0.0
        if ct in ("u8", "i8", "i32"):
            return float(int(x))
        return x  # f64

    def value(self, r):
        return self.val[(r["var"], r["elem"])]

    def ack_bits(self, r):
        """ACK_VALUE of command row r: integers as int32, R*4 float32 bits, R*8 float32 bits of the double."""
        if r is None:
            return 0
        k = (r["var"], r["elem"])
        x = self.val[k]
        if self.ctype[k] in ("f32", "f64"):
            return f32_bits(x)
        return i32_bits(int(x))

    def _write(self, r, x):
        k = (r["var"], r["elem"])
        self.val[k] = self._stored(k, x)
        self.side_written.discard(k)
        for v, e, _, sv in r["sides"]:
            self.val[(v, e)] = self._stored((v, e), sv)
            self.side_written.add((v, e))

    def _check(self, r, x):
        if not math.isfinite(x):
            return "NOT_FINITE"
        if r["allowed_set"]:
            return "ACCEPTED" if x in r["allowed_set"] else "NOT_ALLOWED"
        lo, hi = r["lo"], r["hi"]
        if r["wire"] == WIRE["R4"]:  # a float32 value against the float32 limits
            lo, hi = f32(lo), f32(hi)
        return "OUT_OF_RANGE" if (x < lo or x > hi) else "ACCEPTED"

    def _mode_request(self, r, before):
        """MODECON's answer to an accepted ACADMDG write: ACCEPTED (pending until the next even tick) or
        NOT_ALLOWED with the value before it restored."""
        if (r["var"], r["elem"]) != MODE_VAR:
            return "ACCEPTED"
        g = int(self.val[MODE_VAR])
        if g not in GROUND_TABLE_57.get(self.mode, set()):
            self.val[MODE_VAR] = before
            self.mode_refused += 1
            return "NOT_ALLOWED"
        if before != 0:
            self.mode_cancelled += 1
        return "ACCEPTED"

    def _decide(self, data):
        """(status name, dictionary row or None) of one frame; updates the variables."""
        before = self.val.get(MODE_VAR, 0.0)
        st, r = self._decide_frame(data)
        if st == "ACCEPTED" and r is not None:
            st = self._mode_request(r, before)
        return st, r

    def _decide_frame(self, data):
        """(status name, dictionary row or None) of one frame by the dictionary rules alone."""
        had = self.pending is not None
        if len(data) != 8:
            if had:
                self.aborted += 1
            self.pending = None
            return "BAD_LENGTH", None
        opcode, seq, typ, raw = struct.unpack("<HBBI", bytes(data))
        r = self.by_opcode.get(opcode)
        if r is not None and r["wire"] == WIRE["R8"] and typ == R8_LO:
            p, self.pending = self.pending, None
            if p is None or p[0] != opcode or seq != ((p[1] + 1) & 0xFF):
                if had:
                    self.aborted += 1
                return "SEQUENCE", r
            x = struct.unpack("<d", struct.pack("<Q", (p[2] << 32) | raw))[0]
            st = self._check(r, x)
            if st == "ACCEPTED":
                self._write(r, x)
            return st, r
        if had:
            self.aborted += 1
            self.pending = None
        if r is None:
            return "UNKNOWN_OPCODE", None
        if typ != r["wire"]:
            return "WRONG_TYPE", r
        if not r["param"]:
            if raw != 0:
                return "RESERVED", r
            self._write(r, r["fixed_value"])
            return "ACCEPTED", r
        if r["wire"] == WIRE["R8"]:
            self.pending = (opcode, seq, raw)
            return "PENDING", r
        if r["wire"] == WIRE["Byte"] and raw > 255 or r["wire"] == WIRE["L1"] and raw > 1:
            return "OUT_OF_RANGE", r
        x = float(raw if r["wire"] in (WIRE["Byte"], WIRE["L1"]) else
                  (struct.unpack("<i", struct.pack("<I", raw))[0] if r["wire"] == WIRE["I4"] else f32_of_bits(raw)))
        st = self._check(r, x)
        if st == "ACCEPTED":
            self._write(r, x)
        return st, r

    def apply(self, data):
        """Expected acknowledgement of one GND_CMD frame (bytes as a list): dict(opcode, seq, status, value_bits)."""
        st, r = self._decide(data)
        if st == "ACCEPTED":
            self.accepted += 1
        elif st != "PENDING":
            self.rejected += 1
        echo = len(data) >= 3
        opcode = (data[0] | (data[1] << 8)) if echo else 0
        # a frame that is not 8 bytes is not decoded: the ack echoes what it can and reports no variable
        bits = self.ack_bits(r) if st not in ("BAD_LENGTH", "UNKNOWN_OPCODE") else 0
        k = (r["var"], r["elem"]) if r is not None else None
        return {"opcode": opcode, "seq": data[2] if echo else 0, "status": ST[st], "value_bits": bits,
                "_st": st, "_side": k in self.side_written}

    def step(self, tick):
        """The STEP of `tick`: EPHEM takes (or refuses) a committed element set and clears EPH_LOAD_PEND; ATTEST
        takes the staged DBC set (ATTLOAD), the FLTINIT request (ATTINIT) and a DBC patch (DBCPATCH) and clears
        their flags (gro_obc.c); in an even tick MODECON takes the pending mode request and clears ACADMDG."""
        for k in (("eph_load_pend", 0), ("att_load_pend", 0), ("att_init_pend", 0), ("dbc_patch_pend", 0)):
            if k in self.val:
                self.val[k] = 0.0
        if tick % 2 == 0:
            g = int(self.val.get(MODE_VAR, 0.0))
            if g != 0:
                self.mode = g
                self.modes.append(g)
            self.val[MODE_VAR] = 0.0


# ----------------------------------------------------------------------------- the scenario
class Script:
    """Packs frames into ticks and runs the model along, tick by tick."""

    def __init__(self, model):
        self.m = model
        self.tick = FIRST_TICK
        self.in_tick = 0
        self.seq = 1
        self.ground, self.expect = [], []

    def next_seq(self, n=1):
        q = self.seq
        self.seq = (self.seq + n) & 0xFF
        return q

    def _advance(self):
        self.m.step(self.tick)  # the STEP that ends the tick
        self.tick += 1
        self.in_tick = 0

    def fit(self, n):
        """The next n frames go out in one tick."""
        if self.in_tick + n > FRAMES_PER_TICK:
            self._advance()

    def new_tick(self):
        if self.in_tick:
            self._advance()

    def send(self, entry, frames, want, req, what):
        """entry: the ground entry without t_s; frames: its GND_CMD frames (byte lists) as pil encodes them;
        want: the intended status names (checked against the model); req: requirement tags of the acks."""
        self.fit(len(frames))
        want = [w() if callable(w) else w for w in want]  # a mode command's answer depends on the mode now
        self.in_tick += len(frames)
        t = round(self.tick * TICK_S, 3)
        self.ground.append(dict({"t_s": t}, **entry))
        for fr, w in zip(frames, want):
            a = self.m.apply(fr)
            if a["_st"] != w:
                raise SystemExit(f"gen_gro_cmd_test_scenario: {what}: the model says {a['_st']}, the script meant {w}")
            tags = list(req) + (["R6"] if a["_side"] and a["_st"] != "ACCEPTED" and "R6" not in req else [])
            self.expect.append({"t_s": t, "seq": a["seq"], "opcode": a["opcode"], "status": a["status"],
                                "value_bits": a["value_bits"], "req": tags, "what": what})

    def cmd(self, r, value, want, req, what):
        """A dictionary command as {cmd, value, seq}, which pil encodes (tools/pil/gro_cmd.py)."""
        n = 2 if r["wire"] == WIRE["R8"] else 1
        q = self.next_seq(n)
        e = {"cmd": r["mnemonic"], "seq": q}
        if r["param"]:
            e["value"] = value
        self.send(e, encode(r, value, q), want if isinstance(want, list) else [want], req, what)

    def raw(self, data, want, req, what):
        """A frame as given; the script's sequence number continues after its CMD_SEQ."""
        if len(data) >= 3:
            self.seq = (data[2] + 1) & 0xFF
        self.send({"raw": {"id": GND_CMD_ID, "data": data}, "what": what}, [data], [want], req, what)

    def raw_r8(self, r, hi, lo, want, req, what):
        q = self.seq
        self.fit(2)
        self.raw(frame(r["opcode"], q, WIRE["R8"], hi), want[0], req, what + " (upper half)")
        self.raw(frame(r["opcode"], q + 1, R8_LO, lo), want[1], req, what + " (lower half)")


def encode(r, value, seq):
    """The frames tools/pil/gro_cmd.encode makes of {cmd, value, seq} (written out here, so the model does not
    depend on the tool under test)."""
    w = r["wire"]
    if not r["param"]:
        return [frame(r["opcode"], seq, w, 0)]
    if w == WIRE["R4"]:
        return [frame(r["opcode"], seq, w, f32_bits(float(value)))]
    if w == WIRE["R8"]:
        b = struct.unpack("<Q", struct.pack("<d", float(value)))[0]
        return [frame(r["opcode"], seq, w, b >> 32), frame(r["opcode"], seq + 1, R8_LO, b & 0xFFFFFFFF)]
    return [frame(r["opcode"], seq, w, i32_bits(int(value)))]


def wrong_type(w):
    return 3 if w != 3 else 4


def valid_value(m, r, epoch_tcon):
    """A valid value that differs from the one in effect (and from the maximum just sent)."""
    name = r["mnemonic"]
    if name in VALID:
        return VALID[name]
    if name == "EPHEPOCH":
        return epoch_tcon
    cur = m.value(r)
    if r["allowed_set"]:
        return next(a for a in (128.0, 16.0) if a != cur)
    lo, hi = r["lo"], r["hi"]
    for frac in (0.3, 0.7, 0.55):
        x = lo + frac * (hi - lo)
        if r["wire"] in (WIRE["Byte"], WIRE["L1"], WIRE["I4"]):
            x = float(round(x))
        elif r["wire"] == WIRE["R4"]:
            x = f32(float(f"{x:.6g}"))
        else:
            x = float(f"{x:.9g}")
        if x != cur and lo <= x <= hi:
            return int(x) if r["wire"] != WIRE["R4"] and r["wire"] != WIRE["R8"] else x
    raise SystemExit(f"gen_gro_cmd_test_scenario: no valid value for {name}")


def out_of_range(r):
    """[(value, status)] outside the range / allowed set."""
    if r["allowed_set"]:
        return [(5.0, "NOT_ALLOWED"), (1024.0, "NOT_ALLOWED")]
    lo, hi = r["lo"], r["hi"]
    if r["wire"] == WIRE["R4"]:
        return [(f32_next(f32(lo), False), "OUT_OF_RANGE"), (f32_next(f32(hi), True), "OUT_OF_RANGE")]
    if r["wire"] == WIRE["R8"]:
        return [(math.nextafter(lo, -math.inf), "OUT_OF_RANGE"), (math.nextafter(hi, math.inf), "OUT_OF_RANGE")]
    return [(int(lo) - 1, "OUT_OF_RANGE"), (int(hi) + 1, "OUT_OF_RANGE")]


def build():
    with open(BASE) as f:
        base = json.load(f)
    rows = read_dictionary()
    m = Model(rows)
    s = Script(m)
    by_name = {r["mnemonic"]: r for r in rows}
    ep = base["epoch"]["date_tt"]

    jd = 2451545.0 + (datetime.datetime.fromisoformat(ep) - datetime.datetime(2000, 1, 1, 12)).total_seconds() / 86400.0
    epoch_tcon = round((jd - SCLK_EPOCH_JD) * 86400.0, 3)

    def mode_want(x):
        """What MODECON answers to a ground request for mode x now (Table 5-7; modes 8, 9 are not MODECON's)."""
        return lambda: "ACCEPTED" if int(x) in GROUND_TABLE_57.get(m.mode, set()) else "NOT_ALLOWED"

    n_r4 = 0
    for i, r in enumerate(rows):
        name, w, op = r["mnemonic"], r["wire"], r["opcode"]
        is_mode = (r["var"], r["elem"]) == MODE_VAR
        s.new_tick()
        if r["param"]:
            for v, st in out_of_range(r):
                s.cmd(r, v, ["PENDING", st] if w == WIRE["R8"] else st, ["R5"], f"{name} = {v!r} (outside)")
            if w == WIRE["R4"]:
                s.raw(frame(op, s.seq, w, 0x7FC00000), "NOT_FINITE", ["R5"], f"{name} NaN")
                if n_r4 % 4 == 0:
                    s.raw(frame(op, s.seq, w, 0xFF800000), "NOT_FINITE", ["R5"], f"{name} -Inf")
                n_r4 += 1
            elif w == WIRE["R8"]:
                s.raw_r8(r, 0x7FF80000, 0, ["PENDING", "NOT_FINITE"], ["R5"], f"{name} NaN")
            if not r["allowed_set"]:
                hi = r["hi"] if w != WIRE["R4"] else f32(r["hi"])
                hv = int(hi) if w in (WIRE["Byte"], WIRE["L1"], WIRE["I4"]) else hi
                s.cmd(r, hv, ["PENDING", "ACCEPTED"] if w == WIRE["R8"] else (mode_want(hv) if is_mode else "ACCEPTED"),
                      ["R4"] if is_mode else ["R5"], f"{name} = {hv!r} (maximum)")
            # a mode the model's mode may go to (Table 5-7), else the generic valid value
            v = min(GROUND_TABLE_57[m.mode]) if is_mode else valid_value(m, r, epoch_tcon)
            s.cmd(r, v, ["PENDING", "ACCEPTED"] if w == WIRE["R8"] else (mode_want(v) if is_mode else "ACCEPTED"),
                  ["R1", "R4"] if is_mode else ["R1"], f"{name} = {v!r}")
        else:
            s.raw(frame(op, s.seq, w, 1), "RESERVED", ["R5"], f"{name} with CMD_VALUE 1")
            s.cmd(r, None, mode_want(r["fixed_value"]) if is_mode else "ACCEPTED",
                  ["R1", "R4"] if is_mode else ["R1"], f"{name}")
        if i % 3 == 2:
            dlc = 4 + (i // 3) % 4
            s.raw(frame(op, s.seq, w, 0, dlc), "BAD_LENGTH", ["R7"], f"{name} DLC {dlc}")
        s.raw(frame(op, s.seq, wrong_type(w), 0), "WRONG_TYPE", ["R3"], f"{name} CMD_TYPE {wrong_type(w)}")

    # GRO-D-R6 once more with values that differ from the boot values: a solar-array move writes MODESA
    # (seen in the ack of SAnSTOP) and SAnINEN zeroes SAMOVE (seen in the ack of a refused SAnPOS)
    for a in ("1", "2"):
        pos, neg, inen, stop = (by_name[f"SA{a}{x}"] for x in ("POS", "NEG", "INEN", "STOP"))
        s.new_tick()
        s.cmd(pos, 1.0, "ACCEPTED", ["R1"], f"SA{a}POS = 1.0")
        s.cmd(stop, None, "ACCEPTED", ["R1"], f"SA{a}STOP")
        s.cmd(neg, 0.5, "ACCEPTED", ["R1"], f"SA{a}NEG = 0.5")
        s.raw(frame(stop["opcode"], s.seq, stop["wire"], 1), "RESERVED", ["R6"], f"SA{a}STOP with CMD_VALUE 1")
        s.new_tick()
        s.cmd(inen, None, "ACCEPTED", ["R1"], f"SA{a}INEN")
        s.cmd(pos, 5.0, "OUT_OF_RANGE", ["R5"], f"SA{a}POS = 5.0 (outside)")

    # unknown opcodes and frames too short to echo anything
    s.new_tick()
    for op in UNKNOWN_OPCODES:
        s.raw(frame(op, s.seq, 3, 0), "UNKNOWN_OPCODE", ["R7"], f"opcode {op} (unknown)")
    s.new_tick()
    s.raw([], "BAD_LENGTH", ["R7"], "GND_CMD DLC 0")
    s.raw([by_name["TAM1"]["opcode"], 0], "BAD_LENGTH", ["R7"], "GND_CMD DLC 2")

    # R*8 sequence faults (each case in one tick)
    tt, ea, tam1 = by_name["TTURN"]["opcode"], by_name["EPHA"]["opcode"], by_name["TAM1"]["opcode"]
    b = struct.unpack("<Q", struct.pack("<d", 1000.0))[0]
    b2 = struct.unpack("<Q", struct.pack("<d", 2000.5))[0]
    hi, lo, hi2, lo2 = b >> 32, b & 0xFFFFFFFF, b2 >> 32, b2 & 0xFFFFFFFF
    s.new_tick()
    s.raw(frame(tt, s.seq, R8_LO, lo), "SEQUENCE", ["R3"], "TTURN lower half without an upper half")
    cases = [
        [(tt, 0, WIRE["R8"], hi, 8, "PENDING", "TTURN = 1000 upper half"),
         (tam1, 1, 3, 0, 8, "ACCEPTED", "TAM1 between the halves"),
         (tt, 1, R8_LO, lo, 8, "SEQUENCE", "TTURN = 1000 lower half after the TAM1 frame")],
        [(tt, 0, WIRE["R8"], hi, 8, "PENDING", "TTURN = 1000 upper half"),
         (tt, 1, WIRE["R8"], 0, 6, "BAD_LENGTH", "TTURN DLC 6 between the halves"),
         (tt, 1, R8_LO, lo, 8, "SEQUENCE", "TTURN = 1000 lower half after the short frame")],
        [(tt, 0, WIRE["R8"], hi, 8, "PENDING", "TTURN = 1000 upper half"),
         (tt, 2, R8_LO, lo, 8, "SEQUENCE", "TTURN = 1000 lower half with CMD_SEQ + 2")],
        [(ea, 0, WIRE["R8"], hi, 8, "PENDING", "EPHA = 1000 upper half"),
         (tt, 1, R8_LO, lo, 8, "SEQUENCE", "TTURN lower half after an EPHA upper half")],
        [(tt, 0, WIRE["R8"], hi, 8, "PENDING", "TTURN = 1000 upper half"),
         (tt, 1, WIRE["R8"], hi2, 8, "PENDING", "TTURN = 2000.5 upper half (restaged)"),
         (tt, 2, R8_LO, lo2, 8, "ACCEPTED", "TTURN = 2000.5 lower half")],
    ]
    for case in cases:
        s.new_tick()
        q = s.seq
        for op, dq, typ, val, dlc, want, what in case:
            s.raw(frame(op, q + dq, typ, val, dlc), want, ["R1"] if want == "ACCEPTED" else
                  (["R7"] if want == "BAD_LENGTH" else ["R3"]), what)
    last_tick = s.tick
    s.new_tick()
    s.m.step(s.tick + (s.tick % 2))  # the next MODECON cycle takes a request still pending (R14)

    n_frames = len(s.expect)
    duration = round((last_tick + MARGIN_TICKS) * TICK_S, 3)
    expect = s.expect
    tally = {k: sum(1 for e in expect if k in e["req"]) for k in ("R1", "R3", "R4", "R5", "R6", "R7")}
    out = {
        "name": "gro-obc-commands",
        "spacecraft": "gro",
        "description": (
            "GRO OBC ground-command test over the bus (issue 5): every App. D command and every project addition "
            f"of fsw/gro/obc/cmd/gro_cmd_dict.tsv ({len(rows)} rows, in order) with out-of-range / not-allowed values, "
            "NaN/Inf, the maximum, a valid value, a reserved CMD_VALUE for fixed commands, a wrong CMD_TYPE and "
            "(every third row) a short frame; then unknown opcodes and the R*8 two-frame faults. "
            f"{n_frames} GND_CMD frames, at most {FRAMES_PER_TICK} per tick; each acknowledgement's status and "
            "value in effect (a rejected frame's ack shows the value before it: nothing changed) is compared with "
            "an independent model of the dictionary. Mode commands are MODECON requests: refused NOT_ALLOWED where "
            "Table 5-7 forbids them from the mode of the moment, and the modes they cause are checked in "
            "OBC_TLM_MODE (issue 14). The spacecraft holds its attitude; the OBC node runs. "
            "Generated by tools/gen_gro_cmd_test_scenario.py."),
        "duration_s": duration,
        "tick_us": 128000,
        "truth_period_s": 1.024,
        "epoch": base["epoch"],
        "orbit": base["orbit"],
        "attitude": base["attitude"],
        "prescribed": [{"type": "hold", "duration_s": duration}],
        "sim": base["sim"],
        "nodes": ["OBC"],
        "faults": [],
        "ground": s.ground,
        "criteria": [
            {"id": "GRO-D-R7", "description": f"every GND_CMD frame acknowledged in its tick with the expected "
             f"status and value in effect ({n_frames} acks, matched in order by CMD_SEQ and opcode): missing or "
             "different", "metric": "gro_obc_acks_expected", "n_expected": n_frames, "expect": expect,
             "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-D-R1", "description": f"every dictionary command accepted with its new value ({tally['R1']} "
             "acks): missing or different", "metric": "gro_obc_acks_expected", "only": "R1", "limit": 0, "op": "==",
             "units": "acks"},
            {"id": "GRO-D-R3", "description": f"wrong CMD_TYPE and R*8 sequence faults rejected, value unchanged "
             f"({tally['R3']} acks): missing or different", "metric": "gro_obc_acks_expected", "only": "R3",
             "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-D-R5", "description": f"values outside the range / allowed set, NaN, Inf and reserved "
             f"values rejected with the value unchanged, the maximum accepted ({tally['R5']} acks): missing or "
             "different", "metric": "gro_obc_acks_expected", "only": "R5", "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-D-R6", "description": f"acks whose value in effect was written as another command's side "
             f"effect (SAnINEN, SAnNEG, SAnPOS -> MODESA, SAMOVE) ({tally['R6']} acks): missing or different",
             "metric": "gro_obc_acks_expected", "only": "R6", "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-D-R4", "description": f"mode commands: accepted as ground requests where Table 5-7 allows "
             f"them from the mode of the moment, refused NOT_ALLOWED with the pending request in effect otherwise "
             f"({tally['R4']} acks): missing or different", "metric": "gro_obc_acks_expected", "only": "R4",
             "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-5.2.4.6-R8", "description": "the effect of the mode commands: the ACAD modes OBC_TLM_MODE "
             "shows, in order (each accepted request taken at the next MODECON cycle, a superseded one never)",
             "metric": "telemetry_value_sequence", "column": "OBC_TLM_MODE.MODE_ACADMD", "limit": m.modes,
             "op": "==", "units": ""},
            {"id": "GRO-5.2.4.6-R8", "description": "the mode the executive runs in (OBC_TLM_EXEC) at the end = the "
             "model's", "metric": "telemetry_final", "columns": ["OBC_TLM_EXEC.EXEC_ACADMD"], "limit": m.mode,
             "op": "==", "units": ""},
            {"id": "GRO-5.2.4.6-R15", "description": "mode requests MODECON refused (range, same mode, Table 5-7), "
             "counted in OBC_TLM_MODE", "metric": "telemetry_final", "columns": ["OBC_TLM_MODE.MODE_N_REJECTED"],
             "limit": m.mode_refused, "op": "==", "units": "count"},
            {"id": "GRO-5.2.4.6-R15", "description": "mode requests cancelled (superseded by a newer ground request "
             "before the MODECON cycle, D-122), counted in OBC_TLM_MODE", "metric": "telemetry_final",
             "columns": ["OBC_TLM_MODE.MODE_N_CANCELLED"], "limit": m.mode_cancelled, "op": "==", "units": "count"},
            {"id": "GRO-D-R7", "description": "OBC_CMD_ACK frames minus GND_CMD frames sent (one ack per frame)",
             "metric": "gro_obc_ack_count_error", "limit": 0, "op": "==", "units": "frames"},
            {"id": "GRO-D-R7", "description": "OBC_CMD_COUNT accepted at the end = the model's accepted commands",
             "metric": "telemetry_final", "columns": ["OBC_CMD_COUNT.CNT_ACCEPTED"], "limit": m.accepted,
             "op": "==", "units": "count"},
            {"id": "GRO-D-R7", "description": "OBC_CMD_COUNT rejected at the end = the model's rejected frames",
             "metric": "telemetry_final", "columns": ["OBC_CMD_COUNT.CNT_REJECTED"], "limit": m.rejected,
             "op": "==", "units": "count"},
            {"id": "GRO-D-R3", "description": "OBC_CMD_COUNT staged R*8 halves dropped at the end = the model's",
             "metric": "telemetry_final", "columns": ["OBC_CMD_COUNT.CNT_R8_ABORTED"], "limit": m.aborted,
             "op": "==", "units": "count"},
            {"id": "GRO-D-R7", "description": "node command counter: accepted (run record)", "metric": "run_value",
             "path": "obc.cmd_accepted", "limit": m.accepted, "op": "==", "units": ""},
            {"id": "GRO-D-R7", "description": "node command counter: rejected (run record)", "metric": "run_value",
             "path": "obc.cmd_rejected", "limit": m.rejected, "op": "==", "units": ""},
            {"id": "D-059-ERR", "description": "OBC bus errors (unknown ids + bad lengths of non-command frames)",
             "metric": "telemetry_final", "columns": ["OBC_TLM_ERR1.ERR_UNKNOWN_ID", "OBC_TLM_ERR1.ERR_BAD_DLC",
                                                       "OBC_TLM_ERR1.ERR_STEP_REPEAT", "OBC_TLM_ERR1.ERR_STEP_SKIP"],
             "limit": 0, "op": "==", "units": ""},
            {"id": "D-059-TX", "description": "OBC transmit frames dropped", "metric": "run_value",
             "path": "obc.tx_dropped", "limit": 0, "op": "==", "units": ""},
            {"id": "D-059-EPH", "description": "element sets refused by EPHEM (the one EPHLOAD commits the valid "
             "TDRS-East set staged last)", "metric": "run_value", "path": "obc.eph_load_rejected", "limit": 0,
             "op": "==", "units": ""},
            {"id": "DESIGN-4-RUN", "description": "the run reached its end", "metric": "sim_time", "op": ">=",
             "limit": round(duration - 0.1, 3), "units": "s", "needs_full_run": True},
        ],
    }
    return out


def dumps(sc):
    """JSON with one line per ground entry and per expected ack (the file stays readable and diffable)."""
    def lines(items, ind):
        body = ",\n".join(ind + "  " + json.dumps(x, separators=(", ", ": ")) for x in items)
        return "[\n" + body + "\n" + ind + "]"
    parts = []
    for k, v in sc.items():
        if k == "ground":
            parts.append(f' "{k}": ' + lines(v, " "))
        elif k == "criteria":
            cs = []
            for c in v:
                items = []
                for ck, cv in c.items():
                    if ck == "expect":
                        items.append(f'   "{ck}": ' + lines(cv, "   "))
                    else:
                        items.append(f'   "{ck}": ' + json.dumps(cv))
                cs.append("  {\n" + ",\n".join(items) + "\n  }")
            parts.append(f' "{k}": [\n' + ",\n".join(cs) + "\n ]")
        else:
            parts.append(f' "{k}": ' + json.dumps(v, indent=1).replace("\n", "\n "))
    return "{\n" + ",\n".join(parts) + "\n}\n"


def generator_main(tool, doc, out, build_fn, source=""):
    """The command line of a scenario generator: write `out` from build_fn(), or with --check compare it (exit 1
    when it differs). `source` names what the scenario is generated from, for the --check message."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare with the committed scenario instead of writing")
    a = ap.parse_args()
    text = dumps(build_fn())
    if a.check:
        same = os.path.exists(out) and open(out).read() == text
        verdict = "matches" if same else "DIFFERS"
        if source:
            verdict += (" " if same else " from ") + source
        print(f"{tool}: {out} {verdict}")
        return 0 if same else 1
    with open(out, "w") as f:
        f.write(text)
    print(f"{tool}: wrote {out}")
    return 0


def main():
    return generator_main("gen_gro_cmd_test_scenario", __doc__, OUT, build, "the dictionary")


if __name__ == "__main__":
    sys.exit(main())
