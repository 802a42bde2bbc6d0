"""Every registered metric (tools/pil/criteria, core.METRICS) judged through criteria.evaluate() on synthetic data:
a passing case, a failing case and the missing-data cases (a missing column, an empty window, a NaN sample, too
few samples where the metric states a minimum), which must FAIL with a note, never pass on no data (issue 13,
"Criteria engine"). test_every_registered_metric_has_its_cases fails when a metric has no case of a kind.

Expected values are worked by hand on the synthetic data (the arithmetic is in the comment of each case)."""
import math
import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools.pil import criteria as crit  # noqa: E402
from tools.pil.criteria import core, gro_common  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_criteria_gro_attdet import _attest_ctx  # noqa: E402  (one copy of the synthetic ATTEST rows)

NAN = float("nan")
ARCSEC = math.pi / 648000.0
TICK = 0.128
CASES = []


def case(metric, kind, build, want):
    """kind: pass / fail (want = the measured value, or (value, absolute tolerance)) or missing (want = a
    substring of the note)."""
    CASES.append(pytest.param(metric, kind, build, want, id=f"{metric}-{kind}-{len(CASES)}"))


def mod(base, fn):
    """A build: base() then fn(ctx, c) changing the data or the criterion in place."""
    def build():
        ctx, c = base()
        fn(ctx, c)
        return ctx, c
    return build


def setv(table, col, idx, v):
    """fn for mod(): table[col][idx] = v ("truth" or "telemetry")."""
    def fn(ctx, c):
        a = np.array(ctx[table][col], dtype=float)
        a[idx] = v
        ctx[table][col] = a
    return fn


def drop(table, col):
    return lambda ctx, c: ctx[table].pop(col)


def crit_set(**kw):
    return lambda ctx, c: c.update(kw)


