"""GRO ground commands as the ground tools see them: the App. D dictionary (fsw/gro/obc/cmd/gro_cmd_dict.tsv)
encoded into GND_CMD frames (fsw/icd/gro.dbc, D-059 and the H4 decision in docs/decisions.md).

GND_CMD (0x050, 8 bytes, little-endian): CMD_OPCODE u16 (App. D row Dnnn -> nnn, addition Annn -> 200+nnn),
CMD_SEQ u8, CMD_TYPE u8 (1 Byte, 2 L*1, 3 I*4, 4 R*4; R*8 in two frames, 5 = upper and 6 = lower 32 bits
with CMD_SEQ+1), CMD_VALUE 32 bits (integer, or IEEE float32 bits; 0 for fixed-value commands).

A scenario's ground list for GRO may hold
  {"t_s": T, "cmd": "TAM2"}                     a fixed-value command
  {"t_s": T, "cmd": "SC1THRES", "value": 2}     a parametric command
  {"t_s": T, "raw": {"id": 80, "data": [..]}}   any frame as given (malformed-frame tests)
  {"t_s": T, "uplink_ephemeris": true}          the GRO element set of the scenario's own orbit
                                                (EPHSEL 0, EPHA..EPHEPOCH, EPHLOAD), as the ground's
                                                orbit determination would give it
  {"t_s": T, "uplink_attitude": {"error_arcsec": [ex, ey, ez]}}
                                                Q1..Q4 = the scenario's initial attitude with a small
                                                rotation error of those components (body axes, arcsec),
                                                as a ground attitude solution would give it
and resolve_ground() turns each into {"t_s", "frames": [{"id", "data"}], "what"} for pil_gro.
"""
import datetime
import math
import struct

from . import icd
from .gro_cmd_dict import PATH as DICT_PATH, read_rows

GND_CMD_ID = icd.message("gro", "GND_CMD").frame_id                    # 0x050
_CMD_TYPE = icd.choices("gro", "GND_CMD", "CMD_TYPE")                   # VAL_ 80 CMD_TYPE
WIRE = {t: _CMD_TYPE[v] for t, v in (("Byte", "BYTE"), ("L1", "L1"), ("I4", "I4"), ("R4", "R4"), ("R8", "R8_HI"))}
R8_LO = _CMD_TYPE["R8_LO"]
EARTH_RADIUS_KM = 6378.137        # sim/env/orbit_j2 kEarthRadius
SCLK_EPOCH_JD = icd.gro_sclk_epoch_jd()  # 1957-09-01 0h (gro.dbc SCLK; the simulator's SCLK counts TT from it)


def load_dictionary(path=DICT_PATH):
    """mnemonic -> dict(opcode, wire, param, lo, hi, id, units), from the rows of tools/pil/gro_cmd_dict.py."""
    out = {}
    for row in read_rows(path):
        ident = row["id"]
        n = int(ident[1:])
        opcode = n if ident[0] == "D" else 200 + n
        lo = float(row["min"]) if row["min"] else None
        hi = float(row["max"]) if row["max"] else None
        out[row["mnemonic"]] = {"opcode": opcode, "wire": WIRE[row["type"]], "param": row["kind"] == "param",
                                "lo": lo, "hi": hi, "id": ident, "units": row["units"]}
    return out


def _frame(opcode, seq, wire, value_bits):
    return list(struct.pack("<HBBI", opcode, seq & 0xFF, wire, value_bits & 0xFFFFFFFF))


def encode(d, mnemonic, value=None, seq=0):
    """Frames (lists of 8 bytes) for one command; raises SystemExit with a clear message on bad input."""
    if mnemonic not in d:
        close = [m for m in d if m.startswith(mnemonic[:3])][:8]
        raise SystemExit(f"pil: unknown GRO command '{mnemonic}'" + (f" (did you mean {', '.join(close)}?)" if close else ""))
    c = d[mnemonic]
    if not c["param"]:
        if value is not None:
            raise SystemExit(f"pil: GRO command {mnemonic} ({c['id']}) sets a fixed value and takes no value")
        return [_frame(c["opcode"], seq, c["wire"], 0)]
    if value is None:
        raise SystemExit(f"pil: GRO command {mnemonic} ({c['id']}) needs a value [{c['lo']}, {c['hi']}] {c['units']}")
    w = c["wire"]
    if w == 4:
        return [_frame(c["opcode"], seq, 4, struct.unpack("<I", struct.pack("<f", float(value)))[0])]
    if w == 5:
        bits = struct.unpack("<Q", struct.pack("<d", float(value)))[0]
        return [_frame(c["opcode"], seq, 5, bits >> 32), _frame(c["opcode"], seq + 1, R8_LO, bits & 0xFFFFFFFF)]
    v = int(value)
    if v != value:
        raise SystemExit(f"pil: GRO command {mnemonic} takes an integer, got {value}")
    return [_frame(c["opcode"], seq, w, v & 0xFFFFFFFF)]


def jd_of_date_tt(s):
    t = datetime.datetime.fromisoformat(s)
    return 2451545.0 + (t - datetime.datetime(2000, 1, 1, 12, 0, 0)).total_seconds() / 86400.0


