"""Metrics on truth, telemetry and the run record that either spacecraft uses: extremes and settling of truth
columns over windows, telemetry conditions, transitions, final counters, sequence gaps, nodes, run values."""
import math

import numpy as np

from .core import column, held, in_window, metric, require, time_mask, window_end, window_start


def truth_window(ctx, c):
    """(truth, mask of its rows in [t0, t1]); raises on an empty window."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    m = in_window(t, window_start(ctx, c), window_end(ctx, c, t[-1]))
    if not np.any(m):
        raise ValueError("empty window")
    return tr, m


@metric
def truth_max_abs(ctx, c):
    """max |truth[column]| * scale over [t0, t1] (defaults: whole run)."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1])
    m = in_window(t, t0, t1)
    if c.get("sunlit_only"):
        m &= column(tr, "sunlit") > 0.5
    if not np.any(m):
        raise ValueError(f"empty window [{t0}, {t1}]")
    vals = [np.max(np.abs(require(column(tr, col)[m], c, col, window=(t0, t1)))) for col in c["columns"]]
    return max(vals) * c.get("scale", 1.0)


@metric
def truth_min(ctx, c):
    """min truth[column] over [t0, t1] (defaults: whole run)."""
    tr, m = truth_window(ctx, c)
    return min(float(np.min(require(column(tr, col)[m], c, col))) for col in c["columns"])


@metric
def truth_max_abs_while_telemetry(ctx, c):
    """max |truth[columns]| over the truth samples at which every telemetry column in `while`
    ({column: value}) has held that value (sample-and-hold of the decoded telemetry) for at least
    `guard_s` (default 0.25 s: the command of a tick acts from the next tick) within [t0, t1].
    Raises when the condition holds for less than `min_s` (default 1 s) in all, so an absent
    condition cannot pass by default. E.g. no rod current while both Sun presence flags are 0."""
    tr, tl = ctx["truth"], ctx["telemetry"]
    t = column(tr, "t_s")
    guard = c.get("guard_s", 0.25)
    tt = column(tl, "t_s")
    cond = np.ones(len(t), dtype=bool)
    cond_late = np.ones(len(t), dtype=bool)
    for col, val in c["while"].items():
        x = column(tl, col)
        cond &= held(tt, x, t) == val
        cond_late &= held(tt, x, t - guard) == val
    m = in_window(t, window_start(ctx, c), window_end(ctx, c, t[-1])) & cond & cond_late
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    if np.count_nonzero(m) * dt < c.get("min_s", 1.0):
        raise ValueError(f"condition {c['while']} held for only {np.count_nonzero(m) * dt:.1f} s")
    ctx.setdefault("notes", []).append(f"{c['while']} held {np.count_nonzero(m) * dt:.0f} s")
    return max(float(np.max(np.abs(require(column(tr, col)[m], c, col)))) for col in c["columns"]) * c.get("scale", 1.0)


@metric
def telemetry_time_where(ctx, c):
    """Seconds of the run (telemetry sample-and-hold on the truth time grid) during which every
    telemetry column in `while` ({column: value}) has that value and every truth column in
    `truth_while` has its value. Fails (require) when a `while` column reported nothing in [t0, t1], or a
    `truth_while` column has a NaN there: a condition on absent data is not "never true"."""
    tr, tl = ctx["truth"], ctx["telemetry"]
    t = column(tr, "t_s")
    tt = column(tl, "t_s")
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1] if len(t) else 0.0)
    win = in_window(t, t0, t1)
    require(t[win], c, "truth", window=(t0, t1))
    cond = np.ones(len(t), dtype=bool)
    for col, val in c["while"].items():
        x = column(tl, col)
        # a column that never reported in the window holds no value: that is missing data, not "never val"
        require(x[~np.isnan(x) & in_window(tt, t0, t1)], c, col, window=(t0, t1))
        cond &= held(tt, x, t) == val
    for col, val in c.get("truth_while", {}).items():
        x = column(tr, col)
        require(x[win], c, col, window=(t0, t1))
        cond &= x == val
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return float(np.count_nonzero(cond & win) * dt)


