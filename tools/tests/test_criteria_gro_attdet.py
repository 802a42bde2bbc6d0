"""tools/pil/criteria/gro_attdet.py on hand-made ATTEST telemetry and truth: the IRU channel schedule and the
drift error against it, the star identifications checked over the STARAVG span, cycle counts and stars
identified. Expected values by inspection of the synthetic data."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import gro_attdet  # noqa: E402

ARCSEC = np.pi / 648000.0
TICK = 0.128


def test_channel_schedule():
    # A channels are 1, 3, 5 (X, Y, Z), B channels 2, 4, 6; the schedule is sorted by start time
    c = {"channels": [[100.0, "BAA"], [0.0, "AAA"], [200.0, "BBB"]]}
    ch = gro_attdet._channels_at(c, np.array([0.0, 50.0, 100.0, 150.0, 250.0]))
    assert ch.tolist() == [[1, 3, 5], [1, 3, 5], [2, 3, 5], [2, 3, 5], [2, 4, 6]]
    assert gro_attdet._channels_at({}, np.array([-5.0, 5.0])).tolist() == [[1, 3, 5], [1, 3, 5]]  # default AAA


def test_bias_error_against_the_scheduled_channel():
    # truth drift of channel k is the constant k * 0.01 arcsec/s; THETB follows the scheduled channel with an
    # error of 0.001, -0.002, 0.003 arcsec/s on X, Y, Z
    t = np.round(np.arange(0, 400.0, TICK), 6)
    truth = {"t_s": t}
    truth.update({f"iru_b{k}": np.full(len(t), k * 0.01 * ARCSEC) for k in range(1, 7)})
    ta = np.array([32.768, 65.536, 131.072, 262.144])
    sched = {"channels": [[0.0, "AAA"], [100.0, "BAB"]]}
    want_ch = np.array([[1, 3, 5], [1, 3, 5], [2, 3, 6], [2, 3, 6]])
    err = np.array([0.001, -0.002, 0.003])
    th = (want_ch * 0.01 + err) * ARCSEC
    tl = {"t_s": ta, "OBC_TLM_THETB.THETB_X": th[:, 0], "OBC_TLM_THETB.THETB_Y": th[:, 1],
          "OBC_TLM_THETB.THETB_Z": th[:, 2]}
    ctx = {"truth": truth, "telemetry": tl}
    assert gro_attdet.gro_attdet_bias_error(ctx, sched) == pytest.approx(0.003, abs=1e-12)
    assert gro_attdet.gro_attdet_bias_error(ctx, dict(sched, stat="rms")) == \
        pytest.approx(np.sqrt(np.mean(err ** 2)), abs=1e-12)
    # with the default schedule (A channels throughout) the two late cycles are off by 0.01 on X and Z
    assert gro_attdet.gro_attdet_bias_error(ctx, {}) == pytest.approx(0.013, abs=1e-12)


def _attest_ctx():
    t = np.round(np.arange(0, 40.0, TICK), 6)
    fhst1 = np.where(t < 10.0, 5.0, 7.0)                  # FHST 1 tracks HR 5, then HR 7 from t = 10.0
    fhst2 = np.full(len(t), 9.0)
    #             t      sensor VSD  HR    update
    rows = [(5.12, 0, 1, 5, 1),     # held HR 5 over [3.92, 5.12]: right
            (10.496, 0, 1, 7, 1),   # the span [9.296, 10.496] still holds HR 5: wrong
            (12.032, 0, 1, 7, 1),   # right
            (20.096, 0, 1, 9, 1),   # FHST 1 never tracked HR 9: wrong
            (24.064, 1, 1, 9, 0),   # FHST 2 tracks HR 9: right (not applied)
            (28.032, 2, 1, 3, 0),   # FSS: not a star identification
            (32.0, 0, 0, 3, 0)]     # no valid measurement: not counted
    tl = {"t_s": np.array([r[0] for r in rows]),
          "OBC_TLM_AEST.AE_SENSOR": np.array([r[1] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_VSD": np.array([r[2] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_HR": np.array([r[3] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_UPDATE": np.array([r[4] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_CYCLES": np.arange(1.0, len(rows) + 1)}
    return {"truth": {"t_s": t, "fhst1_hr": fhst1, "fhst2_hr": fhst2}, "telemetry": tl}


def test_star_id_errors_over_the_staravg_span():
    ctx = _attest_ctx()
    assert gro_attdet.gro_attest_star_id_errors(ctx, {}) == 2
    assert gro_attdet.gro_attest_star_id_errors(ctx, {"from_s": 11.0}) == 1
    assert gro_attdet.gro_attest_star_id_errors(ctx, {"until_s": 10.0}) == 0
    # a tracker dropping its star for one tick inside the span makes the identification wrong
    ctx["truth"]["fhst1_hr"][np.searchsorted(ctx["truth"]["t_s"], 11.5)] = 0.0
    assert gro_attdet.gro_attest_star_id_errors(ctx, {}) == 3


def test_attest_counts_and_stars_identified():
    ctx = _attest_ctx()
    assert gro_attdet.gro_attest_count(ctx, {}) == 7
    assert gro_attdet.gro_attest_count(ctx, {"where": {"AE_SENSOR": [0, 1], "AE_UPDATE": 1}}) == 4
    assert gro_attdet.gro_attest_count(ctx, {"where": {"AE_SENSOR": 2}, "from_s": 25.0}) == 1
    assert gro_attdet.gro_attest_stars_identified(ctx, {}) == 3                        # HR 5, 7, 9 applied
    assert gro_attdet.gro_attest_stars_identified(ctx, {"exclude_before_s": 11.0}) == 1  # 9 only
