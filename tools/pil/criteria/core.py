"""The criteria core: the context a metric sees, column access, time windows, held values, the
comparison operators, the metric registry and `evaluate`.

A criterion in a scenario file is {"id", "description", "metric", "limit", ...}; `metric` names a function
registered with @metric (one module per spacecraft area registers its own: generic, hessi, gro_sim, gro_obc,
gro_attdet), which returns the measured figure; the comparison `op` (default "<=") decides.

A metric is called as f(ctx, c): c is the criterion's dict, ctx the run (see context()).
"""
import math

import numpy as np

METRICS = {}


def metric(fn):
    """Registers `fn` as the metric named fn.__name__ (what a criterion's "metric" says). A name registered
    twice is an error, so two area modules cannot silently shadow each other."""
    name = fn.__name__
    if name in METRICS and METRICS[name] is not fn:
        raise ValueError(f"metric {name} registered twice ({METRICS[name].__module__} and {fn.__module__})")
    METRICS[name] = fn
    return fn


def context(truth, telemetry, run, scenario, truncated=False):
    """What every metric sees: truth.csv and telemetry.csv as {column: numpy array} (tools/pil/icd.py
    read_csv_columns), the run record (run.json), the scenario, its spacecraft, and whether the run was
    shorter than the scenario (criteria with needs_full_run are then skipped)."""
    return {"truth": truth, "telemetry": telemetry, "run": run, "truncated": truncated,
            "spacecraft": scenario.get("spacecraft", "hessi"), "scenario": scenario}


# ----------------------------------------------------------------------------- columns and windows
def column(data, name):
    """Column `name` of a truth or telemetry table as a float array (KeyError naming it if absent)."""
    if name not in data:
        raise KeyError(f"column {name} not in data")
    return np.asarray(data[name], dtype=float)


def in_window(t, t0, t1):
    """Mask of the times t in [t0, t1]."""
    t = np.asarray(t)
    return (t >= t0) & (t <= t1)


def mode_entry_time(ctx, mode, nth=0):
    """Simulation time at which TLM_A.MODE first (nth) becomes `mode` (inf if never). Uses the run
    record's mode_log (every TLM_A change, exact even when bus.log is decimated) when present."""
    ml = ctx.get("run", {}).get("mode_log")
    if ml:
        n = 0
        for i, e in enumerate(ml):
            if e["mode"] == mode and (i == 0 or ml[i - 1]["mode"] != mode):
                if n == nth:
                    return float(e["t_s"])
                n += 1
        return math.inf
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, "TLM_A.MODE")
    ok = ~np.isnan(x)
    t, x = t[ok], x[ok]
    entries = np.nonzero((x == mode) & np.concatenate([[True], x[:-1] != mode]))[0]
    return float(t[entries[nth]]) if 0 <= nth < len(entries) else math.inf


def window_start(ctx, c, default=0.0):
    """Window start: t0_s, or {"t0_after_mode": {"mode": m, "offset_s": x}} = entry of mode m + x."""
    if "t0_after_mode" in c:
        a = c["t0_after_mode"]
        return mode_entry_time(ctx, a["mode"], a.get("nth", 0)) + a.get("offset_s", 0.0)
    return c.get("t0_s", default)


def window_end(ctx, c, default):
    """Window end: t1_s, or {"t1_after_mode": {"mode": m, "offset_s": x}} = entry of mode m + x."""
    if "t1_after_mode" in c:
        a = c["t1_after_mode"]
        return mode_entry_time(ctx, a["mode"], a.get("nth", 0)) + a.get("offset_s", 0.0)
    return c.get("t1_s", default)


def time_mask(c, t):
    """Mask of times inside [from_s, until_s] (both optional), outside every [a, b] of `exclude`."""
    ok = np.ones(len(t), dtype=bool)
    if "from_s" in c:
        ok &= t >= c["from_s"]
    if "until_s" in c:
        ok &= t <= c["until_s"]
    for a, b in c.get("exclude", []):
        ok &= ~((t >= a) & (t <= b))
    return ok