@metric
def truth_max_abs_error(ctx, c):
    """max |truth[column] - target| over [t0, t1]."""
    tr, m = truth_window(ctx, c)
    x = require(column(tr, c["column"])[m], c, c["column"])
    return float(np.max(np.abs(x - c["target"]))) * c.get("scale", 1.0)


@metric
def truth_first_time_below(ctx, c):
    """First time after which |truth[column]|*scale stays below `threshold` to the end of the
    window; inf if it never settles. Fails on an empty window or a NaN sample (NaN is not "below")."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    x = np.abs(column(tr, c["column"])) * c.get("scale", 1.0)
    t1 = window_end(ctx, c, t[-1] if len(t) else 0.0)
    m = t <= t1
    t, x = t[m], require(x[m], c, c["column"], window=(t[0] if len(t) else 0.0, t1))
    above = np.nonzero(x >= c["threshold"])[0]
    if len(above) == 0:
        return float(t[0])
    if above[-1] == len(t) - 1:
        return math.inf
    return float(t[above[-1] + 1])


@metric
def truth_max_abs_after(ctx, c):
    """max |truth[column]| over t >= t0_s (e.g. dipole after a commanded Idle)."""
    return truth_max_abs(ctx, dict(c, t1_s=float(column(ctx["truth"], "t_s")[-1])))


@metric
def telemetry_transition_time(ctx, c):
    """Simulation time of the first change of telemetry `column` from value `from` to `to`
    (inf if it never happens). Fails when the column reported fewer than min_samples (default 2) values."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, c["column"])
    ok = ~np.isnan(x)
    t, x = t[ok], require(x[ok], c, c["column"], 2)
    hits = np.nonzero((x[:-1] == c["from"]) & (x[1:] == c["to"]))[0]
    return float(t[hits[0] + 1]) if len(hits) else math.inf


@metric
def telemetry_value_before(ctx, c):
    """Max |value| of telemetry `column` wherever it differs from `expected` before time t1_s
    (0 when it always equals `expected`). Fails when the column reported nothing (fewer than min_samples,
    default 1) before t1_s: a value never reported is not the expected one."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, c["column"])
    m = (t < c["t1_s"]) & ~np.isnan(x)
    require(x[m], c, c["column"], window=(t[0] if len(t) else 0.0, c["t1_s"]))
    bad = x[m][x[m] != c["expected"]]
    return float(np.max(np.abs(bad))) if len(bad) else 0.0


@metric
def telemetry_final(ctx, c):
    """Largest last-reported value among telemetry `columns` (e.g. error counters)."""
    tl = ctx["telemetry"]
    out = 0.0
    if not c["columns"]:
        raise ValueError("telemetry_final: no columns")
    for col in c["columns"]:
        x = column(tl, col)
        x = x[~np.isnan(x)]
        if len(x) == 0:
            raise KeyError(f"telemetry column {col} never reported")
        out = max(out, float(x[-1]))
    return out


@metric
def telemetry_seq_gaps(ctx, c):
    """Frames lost according to the telemetry sequence counters (8-bit, wrapping): the sum over consecutive
    reports of (step mod 256) - 1. A repeated value (step 0: a stalled counter or a frame seen twice) counts
    as one error, never as -1 (which would cancel a real loss). Fails when a counter reported fewer than
    min_samples (default 2) values: a counter that never reports has lost everything, not nothing."""
    tl = ctx["telemetry"]
    lost = 0
    if not c["columns"]:
        raise ValueError("telemetry_seq_gaps: no columns")
    for col in c["columns"]:
        x = column(tl, col)
        x = require(x[~np.isnan(x)], c, col, 2).astype(int)
        d = np.diff(x) % 256
        lost += int(np.sum(d[d > 0] - 1)) + int(np.count_nonzero(d == 0))
    return float(lost)


@metric
def telemetry_rows_where(ctx, c):
    """Telemetry rows inside [from_s, until_s] on which every column of `where` ({column: value or [values]}) is
    reported with that value, e.g. the OBC_MTA frames with MTA_ZERO_CMD = 1 (C.MGTZ) among the law's own frames.
    Fails (require) when the first `where` column reported nothing in the window: no frames is not zero frames."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    w = c["where"]
    if not w:
        raise ValueError("telemetry_rows_where: no where columns")
    m = time_mask(c, t)
    first = column(tl, next(iter(w)))
    require(first[m & ~np.isnan(first)], c, next(iter(w)), window=(c.get("from_s", "start"), c.get("until_s", "end")))
    for col, v in w.items():
        x = column(tl, col)
        m &= np.isin(np.nan_to_num(x, nan=-1e300), v if isinstance(v, list) else [v])
    return float(np.count_nonzero(m))


