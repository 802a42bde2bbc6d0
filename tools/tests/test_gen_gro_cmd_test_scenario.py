"""hil/scenarios/gro-obc-commands.json is what tools/gen_gro_cmd_test_scenario.py makes from the GRO command
dictionary, pil encodes its ground list into exactly the frames the generator's model judged, and the
expected acknowledgements cover what issue 5 asks for: every dictionary row accepted (GRO-D-R1), a wrong
CMD_TYPE for every row (GRO-D-R3), a value outside every range / allowed set (GRO-D-R5), side effects
(GRO-D-R6), an acknowledgement for every frame (GRO-D-R7). The metrics that judge those acknowledgements
(gro_obc_acks_expected, gro_obc_ack_count_error) are tested in test_criteria_gro_obc.py."""
import json
import math
import os
import struct
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, ROOT)
import gen_gro_cmd_test_scenario as g  # noqa: E402
from tools.pil import gro_cmd  # noqa: E402

ST = {"ACCEPTED": 0, "UNKNOWN_OPCODE": 1, "OUT_OF_RANGE": 2, "NOT_FINITE": 4, "WRONG_TYPE": 5, "BAD_LENGTH": 6,
      "NOT_ALLOWED": 7, "SEQUENCE": 8, "PENDING": 9, "RESERVED": 10}  # gro.dbc VAL_ 1008, gro_cmd.h


@pytest.fixture(scope="module")
def sc():
    with open(g.OUT) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def expect(sc):
    return sc["criteria"][0]["expect"]


@pytest.fixture(scope="module")
def rows():
    return g.read_dictionary()


def test_committed_scenario_matches_generator():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "gen_gro_cmd_test_scenario.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_status_codes_read_from_the_dbc():
    assert g.ST == ST


def test_float32_neighbours():
    # 1.754 rounds to the float32 0x3FE08312 = 1.75399994850158691; its neighbours are 1 ulp = 2^-23 away
    x = g.f32(1.754)
    assert g.f32_bits(x) == 0x3FE08312
    assert g.f32_next(x, True) - x == pytest.approx(2.0 ** -23, rel=1e-12)
    assert x - g.f32_next(x, False) == pytest.approx(2.0 ** -23, rel=1e-12)
    assert g.f32_next(0.0, False) < 0.0 and g.f32_next(0.0, False) == -(2.0 ** -149)
    assert g.f32_next(-1.0, True) == -1.0 + 2.0 ** -24


def test_boot_values_from_the_dictionary(rows):
    # hand-read from gro_cmd_dict.tsv: ATTHOLD Y (IAH = 1), Q4 default 1.0, SA1PER default 64 msec,
    # SHRTPUL P (ACTPULSE = 0.256 s as float32), ACADMDG no default (0), XCHANA Y (IGY(1) = 0), TAM1 Y (SELMAG 1)
    m = g.Model(rows)
    v = m.val
    assert v[("iah", 0)] == 1.0 and v[("dinit", 4)] == 1.0 and v[("saper", 1)] == 64.0
    assert v[("actpulse", 0)] == g.f32(0.256) and v[("acadmdg", 0)] == 0.0
    assert v[("igy", 1)] == 0.0 and v[("selmag", 0)] == 1.0 and v[("sadir", 1)] == 0.0


def test_model_frame_rules(rows):
    """The GND_CMD rules of gro.dbc / gro_cmd.h on single frames, worked by hand."""
    m = g.Model(rows)
    by = {r["mnemonic"]: r for r in rows}
    sa = by["SA1NEG"]  # R*4 [0, 1.754], side effects MODESA(1) = 3, SADIR(1) = 1
    a = m.apply(g.frame(sa["opcode"], 7, 4, g.f32_bits(g.f32(1.754))))
    assert (a["status"], a["value_bits"], a["seq"]) == (ST["ACCEPTED"], 0x3FE08312, 7)
    assert m.val[("modesa", 1)] == 3.0 and m.val[("sadir", 1)] == 1.0
    a = m.apply(g.frame(sa["opcode"], 8, 4, 0x3FE08313))  # 1 ulp above the float32 limit
    assert (a["status"], a["value_bits"]) == (ST["OUT_OF_RANGE"], 0x3FE08312)
    a = m.apply(g.frame(sa["opcode"], 9, 4, 0, dlc=5))
    assert (a["status"], a["value_bits"], a["opcode"], a["seq"]) == (ST["BAD_LENGTH"], 0, sa["opcode"], 9)
    a = m.apply([1, 2])
    assert (a["status"], a["opcode"], a["seq"]) == (ST["BAD_LENGTH"], 0, 0)
    tt = by["TTURN"]  # R*8: 2000.5 = 0x409F4200_00000000
    assert m.apply(g.frame(tt["opcode"], 254, 5, 0x409F4200))["status"] == ST["PENDING"]
    a = m.apply(g.frame(tt["opcode"], 255, 6, 0))
    assert (a["status"], a["value_bits"]) == (ST["ACCEPTED"], g.f32_bits(2000.5))
    assert m.apply(g.frame(tt["opcode"], 0, 6, 0))["status"] == ST["SEQUENCE"]
    assert m.apply(g.frame(200, 1, 3, 0))["status"] == ST["UNKNOWN_OPCODE"]
    per = by["SA1PER"]
    assert m.apply(g.frame(per["opcode"], 2, 4, g.f32_bits(5.0)))["status"] == ST["NOT_ALLOWED"]
    assert m.apply(g.frame(by["ATTNO"]["opcode"], 3, 1, 1))["status"] == ST["RESERVED"]
    assert (m.accepted, m.rejected, m.aborted) == (2, 7, 0)


