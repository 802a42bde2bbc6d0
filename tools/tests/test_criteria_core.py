"""tools/pil/criteria/core.py: the registry, windows (times, after mode entries), held values, operators,
statistics and evaluate() (failures, truncated runs). Synthetic data; expected values by inspection."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import criteria  # noqa: E402
from tools.pil.criteria import core, generic  # noqa: E402

SCENARIOS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                         "hil", "scenarios")


def _mode_ctx():
    t = np.arange(0.0, 10.0, 0.125)                      # truth every tick
    i = np.where((t >= 3.0) & (t < 6.0), 0.0, 0.2)      # rods off in [3, 6)
    i[np.searchsorted(t, 3.0)] = 0.2                    # the entry tick still carries the old command
    return {"truth": {"t_s": t, "ix": i, "sunlit": np.ones_like(t)},
            "run": {"mode_log": [{"t_s": 0.0, "mode": 4}, {"t_s": 2.875, "mode": 5}, {"t_s": 8.0, "mode": 4}]}}


# ----------------------------------------------------------------------------- registry
def test_registry_holds_every_metric_the_scenarios_name():
    import json
    named = set()
    for fn in os.listdir(SCENARIOS):
        if fn.endswith(".json") and not fn.endswith(".schema.json"):
            with open(os.path.join(SCENARIOS, fn)) as f:
                named |= {c["metric"] for c in json.load(f).get("criteria", [])}
    assert named and named <= set(core.METRICS)
    # every metric is also an attribute of the package, the same function
    assert all(getattr(criteria, n) is f for n, f in core.METRICS.items())


def test_registering_a_name_twice_is_an_error():
    def truth_max_abs(ctx, c):  # same name as generic.truth_max_abs
        return 0.0
    with pytest.raises(ValueError, match="registered twice"):
        core.metric(truth_max_abs)
    assert core.METRICS["truth_max_abs"] is generic.truth_max_abs
    assert core.metric(generic.truth_max_abs) is generic.truth_max_abs  # the same function again is harmless


# ----------------------------------------------------------------------------- windows
def test_window_after_mode_entries():
    c = _mode_ctx()
    # Idle entered at 2.875: [entry + 0.25, entry + 3.0] = [3.125, 5.875] lies inside the off interval
    assert generic.truth_max_abs(c, {"columns": ["ix"], "t0_after_mode": {"mode": 5, "offset_s": 0.25},
                                     "t1_after_mode": {"mode": 5, "offset_s": 3.0}}) == 0.0
    # the entry tick itself is not: the guard matters
    assert generic.truth_max_abs(c, {"columns": ["ix"], "t0_after_mode": {"mode": 5, "offset_s": 0.0},
                                     "t1_after_mode": {"mode": 5, "offset_s": 3.0}}) == 0.2
    # second entry into Normal (nth 1) at 8.0
    assert core.mode_entry_time(c, 4, nth=1) == 8.0
    assert core.window_start(c, {}) == 0.0 and core.window_end(c, {"t1_s": 4.0}, 9.0) == 4.0


def test_mode_entry_time_from_telemetry_without_mode_log():
    nan = float("nan")
    t = np.arange(9.0)
    mode = np.array([1, 1, nan, 2, 2, 1, nan, 2, 3])      # NaN rows (other frames) are not mode changes
    c = {"run": {}, "telemetry": {"t_s": t, "TLM_A.MODE": mode}}
    assert core.mode_entry_time(c, 1) == 0.0 and core.mode_entry_time(c, 1, nth=1) == 5.0
    assert core.mode_entry_time(c, 2) == 3.0 and core.mode_entry_time(c, 2, nth=1) == 7.0
    assert core.mode_entry_time(c, 2, nth=2) == math.inf and core.mode_entry_time(c, 7) == math.inf
    assert core.mode_entry_time(c, 2, nth=-1) == math.inf


def test_time_mask_held_and_stat():
    t = np.arange(10.0)
    m = core.time_mask({"from_s": 2, "until_s": 8, "exclude": [[4, 5]]}, t)
    assert list(np.nonzero(m)[0]) == [2, 3, 6, 7, 8]
    assert list(core.in_window(t, 3, 4)) == [False] * 3 + [True, True] + [False] * 5
    h = core.held(np.array([1.0, 2.0, 3.0]), np.array([10.0, np.nan, 30.0]), np.array([0.5, 1.0, 2.5, 3.0, 9.0]))
    assert np.isnan(h[0]) and list(h[1:]) == [10.0, 10.0, 30.0, 30.0]   # the NaN sample is no sample
    assert core.stat([3.0, -4.0], {}) == 4.0
    assert core.stat([3.0, -4.0], {"stat": "rms"}) == math.sqrt(12.5)
    with pytest.raises(ValueError):
        core.stat([], {})
    with pytest.raises(KeyError, match="nope"):
        core.column({"a": [1]}, "nope")


# ----------------------------------------------------------------------------- operators and evaluate
def test_operators():
    assert core.OPS["ends_with"]([1, 2, 5, 4], [4])
    assert not core.OPS["ends_with"]([4, 5], [4])
    assert not core.OPS["ends_with"]([], [4])
    assert core.OPS["starts_with"]([1, 2, 5], [1, 2]) and not core.OPS["starts_with"]([2], [1, 2])
    assert core.OPS["in"](2.0, [1, 3]) and not core.OPS["in"](3.5, [1, 3])


def _ctx(t, **cols):
    d = {"t_s": list(t)}
    d.update({k: list(v) for k, v in cols.items()})
    return {"truth": d, "telemetry": d, "run": {"nodes": [{"name": "ACS", "dead": True, "dead_at_s": 21.0}],
                                                "sim_seconds": 40.0}}


def test_evaluate_reports_fail_and_truncation():
    ctx = _ctx([0, 1, 2], x=[0, 1, 2])
    ctx["truncated"] = True
    res = core.evaluate([
        {"id": "A", "description": "max", "metric": "truth_max_abs", "columns": ["x"], "limit": 1.5},
        {"id": "B", "description": "full", "metric": "truth_max_abs", "columns": ["x"], "limit": 5, "needs_full_run": True},
        {"id": "C", "description": "bad column", "metric": "truth_max_abs", "columns": ["nope"], "limit": 5},
    ], ctx)
    assert res[0]["pass"] is False and res[0]["measured"] == 2.0
    assert res[1]["pass"] is None
    assert res[2]["pass"] is False and "could not evaluate" in res[2]["note"]


def test_evaluate_unknown_metric_and_infinite_measure():
    ctx = _ctx([0, 1, 2], x=[5, 4, 3])
    res = core.evaluate([{"id": "U", "description": "typo", "metric": "truth_max_abss", "limit": 1},
                         {"id": "I", "description": "never settles", "metric": "truth_first_time_below",
                          "column": "x", "threshold": 1.0, "limit": 10}], ctx)
    assert res[0]["pass"] is False and "truth_max_abss" in res[0]["note"]
    assert res[1]["measured"] == "inf" and res[1]["pass"] is False


def test_context_keys():
    ctx = core.context({"t_s": [0]}, {"t_s": [0]}, {"sim_seconds": 1.0}, {"spacecraft": "gro"}, truncated=True)
    assert ctx["spacecraft"] == "gro" and ctx["truncated"] and ctx["run"]["sim_seconds"] == 1.0
    assert core.context({}, {}, {}, {})["spacecraft"] == "hessi"
