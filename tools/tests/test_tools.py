"""Tests of the Python ground tools (run by ctest `python_tools`). Expected values are hand-computed
from the DBC's scales and from the synthetic data built in each test."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

from tools.pil import criteria, icd  # noqa: E402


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


def _ctx(t, **cols):
    d = {"t_s": list(t)}
    d.update({k: list(v) for k, v in cols.items()})
    return {"truth": d, "telemetry": d, "run": {"nodes": [{"name": "ACS", "dead": True, "dead_at_s": 21.0}],
                                                "sim_seconds": 40.0}}


def test_criteria_metrics_on_synthetic_data():
    t = np.arange(0.0, 10.0, 1.0)
    x = np.array([5, 4, -3, 2, 1, 0.5, 0.2, 0.1, 0.05, 0.01])
    ctx = _ctx(t, x=x, mode=[1, 1, 1, 1, 2, 2, 2, 2, 2, 2], seq=[250, 251, 252, 254, 255, 0, 1, 2, 3, 4])
    assert criteria.truth_max_abs(ctx, {"columns": ["x"], "t0_s": 2, "t1_s": 4}) == 3.0
    assert criteria.truth_max_abs_error(ctx, {"column": "x", "target": 1.0, "t0_s": 4, "t1_s": 9}) == 0.99
    assert criteria.truth_first_time_below(ctx, {"column": "x", "threshold": 0.3}) == 6.0
    assert criteria.telemetry_transition_time(ctx, {"column": "mode", "from": 1, "to": 2}) == 4.0
    assert criteria.telemetry_transition_time(ctx, {"column": "mode", "from": 2, "to": 1}) == math.inf
    assert criteria.telemetry_seq_gaps(ctx, {"columns": ["seq"]}) == 1.0  # 252 -> 254 lost one
    assert criteria.node_dead_at(ctx, {"node": "ACS"}) == 21.0


def test_evaluate_reports_fail_and_truncation():
    ctx = _ctx([0, 1, 2], x=[0, 1, 2])
    ctx["truncated"] = True
    res = criteria.evaluate([
        {"id": "A", "description": "max", "metric": "truth_max_abs", "columns": ["x"], "limit": 1.5},
        {"id": "B", "description": "full", "metric": "truth_max_abs", "columns": ["x"], "limit": 5, "needs_full_run": True},
        {"id": "C", "description": "bad column", "metric": "truth_max_abs", "columns": ["nope"], "limit": 5},
    ], ctx)
    assert res[0]["pass"] is False and res[0]["measured"] == 2.0
    assert res[1]["pass"] is None
    assert res[2]["pass"] is False and "could not evaluate" in res[2]["note"]


def test_spin_phase_drift_closed_form():
    # HESSI-3.2-R4 measure: w_z = W + eps*t -> drift over T = 10*2*pi/W is eps*T^2/2 (trapezoid exact)
    W, eps = 1.57, 1e-6
    t = np.arange(0.0, 200.0, 0.5)
    ctx = _ctx(t, wz=W + eps * t, sunlit=np.ones_like(t))
    T = 10 * 2 * math.pi / W
    j = int(np.searchsorted(t, T))       # the window ends on the first sample at or after t0 + T
    want = eps * t[j] ** 2 / 2 * 180 / math.pi * 3600
    got = criteria.truth_spin_phase_drift(ctx, {"omega_s": W, "t0_s": 0.0})
    assert math.isclose(got, want, rel_tol=1e-9)
    # a window touching eclipse is not used
    lit = np.ones_like(t)
    lit[(t > 30) & (t < 200)] = 0
    ctx = _ctx(t, wz=W + eps * t, sunlit=lit)
    try:
        criteria.truth_spin_phase_drift(ctx, {"omega_s": W})
    except ValueError:
        pass
    else:
        raise AssertionError("eclipse windows must be excluded")


def test_mode_sequence_and_entry():
    t = np.arange(0.0, 8.0, 1.0)
    ctx = _ctx(t)
    ctx["telemetry"]["TLM_A.MODE"] = [1, 1, 2, 2, 5, 5, 3, 4]
    ctx["telemetry"]["TLM_A.TO_IDLE_FLAG"] = [0, 0, 0, 0, 2, 2, 0, 0]
    assert criteria.telemetry_mode_sequence(ctx, {}) == [1, 2, 5, 3, 4]
    assert criteria.telemetry_mode_entry(ctx, {"mode": 5}) == 4.0
    assert criteria.telemetry_value_at_mode_entry(ctx, {"mode": 5, "column": "TLM_A.TO_IDLE_FLAG"}) == 2.0