def _replay(sc):
    """pil's encoding of the ground list (tools/pil/gro_cmd.resolve_ground), judged by the model tick by tick."""
    m = g.Model(g.read_dictionary())
    out, tick = [], None
    for e in gro_cmd.resolve_ground(sc):
        k = round(e["t_s"] / g.TICK_S)
        if tick is not None:
            for j in range(tick, k):
                m.step(j)
        tick = k
        for f in e["frames"]:
            assert f["id"] == g.GND_CMD_ID
            a = m.apply(f["data"])
            out.append({"t_s": e["t_s"], "seq": a["seq"], "opcode": a["opcode"], "status": a["status"],
                        "value_bits": a["value_bits"]})
    return out, m


def test_pil_encodes_the_frames_the_model_judged(sc, expect):
    got, m = _replay(sc)
    assert len(got) == len(expect) == sc["criteria"][0]["n_expected"]
    for x, e in zip(got, expect):
        assert x == {k: e[k] for k in x}, e["what"]
    limits = {c["columns"][0]: c["limit"] for c in sc["criteria"] if c["metric"] == "telemetry_final"}
    assert limits["OBC_CMD_COUNT.CNT_ACCEPTED"] == m.accepted
    assert limits["OBC_CMD_COUNT.CNT_REJECTED"] == m.rejected
    assert limits["OBC_CMD_COUNT.CNT_R8_ABORTED"] == m.aborted == 5
    assert m.accepted + m.rejected + sum(1 for e in expect if e["status"] == ST["PENDING"]) == len(expect)


def test_at_most_four_frames_per_tick_and_room_after_the_last(sc, expect):
    per = {}
    for e in expect:
        per[e["t_s"]] = per.get(e["t_s"], 0) + 1
    assert max(per.values()) <= g.FRAMES_PER_TICK
    # OBC_CMD_COUNT goes out every 16 ticks: two of its periods after the last command
    assert sc["duration_s"] - max(per) >= 2 * 16 * g.TICK_S


def test_every_dictionary_row_accepted(rows, expect):  # GRO-D-R1
    acc = {e["opcode"] for e in expect if e["status"] == ST["ACCEPTED"] and "R1" in e["req"]}
    assert len(rows) == 187 + 99  # App. D + additions A001..A099
    # ORBCON (9) and THRCOM (8) are ACE modes: MODECON refuses them in every mode (GRO-D-R4, D-121)
    assert [r["id"] for r in rows if r["opcode"] not in acc] == ["D093", "D161"]


def test_mode_commands_refused_where_table_57_forbids(rows, expect):  # GRO-D-R4
    modes = {r["opcode"] for r in rows if r["var"] == "acadmdg"}
    refused = [e for e in expect if e["opcode"] in modes and e["status"] == ST["NOT_ALLOWED"]]
    assert {e["opcode"] for e in refused} >= {93, 161}
    assert all("R4" in e["req"] for e in refused)


def test_every_row_gets_a_wrong_type_frame(rows, sc, expect):  # GRO-D-R3
    wt = {e["opcode"] for e in expect if e["status"] == ST["WRONG_TYPE"]}
    assert all(r["opcode"] in wt for r in rows)
    raws = [e["raw"]["data"] for e in sc["ground"] if "raw" in e and len(e["raw"]["data"]) == 8]
    by_op = {r["opcode"]: r for r in rows}
    for d in raws:
        op, typ = d[0] | d[1] << 8, d[3]
        if op in by_op and typ not in (by_op[op]["wire"], 6):
            assert typ in (1, 2, 3, 4, 5)