def held(t_src, x_src, t):
    """Sample-and-hold of the series (t_src, x_src) at times t (NaN before its first sample)."""
    ok = ~np.isnan(x_src)
    ts, xs = np.asarray(t_src)[ok], np.asarray(x_src)[ok]
    i = np.searchsorted(ts, t, side="right") - 1
    out = np.full(len(t), np.nan)
    good = i >= 0
    out[good] = xs[i[good]]
    return out


def require(values, c, what, default_min=1, window=None):
    """The samples a metric judges, checked before it judges them: raises ValueError (so evaluate() fails the
    criterion with the message as its note) when there are none ("<what>: 0 samples in [t0, t1]", with
    `window` = (t0, t1)), when any is NaN ("<what>: 3 NaN samples in the window") or when there are fewer
    than the criterion's `min_samples` (default `default_min`; "<what>: 12 samples, fewer than min_samples
    100"). Counts rows (the first axis) of a 2-D array. Returns the values as a float array. A metric that
    counts events (errors == 0) calls it on what it counts over, so no data cannot read as no errors."""
    v = np.asarray(values, dtype=float)
    n = int(v.shape[0]) if v.ndim else 1
    if n == 0:
        raise ValueError(f"{what}: 0 samples" + (f" in [{window[0]}, {window[1]}]" if window is not None else ""))
    bad = int(np.count_nonzero(np.isnan(v)))
    if bad:
        raise ValueError(f"{what}: {bad} NaN samples in the window")
    need = c.get("min_samples", default_min)
    if n < need:
        raise ValueError(f"{what}: {n} samples, fewer than min_samples {need}")
    return v


def stat(e, c, what="samples"):
    """max |e| (c["stat"] "max", the default) or the rms of e; raises (require) on no samples, on a NaN
    sample and on fewer than the criterion's min_samples values."""
    e = require(e, c, what)
    return float(np.max(np.abs(e))) if c.get("stat", "max") == "max" else float(np.sqrt(np.mean(e * e)))


# ----------------------------------------------------------------------------- judging
OPS = {
    "<=": lambda m, l: m <= l,
    "<": lambda m, l: m < l,
    ">=": lambda m, l: m >= l,
    ">": lambda m, l: m > l,
    "==": lambda m, l: m == l,
    "starts_with": lambda m, l: list(m[:len(l)]) == list(l),
    "ends_with": lambda m, l: len(m) >= len(l) and list(m[len(m) - len(l):]) == list(l),
    "in": lambda m, l: l[0] <= m <= l[1],
}


def evaluate(criteria, ctx):
    """Returns the summary's criteria list [{id, description, measured, limit, pass}]."""
    out = []
    for c in criteria:
        entry = {"id": c["id"], "description": c["description"], "limit": c["limit"],
                 "op": c.get("op", "<="), "units": c.get("units", "")}
        needs = c.get("needs_full_run", False)
        if needs and ctx.get("truncated"):
            entry.update(measured=None, passed=None, note="not evaluated: run shorter than the scenario")
            entry["pass"] = None
            out.append(entry)
            continue
        try:
            measured = METRICS[c["metric"]](ctx, c)
            if measured is None or (isinstance(measured, (float, np.floating)) and math.isnan(measured)):
                # a NaN compares false with every limit, but is no measurement: say so
                measured, ok = None, False
                entry["note"] = "could not evaluate: the metric gave no value (NaN)"
            else:
                ok = bool(OPS[entry["op"]](measured, c["limit"]))
        except (KeyError, IndexError, ValueError, TypeError) as e:
            measured, ok = None, False
            entry["note"] = f"could not evaluate: {e}"
        if isinstance(measured, (list, str)) or measured is None:
            entry["measured"] = measured
        else:
            entry["measured"] = None if math.isnan(measured) else (measured if math.isfinite(measured) else str(measured))
        entry["pass"] = ok
        out.append(entry)
    return out
