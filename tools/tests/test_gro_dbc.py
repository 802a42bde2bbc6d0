"""fsw/icd/gro.dbc (issue 4): the GRO hardware registers in counts, checked against hand-calculated
encodings from the seed's resolutions (digest I sec 1, decisions D-048)."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import icd  # noqa: E402


@pytest.fixture(scope="module")
def db():
    return icd.load("gro")


def raw(db, name, values):
    m = db.get_message_by_name(name)
    return m, m.encode({s.name: values.get(s.name, 0) for s in m.signals}, scaling=False)


def test_frames_unique_and_classic_can(db):
    ids = [m.frame_id for m in db.messages]
    assert len(ids) == len(set(ids))
    assert all(m.length <= 8 and m.frame_id < 0x800 for m in db.messages)
    for name in ["STEP", "PING", "DONE_OBC", "DONE_ACE", "HELLO_OBC", "HELLO_ACE", "IRU_A", "IRU_B", "TACH", "FSS",
                 "CSS", "TAM1", "TAM2", "MTA_DPM", "FHST1", "FHST2", "HGA_POS", "SA_POS", "HW_STATUS", "SCLK",
                 "OBC_RW", "ACE_RW", "OBC_MTA", "ACE_MTA", "OBC_ACT", "ACE_ACT", "OBC_OAT", "ACE_OAT", "OBC_HGA",
                 "OBC_SA", "ACE_SA", "OBC_FHST1_CMD", "OBC_FHST2_CMD", "OBC_HW_CMD", "ACE_HW_CMD", "ACE_AUTH",
                 "OBC_ACE_MODE"]:
        db.get_message_by_name(name)


def test_lockstep_layout_matches_hessi(db):
    # the harness is generic: STEP / DONE / PING / HELLO carry the same fields at the same bits
    h = icd.load("hessi")
    for g, s in [("STEP", "STEP"), ("DONE_OBC", "DONE_ACS"), ("PING", "PING"), ("HELLO_OBC", "HELLO_ACS")]:
        a = [(x.name, x.start, x.length) for x in db.get_message_by_name(g).signals]
        b = [(x.name, x.start, x.length) for x in h.get_message_by_name(s).signals]
        assert a == b


def test_tam_counts(db):  # GRO-1.2.1 TAM resolution; CMS = -3.315e-4 G/count (seed line 9251, digest I K11)
    m = db.get_message_by_name("TAM1")
    # 1e-5 T = 0.1 G -> 0.1 / -3.315e-4 = -301.66 -> -302 counts; decoded back -302 * -3.315e-8 T
    d = m.decode(m.encode({"TAM1_X": 1e-5, "TAM1_Y": 0, "TAM1_Z": 0, "TAM1_ON": 1, "TAM1_SAT_X": 0,
                           "TAM1_SAT_Y": 0, "TAM1_SAT_Z": 0, "TAM1_SEQ": 0}), scaling=False)
    assert d["TAM1_X"] == -302


def test_fss_tan_linear_counts(db):  # tan = -0.62487 + 7.628e-5 N (seed lines 8004-8012)
    m = db.get_message_by_name("FSS")
    vals = {s.name: 0 for s in m.signals}
    vals.update(FSS_H1_ALPHA=0.0, FSS_H1_BETA=0.5, FSS_H2_ALPHA=-0.62487, FSS_H2_BETA=-0.62487)
    d = m.decode(m.encode(vals), scaling=False)
    assert d["FSS_H1_ALPHA"] == 8192    # null: 0.62487 / 7.628e-5 = 8191.79
    assert d["FSS_H1_BETA"] == 14747    # tan = 0.5: 1.12487 / 7.628e-5 = 14746.6
    assert d["FSS_H2_ALPHA"] == 0       # -32 deg
    # full scale: 16383 counts = tan 0.62484, i.e. 32 deg less a fraction of a count
    assert m.get_signal_by_name("FSS_H1_ALPHA").maximum == pytest.approx(16383 * 7.628e-5 - 0.62487)


def test_wheel_and_torquer_command_scales(db):  # CONV = 3208.556 counts/ft lbf; XTDE = 1.02228 (digest I K13, K14)
    rw = db.get_message_by_name("OBC_RW").get_signal_by_name("RW1_CMD")
    assert rw.scale == pytest.approx(1 / 3208.556 * 1.3558179, rel=1e-4)   # ft lbf -> N m
    assert rw.maximum == pytest.approx(2047 * rw.scale)
    mt = db.get_message_by_name("ACE_MTA").get_signal_by_name("MTORQ1")
    assert mt.scale == pytest.approx(1 / 1.02228, rel=1e-5)
    assert mt.maximum == pytest.approx(2002.4, abs=0.1)   # +-2047 counts = +-2002 A m2 (2000 A m2 rated)


def test_fhst_and_iru_resolutions(db):
    h = db.get_message_by_name("FHST1").get_signal_by_name("FHST1_H")
    assert h.scale == pytest.approx(7.0 / 206264.806, rel=1e-4)            # KST = 7 arcsec
    assert h.maximum == pytest.approx(2047 * h.scale) and h.maximum * 180 / 3.14159265 == pytest.approx(3.98, abs=0.01)
    ch = db.get_message_by_name("IRU_A").get_signal_by_name("IRU_CH1")
    assert ch.length == 16 and not ch.is_signed                             # modulo-65536 pulse counter
    t = db.get_message_by_name("TACH").get_signal_by_name("TACH1_COUNT")
    assert t.length == 12                                                   # 4096 = register range + 1


def test_ground_command_frames(db):  # issue 5: GND_CMD / OBC_CMD_ACK / OBC_CMD_COUNT (GRO-D-R3, GRO-D-R7)
    ids = {m.name: m.frame_id for m in db.messages}
    assert ids["GND_CMD"] == 0x050 and ids["OBC_CMD_ACK"] == 0x3F0 and ids["OBC_CMD_COUNT"] == 0x3F1
    assert db.get_message_by_name("GND_CMD").senders == ["GND"]
    assert db.get_message_by_name("OBC_CMD_ACK").senders == ["OBC"]
    # SA1PER (App. D row D135 -> opcode 135 = 0x0087), seq 0x2A, CMD_TYPE 4 (R*4), 128.0 ms:
    # float32 128.0 = 2^7 -> sign 0, exponent 127+7 = 134 = 0x86 -> 0x43000000; little-endian bytes
    _, b = raw(db, "GND_CMD", {"CMD_OPCODE": 135, "CMD_SEQ": 0x2A, "CMD_TYPE": 4, "CMD_VALUE": 0x43000000})
    assert b == bytes([0x87, 0x00, 0x2A, 0x04, 0x00, 0x00, 0x00, 0x43])
    # TTURN (D163 -> 0x00A3) as R*8 = 1 + 2^-52 = 0x3FF0000000000001: upper half (CMD_TYPE 5) 0x3FF00000,
    # lower half (CMD_TYPE 6, seq + 1) 0x00000001
    _, hi = raw(db, "GND_CMD", {"CMD_OPCODE": 163, "CMD_SEQ": 7, "CMD_TYPE": 5, "CMD_VALUE": 0x3FF00000})
    _, lo = raw(db, "GND_CMD", {"CMD_OPCODE": 163, "CMD_SEQ": 8, "CMD_TYPE": 6, "CMD_VALUE": 1})
    assert hi == bytes([0xA3, 0x00, 0x07, 0x05, 0x00, 0x00, 0xF0, 0x3F])
    assert lo == bytes([0xA3, 0x00, 0x08, 0x06, 0x01, 0x00, 0x00, 0x00])
    # I*4 -1 (two's complement 0xFFFFFFFF) for B0 (D006)
    _, b = raw(db, "GND_CMD", {"CMD_OPCODE": 6, "CMD_SEQ": 0, "CMD_TYPE": 3, "CMD_VALUE": 0xFFFFFFFF})
    assert b == bytes([0x06, 0x00, 0x00, 0x03, 0xFF, 0xFF, 0xFF, 0xFF])
    # ack: opcode 135, seq 0x2A, NOT_ALLOWED (7), value in effect 64.0 = 2^6 -> exponent 133 = 0x85 -> 0x42800000
    _, b = raw(db, "OBC_CMD_ACK", {"ACK_OPCODE": 135, "ACK_SEQ": 0x2A, "ACK_STATUS": 7, "ACK_VALUE": 0x42800000})
    assert b == bytes([0x87, 0x00, 0x2A, 0x07, 0x00, 0x00, 0x80, 0x42])
    _, b = raw(db, "OBC_CMD_COUNT", {"CNT_ACCEPTED": 0x1234, "CNT_REJECTED": 0x56, "CNT_LAST_REJECT_OPCODE": 212,
                                     "CNT_LAST_REJECT_STATUS": 2, "CNT_R8_ABORTED": 3})
    assert b == bytes([0x34, 0x12, 0x56, 0x00, 0xD4, 0x00, 0x02, 0x03])
    # status names agree with gro_cmd.h gro_cmd_status_t
    st = db.get_message_by_name("OBC_CMD_ACK").get_signal_by_name("ACK_STATUS").choices
    assert {int(k): str(v) for k, v in st.items()} == {0: "ACCEPTED", 1: "UNKNOWN_OPCODE", 2: "OUT_OF_RANGE",
                                                       4: "NOT_FINITE", 5: "WRONG_TYPE", 6: "BAD_LENGTH",
                                                       7: "NOT_ALLOWED", 8: "SEQUENCE", 9: "PENDING", 10: "RESERVED"}
