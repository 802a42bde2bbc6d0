"""tools/pil/criteria/generic.py: truth extremes and settling over windows, conditions on decoded telemetry
(sample-and-hold with a guard), transitions, sequence gaps, final values, nodes, run values. Synthetic data;
expected values by inspection."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import generic  # noqa: E402


def _ctx(t, **cols):
    d = {"t_s": list(t)}
    d.update({k: list(v) for k, v in cols.items()})
    return {"truth": d, "telemetry": d, "run": {"nodes": [{"name": "ACS", "dead": True, "dead_at_s": 21.0}],
                                                "sim_seconds": 40.0, "obc": {"tx_dropped": 3}}}


def _rods_ctx():
    t = np.arange(0.0, 10.0, 0.125)                      # truth every tick
    i = np.where((t >= 3.0) & (t < 6.0), 0.0, 0.2)      # rods off in [3, 6)
    i[np.searchsorted(t, 3.0)] = 0.2                    # the entry tick still carries the old command
    tl_t = np.arange(0.0, 10.0, 0.125)
    flag = np.where((tl_t >= 2.875) & (tl_t < 6.0), 0.0, 1.0)
    mode = np.where(tl_t < 2.875, 4.0, 5.0)
    return {"truth": {"t_s": t, "ix": i, "sunlit": np.ones_like(t)},
            "telemetry": {"t_s": tl_t, "SPI": flag, "MODE": mode}}


def test_criteria_metrics_on_synthetic_data():
    t = np.arange(0.0, 10.0, 1.0)
    x = np.array([5, 4, -3, 2, 1, 0.5, 0.2, 0.1, 0.05, 0.01])
    ctx = _ctx(t, x=x, mode=[1, 1, 1, 1, 2, 2, 2, 2, 2, 2], seq=[250, 251, 252, 254, 255, 0, 1, 2, 3, 4])
    assert generic.truth_max_abs(ctx, {"columns": ["x"], "t0_s": 2, "t1_s": 4}) == 3.0
    assert generic.truth_max_abs_error(ctx, {"column": "x", "target": 1.0, "t0_s": 4, "t1_s": 9}) == 0.99
    assert generic.truth_first_time_below(ctx, {"column": "x", "threshold": 0.3}) == 6.0
    assert generic.telemetry_transition_time(ctx, {"column": "mode", "from": 1, "to": 2}) == 4.0
    assert generic.telemetry_transition_time(ctx, {"column": "mode", "from": 2, "to": 1}) == math.inf
    assert generic.telemetry_seq_gaps(ctx, {"columns": ["seq"]}) == 1.0  # 252 -> 254 lost one
    assert generic.node_dead_at(ctx, {"node": "ACS"}) == 21.0


def test_transition_skips_rows_without_the_column():
    nan = float("nan")
    ctx = _ctx([0, 1, 2, 3, 4, 5], m=[1, nan, nan, 2, 1, 2])   # 1 -> 2 across the NaN rows: first at t = 3
    assert generic.telemetry_transition_time(ctx, {"column": "m", "from": 1, "to": 2}) == 3.0
    assert generic.telemetry_transition_time(ctx, {"column": "m", "from": 2, "to": 1}) == 4.0
    assert generic.telemetry_transition_time(ctx, {"column": "m", "from": 2, "to": 2}) == math.inf


def test_max_while_telemetry_with_guard_and_minimum():
    c = _rods_ctx()
    spec = {"columns": ["ix"], "while": {"SPI": 0}, "guard_s": 0.25, "min_s": 2.0}
    assert generic.truth_max_abs_while_telemetry(c, spec) == 0.0
    # no guard: the tick at 3.0 (flag already 0 since 2.875) still carries 0.2 A
    assert generic.truth_max_abs_while_telemetry(c, dict(spec, guard_s=0.0)) == 0.2
    # a condition that held for too short a time cannot pass by default
    with pytest.raises(ValueError):
        generic.truth_max_abs_while_telemetry(c, dict(spec, min_s=5.0))
    # 3.125 s of SPI 0 on the 0.125 s grid, 2.875 <= t < 6.0 -> 25 samples
    assert generic.telemetry_time_where(c, {"while": {"SPI": 0}}) == pytest.approx(25 * 0.125)
    assert generic.telemetry_time_where(c, {"while": {"SPI": 0, "MODE": 4}}) == 0.0


def test_truth_min():
    c = _rods_ctx()
    assert generic.truth_min(c, {"columns": ["ix"]}) == 0.0
    assert generic.truth_min(c, {"columns": ["ix"], "t1_s": 2.0}) == 0.2


def test_final_values_nodes_and_run_values():
    nan = float("nan")
    ctx = _ctx([0, 1, 2], a=[1, 5, nan], b=[0, 0, 2], e=[1, 1, 3])
    assert generic.telemetry_final(ctx, {"columns": ["a", "b"]}) == 5.0   # last reported: a 5, b 2
    with pytest.raises(KeyError):
        generic.telemetry_final(_ctx([0], a=[nan]), {"columns": ["a"]})
    assert generic.telemetry_value_before(ctx, {"column": "e", "expected": 1, "t1_s": 2}) == 0.0
    assert generic.telemetry_value_before(ctx, {"column": "e", "expected": 1, "t1_s": 3}) == 3.0
    assert generic.telemetry_count_changes(ctx, {"column": "e"}) == 1.0
    assert generic.dead_nodes(ctx, {}) == 1.0 and generic.sim_time(ctx, {}) == 40.0
    assert generic.run_value(ctx, {"path": "obc.tx_dropped"}) == 3.0
    with pytest.raises(KeyError, match="obc.nope"):
        generic.run_value(ctx, {"path": "obc.nope"})
    assert generic.truth_max_abs_after(_ctx([0, 1, 2], x=[9, 1, -2]), {"columns": ["x"], "t0_s": 1}) == 2.0
