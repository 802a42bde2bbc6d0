"""tools/pil/criteria/gro_obc.py on hand-made telemetry: the GRO OBC command acknowledgements
(gro_obc_acks_expected, gro_obc_ack_count_error; GRO-D-R7) and the processed outputs against truth. Expected
values by inspection of the synthetic data."""
import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools.pil.criteria import core, gro_obc  # noqa: E402


# ----------------------------------------------------------------------------- acknowledgements
def _tl(acks):
    cols = {k: np.array([a[i] for a in acks], dtype=float) for i, k in enumerate(
        ["t_s", "OBC_CMD_ACK.ACK_SEQ", "OBC_CMD_ACK.ACK_OPCODE", "OBC_CMD_ACK.ACK_STATUS", "OBC_CMD_ACK.ACK_VALUE"])}
    return {"telemetry": cols}


def _exp(acks, req=("R1",)):
    return [{"t_s": a[0], "seq": a[1], "opcode": a[2], "status": a[3], "value_bits": a[4], "req": list(req)}
            for a in acks]


def test_metric_acks_expected():
    acks = [(0.256, 255, 3, 0, 7), (0.256, 0, 3, 2, 7), (0.384, 0, 3, 0, 9)]  # seq wraps, (0, 3) twice
    ctx = _tl(acks)
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": _exp(acks)}) == 0
    bad = _exp(acks)
    bad[1]["value_bits"] = 8
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": bad}) == 1
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": bad, "only": "R1"}) == 1   # all three tagged R1
    with pytest.raises(ValueError, match="tagged R5"):  # no ack tagged R5: nothing judged, not 0 mismatches
        gro_obc.gro_obc_acks_expected(ctx, {"expect": bad, "only": "R5"})
    late = _exp(acks)
    late[2]["t_s"] = 0.512  # acknowledged in another tick: missing
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": late}) == 1
    assert gro_obc.gro_obc_acks_expected(_tl(acks[:2]), {"expect": _exp(acks)}) == 1
    with pytest.raises(ValueError):
        gro_obc.gro_obc_acks_expected(ctx, {"expect": _exp(acks), "n_expected": 4})
    ref = {"scenario": {"criteria": [{"metric": "gro_obc_acks_expected", "expect": bad, "n_expected": 3}]}}
    assert gro_obc.gro_obc_acks_expected(dict(ctx, **ref), {"only": "R1"}) == 1
    assert core.METRICS["gro_obc_acks_expected"] is gro_obc.gro_obc_acks_expected
    assert core.METRICS["gro_obc_ack_count_error"] is gro_obc.gro_obc_ack_count_error


def test_metric_ack_count():
    sc = {"ground": [{"t_s": 0.0, "cmd": "TAM2"}, {"t_s": 0.0, "cmd": "TTURN", "value": 5.0},
                     {"t_s": 0.128, "raw": {"id": 80, "data": [1]}}]}  # 1 + 2 + 1 frames
    acks = [(0.0, 1, 156, 0, 2), (0.0, 2, 163, 9, 0), (0.0, 3, 163, 0, 0)]
    assert gro_obc.gro_obc_ack_count_error(dict(_tl(acks), scenario=sc), {}) == -1
    acks.append((0.128, 0, 0, 6, 0))
    assert gro_obc.gro_obc_ack_count_error(dict(_tl(acks), scenario=sc), {}) == 0


# ----------------------------------------------------------------------------- processed outputs against truth
TICK = 0.128


