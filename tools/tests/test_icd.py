"""tools/pil/icd.py: the DBC accessors (signals, wrapping-register moduli, count limits, value tables, facts the
DBC states in its comments), the ground-command names, the telemetry decoder (bus.log -> telemetry.csv), and the
fast decoder (_frame_decoder, iter_log_frames) against cantools, the reference, on random payloads of every
frame of both DBCs and on a hand-written log. Expected values are read by hand from fsw/icd/*.dbc or
hand-computed from the DBC's scales and the synthetic data built in each test."""
import math
import os
import random
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import icd  # noqa: E402


# ----------------------------------------------------------------------------- DBC accessors
def test_signal_scale_range_and_count_limit():
    # gro.dbc: SG_ FHST1_H : 0|16@1- (3.3937e-05,0) [-0.069469039|0.069469039] "rad"
    s = icd.signal("gro", "FHST1", "FHST1_H")
    assert s.scale == 3.3937e-05 and s.length == 16 and s.is_signed
    assert icd.count_limit(s) == 2047                  # 0.069469039 / 3.3937e-5 = 2047.000
    # SG_ IRU_CH1 : 0|16@1+ and SG_ TACH1_COUNT : 0|12@1+
    assert icd.modulus(icd.signal("gro", "IRU_A", "IRU_CH1")) == 65536
    assert icd.modulus(icd.signal("gro", "TACH", "TACH1_COUNT")) == 4096


def test_count_limit_refuses_a_range_that_is_not_whole_counts():
    class Sig:
        name, maximum, scale = "X", 1.0, 0.3
    with pytest.raises(ValueError, match="whole number"):
        icd.count_limit(Sig())


def test_value_table_and_comment_facts():
    # VAL_ 1008 ACK_STATUS 0 "ACCEPTED" 1 "UNKNOWN_OPCODE" 2 "OUT_OF_RANGE" 4 "NOT_FINITE" ...
    st = icd.choices("gro", "OBC_CMD_ACK", "ACK_STATUS")
    assert st["ACCEPTED"] == 0 and st["OUT_OF_RANGE"] == 2 and st["RESERVED"] == 10 and len(st) == 10
    # CM_ BO_ 1 "Lockstep: simulator starts tick k (128 ms); ..."
    assert icd.tick_s("gro") == 0.128
    # CM_ BO_ 288 "Spacecraft clock: seconds since 1957-09-01 0h UT ...": JD 2436082.5
    # (J2000.0 = JD 2451545.0 = 2000-01-01 12h; 1957-09-01 0h is 15462.5 days earlier)
    assert icd.gro_sclk_epoch_jd() == 2436082.5
    # CM_ BO_ 260 "... 60 counts per wheel revolution ..."
    assert icd.comment_match("gro", "TACH", r"(\d+) counts per wheel revolution").group(1) == "60"
    with pytest.raises(KeyError, match="does not state"):
        icd.comment_match("gro", "TACH", r"no such words")
    with pytest.raises(KeyError):
        icd.tick_s("hessi")                              # hessi.dbc does not state its tick in the STEP comment


# ----------------------------------------------------------------------------- ground-command names
def test_command_dictionary_resolves_names():
    db = icd.load("hessi")
    ids = icd.command_ids(db)
    assert ids["MODE_COMMAND"] == 1      # Table 7-1 row 1
    assert ids["ACQ_GAIN"] == 22         # Table 7-1 row 22
    assert ids["TIME_ACQ2PREC"] == 42    # Table 7-1 row 42
    assert ids["GROUND_MODE"] == 100 and ids["SUN_SENSOR_TOGGLE"] == 101
    assert icd.resolve_command(db, "acq_gain") == 22


def test_unknown_command_is_a_clear_error():
    db = icd.load("hessi")
    try:
        icd.resolve_command(db, "ACQ_GAINN")
    except SystemExit as e:
        assert "unknown ground command" in str(e) and "ACQ_GAIN" in str(e)
    else:
        raise AssertionError("no error for an unknown command")


# ----------------------------------------------------------------------------- bus.log -> telemetry.csv
def test_decode_log_engineering_units(tmp_path):
    # MAG1 = 0x1000 = 4096 counts * 5/32768 V = 0.625 V; TQR IX = 32767 counts = 0.25 A;
    # TLM_PARAM id 22 (ACQ_GAIN) value float32 1e11 = 0x51BA43B7 little-endian
    log = tmp_path / "bus.log"
    log.write_text("(0000000000.000000) inproc 110#0010000000000000\n"
                   "(0000000000.000000) inproc 180#FF7F000000000100\n"
                   "(0000000000.125000) inproc 19A#16000000B743BA51\n"
                   "(0000000000.125000) inproc 010#0100000000000000\n")
    out = tmp_path / "t.csv"
    n, cols = icd.decode_log(str(log), str(out))
    assert n == 2
    c = icd.read_csv_columns(str(out))
    assert math.isclose(c["MAG.MAG1"][0], 0.625, rel_tol=1e-9)
    assert math.isclose(c["TQR_CMD.IX"][0], 0.25, rel_tol=1e-9)
    assert math.isclose(c["P.ACQ_GAIN"][1], 1e11, rel_tol=1e-7)
    assert not any(k.startswith("STEP") for k in cols)  # lockstep frames are not telemetry


def test_decode_keeps_repeated_frames_in_one_stamp(tmp_path):
    # two CMD_ACKs at the same simulation time: both must be in the CSV
    log = tmp_path / "bus.log"
    log.write_text("(0000000001.000000) inproc 1A0#1600010200000000\n"
                   "(0000000001.000000) inproc 1A0#1400020000000000\n")
    out = tmp_path / "t.csv"
    n, _ = icd.decode_log(str(log), str(out))
    c = icd.read_csv_columns(str(out))
    assert n == 2 and list(c["ACK.ID"]) == [22.0, 20.0] and list(c["ACK.STATUS"]) == [2.0, 0.0]


# ----------------------------------------------------------------------------- the fast decoder against cantools, the reference
@pytest.mark.parametrize("spacecraft", ["hessi", "gro"])
def test_fast_decoder_equals_cantools_on_random_frames(spacecraft):
    db = icd.load(spacecraft)
    rng = random.Random(7)
    checked = 0
    for m in db.messages:
        dec = icd._frame_decoder(m)
        assert dec is not None, f"{m.name}: expected little-endian, non-multiplexed signals"
        for _ in range(200):
            data = bytes(rng.getrandbits(8) for _ in range(m.length))
            ref = m.decode(data, decode_choices=False, scaling=True)
            got = dec(data)
            assert got.keys() == ref.keys()
            for k in ref:
                if ref[k] != ref[k]:  # NaN float payloads
                    assert got[k] != got[k]
                else:
                    assert got[k] == pytest.approx(ref[k], rel=1e-12, abs=0) and type(got[k]) is type(ref[k]), (m.name, k)
            checked += 1
    assert checked >= 200 * len(db.messages)


def test_log_parser_reads_candump_format(tmp_path):
    p = tmp_path / "bus.log"
    p.write_text("(12.125000) vcan0 110#0102030405060708\n"
                 "garbage line\n"
                 "(12.250000) vcan0 1A0#\n"
                 "(12.375000) vcan0 7FF#00FF\n")
    assert list(icd.iter_log_frames(str(p))) == [(12.125, 0x110, bytes(range(1, 9))), (12.25, 0x1A0, b""),
                                                 (12.375, 0x7FF, b"\x00\xff")]