def test_every_range_and_allowed_set_violated(rows, sc, expect):  # GRO-D-R5
    """For every parametric row a frame whose decoded value lies outside [min, max] (both sides) or outside
    the allowed set, acknowledged as a rejection; R*4/R*8 rows also get a NaN."""
    sent = {}
    for e in gro_cmd.resolve_ground(sc):
        fr = [f["data"] for f in e["frames"]]
        if len(fr[0]) != 8:
            continue
        op, _, typ, raw = struct.unpack("<HBBI", bytes(fr[0]))
        if typ == 4:
            x = struct.unpack("<f", struct.pack("<I", raw))[0]
        elif typ == 5 and len(fr) == 2:
            x = struct.unpack("<d", struct.pack("<Q", raw << 32 | struct.unpack("<I", bytes(fr[1][4:]))[0]))[0]
        elif typ == 3:
            x = struct.unpack("<i", struct.pack("<I", raw))[0]
        elif typ in (1, 2):
            x = raw
        else:
            continue
        sent.setdefault(op, []).append(x)
    rejected = {(e["opcode"], e["status"]) for e in expect}
    for r in rows:
        if not r["param"]:
            assert (r["opcode"], ST["RESERVED"]) in rejected, r["id"]
            continue
        xs = sent[r["opcode"]]
        if r["allowed_set"]:
            assert any(math.isfinite(x) and x not in r["allowed_set"] for x in xs), r["id"]
            assert (r["opcode"], ST["NOT_ALLOWED"]) in rejected, r["id"]
        else:
            # Byte and L*1 values are unsigned on the wire: below 0 cannot be sent (-1 goes out as 2^32 - 1)
            unsigned_zero = r["type"] in ("Byte", "L1") and r["lo"] == 0
            assert unsigned_zero or any(x < r["lo"] for x in xs), r["id"]
            assert any(x > r["hi"] for x in xs), r["id"]
            assert (r["opcode"], ST["OUT_OF_RANGE"]) in rejected, r["id"]
        if r["type"] in ("R4", "R8"):
            assert (r["opcode"], ST["NOT_FINITE"]) in rejected, r["id"]


def test_rejected_frames_report_the_value_before(expect, rows):  # GRO-D-R5 "changed nothing"
    """A rejected or staged frame's ack carries the value the previous ack of the same command showed
    (frames next to each other in the script; EPHLOAD excluded: EPHEM clears its flag at the STEP)."""
    ephload = next(r["opcode"] for r in rows if r["mnemonic"] == "EPHLOAD")
    modes = {r["opcode"] for r in rows if r["var"] == "acadmdg"}
    n = 0
    for p, e in zip(expect, expect[1:]):
        if e["opcode"] != p["opcode"] or e["opcode"] == ephload or e["status"] == ST["ACCEPTED"]:
            continue
        if e["opcode"] in modes and e["t_s"] != p["t_s"]:
            continue  # a MODECON cycle between the two ticks took the request and cleared ACADMDG (R14)
        if ST["BAD_LENGTH"] in (e["status"], p["status"]) or e["status"] == ST["UNKNOWN_OPCODE"]:
            continue
        assert e["value_bits"] == p["value_bits"], e["what"]
        n += 1
    assert n > 400


def test_side_effect_acks(expect):  # GRO-D-R6
    r6 = [e for e in expect if "R6" in e["req"]]
    # SAnSTOP after a move shows MODESA = 3, a refused SAnPOS after SAnINEN shows SAMOVE = 0
    assert {(e["what"], e["value_bits"]) for e in r6 if e["t_s"] > 40} == {
        ("SA1STOP with CMD_VALUE 1", 3), ("SA2STOP with CMD_VALUE 1", 3),
        ("SA1POS = 5.0 (outside)", 0), ("SA2POS = 5.0 (outside)", 0)}


def test_every_frame_expected_and_some_short(expect, sc):  # GRO-D-R7
    frames = [f for e in gro_cmd.resolve_ground(sc) for f in e["frames"]]
    assert len(frames) == len(expect)
    short = [f for f in frames if len(f["data"]) < 8]
    assert len(short) >= 80 and {len(f["data"]) for f in short} >= {0, 2, 4, 5, 6, 7}