def test_sun_error_in_the_frame_of_the_head_used():
    # truth Sun at head-frame angles (a, b) of the head FSS_HN says; the OBC reports a + da, b + db
    n = 40
    t = np.round(np.arange(n) * TICK, 6)
    hn = np.arange(n) % 2
    a = np.radians(np.linspace(-20.0, 20.0, n))
    b = np.radians(np.linspace(10.0, -10.0, n))
    s_head = np.stack([np.tan(a), np.tan(b), np.ones(n)], axis=1)
    s_head /= np.linalg.norm(s_head, axis=1)[:, None]
    body = np.array([gro_obc.GRO_FSS_MOUNT[h].T @ s for h, s in zip(hn, s_head)])
    da, db = np.radians(0.01), np.radians(-0.02)
    tl = {"t_s": t, "OBC_TLM_SUN.FSS_TA": np.tan(a + da), "OBC_TLM_SUN.FSS_TB": np.tan(b + db),
          "OBC_TLM_SUN.FSS_SUNPRS": np.where(np.arange(n) == 5, 0.0, 1.0), "OBC_TLM_SUN.FSS_HN": hn.astype(float)}
    ctx = {"telemetry": tl, "truth": {"t_s": t, "sun_bx": body[:, 0], "sun_by": body[:, 1], "sun_bz": body[:, 2]}}
    assert gro_obc.gro_obc_sun_error(ctx, {}) == pytest.approx(0.02, abs=1e-9)
    rms = np.sqrt((0.01 ** 2 + 0.02 ** 2) / 2)
    assert gro_obc.gro_obc_sun_error(ctx, {"stat": "rms"}) == pytest.approx(rms, abs=1e-9)
    with pytest.raises(ValueError, match="present in only"):
        gro_obc.gro_obc_sun_error(ctx, {"min_samples": n})


def _star_near_boresight(unit):
    """A catalogue star within 10 deg of FHST `unit`'s boresight for the identity attitude, and its unit vector
    in the tracker frame (App. A.8 mounting applied by hand)."""
    from tools.pil.criteria import gro_common
    m = gro_common.GRO_FHST_MOUNT[unit - 1]
    for hr, u in sorted(gro_common.star_units().items()):
        d = m @ np.array(u)
        if d[2] > np.cos(np.radians(10.0)):
            return hr, d
    raise AssertionError("no star near the boresight")


def test_los_error_against_the_star_held_over_the_average():
    # identity attitude, no aberration: the truth line of sight is the catalogue star d in the tracker frame;
    # the OBC reports d turned by 10 arcsec about an axis normal to it
    hr, d = _star_near_boresight(1)
    axis = np.cross(d, [1.0, 0.0, 0.0])
    axis /= np.linalg.norm(axis)
    delta = 10.0 * np.pi / 648000.0
    los = np.cos(delta) * d + np.sin(delta) * np.cross(axis, d)
    n = 60
    t = np.round(np.arange(n) * TICK, 6)
    fhst1 = np.full(n, float(hr))
    fhst1[30] = hr + 1.0                                  # another star at row 30: averages over it not judged
    truth = {"t_s": t, "qw": np.ones(n), "qx": np.zeros(n), "qy": np.zeros(n), "qz": np.zeros(n),
             "fhst1_hr": fhst1, "fhst2_hr": np.zeros(n)}
    rows = [10, 20, 32, 34, 36, 40, 50, 4]                # 32, 34, 36 hold row 30 in their span; 4 < 6 samples
    valid = np.full(n, np.nan)
    valid[rows] = 1.0
    valid[50] = 0.0                                       # not valid: not judged
    tl = {"t_s": t, "OBC_TLM_LOS.LOS_XSC": np.where(np.isnan(valid), np.nan, los[0]),
          "OBC_TLM_LOS.LOS_YSC": np.where(np.isnan(valid), np.nan, los[1]),
          "OBC_TLM_LOS.LOS_FHST": np.where(np.isnan(valid), np.nan, 0.0), "OBC_TLM_LOS.LOS_VALID": valid}
    ctx = {"telemetry": tl, "truth": truth}
    # judged: rows 10, 20, 40 (36 spans rows 30..36: the other star at 30)
    assert gro_obc.gro_obc_los_error(ctx, {"aberration": False, "min_samples": 3}) == pytest.approx(10.0, abs=1e-6)
    with pytest.raises(ValueError, match="3 samples, fewer than min_samples 5"):
        gro_obc.gro_obc_los_error(ctx, {"aberration": False})
    # the same rows said to come from FHST 2, whose truth tracks no star (HR 0): none judged
    tl["OBC_TLM_LOS.LOS_FHST"] = np.where(np.isnan(valid), np.nan, 1.0)
    with pytest.raises(ValueError, match="OBC LOS judged samples: 0 samples"):
        gro_obc.gro_obc_los_error(ctx, {"aberration": False})