def ephemeris_commands(sc):
    """The EPHSEL/EPH*/EPHLOAD sequence for the scenario's orbit (mean elements at the scenario epoch)."""
    o = sc.get("orbit", {})
    if "a_km" in o:
        a, e = o["a_km"], o.get("e", 0.0)
        argp, m0 = math.radians(o.get("argp_deg", 0.0)), math.radians(o.get("mean_anomaly_deg", 0.0))
    else:
        a, e = EARTH_RADIUS_KM + o.get("altitude_km", 450.0), 0.0
        argp, m0 = 0.0, math.radians(o.get("arg_lat_deg", 0.0))
    ep = sc.get("epoch", {})
    if "jd_tt" in ep:
        jd = ep["jd_tt"]
    elif "date_tt" in ep:
        jd = jd_of_date_tt(ep["date_tt"])
    else:
        raise SystemExit("pil: uplink_ephemeris needs the scenario's epoch (jd_tt or date_tt)")
    return [("EPHSEL", 0), ("EPHA", a), ("EPHE", e), ("EPHI", math.radians(o.get("inclination_deg", 28.5))),
            ("EPHRAAN", math.radians(o.get("raan_deg", 0.0))), ("EPHARGP", argp), ("EPHM0", m0),
            ("EPHEPOCH", (jd - SCLK_EPOCH_JD) * 86400.0), ("EPHLOAD", None)]


ARCSEC_RAD = math.pi / 648000.0


def attitude_commands(sc, spec):
    """Q1..Q4 for the scenario's initial attitude (attitude.initial.q_ib = [w, x, y, z]) rotated by the
    small error spec["error_arcsec"] (body axes). The OBC's EPA is (Q1, Q2, Q3, Q4) = (x, y, z, w) of q_ib, the
    convention of the gro-obc-sensing scenario; the error enters as q_ib (x) dq, dq = (cos(|e|/2), sin(|e|/2) e/|e|)."""
    init = sc.get("attitude", {}).get("initial", {})
    if "q_ib" not in init:
        raise SystemExit("pil: uplink_attitude needs attitude.initial.q_ib in the scenario")
    w, x, y, z = (float(c) for c in init["q_ib"])
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    e = [float(c) * ARCSEC_RAD for c in (spec or {}).get("error_arcsec", [0.0, 0.0, 0.0])]
    if len(e) != 3 or not all(math.isfinite(c) for c in e):
        raise SystemExit("pil: uplink_attitude.error_arcsec must be 3 finite numbers")
    ang = math.sqrt(sum(c * c for c in e))
    if ang > 0.0:
        s_ = math.sin(0.5 * ang) / ang
        dw, dx, dy, dz = math.cos(0.5 * ang), e[0] * s_, e[1] * s_, e[2] * s_
    else:
        dw, dx, dy, dz = 1.0, 0.0, 0.0, 0.0
    qw = w * dw - x * dx - y * dy - z * dz
    qx = w * dx + x * dw + y * dz - z * dy
    qy = w * dy - x * dz + y * dw + z * dx
    qz = w * dz + x * dy - y * dx + z * dw
    if qw < 0.0:
        qw, qx, qy, qz = -qw, -qx, -qy, -qz
    return [("Q1", qx), ("Q2", qy), ("Q3", qz), ("Q4", qw)]


def resolve_ground(sc):
    """Scenario ground list -> entries with encoded frames; sequence numbers run over the whole script."""
    d = load_dictionary()
    seq = 1
    out = []
    for i, g in enumerate(sc.get("ground", [])):
        if "frames" in g:
            out.append(g)
            continue
        t = g.get("t_s", 0.0)
        if "raw" in g:
            r = g["raw"]
            out.append({"t_s": t, "frames": [{"id": int(r.get("id", GND_CMD_ID)), "data": list(r["data"])}],
                        "what": g.get("what", "raw frame")})
            continue
        if g.get("uplink_ephemeris"):
            cmds = ephemeris_commands(sc)
        elif "uplink_attitude" in g:
            cmds = attitude_commands(sc, g["uplink_attitude"])
        else:
            cmds = [(g.get("cmd"), g.get("value"))]
        if cmds[0][0] is None:
            raise SystemExit(f"pil: ground[{i}] needs cmd, raw, uplink_ephemeris or uplink_attitude")
        frames = []
        for m, v in cmds:
            fr = encode(d, m, v, g.get("seq", seq) if len(cmds) == 1 else seq)
            seq += len(fr)
            frames += [{"id": GND_CMD_ID, "data": f} for f in fr]
        if g.get("uplink_ephemeris"):
            what = "uplink ephemeris"
        elif "uplink_attitude" in g:
            what = "uplink attitude (error %s arcsec)" % (g["uplink_attitude"] or {}).get("error_arcsec", [0, 0, 0])
        else:
            what = f"{cmds[0][0]}" + (f" = {cmds[0][1]}" if cmds[0][1] is not None else "")
        out.append({"t_s": t, "frames": frames, "what": what})
    return out