def _close(got, want):
    if isinstance(want, (list, str)):
        return got == want
    if isinstance(want, tuple):  # (value, absolute tolerance)
        return got == pytest.approx(want[0], rel=0, abs=want[1])
    return got == pytest.approx(want, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("metric,kind,build,want", CASES)
def test_case(metric, kind, build, want):
    ctx, c = build()
    r = crit.evaluate([dict(c, id="T", description="case", metric=metric)], ctx)[0]
    if kind == "pass":
        assert r["pass"] is True and "note" not in r, r
        assert _close(r["measured"], want), r
    elif kind == "fail":
        assert r["pass"] is False and "note" not in r, r
        assert _close(r["measured"], want), r
    else:
        assert r["pass"] is False and r["measured"] is None, r
        assert want in r["note"], r


def test_every_registered_metric_has_its_cases():
    kinds = {}
    for p in CASES:
        kinds.setdefault(p.values[0], set()).add(p.values[1])
    assert set(kinds) <= set(core.METRICS)                       # no case of an unknown metric
    lacking = {m: sorted({"pass", "fail", "missing"} - kinds.get(m, set())) for m in core.METRICS}
    assert {m: k for m, k in lacking.items() if k} == {}


def test_require_messages():
    c = {}
    with pytest.raises(ValueError, match=r"^x: 0 samples in \[1, 2\]$"):
        core.require([], c, "x", window=(1, 2))
    with pytest.raises(ValueError, match=r"^x: 2 NaN samples in the window$"):
        core.require([1.0, NAN, NAN], c, "x")
    with pytest.raises(ValueError, match=r"^x: 12 samples, fewer than min_samples 100$"):
        core.require(np.zeros(12), {"min_samples": 100}, "x")
    with pytest.raises(ValueError, match="fewer than min_samples 3"):
        core.require(np.zeros((2, 3)), c, "x", default_min=3)    # a 2-D array counts rows
    assert list(core.require([1, 2], c, "x")) == [1.0, 2.0]
    with pytest.raises(ValueError, match="NaN"):
        core.stat([1.0, NAN], {})


def test_evaluate_string_and_nan_measured_values():
    ctx = {"run": {"transport": "inproc", "sim_seconds": NAN}}
    r = crit.evaluate([{"id": "A", "description": "d", "metric": "run_transport", "op": "==", "limit": "inproc"},
                       {"id": "B", "description": "d", "metric": "sim_time", "op": "<=", "limit": 5.0},
                       {"id": "C", "description": "d", "metric": "run_transport", "op": "<=", "limit": 5.0}], ctx)
    assert r[0]["pass"] is True and r[0]["measured"] == "inproc"
    assert r[1]["pass"] is False and r[1]["measured"] is None and "NaN" in r[1]["note"]
    assert r[2]["pass"] is False and "could not evaluate" in r[2]["note"]   # str <= float: TypeError, a failure
    from tools.pil.run import _fmt
    assert _fmt("inproc") == "inproc" and _fmt(None) == "-"


# ============================================================================= generic
def _t5():
    # t = 0..4 s; x = 1, -3, 2, 0.5, 0
    t = np.arange(5.0)
    d = {"t_s": t, "x": np.array([1.0, -3.0, 2.0, 0.5, 0.0])}
    return {"truth": d, "telemetry": d, "run": {}}


def b_max_abs():
    return _t5(), {"columns": ["x"], "t0_s": 1.0, "t1_s": 3.0, "limit": 3.5}


# max |x| over t in [1, 3] = max(3, 2, 0.5) = 3
case("truth_max_abs", "pass", b_max_abs, 3.0)
case("truth_max_abs", "fail", mod(b_max_abs, setv("truth", "x", 2, -4.0)), 4.0)         # |-4| = 4 > 3.5
case("truth_max_abs", "missing", mod(b_max_abs, crit_set(columns=["y"])), "column y")
case("truth_max_abs", "missing", mod(b_max_abs, crit_set(t0_s=10.0, t1_s=11.0)), "empty window")
case("truth_max_abs", "missing", mod(b_max_abs, setv("truth", "x", 2, NAN)), "1 NaN samples")
case("truth_max_abs", "missing", mod(b_max_abs, crit_set(min_samples=4)), "3 samples, fewer than min_samples 4")


def b_after():
    return _t5(), {"columns": ["x"], "t0_s": 2.0, "limit": 2.5}


# t >= 2: |2|, |0.5|, |0| -> 2
case("truth_max_abs_after", "pass", b_after, 2.0)
case("truth_max_abs_after", "fail", mod(b_after, setv("truth", "x", 4, 3.0)), 3.0)
case("truth_max_abs_after", "missing", mod(b_after, crit_set(t0_s=7.0)), "empty window")
case("truth_max_abs_after", "missing", mod(b_after, setv("truth", "x", 3, NAN)), "NaN")


def b_min():
    return _t5(), {"columns": ["x"], "op": ">=", "limit": -3.5}


# min over the run = -3 >= -3.5
case("truth_min", "pass", b_min, -3.0)
case("truth_min", "fail", mod(b_min, setv("truth", "x", 1, -5.0)), -5.0)
case("truth_min", "missing", mod(b_min, crit_set(t0_s=8.0)), "empty window")
case("truth_min", "missing", mod(b_min, setv("truth", "x", 4, NAN)), "NaN")
case("truth_min", "missing", mod(b_min, crit_set(columns=["nope"])), "column nope")


def b_err():
    t = np.arange(5.0)
    d = {"t_s": t, "x": np.array([1.0, 1.25, 0.875, 1.0, 1.0])}
    return {"truth": d, "telemetry": d, "run": {}}, {"column": "x", "target": 1.0, "limit": 0.3}


# |x - 1| = 0, 0.25, 0.125, 0, 0 -> 0.25 (exact binary fractions)
case("truth_max_abs_error", "pass", b_err, 0.25)
case("truth_max_abs_error", "fail", mod(b_err, setv("truth", "x", 3, 1.5)), 0.5)
case("truth_max_abs_error", "missing", mod(b_err, crit_set(t0_s=9.0)), "empty window")
case("truth_max_abs_error", "missing", mod(b_err, setv("truth", "x", 0, NAN)), "NaN")
case("truth_max_abs_error", "missing", mod(b_err, crit_set(column="y")), "column y")


def b_below():
    t = np.arange(6.0)
    d = {"t_s": t, "x": np.array([5.0, 4.0, 0.2, 0.1, 0.05, 0.01])}
    return {"truth": d, "telemetry": d, "run": {}}, {"column": "x", "threshold": 0.3, "limit": 3.0}


# last sample >= 0.3 is t = 1; the next, t = 2, starts the settled stretch
case("truth_first_time_below", "pass", b_below, 2.0)
# 0.5 at t = 3: settled from t = 4 > 3
case("truth_first_time_below", "fail", mod(b_below, setv("truth", "x", 3, 0.5)), 4.0)
case("truth_first_time_below", "fail", mod(b_below, setv("truth", "x", 5, 0.5)), "inf")    # never settles
case("truth_first_time_below", "missing", mod(b_below, setv("truth", "x", 4, NAN)), "NaN")  # NaN is not below
case("truth_first_time_below", "missing", mod(b_below, crit_set(t1_s=-1.0)), "0 samples")
case("truth_first_time_below", "missing", mod(b_below, crit_set(column="y")), "column y")


def _rods():
    # truth every 0.125 s over [0, 10); telemetry flag SPI = 0 on [2, 6), 1 elsewhere; rod current 0.2 A
    # except on [2.25, 6) where it is 0
    t = np.arange(80) * 0.125
    ix = np.where((t >= 2.25) & (t < 6.0), 0.0, 0.2)
    spi = np.where((t >= 2.0) & (t < 6.0), 0.0, 1.0)
    return {"truth": {"t_s": t, "ix": ix, "sunlit": np.ones(80)}, "telemetry": {"t_s": t.copy(), "SPI": spi},
            "run": {}}


def b_while():
    return _rods(), {"columns": ["ix"], "while": {"SPI": 0}, "guard_s": 0.25, "min_s": 1.0, "limit": 0.01}


# SPI held 0 at t and at t - 0.25: t in [2.25, 6): 30 samples (3.75 s >= 1 s), ix = 0 there
case("truth_max_abs_while_telemetry", "pass", b_while, 0.0)
case("truth_max_abs_while_telemetry", "fail", mod(b_while, setv("truth", "ix", 24, 0.5)), 0.5)   # t = 3.0
case("truth_max_abs_while_telemetry", "missing", mod(b_while, setv("truth", "ix", 24, NAN)), "NaN")
case("truth_max_abs_while_telemetry", "missing", mod(b_while, drop("telemetry", "SPI")), "column SPI")
case("truth_max_abs_while_telemetry", "missing",
     mod(b_while, lambda ctx, c: ctx["telemetry"].update(SPI=np.full(80, NAN))), "held for only 0.0 s")
case("truth_max_abs_while_telemetry", "missing", mod(b_while, crit_set(t0_s=20.0)), "held for only 0.0 s")


def b_where():
    return _rods(), {"while": {"SPI": 0}, "op": ">=", "limit": 3.0}


# held SPI == 0 on truth t in [2, 6): 32 samples * 0.125 s = 4.0 s
case("telemetry_time_where", "pass", b_where, 4.0)
# SPI 0 only on [2, 4): 16 samples = 2.0 s < 3
case("telemetry_time_where", "fail",
     mod(b_where, lambda ctx, c: ctx["telemetry"].update(SPI=np.where((ctx["truth"]["t_s"] >= 2.0) &
                                                                       (ctx["truth"]["t_s"] < 4.0), 0.0, 1.0))), 2.0)
case("telemetry_time_where", "missing",
     mod(b_where, lambda ctx, c: ctx["telemetry"].update(SPI=np.full(80, NAN))), "SPI: 0 samples")
case("telemetry_time_where", "missing", mod(b_where, drop("telemetry", "SPI")), "column SPI")
case("telemetry_time_where", "missing", mod(b_where, crit_set(t0_s=20.0, t1_s=30.0)), "0 samples in [20.0, 30.0]")
case("telemetry_time_where", "missing",
     mod(mod(b_where, crit_set(truth_while={"sunlit": 1})), setv("truth", "sunlit", 5, NAN)), "sunlit: 1 NaN")


def _tl(**cols):
    n = len(next(iter(cols.values())))
    d = {"t_s": np.arange(float(n))}
    d.update({k: np.array(v, dtype=float) for k, v in cols.items()})
    return {"truth": d, "telemetry": d, "run": {}}


def b_trans():
    return _tl(m=[1, NAN, 1, 2, 2]), {"column": "m", "from": 1, "to": 2, "op": "in", "limit": [2.5, 3.5]}


# 1 -> 2 between the reports at t = 2 and t = 3 (the NaN row is another frame): 3.0
case("telemetry_transition_time", "pass", b_trans, 3.0)
case("telemetry_transition_time", "fail", lambda: (_tl(m=[1, 1, 1, 1, 2]), b_trans()[1]), 4.0)
case("telemetry_transition_time", "fail", lambda: (_tl(m=[1, 1, 1, 1, 1]), b_trans()[1]), "inf")
case("telemetry_transition_time", "missing", lambda: (_tl(m=[NAN] * 5), b_trans()[1]), "m: 0 samples")
case("telemetry_transition_time", "missing", lambda: (_tl(m=[NAN, NAN, 1, NAN, NAN]), b_trans()[1]),
     "1 samples, fewer than min_samples 2")
case("telemetry_transition_time", "missing", mod(b_trans, crit_set(column="q")), "column q")


def b_before():
    return _tl(e=[1, 1, 1, 3]), {"column": "e", "expected": 1, "t1_s": 3.0, "op": "==", "limit": 0}


# rows t < 3 all read 1: 0; t1 = 4 takes the 3 in: 3
case("telemetry_value_before", "pass", b_before, 0.0)
case("telemetry_value_before", "fail", mod(b_before, crit_set(t1_s=4.0)), 3.0)
case("telemetry_value_before", "missing", lambda: (_tl(e=[NAN, NAN, NAN, 3]), b_before()[1]), "e: 0 samples")
case("telemetry_value_before", "missing", mod(b_before, crit_set(t1_s=0.0)), "e: 0 samples in [0.0, 0.0]")
case("telemetry_value_before", "missing", mod(b_before, crit_set(column="f")), "column f")


def b_final():
    return _tl(a=[0, 0, NAN], b=[0, NAN, 0]), {"columns": ["a", "b"], "op": "==", "limit": 0}


# last reported: a 0 (t = 1), b 0 (t = 2); then b's last 2
case("telemetry_final", "pass", b_final, 0.0)
case("telemetry_final", "fail", lambda: (_tl(a=[0, 0, NAN], b=[0, NAN, 2]), b_final()[1]), 2.0)
case("telemetry_final", "missing", lambda: (_tl(a=[NAN] * 3, b=[0, 0, 0]), b_final()[1]), "a never reported")
case("telemetry_final", "missing", mod(b_final, crit_set(columns=["a", "c"])), "column c")
case("telemetry_final", "missing", mod(b_final, crit_set(columns=[])), "no columns")


def b_seq():
    return _tl(s=[250, 251, 252, 253, 254, 255, 0, 1]), {"columns": ["s"], "op": "==", "limit": 0}


# steps mod 256 all 1 (255 -> 0 wraps): 0 lost
case("telemetry_seq_gaps", "pass", b_seq, 0.0)
case("telemetry_seq_gaps", "fail", lambda: (_tl(s=[250, 251, 253, 254]), b_seq()[1]), 1.0)    # 252 lost
# steps 1, 0, 2: one lost (252) and one repeat (251 twice); before issue 13 the repeat read -1 and the sum was 0
case("telemetry_seq_gaps", "fail", lambda: (_tl(s=[250, 251, 251, 253]), b_seq()[1]), 2.0)
case("telemetry_seq_gaps", "missing", lambda: (_tl(s=[NAN] * 4), b_seq()[1]), "s: 0 samples")   # never reports
case("telemetry_seq_gaps", "missing", lambda: (_tl(s=[NAN, 7, NAN]), b_seq()[1]),
     "1 samples, fewer than min_samples 2")
case("telemetry_seq_gaps", "missing", mod(b_seq, crit_set(columns=["s", "u"])), "column u")


def b_valseq():
    return _tl(m=[1, NAN, 1, 3, 3, 2, NAN, 2, 5]), {"column": "m", "op": "==", "limit": [1, 3, 2, 5]}


# repeats merged, the NaN rows (other frames) skipped: 1, 3, 2, 5
case("telemetry_value_sequence", "pass", b_valseq, [1, 3, 2, 5])
case("telemetry_value_sequence", "fail", lambda: (_tl(m=[1, 1, 2, 1]), b_valseq()[1]), [1, 2, 1])
case("telemetry_value_sequence", "missing", lambda: (_tl(m=[NAN] * 4), b_valseq()[1]), "m: 0 samples")
case("telemetry_value_sequence", "missing", mod(b_valseq, crit_set(column="q")), "column q")


def b_changes():
    return _tl(x=[0, 0, 1, 1, 0, 0, 1]), {"column": "x", "op": ">=", "limit": 2}


# 0 -> 1 (t 2), 1 -> 0 (t 4), 0 -> 1 (t 6): 3
case("telemetry_count_changes", "pass", b_changes, 3.0)
case("telemetry_count_changes", "fail", lambda: (_tl(x=[0, 0, 0, 0, 0, 0, 1]), b_changes()[1]), 1.0)
case("telemetry_count_changes", "missing", lambda: (_tl(x=[NAN] * 7), b_changes()[1]), "x: 0 samples")
case("telemetry_count_changes", "missing", mod(b_changes, crit_set(t0_s=10.0, t1_s=20.0)), "0 samples in [10.0, 20.0]")
case("telemetry_count_changes", "missing", mod(b_changes, crit_set(t0_s=6.0)), "1 samples, fewer than min_samples 2")


def _run(**kw):
    r = {"nodes": [{"name": "ACS", "dead": False, "dead_at_s": None}], "sim_seconds": 40.0,
         "obc": {"tx_dropped": 0}, "transport": "inproc"}
    r.update(kw)
    return {"run": r, "truth": {}, "telemetry": {}}


case("dead_nodes", "pass", lambda: (_run(), {"op": "==", "limit": 0}), 0.0)
case("dead_nodes", "fail", lambda: (_run(nodes=[{"name": "ACS", "dead": True, "dead_at_s": 21.0}]),
                                    {"op": "==", "limit": 0}), 1.0)
case("dead_nodes", "missing", lambda: (_run(nodes=[]), {"op": "==", "limit": 0}), "lists no flight node")
case("dead_nodes", "missing", lambda: ({"run": {}}, {"op": "==", "limit": 0}), "nodes")

_DEAD = [{"name": "ACS", "dead": True, "dead_at_s": 21.0}]
case("node_dead_at", "pass", lambda: (_run(nodes=_DEAD), {"node": "ACS", "op": "in", "limit": [20, 22]}), 21.0)
case("node_dead_at", "fail", lambda: (_run(), {"node": "ACS", "op": "in", "limit": [20, 22]}), "inf")
case("node_dead_at", "missing", lambda: (_run(nodes=_DEAD), {"node": "OBC", "op": "in", "limit": [20, 22]}),
     "node OBC not in run")

case("sim_time", "pass", lambda: (_run(), {"op": ">=", "limit": 40.0}), 40.0)
case("sim_time", "fail", lambda: (_run(sim_seconds=39.5), {"op": ">=", "limit": 40.0}), 39.5)
case("sim_time", "missing", lambda: ({"run": {}}, {"op": ">=", "limit": 40.0}), "sim_seconds")
case("sim_time", "missing", lambda: (_run(sim_seconds=NAN), {"op": ">=", "limit": 40.0}), "NaN")

case("run_value", "pass", lambda: (_run(), {"path": "obc.tx_dropped", "op": "==", "limit": 0}), 0.0)
case("run_value", "fail", lambda: (_run(obc={"tx_dropped": 3}), {"path": "obc.tx_dropped", "op": "==", "limit": 0}),
     3.0)
case("run_value", "missing", lambda: (_run(), {"path": "obc.nope", "op": "==", "limit": 0}), "run.json has no obc.nope")
case("run_value", "missing", lambda: (_run(obc={"tx_dropped": None}), {"path": "obc.tx_dropped", "op": "==",
                                                                       "limit": 0}), "not a number")

case("run_transport", "pass", lambda: (_run(), {"op": "==", "limit": "inproc"}), "inproc")
case("run_transport", "fail", lambda: (_run(transport="socketcan:vcan0"), {"op": "==", "limit": "inproc"}),
     "socketcan:vcan0")
case("run_transport", "fail", lambda: (_run(), {"op": "==", "limit": "socketcan:vcan0"}), "inproc")  # fell back
case("run_transport", "missing", lambda: ({"run": {}}, {"op": "==", "limit": "inproc"}), "no transport")


# ============================================================================= hessi
def _acks():
    # ACQ_GAIN is command id 22, MODE_COMMAND id 1 (hessi.dbc); ACQ_GAIN acked OUT_OF_RANGE (2), then ACCEPTED (0)
    return _tl(**{"ACK.SEQ": [20, NAN, 21, 22], "ACK.ID": [22, NAN, 22, 1], "ACK.STATUS": [2, NAN, 0, 3]})


def b_ack():
    return _acks(), {"cmd": "ACQ_GAIN", "op": "==", "limit": 2}


case("telemetry_ack_status", "pass", b_ack, 2.0)
case("telemetry_ack_status", "fail", mod(b_ack, crit_set(nth=1)), 0.0)               # the second ack: 0, not 2
case("telemetry_ack_status", "missing", mod(b_ack, crit_set(nth=2)), "ACQ_GAIN: 2 acknowledgements, no #2")
case("telemetry_ack_status", "missing", mod(b_ack, setv("telemetry", "ACK.STATUS", 0, NAN)), "NaN")
case("telemetry_ack_status", "missing", mod(b_ack, drop("telemetry", "ACK.STATUS")), "column ACK.STATUS")


def b_acks_exp():
    return _acks(), {"expect": [{"seq": 20, "cmd": "ACQ_GAIN", "status": 2}, {"seq": 22, "cmd": "MODE_COMMAND",
                                                                               "status": 3}], "op": "==", "limit": 0}


case("telemetry_acks_expected", "pass", b_acks_exp, 0.0)
# seq 21 expected OUT_OF_RANGE but ACCEPTED; seq 99 never acknowledged: 2
case("telemetry_acks_expected", "fail",
     mod(b_acks_exp, lambda ctx, c: c["expect"].extend([{"seq": 21, "cmd": "ACQ_GAIN", "status": 2},
                                                        {"seq": 99, "cmd": "ACQ_GAIN", "status": 2}])), 2.0)
case("telemetry_acks_expected", "fail",      # no CMD_ACK ever reported: both expected acks missing
     mod(b_acks_exp, lambda ctx, c: [ctx["telemetry"].update({k: np.full(4, NAN)})
                                     for k in ("ACK.SEQ", "ACK.ID", "ACK.STATUS")]), 2.0)
case("telemetry_acks_expected", "missing", mod(b_acks_exp, crit_set(expect=[])), "no expected acknowledgements")
case("telemetry_acks_expected", "missing", mod(b_acks_exp, drop("telemetry", "ACK.SEQ")), "column ACK.SEQ")


def b_params():
    return _tl(**{"P.ACQ_GAIN": [1e11, NAN, 1e11 * (1 + 1e-7)]}), {"expect": {"P.ACQ_GAIN": 1e11}, "op": "==",
                                                                     "limit": 0}


# last report 1e11 (1 + 1e-7): within rel_tol 1e-6; against 2e11 it is off by half
case("telemetry_params_equal", "pass", b_params, 0.0)
case("telemetry_params_equal", "fail", mod(b_params, crit_set(expect={"P.ACQ_GAIN": 2e11})), 1.0)
case("telemetry_params_equal", "fail", mod(b_params, crit_set(expect={"P.SAS_DELAY": 2.5})), 1.0)  # never reported
case("telemetry_params_equal", "missing", mod(b_params, crit_set(expect={})), "no parameters listed")


def b_seqm():
    return _tl(**{"TLM_A.MODE": [1, NAN, 1, 2, 5]}), {"op": "starts_with", "limit": [1, 2]}


# modes in order, repeats merged: [1, 2, 5]
case("telemetry_mode_sequence", "pass", b_seqm, [1, 2, 5])
case("telemetry_mode_sequence", "fail", mod(b_seqm, crit_set(op="==", limit=[1, 2, 4])), [1, 2, 5])
case("telemetry_mode_sequence", "missing", lambda: (_tl(**{"TLM_A.MODE": [NAN, NAN]}), b_seqm()[1]),
     "TLM_A.MODE: 0 samples")
case("telemetry_mode_sequence", "missing", lambda: (_tl(x=[1, 2]), b_seqm()[1]), "column TLM_A.MODE")


def b_entry():
    return _tl(**{"TLM_A.MODE": [1, NAN, 1, 2, 5]}), {"mode": 2, "op": "in", "limit": [2.5, 3.5]}


case("telemetry_mode_entry", "pass", b_entry, 3.0)                          # first 2 at t = 3
case("telemetry_mode_entry", "fail", mod(b_entry, crit_set(mode=4)), "inf")  # never entered
case("telemetry_mode_entry", "missing", lambda: (_tl(**{"TLM_A.MODE": [NAN] * 3}), b_entry()[1]),
     "TLM_A.MODE: 0 samples")


def b_at_entry():
    return (_tl(**{"TLM_A.MODE": [1, 1, 2, 2], "TLM_A.TO_IDLE_FLAG": [0, 0, 5, 5]}),
            {"mode": 2, "column": "TLM_A.TO_IDLE_FLAG", "op": "==", "limit": 5})


case("telemetry_value_at_mode_entry", "pass", b_at_entry, 5.0)     # mode 2 from t = 2, where the flag reads 5
case("telemetry_value_at_mode_entry", "fail", mod(b_at_entry, setv("telemetry", "TLM_A.TO_IDLE_FLAG", 2, 3)), 3.0)
case("telemetry_value_at_mode_entry", "missing", mod(b_at_entry, crit_set(mode=4)), "mode 4 never entered")
case("telemetry_value_at_mode_entry", "missing", mod(b_at_entry, crit_set(column="TLM_A.NOPE")), "TLM_A.NOPE")


def b_final_mode():
    ctx = _run(mode_log=[{"t_s": 0.0, "mode": 4}, {"t_s": 10.0, "mode": 5}, {"t_s": 30.0, "mode": 3}])
    return ctx, {"mode": 3, "op": ">=", "limit": 5.0}


case("time_in_final_mode", "pass", b_final_mode, 10.0)                 # 40 s run, in mode 3 since 30 s
case("time_in_final_mode", "fail", mod(b_final_mode, crit_set(mode=5)), 0.0)   # the run does not end in 5
case("time_in_final_mode", "missing", lambda: (_run(), b_final_mode()[1]), "no mode_log")


def b_after_entry():
    ctx = _run(mode_log=[{"t_s": 0.0, "mode": 1}, {"t_s": 10.0, "mode": 4}, {"t_s": 20.0, "mode": 4}])
    return ctx, {"mode": 4, "op": "==", "limit": [4]}


# Normal (4) entered at 10 s and never left: [4]; a trip to Idle (5) at 30 s and back gives [4, 5, 4]
case("telemetry_modes_after_entry", "pass", b_after_entry, [4])
case("telemetry_modes_after_entry", "fail",
     lambda: (_run(mode_log=[{"t_s": 0.0, "mode": 1}, {"t_s": 10.0, "mode": 4}, {"t_s": 30.0, "mode": 5},
                             {"t_s": 35.0, "mode": 4}]), b_after_entry()[1]), [4, 5, 4])
case("telemetry_modes_after_entry", "missing", lambda: (_run(), b_after_entry()[1]), "no mode_log")
case("telemetry_modes_after_entry", "missing", mod(b_after_entry, crit_set(mode=2)), "mode 2 never entered")


def b_once_below():
    # x = 0.5, 0.3, 0.1, 0.15, 0.12 at t = 0..4: first below 0.2 at t = 2 (envelope 0), max from there = 0.15
    d = {"t_s": np.arange(5.0), "x": np.array([0.5, 0.3, 0.1, 0.15, 0.12])}
    return {"truth": d, "telemetry": d, "run": {}}, {"columns": ["x"], "below": 0.2, "limit": 0.2}


case("truth_max_abs_once_below", "pass", b_once_below, 0.15)
case("truth_max_abs_once_below", "fail", mod(b_once_below, setv("truth", "x", 4, 0.25)), 0.25)  # back above: 0.25
case("truth_max_abs_once_below", "missing", mod(b_once_below, crit_set(columns=["y"])), "column y")
case("truth_max_abs_once_below", "missing", mod(b_once_below, crit_set(t0_s=10.0, t1_s=11.0)), "empty window")
case("truth_max_abs_once_below", "missing", mod(b_once_below, setv("truth", "x", 3, NAN)), "1 NaN samples")
case("truth_max_abs_once_below", "missing", mod(b_once_below, crit_set(below=0.05)), "never below 0.05")


def b_spin():
    # w_z = 1.57 rad/s plus a step of d = 1e-4 rad/s on [110, 120); one 10-revolution window (T = 40.02 s) from
    # t0 = 100 holds the whole step: drift d * 10 s = 1e-3 rad = 206.265 arcsec
    t = np.arange(0.0, 400.0, 0.5)
    wz = np.where((t >= 110) & (t < 120), 1.57 + 1e-4, 1.57)
    T = 10 * 2 * math.pi / 1.57
    d = {"t_s": t, "wz": wz, "sunlit": np.ones_like(t)}
    return {"truth": d, "telemetry": d, "run": {}}, {"omega_s": 1.57, "t0_s": 100.0, "t1_s": 100.0 + T + 0.4,
                                                     "limit": 300.0}


case("truth_spin_phase_drift", "pass", b_spin, 1e-3 * 648000.0 / math.pi)
case("truth_spin_phase_drift", "fail",   # step 3e-4: 3e-3 rad = 618.8 arcsec
     mod(b_spin, lambda ctx, c: ctx["truth"].update(
         wz=np.where((ctx["truth"]["t_s"] >= 110) & (ctx["truth"]["t_s"] < 120), 1.57 + 3e-4, 1.57))),
     3e-3 * 648000.0 / math.pi)
case("truth_spin_phase_drift", "missing", mod(b_spin, setv("truth", "wz", 230, NAN)), "NaN")   # t = 115 s
case("truth_spin_phase_drift", "missing", mod(b_spin, setv("truth", "sunlit", 260, 0.0)), "wholly in sunlight")
case("truth_spin_phase_drift", "missing", mod(b_spin, drop("truth", "wz")), "column wz")


# ============================================================================= GRO common data
def _grid(n):
    return np.round(np.arange(n) * TICK, 6)


def _ident(n):
    return {"qw": np.ones(n), "qx": np.zeros(n), "qy": np.zeros(n), "qz": np.zeros(n)}


def _att(n, delta_arcsec, valid=1.0):
    """Truth identity attitude; OBC EPA = (sin(delta / 2), 0, 0): the body error 2 vec(dq) = 2 sin(delta / 2)
    = delta (to 1e-11 relative) about X, an angle of exactly delta."""
    t = _grid(n)
    s = math.sin(delta_arcsec * ARCSEC / 2.0)
    tl = {"t_s": t, "OBC_TLM_ATT.EPA1": np.full(n, s), "OBC_TLM_ATT.EPA2": np.zeros(n),
          "OBC_TLM_ATT.EPA3": np.zeros(n), "OBC_TLM_ATT.EPA_VALID": np.full(n, valid)}
    tr = {"t_s": t.copy()}
    tr.update(_ident(n))
    return {"telemetry": tl, "truth": tr, "run": {}}


def b_axis():
    return _att(100, 2.0), {"limit": 3.0}


case("gro_attdet_axis_error", "pass", b_axis, 2.0)
case("gro_attdet_axis_error", "fail", lambda: (_att(100, 4.0), {"limit": 3.0}), 4.0)
case("gro_attdet_axis_error", "missing", lambda: (_att(100, 2.0, valid=0.0), {"limit": 3.0}), "0 samples")
case("gro_attdet_axis_error", "missing", mod(b_axis, crit_set(from_s=100.0)), "0 samples")
case("gro_attdet_axis_error", "missing", mod(b_axis, setv("truth", "qx", 50, NAN)), "NaN")
case("gro_attdet_axis_error", "missing", mod(b_axis, drop("telemetry", "OBC_TLM_ATT.EPA2")), "EPA2")
case("gro_attdet_axis_error", "missing", mod(b_axis, crit_set(min_samples=400)), "fewer than min_samples 400")

case("gro_obc_attitude_error", "pass", b_axis, 2.0)                  # angle 2 arcsin(sin(delta / 2)) = delta
case("gro_obc_attitude_error", "fail", lambda: (_att(100, 4.0), {"limit": 3.0}), 4.0)
case("gro_obc_attitude_error", "missing", lambda: (_att(100, 2.0, valid=0.0), {"limit": 3.0}), "0 samples")
case("gro_obc_attitude_error", "missing", mod(b_axis, crit_set(per_s=True, min_dt_s=60.0)), "0 samples")  # 12.7 s run
case("gro_obc_attitude_error", "missing", mod(b_axis, setv("truth", "qw", 3, NAN)), "NaN")


def b_bias():
    # truth drift of IRU channel k: k * 0.01 arcsec/s; THETB on the A channels 1, 3, 5 plus 0.001, -0.002, 0.003
    t = _grid(400)
    truth = {"t_s": t}
    truth.update({f"iru_b{k}": np.full(len(t), k * 0.01 * ARCSEC) for k in range(1, 7)})
    ta = np.array([6.4, 12.8, 25.6, 38.4])
    th = (np.array([1, 3, 5]) * 0.01 + np.array([0.001, -0.002, 0.003])) * ARCSEC
    tl = {"t_s": ta}
    for i, a in enumerate("XYZ"):
        tl[f"OBC_TLM_THETB.THETB_{a}"] = np.full(4, th[i])
    return {"truth": truth, "telemetry": tl, "run": {}}, {"limit": 0.005}


case("gro_attdet_bias_error", "pass", b_bias, 0.003)
# X judged against channel 2 (0.02): THETB_X 0.011 - 0.02 = -0.009 arcsec/s
case("gro_attdet_bias_error", "fail", mod(b_bias, crit_set(channels=[[0.0, "BAA"]])), 0.009)
case("gro_attdet_bias_error", "missing", mod(b_bias, crit_set(from_s=100.0)), "0 samples")
case("gro_attdet_bias_error", "missing",
     mod(b_bias, lambda ctx, c: ctx["truth"].update(iru_b3=np.full(400, NAN))), "NaN")
case("gro_attdet_bias_error", "missing", mod(b_bias, drop("telemetry", "OBC_TLM_THETB.THETB_Z")), "THETB_Z")


def _nees(sig_x=2.0, upd=1.0):
    """ATTEST rows every 1.024 s with sigma (sig_x, 1, 1) arcsec and drift sigma 1e-3 arcsec/s, THETB = the truth
    drift (0): za = (2 / sig_x, ~0, 0), zb = 0. ATT rows every tick with the 2-arcsec error about X (_att)."""
    ctx = _att(200, 2.0)
    ctx["truth"].update({f"iru_b{k}": np.zeros(200) for k in range(1, 7)})
    t = ctx["telemetry"]["t_s"]
    rows = np.zeros(200, dtype=bool)
    rows[8:190:8] = True
    def put(k, v):
        ctx["telemetry"][k] = np.where(rows, v, NAN)
    put("OBC_TLM_AEST.AE_UPDATE", upd)
    put("OBC_TLM_ASIG.AE_SIG_AX", sig_x)
    put("OBC_TLM_ASIG.AE_SIG_AY", 1.0)
    put("OBC_TLM_ASIG.AE_SIG_AZ", 1.0)
    for a in "XYZ":
        put(f"OBC_TLM_BSIG.AE_SIG_B{a}", 1e-3)
        put(f"OBC_TLM_THETB.THETB_{a}", 0.0)
    assert np.count_nonzero(rows) == 23 and t[8] == 1.024
    return ctx


# za = (2 / 2, 0, 0): sum z^2 / 3 = 1 / 3 each cycle; with sigma_x 1: 4 / 3
case("gro_attdet_nees", "pass", lambda: (_nees(), {"op": "in", "limit": [0.3, 0.4]}), 1.0 / 3.0)
case("gro_attdet_nees", "fail", lambda: (_nees(1.0), {"op": "in", "limit": [0.3, 0.4]}), 4.0 / 3.0)
case("gro_attdet_nees", "missing", lambda: (_nees(upd=0.0), {"updates_only": True, "op": "in", "limit": [0, 2]}),
     "no ATTEST updates")
case("gro_attdet_nees", "missing",
     mod(lambda: (_nees(), {"op": "in", "limit": [0, 2]}), setv("truth", "qx", 68, NAN)), "NaN")   # row 64 + 4 ticks
case("gro_attdet_nees", "missing",
     mod(lambda: (_nees(), {"state": "drift", "op": "in", "limit": [0, 2]}),
         lambda ctx, c: ctx["truth"].update(iru_b1=np.full(200, NAN))), "NaN")
case("gro_attdet_nees", "missing", lambda: (_nees(), {"op": "in", "limit": [0, 2], "min_samples": 50}),
     "fewer than min_samples 50")

# |z| <= 3 for all 3 axes of every cycle: 1.0; sigma_x 0.5: z_x = 4 > 3, one axis in three: 2 / 3
case("gro_attdet_within_3sigma", "pass", lambda: (_nees(), {"op": ">=", "limit": 0.9}), 1.0)
case("gro_attdet_within_3sigma", "fail", lambda: (_nees(0.5), {"op": ">=", "limit": 0.9}), 2.0 / 3.0)
case("gro_attdet_within_3sigma", "missing", lambda: (_nees(), {"from_s": 100.0, "op": ">=", "limit": 0.9}),
     "no ATTEST updates")
case("gro_attdet_within_3sigma", "missing",
     mod(lambda: (_nees(), {"op": ">=", "limit": 0.9}), setv("truth", "qy", 68, NAN)), "NaN")


# Chi-square NEES test: 23 cycles, decorrelation_s 32.768 s (the ATTEST period) -> N_eff = 23, k = 3 N_eff = 69.
# sigma_x = 2 / sqrt(3): z_x = sqrt(3), mean NEES = 3 / 3 = 1, F = chi2_cdf(69, 69); Wilson-Hilferty:
# ((69/69)^(1/3) - (1 - 2/621)) / sqrt(2/621) = sqrt(2/621) = 0.0568 -> Phi(0.0568) = 0.5226 (WH good to ~1e-3 here).
# sigma_x = 2: mean 1/3, x = 23: ((1/3)^(1/3) - 0.99678) / 0.05675 = -5.35 -> F ~ 4e-8 (too pessimistic).
_CHI = {"decorrelation_s": 32.768, "op": "in", "limit": [0.025, 0.975]}
case("gro_attdet_nees_chi2", "pass", lambda: (_nees(2.0 / math.sqrt(3.0)), dict(_CHI)), (0.5226, 0.002))
case("gro_attdet_nees_chi2", "fail", lambda: (_nees(), dict(_CHI)), (0.0, 1e-6))
case("gro_attdet_nees_chi2", "missing", lambda: (_nees(), {"op": "in", "limit": [0.025, 0.975]}), "decorrelation_s")
case("gro_attdet_nees_chi2", "missing", lambda: (_nees(), dict(_CHI, min_samples=50)), "fewer than min_samples 50")
case("gro_attdet_nees_chi2", "missing", lambda: (_nees(), dict(_CHI, from_s=100.0)), "ATTEST")

# Binomial 3-sigma test, n = round(3 x 23) = 69 samples: sigma_x 2 -> |z| <= 1 everywhere, none outside, P(X >= 0) = 1;
# sigma_x 0.5 -> z_x = 4 on every cycle, 23 of 69 outside: P(X >= 23 | 69, 0.0027) < C(69, 23) 0.0027^23 ~ 1e-40
_BIN = {"decorrelation_s": 32.768, "op": ">=", "limit": 0.025}
case("gro_attdet_3sigma_binom", "pass", lambda: (_nees(), dict(_BIN)), 1.0)
# (the metric forms 1 - cdf, so doubles give ~1e-15 for it: the tolerance is the rounding, not the figure)
case("gro_attdet_3sigma_binom", "fail", lambda: (_nees(0.5), dict(_BIN)), (0.0, 1e-12))
case("gro_attdet_3sigma_binom", "missing", lambda: (_nees(), {"op": ">=", "limit": 0.025}), "decorrelation_s")
case("gro_attdet_3sigma_binom", "missing", lambda: (_nees(), dict(_BIN, min_samples=50)), "fewer than min_samples 50")


def _attest():
    # test_criteria_gro_attdet's ATTEST rows: FHST 1 tracks HR 5, then HR 7 from t = 10.0; FHST 2 HR 9; two of
    # the four FHST identifications are wrong (its comments give the row-by-row reasons)
    return dict(_attest_ctx(), run={})


def b_count():
    return _attest(), {"where": {"AE_SENSOR": [0, 1], "AE_UPDATE": 1}, "op": ">=", "limit": 4}


# sensor 0 or 1 with update 1: rows at 5.12, 10.496, 12.032, 20.096: 4
case("gro_attest_count", "pass", b_count, 4)
case("gro_attest_count", "pass", mod(b_count, crit_set(from_s=25.0, op="==", limit=0)), 0)   # rows exist, none match
case("gro_attest_count", "fail", mod(b_count, crit_set(from_s=11.0)), 2)       # 12.032, 20.096
case("gro_attest_count", "missing", mod(b_count, crit_set(from_s=100.0, op="==", limit=0)),
     "OBC_TLM_AEST rows: 0 samples in [100.0, end]")
case("gro_attest_count", "missing",
     mod(b_count, lambda ctx, c: ctx["telemetry"].update({"OBC_TLM_AEST.AE_CYCLES": np.full(7, NAN)})),
     "OBC_TLM_AEST rows: 0 samples")
case("gro_attest_count", "missing", mod(b_count, setv("telemetry", "OBC_TLM_AEST.AE_UPDATE", 3, NAN)),
     "OBC_TLM_AEST.AE_UPDATE: 1 NaN")
case("gro_attest_count", "missing", mod(b_count, drop("telemetry", "OBC_TLM_AEST.AE_CYCLES")), "AE_CYCLES")
case("gro_attest_count", "missing", mod(b_count, crit_set(min_samples=10)), "7 samples, fewer than min_samples 10")


def b_starid():
    return _attest(), {"until_s": 10.0, "op": "==", "limit": 0}


case("gro_attest_star_id_errors", "pass", b_starid, 0)                 # only the 5.12 cycle: right
case("gro_attest_star_id_errors", "fail", mod(b_starid, crit_set(until_s=40.0)), 2)   # 10.496 and 20.096 wrong
case("gro_attest_star_id_errors", "missing", mod(b_starid, crit_set(from_s=30.0, until_s=40.0)),
     "ATTEST FHST cycles: 0 samples in [30.0, 40.0]")   # 32.0 has no valid measurement
case("gro_attest_star_id_errors", "missing",
     mod(b_starid, lambda ctx, c: ctx["telemetry"].update({k: np.full(7, NAN) for k in list(ctx["telemetry"])
                                                           if k.startswith("OBC_TLM_AEST")})), "0 samples")
case("gro_attest_star_id_errors", "missing", mod(b_starid, drop("truth", "fhst1_hr")), "fhst1_hr")


def b_stars():
    return _attest(), {"op": ">=", "limit": 3}


case("gro_attest_stars_identified", "pass", b_stars, 3)                  # HR 5, 7, 9 applied
case("gro_attest_stars_identified", "fail", mod(b_stars, crit_set(exclude_before_s=11.0)), 1)   # 9 only
case("gro_attest_stars_identified", "missing", mod(b_stars, crit_set(from_s=50.0)), "0 samples in [50.0, end]")
case("gro_attest_stars_identified", "missing", mod(b_stars, drop("telemetry", "OBC_TLM_AEST.AE_HR")), "AE_HR")


# ----------------------------------------------------------------------------- GRO OBC acknowledgements
def _obc_acks(acks):
    cols = {k: np.array([a[i] for a in acks], dtype=float) for i, k in enumerate(
        ["t_s", "OBC_CMD_ACK.ACK_SEQ", "OBC_CMD_ACK.ACK_OPCODE", "OBC_CMD_ACK.ACK_STATUS", "OBC_CMD_ACK.ACK_VALUE"])}
    return {"telemetry": cols, "truth": {}, "run": {}}


_ACKS = [(0.256, 255, 3, 0, 7), (0.256, 0, 3, 2, 7), (0.384, 0, 3, 0, 9)]


def _exp(acks):
    return [{"t_s": a[0], "seq": a[1], "opcode": a[2], "status": a[3], "value_bits": a[4], "req": ["R1"]}
            for a in acks]


def b_obc_acks():
    return _obc_acks(_ACKS), {"expect": _exp(_ACKS), "op": "==", "limit": 0}


def _bad_value(ctx, c):
    c["expect"][1]["value_bits"] = 8


case("gro_obc_acks_expected", "pass", b_obc_acks, 0.0)
case("gro_obc_acks_expected", "fail", mod(b_obc_acks, _bad_value), 1.0)     # ack 2 carries 7, 8 expected
case("gro_obc_acks_expected", "fail", lambda: (_obc_acks(_ACKS[:2]), b_obc_acks()[1]), 1.0)   # third never came
case("gro_obc_acks_expected", "missing", mod(b_obc_acks, crit_set(only="R5")), "tagged R5")
case("gro_obc_acks_expected", "missing", mod(b_obc_acks, crit_set(expect=[])), "no expected acknowledgements")
case("gro_obc_acks_expected", "missing", mod(b_obc_acks, drop("telemetry", "OBC_CMD_ACK.ACK_SEQ")), "ACK_SEQ")

# the ground list puts 1 (TAM2) + 2 (TTURN: two frames) + 1 (raw id 80) = 4 GND_CMD frames on the bus
_GROUND = {"ground": [{"t_s": 0.0, "cmd": "TAM2"}, {"t_s": 0.0, "cmd": "TTURN", "value": 5.0},
                      {"t_s": 0.128, "raw": {"id": 80, "data": [1]}}]}
_ACKS4 = [(0.0, 1, 156, 0, 2), (0.0, 2, 163, 9, 0), (0.0, 3, 163, 0, 0), (0.128, 0, 0, 6, 0)]
case("gro_obc_ack_count_error", "pass", lambda: (dict(_obc_acks(_ACKS4), scenario=_GROUND), {"op": "==", "limit": 0}),
     0.0)
case("gro_obc_ack_count_error", "fail",
     lambda: (dict(_obc_acks(_ACKS4[:3]), scenario=_GROUND), {"op": "==", "limit": 0}), -1.0)   # 3 acks - 4 frames
case("gro_obc_ack_count_error", "missing",
     lambda: (dict(_obc_acks(_ACKS4), scenario={"ground": []}), {"op": "==", "limit": 0}), "sends no GND_CMD")


# ----------------------------------------------------------------------------- GRO OBC outputs against truth
def b_rate(err=0.01):
    # truth body rate (1, 0, 0) arcsec/s, constant: the mean over any window is 1 arcsec/s; the OBC says 1 + err
    n = 800
    t = _grid(n)
    w = 1.0 * ARCSEC
    tr = {"t_s": t, "wx": np.full(n, w), "wy": np.zeros(n), "wz": np.zeros(n)}
    tl = {"t_s": t.copy(), "OBC_TLM_RATE.W_X": np.full(n, w + err * ARCSEC), "OBC_TLM_RATE.W_Y": np.zeros(n),
          "OBC_TLM_RATE.W_Z": np.zeros(n), "OBC_TLM_RATE.W_VALID": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 0.02}


case("gro_obc_rate_error", "pass", b_rate, 0.01)
case("gro_obc_rate_error", "fail", lambda: b_rate(0.05), 0.05)
case("gro_obc_rate_error", "missing", mod(b_rate, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_RATE.W_VALID": np.zeros(800)})), "0 samples")
case("gro_obc_rate_error", "missing", mod(b_rate, crit_set(from_s=200.0)), "0 samples")   # the run ends at 102 s
case("gro_obc_rate_error", "missing", mod(b_rate, setv("truth", "wy", 600, NAN)), "NaN")


def b_sun(da_deg=0.01):
    # as test_criteria_gro_obc: truth Sun at head-frame angles (a, b) of the head FSS_HN says (alternating); the
    # OBC reports tan(a + da), tan(b - 2 da): max error 2 da; sample 5 not present
    n = 40
    t = _grid(n)
    hn = np.arange(n) % 2
    a = np.radians(np.linspace(-20.0, 20.0, n))
    b = np.radians(np.linspace(10.0, -10.0, n))
    s_head = np.stack([np.tan(a), np.tan(b), np.ones(n)], axis=1)
    s_head /= np.linalg.norm(s_head, axis=1)[:, None]
    body = np.array([gro_common.GRO_FSS_MOUNT[h].T @ s for h, s in zip(hn, s_head)])
    da = np.radians(da_deg)
    tl = {"t_s": t, "OBC_TLM_SUN.FSS_TA": np.tan(a + da), "OBC_TLM_SUN.FSS_TB": np.tan(b - 2 * da),
          "OBC_TLM_SUN.FSS_SUNPRS": np.where(np.arange(n) == 5, 0.0, 1.0), "OBC_TLM_SUN.FSS_HN": hn.astype(float)}
    tr = {"t_s": t.copy(), "sun_bx": body[:, 0], "sun_by": body[:, 1], "sun_bz": body[:, 2]}
    return {"telemetry": tl, "truth": tr, "run": {}}, {"limit": 0.03}


case("gro_obc_sun_error", "pass", b_sun, 0.02)
case("gro_obc_sun_error", "fail", lambda: b_sun(0.025), 0.05)
case("gro_obc_sun_error", "missing", mod(b_sun, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_SUN.FSS_SUNPRS": np.zeros(40)})), "present in only 0")
case("gro_obc_sun_error", "missing", mod(b_sun, crit_set(min_samples=40)), "present in only 39")
case("gro_obc_sun_error", "missing", mod(b_sun, setv("truth", "sun_bx", 7, NAN)), "NaN")


def b_field(off_gauss=1e-5):
    # truth field (2, -1, 3) x 1e-5 T; OBC BE in gauss (1 G = 1e-4 T) with off_gauss on X: 1e-5 G = 1 nT
    n = 50
    t = _grid(n)
    b = np.array([2e-5, -1e-5, 3e-5])
    tr = {"t_s": t, "bx": np.full(n, b[0]), "by": np.full(n, b[1]), "bz": np.full(n, b[2])}
    tl = {"t_s": t.copy(), "OBC_TLM_FIELD.BE_X": np.full(n, b[0] * 1e4 + off_gauss),
          "OBC_TLM_FIELD.BE_Y": np.full(n, b[1] * 1e4), "OBC_TLM_FIELD.BE_Z": np.full(n, b[2] * 1e4),
          "OBC_TLM_FIELD.BE_VALID": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 2.0}


case("gro_obc_field_error", "pass", b_field, 1.0)
case("gro_obc_field_error", "fail", lambda: b_field(5e-5), 5.0)
case("gro_obc_field_error", "missing", mod(b_field, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_FIELD.BE_VALID": np.zeros(50)})), "0 samples")
case("gro_obc_field_error", "missing", mod(b_field, crit_set(from_s=10.0)), "0 samples")   # run ends at 6.272 s
case("gro_obc_field_error", "missing", mod(b_field, setv("truth", "bz", 20, NAN)), "NaN")


def b_wheel(err=0.001):
    # wheels at 10 rad/s relative to the body: HW = 0.848035 * 10 = 8.48035 N m s; wheel 2 reads err more
    n = 50
    t = _grid(n)
    tr = {"t_s": t}
    tl = {"t_s": t.copy()}
    for i in range(1, 5):
        tr[f"ws{i}"] = np.full(n, 10.0)
        tl[f"OBC_TLM_WHEEL.HW{i}"] = np.full(n, 8.48035 + (err if i == 2 else 0.0))
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 0.002}


case("gro_obc_wheel_error", "pass", b_wheel, 0.001)
case("gro_obc_wheel_error", "fail", lambda: b_wheel(0.005), 0.005)
case("gro_obc_wheel_error", "missing", mod(b_wheel, crit_set(settle_s=10.0)), "0 samples")
case("gro_obc_wheel_error", "missing", mod(b_wheel, setv("truth", "ws3", 20, NAN)), "NaN")
case("gro_obc_wheel_error", "missing", mod(b_wheel, drop("telemetry", "OBC_TLM_WHEEL.HW4")), "HW4")


def _star(unit, within_deg=3.0):
    """A catalogue star within `within_deg` of FHST `unit`'s boresight for the identity attitude, and its unit
    vector in the tracker frame (the App. A.8 mounting applied by hand)."""
    m = gro_common.GRO_FHST_MOUNT[unit - 1]
    for hr, u in sorted(gro_common.star_units().items()):
        d = m @ np.array(u)
        if d[2] > math.cos(math.radians(within_deg)):
            return hr, d
    raise AssertionError("no star near the boresight")


def b_star(dh=5.0):
    # identity attitude, no aberration: the truth H = atan2(y, z), V = atan2(-x, z) of the star; the OBC average
    # FHHA (in KST counts) is H + dh arcsec, FHVA = V: error dh. 200 rows, rows 0..5 have no four-sample history:
    # 194 averages (>= the default 100)
    hr, d = _star(1)
    n = 200
    t = _grid(n)
    h, v = math.atan2(d[1], d[2]), math.atan2(-d[0], d[2])
    k = gro_common.GRO_FHST_KST_RAD
    tl = {"t_s": t, "OBC_TLM_STAR1.STAR1_FHHA": np.full(n, (h + dh * ARCSEC) / k),
          "OBC_TLM_STAR1.STAR1_FHVA": np.full(n, v / k), "OBC_TLM_STAR1.STAR1_IVASD": np.ones(n)}
    tr = {"t_s": t.copy(), "fhst1_hr": np.full(n, float(hr))}
    tr.update(_ident(n))
    return {"telemetry": tl, "truth": tr, "run": {}}, {"unit": 1, "aberration": False, "limit": 6.0}


case("gro_obc_star_error", "pass", b_star, 5.0)
case("gro_obc_star_error", "fail", lambda: b_star(8.0), 8.0)
case("gro_obc_star_error", "missing", mod(b_star, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_STAR1.STAR1_IVASD": np.zeros(200)})), "only 0 valid averages")
case("gro_obc_star_error", "missing", mod(b_star, crit_set(min_samples=1000)), "only 194 valid averages")
case("gro_obc_star_error", "missing", mod(b_star, setv("truth", "qx", 100, NAN)), "NaN")
case("gro_obc_star_error", "missing", mod(b_star, drop("truth", "fhst1_hr")), "fhst1_hr")


def b_los(delta=10.0):
    # the OBC line of sight is the star d turned by delta arcsec about an axis normal to it: error delta; 60 rows,
    # rows 0..5 not judged (no four-sample span): 54
    hr, d = _star(1)
    axis = np.cross(d, [1.0, 0.0, 0.0])
    axis /= np.linalg.norm(axis)
    dl = delta * ARCSEC
    los = math.cos(dl) * d + math.sin(dl) * np.cross(axis, d)
    n = 60
    t = _grid(n)
    tl = {"t_s": t, "OBC_TLM_LOS.LOS_XSC": np.full(n, los[0]), "OBC_TLM_LOS.LOS_YSC": np.full(n, los[1]),
          "OBC_TLM_LOS.LOS_FHST": np.zeros(n), "OBC_TLM_LOS.LOS_VALID": np.ones(n)}
    tr = {"t_s": t.copy(), "fhst1_hr": np.full(n, float(hr)), "fhst2_hr": np.zeros(n)}
    tr.update(_ident(n))
    return {"telemetry": tl, "truth": tr, "run": {}}, {"aberration": False, "limit": 11.0}


# acos of a dot product within 1e-9 of 1: the angle is good to about sqrt(2 * 1.1e-16) rad = 3e-3 arcsec
case("gro_obc_los_error", "pass", b_los, (10.0, 1e-3))
case("gro_obc_los_error", "fail", lambda: b_los(15.0), (15.0, 1e-3))
case("gro_obc_los_error", "missing", mod(b_los, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_LOS.LOS_VALID": np.zeros(60)})), "0 samples")
case("gro_obc_los_error", "missing", mod(b_los, crit_set(min_samples=100)), "54 samples, fewer than min_samples 100")
case("gro_obc_los_error", "missing", mod(b_los, setv("truth", "qy", 30, NAN)), "NaN")   # clamped to 0 before


def b_pos(dx=3.0, dy=4.0):
    # truth r = (7000, 0, 0) km; the onboard ephemeris is off by (dx, dy, 0) m: |(3, 4, 0)| = 5 m
    n = 30
    t = _grid(n)
    tr = {"t_s": t, "r_x": np.full(n, 7.0e6), "r_y": np.zeros(n), "r_z": np.zeros(n)}
    tl = {"t_s": t.copy(), "OBC_TLM_POS.GROP_X": np.full(n, 7.0e6 + dx), "OBC_TLM_POS.GROP_Y": np.full(n, dy),
          "OBC_TLM_POS.GROP_Z": np.zeros(n), "OBC_TLM_POS.GROP_VALID": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 6.0}


case("gro_obc_position_error", "pass", b_pos, 5.0)
case("gro_obc_position_error", "fail", lambda: b_pos(6.0, 8.0), 10.0)
case("gro_obc_position_error", "missing", mod(b_pos, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_POS.GROP_VALID": np.zeros(30)})), "0 samples")
case("gro_obc_position_error", "missing", mod(b_pos, setv("truth", "r_y", 3, NAN)), "NaN")


def b_orient(d_el=-0.002):
    # identity attitude, r = (0, -7000 km, 0): -r in body = +Y: GEOAZ = atan2(7e6, 0) = pi / 2, GEOEL = acos(0)
    # = pi / 2; the OBC says pi / 2 + 0.001 and pi / 2 + d_el: max |error| 0.002 rad over t > 2.1 s
    n = 40
    t = _grid(n)
    tr = {"t_s": t, "r_x": np.zeros(n), "r_y": np.full(n, -7.0e6), "r_z": np.zeros(n)}
    tr.update(_ident(n))
    tl = {"t_s": t.copy(), "OBC_TLM_ORIENT.GEOAZ": np.full(n, math.pi / 2 + 0.001),
          "OBC_TLM_ORIENT.GEOEL": np.full(n, math.pi / 2 + d_el), "OBC_TLM_OCCULT.ORIENT_VALID": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 0.003}


case("gro_obc_orient_error", "pass", b_orient, 0.002)
case("gro_obc_orient_error", "fail", lambda: b_orient(0.005), 0.005)
case("gro_obc_orient_error", "missing", mod(b_orient, crit_set(from_s=10.0)), "0 samples")   # run ends at 4.99 s
case("gro_obc_orient_error", "missing", mod(b_orient, setv("truth", "r_x", 30, NAN)), "NaN")
case("gro_obc_orient_error", "missing", mod(b_orient, drop("telemetry", "OBC_TLM_ORIENT.GEOEL")), "GEOEL")


def b_occult(bad_rows=()):
    # identity attitude; the Earth centre on FHST 1's boresight b1 = (-1, 1, 0) / sqrt 2 at |r| = 7000 km: Earth
    # radius angle asin(6500 / 7000) = 68.2 deg, + IFOV 5.66 deg = 73.9 deg > 0: FHST 1 occulted; FHST 2's
    # boresight (-1, -1, 0) / sqrt 2 is 90 deg from b1: clear by 16 deg. The OBC says OCSTAT1 1, OCSTAT2 0.
    n = 40
    t = _grid(n)
    b1 = gro_common.GRO_FHST_MOUNT[0][2]
    r = -7.0e6 * b1
    tr = {"t_s": t, "r_x": np.full(n, r[0]), "r_y": np.full(n, r[1]), "r_z": np.full(n, r[2])}
    tr.update(_ident(n))
    oc2 = np.zeros(n)
    oc2[list(bad_rows)] = 1.0
    tl = {"t_s": t.copy(), "OBC_TLM_OCCULT.OCSTAT1": np.ones(n), "OBC_TLM_OCCULT.OCSTAT2": oc2,
          "OBC_TLM_OCCULT.ORIENT_VALID": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"op": "==", "limit": 0}


case("gro_obc_occult_errors", "pass", b_occult, 0.0)
case("gro_obc_occult_errors", "fail", lambda: b_occult((3, 4, 5)), 3.0)       # OCSTAT2 wrongly 1 on 3 samples
case("gro_obc_occult_errors", "missing", mod(b_occult, lambda ctx, c: ctx["telemetry"].update(
    {"OBC_TLM_OCCULT.ORIENT_VALID": np.zeros(40)})), "0 samples")             # no sample judged: not 0 errors
case("gro_obc_occult_errors", "missing", mod(b_occult, crit_set(from_s=10.0)), "0 samples in [10.0, end]")
case("gro_obc_occult_errors", "missing", mod(b_occult, setv("truth", "qz", 12, NAN)), "NaN")
# a margin of 1.4 rad leaves FHST 1 (0 vs 1.29 rad) unjudged, FHST 2 too (1.571 vs 1.29): nothing judged
case("gro_obc_occult_errors", "missing", mod(b_occult, crit_set(margin_rad=1.4)), "OCSTAT1 judged samples: 0 samples")


# ----------------------------------------------------------------------------- GRO simulator sensors
def b_iru(extra=0.0):
    # as test_criteria_gro_sim: body rate 1 arcsec/s on X; channels 1 (gyro 1) and 2 (gyro 3) count exactly from
    # near the 65536 wrap (channel 1 in the low range from tick 20; the increment across the change not judged);
    # `extra` counts added to channel 1 from tick 10 on: one increment of `extra` too many
    n = 40
    t = _grid(n)
    w = 1.0 * ARCSEC
    tr = {"t_s": t, "wx": np.full(n, w), "wy": np.zeros(n), "wz": np.zeros(n)}
    low1 = (np.arange(n) >= 20).astype(float)
    ang = w * t
    lsb1 = np.where(low1 > 0.5, 0.05, 0.8) * ARCSEC
    inc1 = np.concatenate([[0.0], np.diff(ang) / lsb1[1:]])
    inc1[20] = 0.0
    ch1 = (65530.0 + np.cumsum(inc1) + np.where(np.arange(n) >= 10, extra, 0.0)) % 65536.0
    ch2 = (65535.0 + ang / (0.8 * ARCSEC)) % 65536.0
    tl = {"t_s": t.copy(), "IRU_A.IRU_CH1": ch1, "IRU_A.IRU_CH2": ch2, "IRU_A.IRU_CH3": np.zeros(n),
          "IRU_A.IRU_CH4": np.zeros(n), "IRU_B.IRU_CH5": np.zeros(n), "IRU_B.IRU_CH6": np.zeros(n),
          "IRU_B.IRU_LOW_G1": low1, "IRU_B.IRU_LOW_G2": np.zeros(n), "IRU_B.IRU_LOW_G3": np.zeros(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"gyros": [1, 3], "remove_bias": False, "limit": 0.5}


case("gro_iru_residual", "pass", b_iru, 0.0)
case("gro_iru_residual", "fail", lambda: b_iru(2.0), 2.0)
case("gro_iru_residual", "missing", mod(b_iru, setv("truth", "wx", 15, NAN)), "NaN")
case("gro_iru_residual", "missing", mod(b_iru, drop("telemetry", "IRU_A.IRU_CH2")), "IRU_CH2")
case("gro_iru_residual", "missing", mod(b_iru, crit_set(gyros=[])), "no consecutive IRU samples")


def b_iru_bias():
    ctx, c = b_iru()
    return ctx, {"gyros": [1, 3], "limit": 0.1}


# exact counts: bias 0. Channel 2 gaining 0.5 count a tick more: 0.5 * 0.8 arcsec / 0.128 s = 3.125 arcsec/s
case("gro_iru_bias", "pass", b_iru_bias, 0.0)
case("gro_iru_bias", "fail", mod(b_iru_bias, lambda ctx, c: ctx["telemetry"].update(
    {"IRU_A.IRU_CH2": (ctx["telemetry"]["IRU_A.IRU_CH2"] + 0.5 * np.arange(40)) % 65536.0})), 3.125)
case("gro_iru_bias", "missing", mod(b_iru_bias, crit_set(gyros=[])), "no IRU channel judged")   # returned 0 before
case("gro_iru_bias", "missing", mod(b_iru_bias, crit_set(min_samples=100)), "fewer than min_samples 100")
case("gro_iru_bias", "missing", mod(b_iru_bias, setv("truth", "wz", 15, NAN)), "NaN")


def b_fss(da_deg=0.01):
    # head 1: truth Sun at head angles (a, b) swept over +-20 / +-10 deg; the bus says tan(a + da), tan(b):
    # error da; 120 samples present (>= the default 100)
    n = 120
    t = _grid(n)
    a = np.radians(np.linspace(-20.0, 20.0, n))
    b = np.radians(np.linspace(10.0, -10.0, n))
    s = np.stack([np.tan(a), np.tan(b), np.ones(n)], axis=1)
    s /= np.linalg.norm(s, axis=1)[:, None]
    body = s @ gro_common.GRO_FSS_MOUNT[0]          # rows of M^T s
    tl = {"t_s": t, "FSS.FSS_H1_ALPHA": np.tan(a + np.radians(da_deg)), "FSS.FSS_H1_BETA": np.tan(b),
          "FSS.FSS_H1_PRS": np.ones(n)}
    tr = {"t_s": t.copy(), "sun_bx": body[:, 0], "sun_by": body[:, 1], "sun_bz": body[:, 2]}
    return {"telemetry": tl, "truth": tr, "run": {}}, {"head": 1, "limit": 0.02}


case("gro_fss_error", "pass", b_fss, 0.01)
case("gro_fss_error", "fail", lambda: b_fss(0.05), 0.05)
case("gro_fss_error", "missing", mod(b_fss, lambda ctx, c: ctx["telemetry"].update(
    {"FSS.FSS_H1_PRS": np.zeros(120)})), "present in only 0")
case("gro_fss_error", "missing", mod(b_fss, crit_set(min_samples=121)), "present in only 120")
case("gro_fss_error", "missing", mod(b_fss, setv("truth", "sun_bz", 60, NAN)), "NaN")


def b_presence(err_rows=()):
    # as test_criteria_gro_sim: the Sun on head 1's boresight; shadow on ticks [80, 160); the bus says present
    # exactly when lit, but wrongly on err_rows
    n = 240
    k = np.arange(n)
    t = _grid(n)
    sun = np.tile(gro_common.GRO_FSS_MOUNT[0][2], (n, 1))
    shadow = ((k >= 80) & (k < 160)).astype(float)
    prs = 1.0 - shadow
    for r in err_rows:
        prs[r] = 1.0 - prs[r]
    tr = {"t_s": t, "sun_bx": sun[:, 0], "sun_by": sun[:, 1], "sun_bz": sun[:, 2], "shadow": shadow}
    return {"truth": tr, "telemetry": {"t_s": t.copy(), "FSS.FSS_H1_PRS": prs}, "run": {}}, \
        {"head": 1, "op": "==", "limit": 0}


case("gro_fss_presence_errors", "pass", b_presence, 0.0)
case("gro_fss_presence_errors", "fail", lambda: b_presence((40, 120)), 2.0)   # absent in sunlight, present in shadow
case("gro_fss_presence_errors", "missing", mod(b_presence, setv("truth", "shadow", 30, NAN)), "NaN")
# a 100-s guard around the shadow transitions (at 10.24 and 20.48 s) covers the whole 30.6-s run: nothing judged
case("gro_fss_presence_errors", "missing", mod(b_presence, crit_set(guard_s=100.0)), "judged samples: 0 samples")
case("gro_fss_presence_errors", "missing", mod(b_presence, drop("telemetry", "FSS.FSS_H1_PRS")), "FSS_H1_PRS")


def b_tam(dy=2e-9):
    # truth field (2, -1, 3) x 1e-5 T, torquers off; TAM 1 reads dy T more on Y: 2 nT
    n = 30
    t = _grid(n)
    b = [2e-5, -1e-5, 3e-5]
    tr = {"t_s": t, "bx": np.full(n, b[0]), "by": np.full(n, b[1]), "bz": np.full(n, b[2]),
          "mta_m1": np.zeros(n), "mta_m2": np.zeros(n), "mta_m3": np.zeros(n)}
    tl = {"t_s": t.copy(), "TAM1.TAM1_X": np.full(n, b[0]), "TAM1.TAM1_Y": np.full(n, b[1] + dy),
          "TAM1.TAM1_Z": np.full(n, b[2]), "TAM1.TAM1_ON": np.ones(n)}
    return {"truth": tr, "telemetry": tl, "run": {}}, {"unit": 1, "limit": 3.0}


case("gro_tam_error", "pass", b_tam, 2.0)
case("gro_tam_error", "fail", lambda: b_tam(5e-9), 5.0)
case("gro_tam_error", "missing", mod(b_tam, lambda ctx, c: ctx["truth"].update(mta_m2=np.ones(30))),
     "no TAM1 sample with zero torquer dipoles")
case("gro_tam_error", "missing", mod(b_tam, setv("truth", "bx", 3, NAN)), "NaN")


def b_fhst(dh=3.0):
    # identity attitude, no aberration, a star within 3 deg of FHST 1's boresight (inside the +-3.98 deg register):
    # H = atan2(y, z) + dh arcsec, V = atan2(-x, z): error dh; 120 samples in track (>= the default 100)
    hr, d = _star(1)
    n = 120
    t = _grid(n)
    h, v = math.atan2(d[1], d[2]), math.atan2(-d[0], d[2])
    tl = {"t_s": t, "FHST1.FHST1_H": np.full(n, h + dh * ARCSEC), "FHST1.FHST1_V": np.full(n, v),
          "FHST1.FHST1_TRACK": np.ones(n)}
    tr = {"t_s": t.copy(), "fhst1_hr": np.full(n, float(hr))}
    tr.update(_ident(n))
    return {"telemetry": tl, "truth": tr, "run": {}}, {"unit": 1, "aberration": False, "limit": 4.0}


case("gro_fhst_error", "pass", b_fhst, 3.0)
case("gro_fhst_error", "fail", lambda: b_fhst(6.0), 6.0)
case("gro_fhst_error", "missing", mod(b_fhst, lambda ctx, c: ctx["telemetry"].update(
    {"FHST1.FHST1_TRACK": np.zeros(120)})), "tracked in only 0")
case("gro_fhst_error", "missing", mod(b_fhst, setv("truth", "qz", 9, NAN)), "NaN")


def b_fhst_stars(hrs=(5.0, 7.0, 9.0)):
    # the tracker in track throughout; truth tracks hrs[0], hrs[1], ... in equal thirds
    n = 30
    t = _grid(n)
    hr = np.repeat(np.array(hrs, dtype=float), n // len(hrs))
    return ({"truth": {"t_s": t, "fhst1_hr": hr}, "telemetry": {"t_s": t.copy(), "FHST1.FHST1_TRACK": np.ones(n)},
             "run": {}}, {"unit": 1, "op": ">=", "limit": 3})


case("gro_fhst_stars", "pass", b_fhst_stars, 3.0)
case("gro_fhst_stars", "fail", lambda: b_fhst_stars((5.0, 7.0, 7.0)), 2.0)
case("gro_fhst_stars", "missing", mod(b_fhst_stars, setv("truth", "fhst1_hr", 4, NAN)), "NaN")
case("gro_fhst_stars", "missing", mod(b_fhst_stars, drop("telemetry", "FHST1.FHST1_TRACK")), "FHST1_TRACK")


def b_tach(extra=0):
    # as test_criteria_gro_sim: wheel i turns exactly 10 i counts per 256-ms sample; counters start near the
    # 4096 wrap; wheel 3 gains `extra` counts at sample 7
    n = 41
    t = _grid(n)
    tr = {"t_s": t}
    for i in range(1, 5):
        tr[f"ws{i}"] = np.full(n, 10.0 * i * (2.0 * math.pi / 60.0) / 0.256)
    tl = {"t_s": t.copy()}
    odd = np.arange(n) % 2 == 1
    k = np.cumsum(odd) - 1
    for i in range(1, 5):
        counts = (4090 + 10 * i * k) % 4096
        if i == 3:
            counts = np.where(k >= 7, (counts + extra) % 4096, counts)
        tl[f"TACH.TACH{i}_COUNT"] = np.where(odd, counts, np.nan).astype(float)
    return {"truth": tr, "telemetry": tl, "run": {}}, {"limit": 0.5}


case("gro_tach_residual", "pass", b_tach, 0.0)
case("gro_tach_residual", "fail", lambda: b_tach(1), 1.0)
# the NaN speed at tick 11 makes the cumulative wheel angle NaN from there on: 15 of the 20 increments
case("gro_tach_residual", "missing", mod(b_tach, setv("truth", "ws1", 11, NAN)), "TACH1 increments: 15 NaN")
case("gro_tach_residual", "missing", mod(b_tach, lambda ctx, c: [ctx["telemetry"].__setitem__(
    f"TACH.TACH{i}_COUNT", np.where(np.arange(41) == 1, 4090.0, NAN)) for i in range(1, 5)]),
    "TACH1 increments: 0 samples")                                              # one sample: no increment


def b_sclk(dfrac=0.0):
    # run epoch 1.5 days after the 1957-09-01 0h SCLK epoch: SCLK = 129600 s + t; SCLK_FRAC off by dfrac at t = 1
    t = np.array([0.0, 0.128, 1.0, 100.256])
    frac = t - np.floor(t)
    frac[2] += dfrac
    tl = {"t_s": t, "SCLK.SCLK_S": 129600.0 + np.floor(t), "SCLK.SCLK_FRAC": frac}
    return {"telemetry": tl, "truth": {}, "run": {"epoch_jd_tt": 2436082.5 + 1.5}}, {"limit": 1e-3}


case("gro_sclk_error", "pass", b_sclk, 0.0)
case("gro_sclk_error", "fail", lambda: b_sclk(2 ** -6), 2 ** -6)
case("gro_sclk_error", "missing", mod(b_sclk, lambda ctx, c: ctx["telemetry"].update(
    {"SCLK.SCLK_S": np.full(4, NAN)})), "no SCLK frames")
case("gro_sclk_error", "missing", mod(b_sclk, lambda ctx, c: ctx["run"].clear()), "epoch_jd_tt")


def b_eclipse(delay=1):
    # truth shadow on ticks [80, 160); FSS head 1 present when lit, `delay` ticks late at both transitions:
    # |0.128 delay| s each
    n = 240
    k = np.arange(n)
    t = _grid(n)
    shadow = ((k >= 80) & (k < 160)).astype(float)
    prs = 1.0 - ((k >= 80 + delay) & (k < 160 + delay)).astype(float)
    return ({"truth": {"t_s": t, "shadow": shadow},
             "telemetry": {"t_s": t.copy(), "FSS.FSS_H1_PRS": prs, "FSS.FSS_H2_PRS": np.zeros(n)}, "run": {}},
            {"sensor": "fss", "limit": 0.2})


case("gro_eclipse_timing", "pass", b_eclipse, 0.128)
case("gro_eclipse_timing", "fail", lambda: b_eclipse(3), 0.384)
case("gro_eclipse_timing", "missing", mod(b_eclipse, lambda ctx, c: ctx["truth"].update(shadow=np.zeros(240))),
     "truth has 0 shadow transitions")
case("gro_eclipse_timing", "missing", mod(b_eclipse, setv("truth", "shadow", 10, NAN)), "NaN")
case("gro_eclipse_timing", "missing", mod(b_eclipse, lambda ctx, c: ctx["telemetry"].update(
    {"FSS.FSS_H1_PRS": np.ones(240)})), "bus shows 0 presence transitions")


# ----------------------------------------------------------------------------- GRO torques and momentum
def b_gg(rel=0.01):
    # identity attitude, r along (1, 1, 0) / sqrt 2 at 7000 km, I = diag(100, 200, 300): I r_b = (100, 200, 0)
    # / sqrt 2, r_b x I r_b = (0, 0, 1 * 200 - 1 * 100) / 2 = (0, 0, 50); T = 3 mu / r^3 (0, 0, 50); the
    # simulator reports (1 + rel) T: |T_sim - T_ref| / |T_ref| = rel
    n = 10
    t = np.arange(float(n))
    mu, r = 3.986005e14, 7.0e6
    tz = 3.0 * mu / r ** 3 * 50.0
    tr = {"t_s": t, "r_x": np.full(n, r / math.sqrt(2)), "r_y": np.full(n, r / math.sqrt(2)), "r_z": np.zeros(n),
          "tgg_x": np.zeros(n), "tgg_y": np.zeros(n), "tgg_z": np.full(n, tz * (1 + rel))}
    tr.update(_ident(n))
    return ({"truth": tr, "telemetry": {}, "run": {"config": {"inertia_kgm2": [100, 200, 300, 0, 0, 0]}}},
            {"kind": "gravity_gradient", "limit": 0.02})


case("gro_torque_closed_form", "pass", b_gg, 0.01)
case("gro_torque_closed_form", "fail", lambda: b_gg(0.05), 0.05)
case("gro_torque_closed_form", "missing", mod(b_gg, drop("truth", "tgg_y")), "tgg_y")
case("gro_torque_closed_form", "missing", mod(b_gg, setv("truth", "tgg_z", 4, NAN)), "NaN")
case("gro_torque_closed_form", "missing",       # r along body X: r_b x I r_b = 0, nothing to compare with
     mod(b_gg, lambda ctx, c: ctx["truth"].update(r_x=np.full(10, 7e6), r_y=np.zeros(10))), "zero throughout")


def _surfaces_by_hand():
    """Sum of areas, largest |centre| and largest Cd of data/gro/app_b_surfaces.csv, read here line by line."""
    import csv
    with open(os.path.join(ROOT, "data", "gro", "app_b_surfaces.csv")) as f:
        rows = list(csv.DictReader(ln for ln in f if not ln.startswith("#")))
    return (sum(float(r["area_m2"]) for r in rows),
            max(math.sqrt(float(r["cx_m"]) ** 2 + float(r["cy_m"]) ** 2 + float(r["cz_m"]) ** 2) for r in rows),
            max(float(r["cd"]) for r in rows))


def b_aero(frac=0.5):
    # bound = 0.5 rho v^2 Cd A (L + 2 m): the truth aero torque is `frac` of it on body Z
    area, lever, cd = _surfaces_by_hand()
    rho, v = 1e-12, 7600.0
    bound = 0.5 * rho * v ** 2 * cd * area * (lever + 2.0)
    n = 5
    tr = {"t_s": np.arange(float(n)), "v_x": np.full(n, v), "v_y": np.zeros(n), "v_z": np.zeros(n),
          "taero_x": np.zeros(n), "taero_y": np.zeros(n), "taero_z": np.full(n, frac * bound)}
    tr.update(_ident(n))
    return {"truth": tr, "telemetry": {}, "run": {}}, {"kind": "aero", "rho_kg_m3": rho, "op": "in",
                                                      "limit": [0.1, 1.0]}


case("gro_torque_size", "pass", b_aero, 0.5)
case("gro_torque_size", "fail", lambda: b_aero(2.0), 2.0)
case("gro_torque_size", "missing", mod(b_aero, drop("truth", "taero_z")), "taero_z")
case("gro_torque_size", "missing", mod(b_aero, setv("truth", "taero_z", 2, NAN)), "NaN")


def b_momentum(rate=1e-3):
    # identity attitude, only the gravity-gradient torque (0, 0, 1e-3) N m: over 10 s its integral is 1e-2 N m s;
    # H grows at `rate` N m: |dH - int T| / int |T| = |10 rate - 1e-2| / 1e-2
    n = 11
    t = np.arange(float(n))
    tr = {"t_s": t, "h_x": np.zeros(n), "h_y": np.zeros(n), "h_z": rate * t}
    for p in ("tgg_", "taero_", "tsrp_", "tmag_", "tres_", "tthr_"):
        for a in "xyz":
            tr[p + a] = np.full(n, 1e-3) if (p, a) == ("tgg_", "z") else np.zeros(n)
    tr.update(_ident(n))
    return {"truth": tr, "telemetry": {}, "run": {}}, {"limit": 1e-6}


case("gro_momentum_budget", "pass", b_momentum, 0.0)
case("gro_momentum_budget", "fail", lambda: b_momentum(1.1e-3), 0.1)
case("gro_momentum_budget", "missing", mod(b_momentum, drop("truth", "tthr_x")), "tthr_x")
case("gro_momentum_budget", "missing", mod(b_momentum, setv("truth", "h_z", 10, NAN)), "NaN")


# a NaN in the truth star number was dropped silently (NaN > 0 is false); now it fails the criterion
case("gro_obc_star_error", "missing", mod(b_star, setv("truth", "fhst1_hr", 100, NAN)), "truth fhst1_hr")
case("gro_obc_los_error", "missing", mod(b_los, setv("truth", "fhst1_hr", 30, NAN)), "truth fhst1_hr")
case("gro_fhst_error", "missing", mod(b_fhst, setv("truth", "fhst1_hr", 30, NAN)), "truth fhst1_hr")

# the first condition leaves no row (no sensor 3), the second is then judged on the window's rows: 0 counted
case("gro_attest_count", "pass", mod(b_count, crit_set(where={"AE_SENSOR": 3, "AE_UPDATE": 1}, op="==", limit=0)), 0)
# without the sunlit column the metric took the whole run as lit; now the missing column fails it
case("truth_spin_phase_drift", "missing", mod(b_spin, drop("truth", "sunlit")), "column sunlit")
# all torques zero: the ratio had no scale (a ZeroDivisionError that escaped evaluate())
case("gro_momentum_budget", "missing", mod(b_momentum, lambda ctx, c: ctx["truth"].update(tgg_z=np.zeros(11))),
     "no external torque")
case("gro_fhst_error", "missing", mod(b_fhst, crit_set(min_samples=121)), "tracked in only 120")
case("gro_eclipse_timing", "missing", mod(b_eclipse, crit_set(min_transitions=3)), "truth has 2 shadow transitions")


# ---- gro_burn_sma_change / gro_burn_mass (issue 14, D-130): a burn of 1 x 1000 N for 10 s, Isp 300 s, m0 1000 kg:
# J = 10,000 N s, dm = J / (300 x 9.80665) = 3.399054 kg, dv = 300 x 9.80665 ln(1000 / (1000 - dm)) = 10.0171 m/s.
# Truth: identity attitude (thrust axis +Z_B = GCI Z), velocity 7546 m/s along GCI Z (cos theta = 1), a_E = 7e6 m:
# Delta a predicted = 2 a^2 v dv / mu, mu = 3.986004418e14.
BURN = {"thrusters": 1, "thrust_N": 1000.0, "on_time_s": 10.0, "isp_s": 300.0, "mass0_kg": 1000.0}
BURN_DM = 10000.0 / (300.0 * 9.80665)
BURN_DV = 300.0 * 9.80665 * math.log(1000.0 / (1000.0 - BURN_DM))
BURN_DA = 2.0 * 7e6 ** 2 * 7546.0 * BURN_DV / 3.986004418e14


def b_burn(rel=0.001, mass_rel=1e-6, limit=0.002):
    n = 4
    tr = {"t_s": np.arange(float(n)), "v_x": np.zeros(n), "v_y": np.zeros(n), "v_z": np.full(n, 7546.0),
          "sma_energy_m": np.array([7e6, 7e6, 7e6 + BURN_DA * (1 + rel), 7e6 + BURN_DA * (1 + rel)]),
          "mass_kg": np.array([1000.0, 1000.0, 1000.0 - BURN_DM * (1 + mass_rel), 1000.0 - BURN_DM * (1 + mass_rel)])}
    tr.update(_ident(n))
    return {"truth": tr, "telemetry": {}, "run": {}}, {"t0_s": 1.0, "t1_s": 2.0, "burn": dict(BURN), "limit": limit}


case("gro_burn_sma_change", "pass", b_burn, (0.001, 1e-9))
case("gro_burn_sma_change", "fail", lambda: b_burn(rel=0.01), (0.01, 1e-9))
case("gro_burn_sma_change", "missing", mod(b_burn, drop("truth", "sma_energy_m")), "sma_energy_m")
case("gro_burn_sma_change", "missing", mod(b_burn, setv("truth", "sma_energy_m", 1, NAN)), "NaN")
case("gro_burn_sma_change", "missing", mod(b_burn, crit_set(t1_s=10.0)), "does not cover")
case("gro_burn_mass", "pass", lambda: b_burn(limit=1e-5), (1e-6, 1e-9))
case("gro_burn_mass", "fail", lambda: b_burn(mass_rel=1e-4, limit=1e-5), (1e-4, 1e-9))
case("gro_burn_mass", "missing", mod(lambda: b_burn(limit=1e-5), drop("truth", "mass_kg")), "mass_kg")
case("gro_burn_mass", "missing", mod(lambda: b_burn(limit=1e-5), setv("truth", "mass_kg", 2, NAN)), "NaN")


# ---- gro_truth_attitude_offset / gro_truth_first_time_inside / gro_obc_aerr_max (issue 14 gro-tmm, D-155)
def b_att_offset(limit=1.0):
    # identity at t = 0, then a rotation of 0.01 rad about body X: q = (cos 0.005, sin 0.005, 0, 0); the metric's
    # 2 vec(conj(q0) q) = 2 sin(0.005) rad about X = 0.57295541 deg (2 sin(0.005) = 0.0099999583)
    a = 0.01
    tr = {"t_s": np.array([0.0, 1.0, 2.0]), "qw": np.array([1.0, math.cos(a / 2), math.cos(a / 2)]),
          "qx": np.array([0.0, math.sin(a / 2), math.sin(a / 2)]), "qy": np.zeros(3), "qz": np.zeros(3)}
    return {"truth": tr, "telemetry": {}, "run": {}}, {"axis": 0, "limit": limit}


case("gro_truth_attitude_offset", "pass", b_att_offset, 2.0 * math.sin(0.005) * 180.0 / math.pi)
case("gro_truth_attitude_offset", "fail", lambda: b_att_offset(0.5), 2.0 * math.sin(0.005) * 180.0 / math.pi)
case("gro_truth_attitude_offset", "missing", mod(b_att_offset, drop("truth", "qx")), "qx")
case("gro_truth_attitude_offset", "missing", mod(b_att_offset, setv("truth", "qw", 2, NAN)), "NaN")
case("gro_truth_attitude_offset", "missing", mod(b_att_offset, crit_set(t0_s=10.0)), "0 samples")


def b_first_inside(limit=3.5):
    # |wx| = 5, 4, 3, 2, 1 at t = 0..4 s: first sample below 2.5 is t = 3 s
    tr = {"t_s": np.arange(5.0), "wx": np.array([5.0, -4.0, 3.0, -2.0, 1.0])}
    return {"truth": tr, "telemetry": {}, "run": {}}, {"column": "wx", "threshold": 2.5, "limit": limit}


case("gro_truth_first_time_inside", "pass", b_first_inside, 3.0)
case("gro_truth_first_time_inside", "fail", lambda: b_first_inside(2.5), 3.0)
case("gro_truth_first_time_inside", "missing", mod(b_first_inside, drop("truth", "wx")), "wx")
case("gro_truth_first_time_inside", "missing", mod(b_first_inside, setv("truth", "wx", 1, NAN)), "NaN")


def b_aerr(limit=0.2):
    # AERR_X 0.001, -0.002, 0.0015 rad, all valid: max 0.002 rad = 0.11459156 deg
    tl = {"t_s": np.array([0.0, 2.048, 4.096]), "OBC_TLM_AERR.AERR_X": np.array([0.001, -0.002, 0.0015]),
          "OBC_TLM_AERR.AERR_VALID": np.ones(3)}
    return {"truth": {}, "telemetry": tl, "run": {}}, {"axis": 0, "limit": limit}


case("gro_obc_aerr_max", "pass", b_aerr, 0.002 * 180.0 / math.pi)
case("gro_obc_aerr_max", "fail", lambda: b_aerr(0.1), 0.002 * 180.0 / math.pi)
case("gro_obc_aerr_max", "missing", mod(b_aerr, drop("telemetry", "OBC_TLM_AERR.AERR_X")), "AERR_X")
case("gro_obc_aerr_max", "missing", mod(b_aerr, setv("telemetry", "OBC_TLM_AERR.AERR_VALID", slice(None), 0.0)),
     "0 samples")
# ---- gro_pointing_axis_error (issue 14, D-144): truth = target (x) dq, dq a 10 arcsec rotation about Y_B, so the body
# error 2 vec(conj(target) (x) truth) = 2 vec(dq) = (0, 2 sin(5"), 0) = 10 arcsec (to 1e-10) on Y, 0 on X and Z.
PT_TARGET = [0.410575753, 0.690115795, -0.304709978, -0.512171426]


def _qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw]


def b_point(use_dcmd=False):
    n = 5
    tq = np.array(PT_TARGET) / np.linalg.norm(PT_TARGET)
    th = 10.0 * ARCSEC
    q = _qmul(tq, [math.cos(th / 2), 0.0, math.sin(th / 2), 0.0])
    tr = {"t_s": np.arange(float(n)), "qw": np.full(n, q[0]), "qx": np.full(n, q[1]), "qy": np.full(n, q[2]),
          "qz": np.full(n, q[3])}
    c = {"axis": 1, "limit": 12.0}
    sc = {"ground": []}
    if use_dcmd:  # the target as the ground sent it (float32 on the wire, 1e-8 rad: < 0.01 arcsec)
        sc["ground"] = [{"t_s": 0.0, "cmd": f"DCMD{i + 1}", "value": float(tq[(i + 1) % 4])} for i in range(4)]
    else:
        c["target_q_ib"] = list(tq)
    return {"truth": tr, "telemetry": {}, "run": {}, "scenario": sc}, c


case("gro_pointing_axis_error", "pass", b_point, (10.0, 1e-6))
case("gro_pointing_axis_error", "pass", lambda: b_point(use_dcmd=True), (10.0, 0.01))
case("gro_pointing_axis_error", "pass", mod(b_point, crit_set(axis=0)), (0.0, 1e-6))
case("gro_pointing_axis_error", "fail", mod(b_point, crit_set(limit=5.0)), (10.0, 1e-6))
case("gro_pointing_axis_error", "missing", mod(b_point, drop("truth", "qw")), "qw")
case("gro_pointing_axis_error", "missing", mod(b_point, setv("truth", "qx", 2, NAN)), "NaN")
case("gro_pointing_axis_error", "missing", mod(b_point, crit_set(from_s=10.0)), "0 samples")
case("gro_pointing_axis_error", "missing", mod(b_point, lambda ctx, c: c.pop("target_q_ib")), "no target_q_ib")


# ---- gro_wheel_body_momentum (issue 14, D-144): wheel momenta hw = A^T (A A^T)^-1 H for a chosen body H, with the
# pyramid written out here (alpha 45 deg, beta 61 deg: A A^T = diag(4 cb^2, 2 sb^2, 2 sb^2)). H = (0.5 t / P, -3, 0)
# over 3 periods P = 10 s: max |H_i| = 3 (H_X reaches 1.5 - 0.05); secular: the means of the first and the last
# period differ by 0.5 x 2 = 1.0 N m s over 2 P: 0.5 N m s per period.
def b_mom(quantity="max", limit=4.0):
    ca = cs = math.sqrt(0.5)
    cb, sb = math.cos(math.radians(61.0)), math.sin(math.radians(61.0))
    a = np.array([[cb, -ca * sb, cs * sb], [cb, cs * sb, ca * sb], [cb, -cs * sb, -ca * sb], [cb, ca * sb, -cs * sb]]).T
    t = np.arange(0.0, 30.0, 0.1)
    h = np.stack([0.5 * t / 10.0, np.full(len(t), -3.0), np.zeros(len(t))], axis=1)
    hw = h @ np.diag([1 / (4 * cb * cb), 1 / (2 * sb * sb), 1 / (2 * sb * sb)]) @ a  # N x 4 = (A^T (A A^T)^-1 H)^T
    tr = {"t_s": t}
    tr.update({f"hw{j + 1}": hw[:, j] for j in range(4)})
    c = {"quantity": quantity, "limit": limit}
    if quantity == "secular":
        c.update(period_s=10.0, axis=0)
    return {"truth": tr, "telemetry": {}, "run": {}}, c


case("gro_wheel_body_momentum", "pass", b_mom, (3.0, 1e-9))
case("gro_wheel_body_momentum", "fail", lambda: b_mom(limit=2.0), (3.0, 1e-9))
case("gro_wheel_body_momentum", "pass", lambda: b_mom("secular", 1.0), (0.5, 1e-9))
case("gro_wheel_body_momentum", "fail", lambda: b_mom("secular", 0.1), (0.5, 1e-9))
case("gro_wheel_body_momentum", "missing", mod(b_mom, drop("truth", "hw3")), "hw3")
case("gro_wheel_body_momentum", "missing", mod(b_mom, setv("truth", "hw2", 5, NAN)), "NaN")
case("gro_wheel_body_momentum", "missing", mod(lambda: b_mom("secular", 1.0), crit_set(from_s=15.0)), "two periods")


# ---- telemetry_rows_where (issue 14, D-143): six OBC_MTA rows with MTA_ZERO_CMD 1, 0, 0, 1, 0, 1 and a row without
# the frame (NaN): 3 rows match; from_s = 2.5 leaves rows 3..5 (and the NaN row 6): 2.
def b_rows():
    tl = {"t_s": np.arange(7.0), "OBC_MTA.MTA_ZERO_CMD": np.array([1, 0, 0, 1, 0, 1, NAN])}
    return {"truth": {}, "telemetry": tl, "run": {}}, {"where": {"OBC_MTA.MTA_ZERO_CMD": 1}, "op": "==", "limit": 3}


case("telemetry_rows_where", "pass", b_rows, 3.0)
case("telemetry_rows_where", "fail", mod(b_rows, crit_set(from_s=2.5)), 2.0)
case("telemetry_rows_where", "missing", mod(b_rows, drop("telemetry", "OBC_MTA.MTA_ZERO_CMD")), "MTA_ZERO_CMD")
case("telemetry_rows_where", "missing", mod(b_rows, crit_set(from_s=6.5)), "0 samples")
