"""tools/pil/icd.py: the DBC accessors (signals, wrapping-register moduli, count limits, value tables, facts the
DBC states in its comments), the ground-command names, the telemetry decoder. Expected values are read by
hand from fsw/icd/*.dbc or hand-computed from the DBC's scales and the synthetic data built in each test."""
import os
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
