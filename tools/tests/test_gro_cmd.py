"""tools/pil/gro_cmd.py, the ground encoder of GRO commands: GND_CMD frames for fixed, R*4 and R*8 commands
(byte layouts hand-worked as in test_gro_dbc.py), clear errors, the uplinked attitude and ephemeris epoch."""
import math
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import gro_cmd  # noqa: E402


@pytest.fixture(scope="module")
def d():
    return gro_cmd.load_dictionary()


def test_frames_by_hand(d):
    # SA1PER (D135 -> opcode 0x0087), R*4 128.0 = 0x43000000, seq 0x2A
    assert gro_cmd.encode(d, "SA1PER", 128.0, 0x2A) == [[0x87, 0x00, 0x2A, 0x04, 0x00, 0x00, 0x00, 0x43]]
    # TTURN (D163 -> 0x00A3) R*8 2000.5 = 0x409F4200_00000000: upper half type 5, lower half type 6 with seq + 1
    assert gro_cmd.encode(d, "TTURN", 2000.5, 7) == [[0xA3, 0x00, 0x07, 0x05, 0x00, 0x42, 0x9F, 0x40],
                                                     [0xA3, 0x00, 0x08, 0x06, 0x00, 0x00, 0x00, 0x00]]
    # a fixed-value command carries CMD_VALUE 0; its type is the dictionary's (ATTHOLD, D001: Byte = 1)
    assert d["ATTHOLD"]["opcode"] == 1 and gro_cmd.encode(d, "ATTHOLD", None, 3) == [[1, 0, 3, 1, 0, 0, 0, 0]]
    # additions: A001 -> opcode 201
    a1 = next(m for m, r in d.items() if r["id"] == "A001")
    assert d[a1]["opcode"] == 201
    assert gro_cmd.GND_CMD_ID == 0x050 and gro_cmd.WIRE == {"Byte": 1, "L1": 2, "I4": 3, "R4": 4, "R8": 5}


def test_bad_commands_are_clear_errors(d):
    with pytest.raises(SystemExit, match="unknown GRO command 'ATTHOLDX'"):
        gro_cmd.encode(d, "ATTHOLDX")
    with pytest.raises(SystemExit, match="takes no value"):
        gro_cmd.encode(d, "ATTHOLD", 1)
    with pytest.raises(SystemExit, match="needs a value"):
        gro_cmd.encode(d, "SA1PER")


def test_uplinks():
    sc = {"attitude": {"initial": {"q_ib": [1.0, 0.0, 0.0, 0.0]}}, "epoch": {"jd_tt": 2436083.5},
          "orbit": {"altitude_km": 500.0}}
    assert gro_cmd.attitude_commands(sc, {}) == [("Q1", 0.0), ("Q2", 0.0), ("Q3", 0.0), ("Q4", 1.0)]
    # 3600 arcsec about body Z: (Q3, Q4) = (sin 0.5 deg, cos 0.5 deg)
    q = dict(gro_cmd.attitude_commands(sc, {"error_arcsec": [0, 0, 3600]}))
    assert q["Q3"] == pytest.approx(math.sin(math.radians(0.5)), rel=1e-12)
    assert q["Q4"] == pytest.approx(math.cos(math.radians(0.5)), rel=1e-12)
    eph = dict(gro_cmd.ephemeris_commands(sc))
    assert eph["EPHEPOCH"] == 86400.0               # one day after the 1957-09-01 0h SCLK epoch
    assert eph["EPHA"] == 6378.137 + 500.0 and eph["EPHLOAD"] is None