@metric
def telemetry_count_changes(ctx, c):
    """How many times telemetry `column` changes value within [t0, t1] (e.g. hysteresis cycles). Fails with
    fewer than min_samples (default 2) reports in the window."""
    tl = ctx["telemetry"]
    t, x = column(tl, "t_s"), column(tl, c["column"])
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1] if len(t) else 0.0)
    ok = ~np.isnan(x) & in_window(t, t0, t1)
    x = require(x[ok], c, c["column"], 2, window=(t0, t1))  # fewer than 2 reports cannot show a change
    return float(np.count_nonzero(np.diff(x) != 0)) if len(x) > 1 else 0.0


@metric
def dead_nodes(ctx, c):
    """Number of flight nodes the run declared dead. Fails when run.json lists no node (nothing to judge)."""
    nodes = ctx["run"]["nodes"]
    if not nodes:
        raise ValueError("run.json lists no flight node")
    return float(sum(1 for n in nodes if n["dead"]))


@metric
def node_dead_at(ctx, c):
    """Simulation time at which node `node` was declared dead (inf if never)."""
    for n in ctx["run"]["nodes"]:
        if n["name"] == c["node"]:
            return n["dead_at_s"] if n["dead"] else math.inf
    raise KeyError(f"node {c['node']} not in run")


@metric
def sim_time(ctx, c):
    """Simulated seconds the run lasted (run.json sim_seconds)."""
    return float(ctx["run"]["sim_seconds"])


@metric
def run_value(ctx, c):
    """A number from run.json at the dotted `path` (e.g. integrator.halvings_refused, sim.bad_frames)."""
    v = ctx["run"]
    for k in c["path"].split("."):
        if not isinstance(v, dict) or k not in v:
            raise KeyError(f"run.json has no {c['path']}")
        v = v[k]
    if not isinstance(v, (int, float)):
        raise ValueError(f"run.json {c['path']} is {v!r}, not a number")
    return float(v)


@metric
def run_transport(ctx, c):
    """The transport the run used (run.json "transport": "inproc", "socketcan:vcan0", ...), a string for a
    criterion {"op": "==", "limit": "inproc"}: a run that fell back to another bus than the one meant fails."""
    v = ctx["run"].get("transport")
    if not isinstance(v, str) or not v:
        raise KeyError("run.json has no transport")
    return v


@metric
def telemetry_value_sequence(ctx, c):
    """The values telemetry `column` took, in order, consecutive repeats merged (e.g. the modes a node went
    through), as a list of numbers (integers where integral). Fails when the column never reported."""
    x = column(ctx["telemetry"], c["column"])
    x = require(x[~np.isnan(x)], c, c["column"])
    first = np.concatenate([[True], x[1:] != x[:-1]]) if len(x) else np.zeros(0, dtype=bool)
    return [int(v) if float(v).is_integer() else float(v) for v in x[first]]
