"""tools/pil/criteria/hessi.py: the mode sequence and entries (telemetry and the run's mode_log), Table 7-1
acknowledgements and parameter read-back, and the HESSI-3.2-R4 spin-phase drift against its closed form.
Synthetic data; expected values by inspection or closed form."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import hessi  # noqa: E402


def _ctx(t, **cols):
    d = {"t_s": list(t)}
    d.update({k: list(v) for k, v in cols.items()})
    return {"truth": d, "telemetry": d, "run": {"nodes": [{"name": "ACS", "dead": True, "dead_at_s": 21.0}],
                                                "sim_seconds": 40.0}}


def test_acks_expected_and_params_equal():
    nan = float("nan")
    tl = {"t_s": np.array([1.0, 2.0, 3.0, 4.0]),
          "ACK.SEQ": np.array([20, nan, 21, 22]), "ACK.ID": np.array([22, nan, 22, 1]),
          "ACK.STATUS": np.array([2, nan, 0, 3]),
          "P.ACQ_GAIN": np.array([1e11, nan, 1e11, 1e11 * (1 + 1e-7)]), "P.POINT_LOW": np.array([nan, 0.0009, nan, nan])}
    c = {"telemetry": tl}
    ok = [{"seq": 20, "cmd": "ACQ_GAIN", "status": 2}, {"seq": 22, "cmd": "MODE_COMMAND", "status": 3}]
    assert hessi.telemetry_acks_expected(c, {"expect": ok}) == 0.0
    bad = ok + [{"seq": 21, "cmd": "ACQ_GAIN", "status": 2}, {"seq": 99, "cmd": "ACQ_GAIN", "status": 2}]
    assert hessi.telemetry_acks_expected(c, {"expect": bad}) == 2.0  # wrong status; never acknowledged
    assert hessi.telemetry_params_equal(c, {"expect": {"P.ACQ_GAIN": 1e11}, "rel_tol": 1e-6}) == 0.0
    assert hessi.telemetry_params_equal(c, {"expect": {"P.POINT_LOW": 0.0008725, "P.SAS_DELAY": 2.5},
                                            "rel_tol": 1e-6}) == 2.0
    # ACQ_GAIN (id 22) acknowledged twice: OUT_OF_RANGE (2), then ACCEPTED (0); MODE_COMMAND (1) once
    assert hessi.telemetry_ack_status(c, {"cmd": "ACQ_GAIN"}) == 2.0
    assert hessi.telemetry_ack_status(c, {"cmd": "ACQ_GAIN", "nth": 1}) == 0.0
    with pytest.raises(ValueError, match="no #2"):  # never acknowledged a third time: fails whatever the op
        hessi.telemetry_ack_status(c, {"cmd": "ACQ_GAIN", "nth": 2})
    assert hessi.telemetry_ack_status(c, {"cmd": "MODE_COMMAND"}) == 3.0
    with pytest.raises(ValueError, match="TIME_ACQ2PREC: 0 acknowledgements"):  # never acknowledged
        hessi.telemetry_ack_status(c, {"cmd": "TIME_ACQ2PREC"})


def test_spin_phase_drift_closed_form():
    # HESSI-3.2-R4 measure: w_z = W + eps*t -> drift over T = 10*2*pi/W is eps*T^2/2 (trapezoid exact)
    W, eps = 1.57, 1e-6
    t = np.arange(0.0, 200.0, 0.5)
    ctx = _ctx(t, wz=W + eps * t, sunlit=np.ones_like(t))
    T = 10 * 2 * math.pi / W
    j = int(np.searchsorted(t, T))       # the window ends on the first sample at or after t0 + T
    want = eps * t[j] ** 2 / 2 * 180 / math.pi * 3600
    got = hessi.truth_spin_phase_drift(ctx, {"omega_s": W, "t0_s": 0.0})
    assert math.isclose(got, want, rel_tol=1e-9)
    # a window touching eclipse is not used
    lit = np.ones_like(t)
    lit[(t > 30) & (t < 200)] = 0
    ctx = _ctx(t, wz=W + eps * t, sunlit=lit)
    try:
        hessi.truth_spin_phase_drift(ctx, {"omega_s": W})
    except ValueError:
        pass
    else:
        raise AssertionError("eclipse windows must be excluded")


def test_spin_phase_drift_uses_only_wholly_lit_windows():
    # w_z = W plus a step of d on [110, 120): the one window starting at t0 = 100 (t1 admits no other) holds
    # the whole step, so its drift is d * 10 s (the trapezoid's two half-sample edges add d/4 * 0.5 s each and
    # lose as much inside)
    W, d = 1.57, 1e-4
    t = np.arange(0.0, 400.0, 0.5)
    wz = np.where((t >= 110) & (t < 120), W + d, W)
    T = 10 * 2 * math.pi / W
    one = {"omega_s": W, "t0_s": 100.0, "t1_s": 100.0 + T + 0.4}
    ctx = _ctx(t, wz=wz, sunlit=np.ones_like(t))
    assert math.isclose(hessi.truth_spin_phase_drift(ctx, one), d * 10.0 * 180 / math.pi * 3600, rel_tol=1e-9)
    # one unlit sample inside that window: no window left
    ctx = _ctx(t, wz=wz, sunlit=np.where(t == 130.0, 0.0, 1.0))
    try:
        hessi.truth_spin_phase_drift(ctx, one)
    except ValueError:
        pass
    else:
        raise AssertionError("a window with an unlit sample must be excluded")
    # over the whole run with an eclipse: the worst window by a direct loop (numpy's trapezoid per window)
    lit = np.where((t >= 140) & (t < 170), 0.0, 1.0)
    ctx = _ctx(t, wz=wz, sunlit=lit)
    worst = 0.0
    for i in range(len(t)):
        j = int(np.searchsorted(t, t[i] + T))
        if t[i] + T <= t[-1] and j < len(t) and np.all(lit[i:j + 1] > 0.5):
            worst = max(worst, abs(np.trapezoid(wz[i:j + 1] - wz[i], t[i:j + 1])))
    assert worst > 0.0
    assert math.isclose(hessi.truth_spin_phase_drift(ctx, {"omega_s": W}), worst * 180 / math.pi * 3600,
                        rel_tol=1e-9)


def test_mode_sequence_and_entry():
    t = np.arange(0.0, 8.0, 1.0)
    ctx = _ctx(t)
    ctx["telemetry"]["TLM_A.MODE"] = [1, 1, 2, 2, 5, 5, 3, 4]
    ctx["telemetry"]["TLM_A.TO_IDLE_FLAG"] = [0, 0, 0, 0, 2, 2, 0, 0]
    assert hessi.telemetry_mode_sequence(ctx, {}) == [1, 2, 5, 3, 4]
    assert hessi.telemetry_mode_entry(ctx, {"mode": 5}) == 4.0
    assert hessi.telemetry_value_at_mode_entry(ctx, {"mode": 5, "column": "TLM_A.TO_IDLE_FLAG"}) == 2.0


def test_mode_sequence_skips_missing_rows_and_prefers_the_mode_log():
    nan = float("nan")
    ctx = _ctx(range(7))
    ctx["telemetry"]["TLM_A.MODE"] = [nan, 1, nan, 1, 2, nan, 1]
    assert hessi.telemetry_mode_sequence(ctx, {}) == [1, 2, 1]
    ctx["telemetry"]["TLM_A.MODE"] = [nan]
    with pytest.raises(ValueError, match="TLM_A.MODE: 0 samples"):  # no mode at all: no sequence to judge
        hessi.telemetry_mode_sequence(ctx, {})
    ctx["run"]["mode_log"] = [{"t_s": 0.0, "mode": 4}, {"t_s": 1.0, "mode": 4}, {"t_s": 2.0, "mode": 5},
                              {"t_s": 30.0, "mode": 3}]
    assert hessi.telemetry_mode_sequence(ctx, {}) == [4, 5, 3]
    assert hessi.time_in_final_mode(ctx, {"mode": 3}) == 10.0 and hessi.time_in_final_mode(ctx, {"mode": 5}) == 0.0


def _judge(ctx, c):
    """The criterion as evaluate() judges it (pass, measured, note)."""
    from tools.pil.criteria import core
    e = core.evaluate([dict({"id": "X", "description": "x"}, **c)], ctx)[0]
    return e["pass"], e["measured"], e.get("note", "")


def test_spin_phase_drift_all_windows_counts_eclipse():
    # HESSI-3.2-R4, seed Table 3-1: 180 arcsec in 10 revs with no sunlight condition. w_z = W plus a step
    # of d on [110, 120) inside an eclipse: sunlit-only windows see no window; "sunlit_only": false sees the
    # step, drift d * 10 s (as in test_spin_phase_drift_uses_only_wholly_lit_windows)
    W = 1.57
    t = np.arange(0.0, 400.0, 0.5)
    T = 10 * 2 * math.pi / W
    one = {"metric": "truth_spin_phase_drift", "omega_s": W, "t0_s": 100.0, "t1_s": 100.0 + T + 0.4,
           "limit": 180.0}
    lit = np.where((t > 105) & (t < 125), 0.0, 1.0)
    for d, ok in ((1e-5, True), (1e-4, False)):  # d * 10 s: 1e-4 rad = 20.6 arcsec passes, 206.3 fails
        wz = np.where((t >= 110) & (t < 120), W + d, W)
        ctx = _ctx(t, wz=wz, sunlit=lit)
        want = d * 10.0 * 180 / math.pi * 3600
        assert math.isclose(hessi.truth_spin_phase_drift(ctx, dict(one, sunlit_only=False)), want, rel_tol=1e-9)
        passed, measured, _ = _judge(ctx, dict(one, sunlit_only=False))
        assert passed is ok and math.isclose(measured, want, rel_tol=1e-9)
        passed, _, note = _judge(ctx, one)  # the default (sunlit windows only) has no window here
        assert passed is False and "wholly in sunlight" in note
    # missing data: no w_z column; a window too short for 10 revolutions
    ctx = _ctx(t, sunlit=lit)
    passed, _, note = _judge(ctx, dict(one, sunlit_only=False))
    assert passed is False and "wz" in note
    ctx = _ctx(t, wz=np.full_like(t, W), sunlit=lit)
    passed, _, note = _judge(ctx, dict(one, sunlit_only=False, t1_s=100.0 + T - 1.0))
    assert passed is False and "no 10-revolution window" in note


def test_modes_after_entry_normal_never_left():
    # issue 13: once Normal (4) is entered it is never left; judged from the run record's mode_log
    ctx = _ctx(range(3))
    ctx["run"]["mode_log"] = [{"t_s": 0.0, "mode": 1}, {"t_s": 9000.0, "mode": 2}, {"t_s": 20000.0, "mode": 5},
                              {"t_s": 20060.0, "mode": 3}, {"t_s": 90000.0, "mode": 4},
                              {"t_s": 90001.0, "mode": 4}]  # a flag-only change repeats the mode
    c = {"metric": "telemetry_modes_after_entry", "mode": 4, "limit": [4], "op": "=="}
    assert hessi.telemetry_modes_after_entry(ctx, c) == [4]
    assert _judge(ctx, c)[0] is True
    # a Normal -> Idle trip and a return to Normal: [4, 5, 4] fails
    ctx["run"]["mode_log"] += [{"t_s": 95000.0, "mode": 5}, {"t_s": 96000.0, "mode": 2},
                               {"t_s": 97000.0, "mode": 4}]
    assert hessi.telemetry_modes_after_entry(ctx, c) == [4, 5, 2, 4]
    assert _judge(ctx, c)[0] is False
    assert hessi.telemetry_modes_after_entry(ctx, dict(c, nth=1)) == [4]  # from the second entry
    # missing data: Normal never entered; no mode_log at all
    ctx["run"]["mode_log"] = [{"t_s": 0.0, "mode": 1}, {"t_s": 9000.0, "mode": 2}]
    passed, _, note = _judge(ctx, c)
    assert passed is False and "never entered" in note
    ctx["run"]["mode_log"] = []
    passed, _, note = _judge(ctx, c)
    assert passed is False and "mode_log" in note


def test_max_abs_once_below():
    # HESSI-3.2-R3 after a start above the bound: x = 0.3 - 0.01 t (deg) down to 0.1 at t = 20, then a bump
    # to 0.15 (pass at 0.2) or 0.25 (fail) at t = 30; the window opens at t = 10.5 (first sample below 0.2:
    # t = 11, x = 0.19)
    t = np.arange(0.0, 40.0, 1.0)
    base = np.maximum((30.0 - t) / 100.0, 0.1)  # 0.2 exactly at t = 10 (not below), 0.19 at t = 11
    c = {"metric": "truth_max_abs_once_below", "columns": ["a"], "below": 0.2, "t0_s": 0.0, "limit": 0.2}
    for bump, ok in ((0.15, True), (0.25, False)):
        x = np.where(t == 30.0, bump, base)
        ctx = _ctx(t, a=x)
        assert math.isclose(hessi.truth_max_abs_once_below(ctx, c), max(bump, 0.19), rel_tol=1e-12)
        assert _judge(ctx, c)[0] is ok
    # the notes give the settling time
    ctx = _ctx(t, a=base)
    hessi.truth_max_abs_once_below(ctx, c)
    assert "first below 0.2 at t = 11 s" in ctx["notes"][-1]
    # missing data: never below; a NaN sample; an empty window; no such column
    passed, _, note = _judge(_ctx(t, a=np.full_like(t, 0.3)), c)
    assert passed is False and "never below" in note
    passed, _, note = _judge(_ctx(t, a=np.where(t == 35.0, np.nan, base)), c)
    assert passed is False and "NaN" in note
    passed, _, note = _judge(_ctx(t, a=base), dict(c, t0_s=100.0))
    assert passed is False and "empty window" in note
    passed, _, note = _judge(_ctx(t, b=base), c)
    assert passed is False and "column a" in note
    # envelope_s: a trough (0.19 at t = 8) before a peak above the bound (0.21 at t = 9) on the descent.
    # The single-sample window opens at t = 8 and sees 0.21: fails. With envelope_s = 2 s the window opens at
    # the first sample whose next 2 s stay below 0.2: t = 10 ([0.18, 0.19, 0.18]); the max after is 0.19
    x = np.full_like(t, 0.15)
    x[:8] = 0.30
    x[8:13] = [0.19, 0.21, 0.18, 0.19, 0.18]
    ctx = _ctx(t, a=x)
    assert _judge(ctx, c)[0] is False
    assert math.isclose(hessi.truth_max_abs_once_below(ctx, c), 0.21, rel_tol=1e-12)
    ce = dict(c, envelope_s=2.0)
    assert _judge(ctx, ce)[0] is True
    hessi.truth_max_abs_once_below(ctx, ce)
    assert "first below 0.2 at t = 10 s" in ctx["notes"][-1]
    assert math.isclose(hessi.truth_max_abs_once_below(ctx, ce), 0.19, rel_tol=1e-12)
    passed, _, note = _judge(_ctx(t, a=x), dict(ce, envelope_s=100.0))  # no 100 s of data after any sample
    assert passed is False and "never below" in note
