"""Metrics on truth, telemetry and the run record that either spacecraft uses: extremes and settling of truth
columns over windows, telemetry conditions, transitions, final counters, sequence gaps, nodes, run values."""
import math

import numpy as np

from .core import column, held, in_window, metric, window_end, window_start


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
    vals = [np.nanmax(np.abs(column(tr, col)[m])) for col in c["columns"]]
    return max(vals) * c.get("scale", 1.0)


@metric
def truth_min(ctx, c):
    """min truth[column] over [t0, t1] (defaults: whole run)."""
    tr, m = truth_window(ctx, c)
    return min(float(np.nanmin(column(tr, col)[m])) for col in c["columns"])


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
    return max(float(np.nanmax(np.abs(column(tr, col)[m]))) for col in c["columns"]) * c.get("scale", 1.0)


@metric
def telemetry_time_where(ctx, c):
    """Seconds of the run (telemetry sample-and-hold on the truth time grid) during which every
    telemetry column in `while` ({column: value}) has that value and every truth column in
    `truth_while` has its value."""
    tr, tl = ctx["truth"], ctx["telemetry"]
    t = column(tr, "t_s")
    tt = column(tl, "t_s")
    cond = np.ones(len(t), dtype=bool)
    for col, val in c["while"].items():
        cond &= held(tt, column(tl, col), t) == val
    for col, val in c.get("truth_while", {}).items():
        cond &= column(tr, col) == val
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return float(np.count_nonzero(cond & in_window(t, window_start(ctx, c), window_end(ctx, c, t[-1]))) * dt)


@metric
def truth_max_abs_error(ctx, c):
    """max |truth[column] - target| over [t0, t1]."""
    tr, m = truth_window(ctx, c)
    return float(np.nanmax(np.abs(column(tr, c["column"])[m] - c["target"]))) * c.get("scale", 1.0)


@metric
def truth_first_time_below(ctx, c):
    """First time after which |truth[column]|*scale stays below `threshold` to the end of the
    window; inf if it never settles."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    x = np.abs(column(tr, c["column"])) * c.get("scale", 1.0)
    t1 = window_end(ctx, c, t[-1])
    m = t <= t1
    t, x = t[m], x[m]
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
    (inf if it never happens)."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, c["column"])
    ok = ~np.isnan(x)
    t, x = t[ok], x[ok]
    hits = np.nonzero((x[:-1] == c["from"]) & (x[1:] == c["to"]))[0]
    return float(t[hits[0] + 1]) if len(hits) else math.inf


@metric
def telemetry_value_before(ctx, c):
    """Max |value| of telemetry `column` wherever it differs from `expected` before time t1_s
    (0 when it always equals `expected`)."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, c["column"])
    m = (t < c["t1_s"]) & ~np.isnan(x)
    bad = x[m][x[m] != c["expected"]]
    return float(np.max(np.abs(bad))) if len(bad) else 0.0


@metric
def telemetry_final(ctx, c):
    """Largest last-reported value among telemetry `columns` (e.g. error counters)."""
    tl = ctx["telemetry"]
    out = 0.0
    for col in c["columns"]:
        x = column(tl, col)
        x = x[~np.isnan(x)]
        if len(x) == 0:
            raise KeyError(f"telemetry column {col} never reported")
        out = max(out, float(x[-1]))
    return out


@metric
def telemetry_seq_gaps(ctx, c):
    """Frames lost according to the telemetry sequence counters (8-bit, wrapping)."""
    tl = ctx["telemetry"]
    lost = 0
    for col in c["columns"]:
        x = column(tl, col)
        x = x[~np.isnan(x)].astype(int)
        d = np.diff(x) % 256
        lost += int(np.sum(d - 1))
    return float(lost)


@metric
def telemetry_count_changes(ctx, c):
    """How many times telemetry `column` changes value within [t0, t1] (e.g. hysteresis cycles)."""
    tl = ctx["telemetry"]
    t, x = column(tl, "t_s"), column(tl, c["column"])
    ok = ~np.isnan(x) & in_window(t, window_start(ctx, c), window_end(ctx, c, t[-1] if len(t) else 0.0))
    x = x[ok]
    return float(np.count_nonzero(np.diff(x) != 0)) if len(x) > 1 else 0.0


@metric
def dead_nodes(ctx, c):
    """Number of flight nodes the run declared dead."""
    return float(sum(1 for n in ctx["run"]["nodes"] if n["dead"]))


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
    return float(v)
