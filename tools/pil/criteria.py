"""Pass/fail criteria of a scenario, evaluated on simulator truth (truth.csv), on the run record
(run.json) and, for mode sequences and counters, on decoded telemetry (telemetry.csv).

Each criterion in a scenario file is {"id", "description", "metric", "limit", ...}; `metric` names
a function below, which returns the measured figure; the comparison `op` (default "<=") decides.
"""
import math
import os

import numpy as np

RAD2DEG = 180.0 / math.pi


def _window(t, t0, t1):
    t = np.asarray(t)
    return (t >= t0) & (t <= t1)


def _col(data, name):
    if name not in data:
        raise KeyError(f"column {name} not in data")
    return np.asarray(data[name], dtype=float)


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
    t = _col(tl, "t_s")
    x = _col(tl, "TLM_A.MODE")
    ok = ~np.isnan(x)
    t, x = t[ok], x[ok]
    n = 0
    for i in range(len(x)):
        if x[i] == mode and (i == 0 or x[i - 1] != mode):
            if n == nth:
                return float(t[i])
            n += 1
    return math.inf


def _t0(ctx, c, default=0.0):
    """Window start: t0_s, or {"t0_after_mode": {"mode": m, "offset_s": x}} = entry of mode m + x."""
    if "t0_after_mode" in c:
        a = c["t0_after_mode"]
        return mode_entry_time(ctx, a["mode"], a.get("nth", 0)) + a.get("offset_s", 0.0)
    return c.get("t0_s", default)


def _t1(ctx, c, default):
    """Window end: t1_s, or {"t1_after_mode": {"mode": m, "offset_s": x}} = entry of mode m + x."""
    if "t1_after_mode" in c:
        a = c["t1_after_mode"]
        return mode_entry_time(ctx, a["mode"], a.get("nth", 0)) + a.get("offset_s", 0.0)
    return c.get("t1_s", default)


def _held(t_src, x_src, t):
    """Sample-and-hold of the series (t_src, x_src) at times t (NaN before its first sample)."""
    ok = ~np.isnan(x_src)
    ts, xs = np.asarray(t_src)[ok], np.asarray(x_src)[ok]
    i = np.searchsorted(ts, t, side="right") - 1
    out = np.full(len(t), np.nan)
    good = i >= 0
    out[good] = xs[i[good]]
    return out


# ----------------------------------------------------------------------------- metrics

def truth_max_abs(ctx, c):
    """max |truth[column]| * scale over [t0, t1] (defaults: whole run)."""
    tr = ctx["truth"]
    t = _col(tr, "t_s")
    t0, t1 = _t0(ctx, c), _t1(ctx, c, t[-1])
    m = _window(t, t0, t1)
    if c.get("sunlit_only"):
        m &= _col(tr, "sunlit") > 0.5
    if not np.any(m):
        raise ValueError(f"empty window [{t0}, {t1}]")
    vals = [np.nanmax(np.abs(_col(tr, col)[m])) for col in c["columns"]]
    return max(vals) * c.get("scale", 1.0)


def _truth_window(ctx, c):
    """(truth, mask of its rows in [t0, t1]); raises on an empty window."""
    tr = ctx["truth"]
    t = _col(tr, "t_s")
    m = _window(t, _t0(ctx, c), _t1(ctx, c, t[-1]))
    if not np.any(m):
        raise ValueError("empty window")
    return tr, m


def truth_min(ctx, c):
    """min truth[column] over [t0, t1] (defaults: whole run)."""
    tr, m = _truth_window(ctx, c)
    return min(float(np.nanmin(_col(tr, col)[m])) for col in c["columns"])


def truth_max_abs_while_telemetry(ctx, c):
    """max |truth[columns]| over the truth samples at which every telemetry column in `while`
    ({column: value}) has held that value (sample-and-hold of the decoded telemetry) for at least
    `guard_s` (default 0.25 s: the command of a tick acts from the next tick) within [t0, t1].
    Raises when the condition holds for less than `min_s` (default 1 s) in all, so an absent
    condition cannot pass by default. E.g. no rod current while both Sun presence flags are 0."""
    tr, tl = ctx["truth"], ctx["telemetry"]
    t = _col(tr, "t_s")
    guard = c.get("guard_s", 0.25)
    tt = _col(tl, "t_s")
    cond = np.ones(len(t), dtype=bool)
    cond_late = np.ones(len(t), dtype=bool)
    for col, val in c["while"].items():
        x = _col(tl, col)
        cond &= _held(tt, x, t) == val
        cond_late &= _held(tt, x, t - guard) == val
    m = _window(t, _t0(ctx, c), _t1(ctx, c, t[-1])) & cond & cond_late
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    if np.count_nonzero(m) * dt < c.get("min_s", 1.0):
        raise ValueError(f"condition {c['while']} held for only {np.count_nonzero(m) * dt:.1f} s")
    ctx.setdefault("notes", []).append(f"{c['while']} held {np.count_nonzero(m) * dt:.0f} s")
    return max(float(np.nanmax(np.abs(_col(tr, col)[m]))) for col in c["columns"]) * c.get("scale", 1.0)


def telemetry_time_where(ctx, c):
    """Seconds of the run (telemetry sample-and-hold on the truth time grid) during which every
    telemetry column in `while` ({column: value}) has that value and every truth column in
    `truth_while` has its value."""
    tr, tl = ctx["truth"], ctx["telemetry"]
    t = _col(tr, "t_s")
    tt = _col(tl, "t_s")
    cond = np.ones(len(t), dtype=bool)
    for col, val in c["while"].items():
        cond &= _held(tt, _col(tl, col), t) == val
    for col, val in c.get("truth_while", {}).items():
        cond &= _col(tr, col) == val
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return float(np.count_nonzero(cond & _window(t, _t0(ctx, c), _t1(ctx, c, t[-1]))) * dt)


def truth_max_abs_error(ctx, c):
    """max |truth[column] - target| over [t0, t1]."""
    tr, m = _truth_window(ctx, c)
    return float(np.nanmax(np.abs(_col(tr, c["column"])[m] - c["target"]))) * c.get("scale", 1.0)


def truth_first_time_below(ctx, c):
    """First time after which |truth[column]|*scale stays below `threshold` to the end of the
    window; inf if it never settles."""
    tr = ctx["truth"]
    t = _col(tr, "t_s")
    x = np.abs(_col(tr, c["column"])) * c.get("scale", 1.0)
    t1 = _t1(ctx, c, t[-1])
    m = t <= t1
    t, x = t[m], x[m]
    above = np.nonzero(x >= c["threshold"])[0]
    if len(above) == 0:
        return float(t[0])
    if above[-1] == len(t) - 1:
        return math.inf
    return float(t[above[-1] + 1])


def telemetry_transition_time(ctx, c):
    """Simulation time of the first change of telemetry `column` from value `from` to `to`
    (inf if it never happens)."""
    tl = ctx["telemetry"]
    t = _col(tl, "t_s")
    x = _col(tl, c["column"])
    ok = ~np.isnan(x)
    t, x = t[ok], x[ok]
    for i in range(1, len(x)):
        if x[i - 1] == c["from"] and x[i] == c["to"]:
            return float(t[i])
    return math.inf


def telemetry_value_before(ctx, c):
    """Max |value| of telemetry `column` wherever it differs from `expected` before time t1_s
    (0 when it always equals `expected`)."""
    tl = ctx["telemetry"]
    t = _col(tl, "t_s")
    x = _col(tl, c["column"])
    m = (t < c["t1_s"]) & ~np.isnan(x)
    bad = x[m][x[m] != c["expected"]]
    return float(np.max(np.abs(bad))) if len(bad) else 0.0


def telemetry_final(ctx, c):
    """Largest last-reported value among telemetry `columns` (e.g. error counters)."""
    tl = ctx["telemetry"]
    out = 0.0
    for col in c["columns"]:
        x = _col(tl, col)
        x = x[~np.isnan(x)]
        if len(x) == 0:
            raise KeyError(f"telemetry column {col} never reported")
        out = max(out, float(x[-1]))
    return out


def telemetry_seq_gaps(ctx, c):
    """Frames lost according to the telemetry sequence counters (8-bit, wrapping)."""
    tl = ctx["telemetry"]
    lost = 0
    for col in c["columns"]:
        x = _col(tl, col)
        x = x[~np.isnan(x)].astype(int)
        d = np.diff(x) % 256
        lost += int(np.sum(d - 1))
    return float(lost)


def telemetry_ack_status(ctx, c):
    """CMD_ACK status of the n-th (default first) acknowledgement of command `cmd` (a DBC name);
    -1 if it was never acknowledged. 0 = ACCEPTED, 2 = OUT_OF_RANGE, ... (hessi.dbc VAL_)."""
    from . import icd
    cid = icd.resolve_command(icd.load(ctx.get("spacecraft", "hessi")), c["cmd"])
    tl = ctx["telemetry"]
    ids = _col(tl, "ACK.ID")
    st = _col(tl, "ACK.STATUS")
    hits = [s for i, s in zip(ids, st) if i == cid]
    n = c.get("nth", 0)
    return float(hits[n]) if len(hits) > n else -1.0


def telemetry_acks_expected(ctx, c):
    """Number of expected acknowledgements ({seq, cmd, status} in `expect`) that are missing or
    carry another status; each expected command is matched by its CMD_SEQ and command id."""
    from . import icd
    db = icd.load(ctx.get("spacecraft", "hessi"))
    tl = ctx["telemetry"]
    seqs, ids, st = _col(tl, "ACK.SEQ"), _col(tl, "ACK.ID"), _col(tl, "ACK.STATUS")
    ok = ~np.isnan(seqs)
    got = {}
    for q, i, s in zip(seqs[ok], ids[ok], st[ok]):
        got.setdefault((int(q), int(i)), []).append(int(s))
    bad = []
    for e in c["expect"]:
        cid = icd.resolve_command(db, e["cmd"])
        seen = got.get((int(e["seq"]), cid), [])
        if e["status"] not in seen:
            bad.append(f"{e['cmd']}#{e['seq']}: {seen or 'no ack'} (want {e['status']})")
    if bad:
        ctx.setdefault("notes", []).extend(bad)
        print("  ack mismatches: " + "; ".join(bad[:10]) + (" ..." if len(bad) > 10 else ""))
    return float(len(bad))


def telemetry_params_equal(ctx, c):
    """Number of telemetry parameters P.<NAME> whose last reported value differs from `expect`
    ({column: value}) by more than rel_tol * |value| + abs_tol (or was never reported)."""
    tl = ctx["telemetry"]
    rel, ab = c.get("rel_tol", 1e-6), c.get("abs_tol", 0.0)
    bad = []
    for col, want in c["expect"].items():
        x = _col(tl, col) if col in tl else np.zeros(0)
        x = x[~np.isnan(x)]
        if len(x) == 0 or abs(x[-1] - want) > rel * abs(want) + ab:
            bad.append(f"{col} = {x[-1] if len(x) else 'never reported'} (want {want})")
    if bad:
        print("  parameter mismatches: " + "; ".join(bad))
    return float(len(bad))


def telemetry_count_changes(ctx, c):
    """How many times telemetry `column` changes value within [t0, t1] (e.g. hysteresis cycles)."""
    tl = ctx["telemetry"]
    t, x = _col(tl, "t_s"), _col(tl, c["column"])
    ok = ~np.isnan(x) & _window(t, _t0(ctx, c), _t1(ctx, c, t[-1] if len(t) else 0.0))
    x = x[ok]
    return float(np.count_nonzero(np.diff(x) != 0)) if len(x) > 1 else 0.0


def truth_max_abs_after(ctx, c):
    """max |truth[column]| over t >= t0_s (e.g. dipole after a commanded Idle)."""
    return truth_max_abs(ctx, dict(c, t1_s=float(_col(ctx["truth"], "t_s")[-1])))


def telemetry_mode_sequence(ctx, c):
    """The modes in the order telemetry shows them (consecutive repeats merged), as a list."""
    ml = ctx.get("run", {}).get("mode_log")
    if ml:
        seq = []
        for e in ml:
            if not seq or seq[-1] != e["mode"]:
                seq.append(int(e["mode"]))
        return seq
    x = _col(ctx["telemetry"], "TLM_A.MODE")
    x = x[~np.isnan(x)].astype(int)
    seq = [int(x[0])] if len(x) else []
    for v in x[1:]:
        if v != seq[-1]:
            seq.append(int(v))
    return seq


def telemetry_mode_entry(ctx, c):
    """Simulation time of the first entry into mode `mode` (inf if never)."""
    return mode_entry_time(ctx, c["mode"], c.get("nth", 0))


def telemetry_value_at_mode_entry(ctx, c):
    """Value of telemetry `column` on the first row at or after the entry into mode `mode`."""
    te = mode_entry_time(ctx, c["mode"], c.get("nth", 0))
    tl = ctx["telemetry"]
    t = _col(tl, "t_s")
    x = _col(tl, c["column"])
    idx = np.nonzero((t >= te) & ~np.isnan(x))[0]
    if not math.isfinite(te) or len(idx) == 0:
        raise ValueError(f"mode {c['mode']} never entered")
    return float(x[idx[0]])


def truth_spin_phase_drift(ctx, c):
    """HESSI-3.2-R4 spin-rate stability (digest S-05): the largest |integral over 10 revolutions of
    (w_z(t) - w_z(t0)) dt| over windows [t0, t0 + 10*2*pi/NORM_SPIN_COM] that start every truth sample
    after the window start and lie wholly in sunlight; arcsec."""
    tr = ctx["truth"]
    t = _col(tr, "t_s")
    wz = _col(tr, "wz")
    lit = _col(tr, "sunlit") if "sunlit" in tr else np.ones_like(t)
    T = c.get("revs", 10) * 2 * math.pi / c.get("omega_s", 1.57)
    t0, t1 = _t0(ctx, c), _t1(ctx, c, t[-1])
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (wz[1:] + wz[:-1]) * np.diff(t))])
    worst, n = 0.0, 0
    for i in np.nonzero((t >= t0) & (t + T <= t1))[0]:
        j = np.searchsorted(t, t[i] + T)
        if j >= len(t) or not np.all(lit[i:j + 1] > 0.5):
            continue
        drift = abs((cum[j] - cum[i]) - wz[i] * (t[j] - t[i]))
        worst = max(worst, drift)
        n += 1
    if n == 0:
        raise ValueError("no 10-revolution window wholly in sunlight")
    return worst * 180.0 / math.pi * 3600.0


def time_in_final_mode(ctx, c):
    """Seconds spent in `mode` from its last entry to the end of the run (0 if the run does not end
    in it)."""
    seq_t = ctx.get("run", {}).get("mode_log") or []
    if not seq_t or seq_t[-1]["mode"] != c["mode"]:
        return 0.0
    i = len(seq_t) - 1
    while i > 0 and seq_t[i - 1]["mode"] == c["mode"]:
        i -= 1
    return float(ctx["run"]["sim_seconds"] - seq_t[i]["t_s"])


def dead_nodes(ctx, c):
    return float(sum(1 for n in ctx["run"]["nodes"] if n["dead"]))


def node_dead_at(ctx, c):
    """Simulation time at which node `node` was declared dead (inf if never)."""
    for n in ctx["run"]["nodes"]:
        if n["name"] == c["node"]:
            return n["dead_at_s"] if n["dead"] else math.inf
    raise KeyError(f"node {c['node']} not in run")


def sim_time(ctx, c):
    return float(ctx["run"]["sim_seconds"])


# ----------------------------------------------------------------------------- GRO: decoded counts vs truth
# Each metric below compares the sensor registers decoded from bus.log (telemetry.csv, engineering units of
# fsw/icd/gro.dbc) with simulator truth (truth.csv) at the same simulation time. They need truth at every
# tick (truth_period_s = the 128-ms tick). The geometry (mounting matrices, LSBs, the aberration formula) is
# written here from the seed (App. A, Sec 1.2.1, Eq 2-12) and gro.dbc, independently of the simulator code.

GRO_TICK_S = 0.128
ARCSEC = math.pi / 648000.0
GRO_IRU_LSB_RAD = {0: 0.8 * ARCSEC, 1: 0.05 * ARCSEC}        # high (0) / low (1) range, seed Sec 1.2.1.2
GRO_IRU_AXIS = [0, 0, 1, 1, 2, 2]                              # ch1..6 = XA, XB, YA, YB, ZA, ZB (App. A.7)
GRO_IRU_GYRO = [0, 2, 1, 2, 0, 1]                              # Table 5-1
_R2 = math.sqrt(0.5)
GRO_FSS_MOUNT = [np.array([[0.0, 1.0, 0.0], [-math.sin(math.radians(60)), 0.0, math.cos(math.radians(60))],
                           [math.cos(math.radians(60)), 0.0, math.sin(math.radians(60))]]),
                 np.array([[0.0, 1.0, 0.0], [math.sin(math.radians(2)), 0.0, math.cos(math.radians(2))],
                           [math.cos(math.radians(2)), 0.0, -math.sin(math.radians(2))]])]   # App. A.9
GRO_FHST_MOUNT = [np.array([[-_R2, -_R2, 0.0], [0.0, 0.0, 1.0], [-_R2, _R2, 0.0]]),
                  np.array([[-_R2, _R2, 0.0], [0.0, 0.0, -1.0], [-_R2, -_R2, 0.0]])]            # App. A.8
GRO_FHST_KST_RAD = 3.3937e-5                                   # FHSTn_H/V LSB (gro.dbc)
GRO_FHST_COUNT_LIMIT = 2047                                    # 12-bit signed register
GRO_TACH_RAD_PER_COUNT = 2.0 * math.pi / 60.0                  # 60 counts per revolution (gro.dbc)
GRO_SCLK_EPOCH_JD = 2436082.5                                  # 1957-09-01 0h (gro.dbc SCLK)
SPEED_OF_LIGHT = 299792458.0
EARTH_SPEED = 20.49552 * ARCSEC * SPEED_OF_LIGHT               # IAU 1976 constant of aberration (Eq 2-13 magnitude)
OBLIQUITY_J2000 = math.radians(23.4392911)


def _gro_align(ctx, cols):
    """Telemetry rows where every column in `cols` is present, and the truth row index at each of their
    times (truth.csv must hold every tick). Returns (telemetry mask, truth index array)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    tt = _col(tl, "t_s")
    m = np.ones(len(tt), dtype=bool)
    for c in cols:
        m &= ~np.isnan(_col(tl, c))
    if not np.any(m):
        raise ValueError(f"no telemetry rows with {cols}")
    us_tl = np.round(tt[m] * 1e6).astype(np.int64)
    us_tr = np.round(_col(tr, "t_s") * 1e6).astype(np.int64)
    j = np.searchsorted(us_tr, us_tl)
    j = np.clip(j, 0, len(us_tr) - 1)
    ok = us_tr[j] == us_tl
    if not np.all(ok):
        if np.count_nonzero(ok) < 0.9 * len(ok):
            raise ValueError("truth.csv does not hold the telemetry times (set truth_period_s to the tick)")
        idx = np.nonzero(m)[0][~ok]
        m[idx] = False
        j = j[ok]
    return m, j


def _truth_vec(tr, names, j):
    return np.stack([_col(tr, n)[j] for n in names], axis=1)


def _quat_rotate_inv(q, v):
    """v_b = conj(q_ib) v_i for rows of q = (w, x, y, z) and v (N x 3)."""
    w, e = q[:, :1], -q[:, 1:]
    t = 2.0 * np.cross(e, v)
    return v + w * t + np.cross(e, t)


def _gro_iru_increments(ctx, c):
    """Per IRU channel of the gyros in `gyros` (1..3; default all): (count increments over consecutive ticks
    in one range, the truth angle over each (trapezoid of the body rate on the channel's input axis) in the
    same counts, the LSB in rad, the tick lengths) - the measured and the expected side of a tick."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    chans = ["IRU_A.IRU_CH1", "IRU_A.IRU_CH2", "IRU_A.IRU_CH3", "IRU_A.IRU_CH4", "IRU_B.IRU_CH5", "IRU_B.IRU_CH6"]
    lows = ["IRU_B.IRU_LOW_G1", "IRU_B.IRU_LOW_G2", "IRU_B.IRU_LOW_G3"]
    m, j = _gro_align(ctx, chans + lows)
    t = _col(tl, "t_s")[m]
    w = _truth_vec(tr, ["wx", "wy", "wz"], j)
    dt = np.diff(t)
    consecutive = np.abs(dt - GRO_TICK_S) < 1e-6
    gyros = [g - 1 for g in c.get("gyros", [1, 2, 3])]
    for ch in range(6):
        g = GRO_IRU_GYRO[ch]
        if g not in gyros:
            continue
        N = _col(tl, chans[ch])[m]
        low = _col(tl, lows[g])[m]
        dn = (N[1:] - N[:-1] + 32768.0) % 65536.0 - 32768.0
        ok = consecutive & (low[1:] == low[:-1])
        lsb = np.where(low[1:] > 0.5, GRO_IRU_LSB_RAD[1], GRO_IRU_LSB_RAD[0])
        expect = 0.5 * (w[1:, GRO_IRU_AXIS[ch]] + w[:-1, GRO_IRU_AXIS[ch]]) * dt / lsb
        yield dn[ok], expect[ok], lsb[ok], dt[ok]


def gro_iru_residual(ctx, c):
    """IRU count increment over each tick minus truth (body rate, trapezoid over the tick, on the channel's
    input axis) in counts of the channel's LSB (range from IRU_B.IRU_LOW_Gn), over the channels of `gyros`
    (1..3; default all). With `remove_bias` (default true) each channel's mean residual (its turn-on bias,
    a unit error the OBC calibrates) is removed first. `stat`: max (default) or rms."""
    worst, sq, n = 0.0, 0.0, 0
    for dn, expect, _, _ in _gro_iru_increments(ctx, c):
        r = dn - expect
        if len(r) == 0:
            continue
        if c.get("remove_bias", True):
            r = r - np.mean(r)
        worst = max(worst, float(np.max(np.abs(r))))
        sq += float(np.sum(r * r))
        n += len(r)
    if n == 0:
        raise ValueError("no consecutive IRU samples")
    ctx.setdefault("notes", []).append(f"IRU {n} increments")
    return worst if c.get("stat", "max") == "max" else math.sqrt(sq / n)


def gro_iru_bias(ctx, c):
    """Largest |mean residual| of the IRU count increments (gro_iru_residual without bias removal) over the
    channels of `gyros`, as a rate in arcsec/s: the turn-on bias seen on the bus (the mean of the increments
    telescopes, so quantisation adds at most one count over the whole run)."""
    worst = 0.0
    for dn, expect, lsb, dt in _gro_iru_increments(ctx, c):
        r = (dn - expect) * lsb / dt
        worst = max(worst, abs(float(np.mean(r))) / ARCSEC)
    return worst


def gro_fss_error(ctx, c):
    """FSS head `head` (1, 2): |decoded alpha, beta - truth| (deg) over the samples with FSS_Hn_PRS = 1; truth
    = atan2 of the truth Sun vector (apparent, body) in the App. A.9 head frame. `stat`: max (default) or rms.
    Fails with fewer than `min_samples` (default 100) present samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    h = int(c["head"])
    cols = [f"FSS.FSS_H{h}_ALPHA", f"FSS.FSS_H{h}_BETA", f"FSS.FSS_H{h}_PRS"]
    m, j = _gro_align(ctx, cols)
    prs = _col(tl, cols[2])[m] > 0.5
    if np.count_nonzero(prs) < c.get("min_samples", 100):
        raise ValueError(f"FSS head {h} present in only {np.count_nonzero(prs)} samples")
    s = _truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j)[prs] @ GRO_FSS_MOUNT[h - 1].T
    a_t, b_t = np.arctan2(s[:, 0], s[:, 2]), np.arctan2(s[:, 1], s[:, 2])
    a_m, b_m = np.arctan(_col(tl, cols[0])[m][prs]), np.arctan(_col(tl, cols[1])[m][prs])
    e = np.degrees(np.concatenate([a_m - a_t, b_m - b_t]))
    ctx.setdefault("notes", []).append(f"FSS{h} {np.count_nonzero(prs)} samples")
    return float(np.max(np.abs(e))) if c.get("stat", "max") == "max" else float(np.sqrt(np.mean(e * e)))


def gro_fss_presence_errors(ctx, c):
    """Samples where FSS head `head` reports presence differently from truth: expected present when the
    spacecraft is lit and both truth angles are within half_fov_deg (32) of the boresight; samples within
    margin_deg (default 0.2) of the FOV edge or within guard_s (default 0.3 s) of a truth shadow transition
    are not judged."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    h = int(c["head"])
    m, j = _gro_align(ctx, [f"FSS.FSS_H{h}_PRS"])
    prs = _col(tl, f"FSS.FSS_H{h}_PRS")[m] > 0.5
    s = _truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j) @ GRO_FSS_MOUNT[h - 1].T
    a, b = np.degrees(np.arctan2(s[:, 0], s[:, 2])), np.degrees(np.arctan2(s[:, 1], s[:, 2]))
    half, margin = c.get("half_fov_deg", 32.0), c.get("margin_deg", 0.2)
    inside = (s[:, 2] > 0) & (np.abs(a) <= half - margin) & (np.abs(b) <= half - margin)
    outside = (s[:, 2] <= 0) | (np.abs(a) > half + margin) | (np.abs(b) > half + margin)
    tt = _col(tr, "t_s")
    shadow = _col(tr, "shadow")
    edges = tt[np.nonzero(np.diff(shadow) != 0)[0] + 1]
    t = tt[j]
    near = np.zeros(len(t), dtype=bool)
    for te in edges:
        near |= np.abs(t - te) <= c.get("guard_s", 0.3)
    lit = shadow[j] < 0.5
    expect_on = inside & lit & ~near
    expect_off = (outside | ~lit) & ~near
    return float(np.count_nonzero(expect_on & ~prs) + np.count_nonzero(expect_off & prs))


def gro_tam_error(ctx, c):
    """TAM `unit` (1, 2): |decoded field - truth field in body| (nT, per axis; TAM axes = body) over the samples
    where the truth torquer dipoles are all zero (no coil coupling). `stat`: max (default) or rms."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    cols = [f"TAM{u}.TAM{u}_X", f"TAM{u}.TAM{u}_Y", f"TAM{u}.TAM{u}_Z", f"TAM{u}.TAM{u}_ON"]
    m, j = _gro_align(ctx, cols)
    on = _col(tl, cols[3])[m] > 0.5
    dip = _truth_vec(tr, ["mta_m1", "mta_m2", "mta_m3"], j)
    use = on & np.all(dip == 0.0, axis=1)
    if not np.any(use):
        raise ValueError(f"no TAM{u} sample with zero torquer dipoles")
    meas = np.stack([_col(tl, cc)[m] for cc in cols[:3]], axis=1)[use]
    e = (meas - _truth_vec(tr, ["bx", "by", "bz"], j)[use]) * 1e9
    return float(np.max(np.abs(e))) if c.get("stat", "max") == "max" else float(np.sqrt(np.mean(e * e)))


_STARS = {}


def _star_units():
    """BSC number -> GCI (J2000) unit vector (seed Eq 2-11) from data/stars/bsc5_v6.csv."""
    if not _STARS:
        import csv
        import os
        path = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                            "data", "stars", "bsc5_v6.csv")
        with open(path) as f:
            rows = (line for line in f if not line.startswith("#"))
            for r in csv.DictReader(rows):
                ra, de = math.radians(float(r["ra_deg"])), math.radians(float(r["dec_deg"]))
                _STARS[int(r["hr"])] = (math.cos(de) * math.cos(ra), math.cos(de) * math.sin(ra), math.sin(de))
    return _STARS


def _gro_star_in_tracker(ctx, u, hr, jj, aberration=True):
    """Unit vectors (N x 3) of the catalogue stars `hr` (BSC numbers) in the App. A.8 frame of FHST `u` at
    the truth rows jj: aberrated (Eq 2-12, first order) with the Earth's velocity (Eq 2-13: speed
    c * 20.49552", direction R x W, R = Earth -> Sun, W = J2000 ecliptic pole) plus the truth spacecraft
    velocity unless `aberration` is false, then rotated with the truth attitude."""
    tr = ctx["truth"]
    stars = _star_units()
    u0 = np.array([stars[int(k)] for k in hr])
    if aberration:
        W = np.array([0.0, -math.sin(OBLIQUITY_J2000), math.cos(OBLIQUITY_J2000)])
        R = _truth_vec(tr, ["esun_x", "esun_y", "esun_z"], jj)
        ve = np.cross(R, W)
        ve = EARTH_SPEED * ve / np.linalg.norm(ve, axis=1)[:, None]
        V = ve + _truth_vec(tr, ["v_x", "v_y", "v_z"], jj)
        u0 = u0 + V / SPEED_OF_LIGHT
        u0 = u0 / np.linalg.norm(u0, axis=1)[:, None]
    q = _truth_vec(tr, ["qw", "qx", "qy", "qz"], jj)
    q = q / np.linalg.norm(q, axis=1)[:, None]
    return _quat_rotate_inv(q, u0) @ GRO_FHST_MOUNT[u - 1].T


def gro_fhst_error(ctx, c):
    """FHST `unit` (1, 2): |decoded H, V - the catalogue star's direction in the App. A.8 tracker frame|
    (arcsec) over the samples in track. The star is the one truth says is tracked (fhstN_hr); its catalogue
    direction is aberrated (Eq 2-12, first order) with the Earth's velocity (Eq 2-13: speed c * 20.49552",
    direction R x W, R = Earth -> Sun, W = J2000 ecliptic pole) plus the truth spacecraft velocity, unless
    aberration is false, and rotated with the truth attitude. Samples whose H or V register is clamped at
    +-2047 counts are left out. `stat`: max (default) or rms; fails with fewer than `min_samples` (default 100)
    tracked samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    cols = [f"FHST{u}.FHST{u}_H", f"FHST{u}.FHST{u}_V", f"FHST{u}.FHST{u}_TRACK"]
    m, j = _gro_align(ctx, cols)
    hr = _col(tr, f"fhst{u}_hr")[j]
    # a star in the outer rim of the +-4 deg TFOV reads the clamped +-2047-count register (+-3.98 deg): not judged
    clamp = GRO_FHST_COUNT_LIMIT * GRO_FHST_KST_RAD * (1.0 - 1e-9)
    unclamped = (np.abs(_col(tl, cols[0])[m]) < clamp) & (np.abs(_col(tl, cols[1])[m]) < clamp)
    track = (_col(tl, cols[2])[m] > 0.5) & (hr > 0) & unclamped
    if np.count_nonzero(track) < c.get("min_samples", 100):
        raise ValueError(f"FHST{u} tracked in only {np.count_nonzero(track)} samples")
    jj = j[track]
    s = _gro_star_in_tracker(ctx, u, hr[track], jj, c.get("aberration", True))
    h_t, v_t = np.arctan2(s[:, 1], s[:, 2]), np.arctan2(-s[:, 0], s[:, 2])
    e = np.concatenate([_col(tl, cols[0])[m][track] - h_t, _col(tl, cols[1])[m][track] - v_t]) / ARCSEC
    ctx.setdefault("notes", []).append(f"FHST{u} {np.count_nonzero(track)} samples, {len(set(hr[track]))} stars")
    return float(np.max(np.abs(e))) if c.get("stat", "max") == "max" else float(np.sqrt(np.mean(e * e)))


def gro_fhst_stars(ctx, c):
    """Number of different stars FHST `unit` tracked (truth fhstN_hr while the frame says TRACK)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    m, j = _gro_align(ctx, [f"FHST{u}.FHST{u}_TRACK"])
    hr = _col(tr, f"fhst{u}_hr")[j]
    track = (_col(tl, f"FHST{u}.FHST{u}_TRACK")[m] > 0.5) & (hr > 0)
    return float(len(set(hr[track].astype(int))))


def gro_tach_residual(ctx, c):
    """Wheel tach count increments (mod 4096 -> -2048..2047) minus truth: the wheel angle relative to the body
    over the sample interval (trapezoid on the truth speeds at every tick), in counts of 2 pi / 60 rad; max
    over the four wheels and all consecutive samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = [f"TACH.TACH{i}_COUNT" for i in range(1, 5)]
    m, j = _gro_align(ctx, cols)
    t = _col(tl, "t_s")[m]
    tt = _col(tr, "t_s")
    worst = 0.0
    ok = np.abs(np.diff(t) - 2 * GRO_TICK_S) < 1e-6
    for i in range(4):
        ws = _col(tr, f"ws{i + 1}")
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (ws[1:] + ws[:-1]) * np.diff(tt))])  # angle since t0
        ang = cum[j]
        N = _col(tl, cols[i])[m]
        dn = (N[1:] - N[:-1] + 2048.0) % 4096.0 - 2048.0
        r = (dn - np.diff(ang) / GRO_TACH_RAD_PER_COUNT)[ok]
        worst = max(worst, float(np.max(np.abs(r))))
    return worst


def gro_sclk_error(ctx, c):
    """|SCLK_S + SCLK_FRAC - (seconds from 1957-09-01 0h to the run epoch + simulation time)| (s), max."""
    tl = ctx["telemetry"]
    t = _col(tl, "t_s")
    s, f = _col(tl, "SCLK.SCLK_S"), _col(tl, "SCLK.SCLK_FRAC")
    ok = ~np.isnan(s) & ~np.isnan(f)
    if not np.any(ok):
        raise ValueError("no SCLK frames")
    epoch = (float(ctx["run"]["epoch_jd_tt"]) - GRO_SCLK_EPOCH_JD) * 86400.0
    e = (s[ok] - math.floor(epoch)) + f[ok] - ((epoch - math.floor(epoch)) + t[ok])
    return float(np.max(np.abs(e)))


def gro_eclipse_timing(ctx, c):
    """Largest |time of a Sun-presence transition on the bus - the nearest truth shadow transition of the same
    sense| (s). `sensor`: fss (either head present) or css (any cell count > 0). Raises when the bus shows a
    different number of transitions than truth, or when truth has fewer than `min_transitions` (default 2)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    if c["sensor"] == "fss":
        cols = ["FSS.FSS_H1_PRS", "FSS.FSS_H2_PRS"]
        m, _ = _gro_align(ctx, cols)
        lit = (_col(tl, cols[0])[m] > 0.5) | (_col(tl, cols[1])[m] > 0.5)
    else:
        cols = [f"CSS.CSS{i}_COUNT" for i in range(1, 5)]
        m, _ = _gro_align(ctx, cols)
        lit = np.any(np.stack([_col(tl, cc)[m] for cc in cols], axis=1) > 0, axis=1)
    t = _col(tl, "t_s")[m]
    tt = _col(tr, "t_s")
    sh = _col(tr, "shadow")
    tr_edges = [(tt[i + 1], sh[i + 1] > 0.5) for i in np.nonzero(np.diff(sh) != 0)[0]]
    bus_edges = [(t[i + 1], not lit[i + 1]) for i in np.nonzero(np.diff(lit.astype(int)) != 0)[0]]
    if len(tr_edges) < c.get("min_transitions", 2):
        raise ValueError(f"truth has {len(tr_edges)} shadow transitions")
    if len(bus_edges) != len(tr_edges):
        raise ValueError(f"bus shows {len(bus_edges)} presence transitions, truth {len(tr_edges)} shadow transitions")
    worst = 0.0
    for (te, into), (tb, into_b) in zip(tr_edges, bus_edges):
        if into != into_b:
            raise ValueError(f"transition sense differs at t = {te:.3f} s")
        worst = max(worst, abs(tb - te))
    ctx.setdefault("notes", []).append(f"{len(tr_edges)} shadow transitions")
    return worst


def run_value(ctx, c):
    """A number from run.json at the dotted `path` (e.g. integrator.halvings_refused, sim.bad_frames)."""
    v = ctx["run"]
    for k in c["path"].split("."):
        if not isinstance(v, dict) or k not in v:
            raise KeyError(f"run.json has no {c['path']}")
        v = v[k]
    return float(v)


# ----------------------------------------------------------------------------- GRO OBC ground commands
def _gro_acks(ctx):
    """OBC_CMD_ACK frames in telemetry order: [(t, seq, opcode, status, value_bits)]."""
    tl = ctx["telemetry"]
    t, q = _col(tl, "t_s"), _col(tl, "OBC_CMD_ACK.ACK_SEQ")
    op, st, val = (_col(tl, f"OBC_CMD_ACK.ACK_{k}") for k in ("OPCODE", "STATUS", "VALUE"))
    ok = ~np.isnan(q)
    return [(float(a), int(b), int(c), int(d), int(e)) for a, b, c, d, e in zip(t[ok], q[ok], op[ok], st[ok], val[ok])]


def gro_obc_acks_expected(ctx, c):
    """Number of expected GRO OBC acknowledgements (`expect`: [{seq, opcode, status, value_bits, t_s, req}],
    `n_expected` of them) that are missing or carry another status or ACK_VALUE. The acks are matched in
    order: each expected one with the next OBC_CMD_ACK of the same CMD_SEQ and opcode (and, with t_s, sent
    in that tick), so the 8-bit sequence numbers may wrap. With `only` (a tag such as "R5") only the
    expected acks carrying that tag in `req` are counted; without `expect` the list of the scenario's
    first gro_obc_acks_expected criterion that has one is used."""
    expect = c.get("expect")
    n = c.get("n_expected")
    if expect is None:
        ref = next((x for x in ctx.get("scenario", {}).get("criteria", [])
                    if x.get("metric") == "gro_obc_acks_expected" and "expect" in x), None)
        if ref is None:
            raise KeyError("no expected acknowledgements in the scenario")
        expect, n = ref["expect"], ref.get("n_expected")
    if n is not None and n != len(expect):
        raise ValueError(f"{len(expect)} expected acks listed, n_expected says {n}")
    got = _gro_acks(ctx)
    pos, bad = 0, []
    for e in expect:
        j = pos
        while j < len(got) and not (got[j][1] == e["seq"] and got[j][2] == e["opcode"] and
                                    ("t_s" not in e or abs(got[j][0] - e["t_s"]) < 1e-4)):
            j += 1
        counted = "only" not in c or c["only"] in e.get("req", [])
        if j == len(got):
            if counted:
                bad.append(f"{e.get('what', e['opcode'])} #{e['seq']}: no ack")
            continue
        pos = j + 1
        if counted and (got[j][3] != e["status"] or got[j][4] != e["value_bits"]):
            bad.append(f"{e.get('what', e['opcode'])} #{e['seq']}: status {got[j][3]} value 0x{got[j][4]:08x} "
                       f"(want {e['status']}, 0x{e['value_bits']:08x})")
    if bad:
        ctx.setdefault("notes", []).extend(bad)
        print("  ack mismatches: " + "; ".join(bad[:10]) + (" ..." if len(bad) > 10 else ""))
    return float(len(bad))


def gro_obc_ack_count_error(ctx, c):
    """OBC_CMD_ACK frames in telemetry minus the GND_CMD frames the scenario's ground list puts on the bus
    (every frame, whatever its length, must be acknowledged once: GRO-D-R7)."""
    from . import gro_cmd
    sent = sum(1 for g in gro_cmd.resolve_ground(ctx["scenario"]) for f in g["frames"]
               if f["id"] == gro_cmd.GND_CMD_ID)
    return float(len(_gro_acks(ctx)) - sent)


# ----------------------------------------------------------------------------- GRO OBC outputs against truth
GRO_WHEEL_INERTIA = 0.848035            # kg m2 (D-052)
GRO_PREFILTER_DELAY_S = 2.0 / (2.0 * math.pi * 0.1)  # two first-order 0.1 Hz stages (seed 5.2.1.1): 3.183 s


def _time_window(c, t):
    """Mask of times inside [from_s, until_s] (both optional), outside every [a, b] of `exclude`."""
    ok = np.ones(len(t), dtype=bool)
    if "from_s" in c:
        ok &= t >= c["from_s"]
    if "until_s" in c:
        ok &= t <= c["until_s"]
    for a, b in c.get("exclude", []):
        ok &= ~((t >= a) & (t <= b))
    return ok


def _stat(e, c):
    e = np.asarray(e, dtype=float)
    if e.size == 0:
        raise ValueError("no samples")
    return float(np.max(np.abs(e))) if c.get("stat", "max") == "max" else float(np.sqrt(np.mean(e * e)))


def gro_obc_rate_error(ctx, c):
    """OBC GYROCOMP body rate W (OBC_TLM_RATE) minus truth (arcsec/s, every axis). W at t is the filtered count
    change over the last ACSINT (512 ms) / ACSINT, so the truth it is compared with is the mean truth body rate
    over [t - 0.512 - D, t - D], D = the prefilter's ramp delay, two first-order 0.1 Hz stages:
    2 / (2 pi 0.1 Hz) = 3.18 s (seed 5.2.1.1, GRO-5.2.1.1-R2). Samples before settle_s (default 60 s) are not
    judged. `stat`: max or rms."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_RATE.W_X", "OBC_TLM_RATE.W_Y", "OBC_TLM_RATE.W_Z", "OBC_TLM_RATE.W_VALID"]
    t = _col(tl, "t_s")
    m = ~np.isnan(_col(tl, cols[0]))
    t = t[m]
    w = np.stack([_col(tl, cc)[m] for cc in cols[:3]], axis=1)
    ok = (_col(tl, cols[3])[m] > 0.5) & (t >= c.get("settle_s", 60.0)) & _time_window(c, t)
    tt = _col(tr, "t_s")
    wt = np.stack([_col(tr, n) for n in ("wx", "wy", "wz")], axis=1)
    # mean over the window from the cumulative trapezoid of the truth rate
    cum = np.vstack([np.zeros((1, 3)), np.cumsum(0.5 * (wt[1:] + wt[:-1]) * np.diff(tt)[:, None], axis=0)])
    d, a = c.get("delay_s", GRO_PREFILTER_DELAY_S), 0.512
    t1, t0 = t[ok] - d, t[ok] - d - a
    ang = lambda x: np.stack([np.interp(x, tt, cum[:, i]) for i in range(3)], axis=1)
    ref = (ang(t1) - ang(t0)) / a
    return _stat((w[ok] - ref).ravel() / ARCSEC, c)


def gro_obc_sun_error(ctx, c):
    """OBC FSSPROC Sun angles atan(TA), atan(TB) (OBC_TLM_SUN with SUNPRS = 1) minus the truth angles of the
    apparent Sun in the App. A.9 frame of the head the OBC used (FSS_HN) (deg). Fails with fewer than
    `min_samples` (default 5)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_SUN.FSS_TA", "OBC_TLM_SUN.FSS_TB", "OBC_TLM_SUN.FSS_SUNPRS", "OBC_TLM_SUN.FSS_HN"]
    m, j = _gro_align(ctx, cols)
    prs = _col(tl, cols[2])[m] > 0.5
    if np.count_nonzero(prs) < c.get("min_samples", 5):
        raise ValueError(f"OBC Sun present in only {np.count_nonzero(prs)} samples")
    hn = _col(tl, cols[3])[m][prs].astype(int)
    sb = _truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j)[prs]
    s = np.stack([GRO_FSS_MOUNT[h] @ v for h, v in zip(hn, sb)])
    a_t, b_t = np.arctan2(s[:, 0], s[:, 2]), np.arctan2(s[:, 1], s[:, 2])
    a_m, b_m = np.arctan(_col(tl, cols[0])[m][prs]), np.arctan(_col(tl, cols[1])[m][prs])
    ctx.setdefault("notes", []).append(f"OBC FSS {np.count_nonzero(prs)} samples")
    return _stat(np.degrees(np.concatenate([a_m - a_t, b_m - b_t])), c)


def gro_obc_field_error(ctx, c):
    """OBC MAGPROC field BE (OBC_TLM_FIELD, gauss, with BE_VALID) minus the truth field in body axes (nT, per
    axis), inside the optional [from_s, until_s] window."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_FIELD.BE_X", "OBC_TLM_FIELD.BE_Y", "OBC_TLM_FIELD.BE_Z", "OBC_TLM_FIELD.BE_VALID"]
    m, j = _gro_align(ctx, cols)
    t = _col(tl, "t_s")[m]
    ok = (_col(tl, cols[3])[m] > 0.5) & _time_window(c, t)
    be = np.stack([_col(tl, cc)[m] for cc in cols[:3]], axis=1)[ok] * 1e-4  # G -> T
    return _stat((be - _truth_vec(tr, ["bx", "by", "bz"], j)[ok]).ravel() * 1e9, c)


def gro_obc_wheel_error(ctx, c):
    """OBC TACPRO wheel momenta HW (OBC_TLM_WHEEL, N m s) minus truth I_w x (speed relative to the body) (N m s),
    max over the four wheels (I_w = 0.848035 kg m2, D-052)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = [f"OBC_TLM_WHEEL.HW{i}" for i in range(1, 5)]
    m, j = _gro_align(ctx, cols)
    t = _col(tl, "t_s")[m]
    ok = t >= c.get("settle_s", 1.0)
    e = [(_col(tl, cols[i])[m] - GRO_WHEEL_INERTIA * _col(tr, f"ws{i + 1}")[j])[ok] for i in range(4)]
    return _stat(np.concatenate(e), c)


def gro_obc_star_error(ctx, c):
    """OBC STARAVG averages FHHA, FHVA of FHST `unit` (OBC_TLM_STARn with IVASD = 1) minus the mean of the truth
    star angles (H = atan2(y, z), V = atan2(-x, z) in the App. A.8 frame, as gro_fhst_error) at the four
    256-ms samples the average holds (arcsec). The star is the one truth tracks at all four samples;
    averages spanning a star change are not judged."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    cols = [f"OBC_TLM_STAR{u}.STAR{u}_FHHA", f"OBC_TLM_STAR{u}.STAR{u}_FHVA", f"OBC_TLM_STAR{u}.STAR{u}_IVASD"]
    m, j = _gro_align(ctx, cols)
    ok = (_col(tl, cols[2])[m] > 0.5) & _time_window(c, _col(tl, "t_s")[m])
    ok &= j >= 6
    jj = j[ok]
    hr = _col(tr, f"fhst{u}_hr")
    lag = [0, 2, 4, 6]  # ticks of 128 ms back to the four samples
    same = np.all([hr[jj - k] == hr[jj] for k in lag], axis=0) & (hr[jj] > 0)
    jj = jj[same]
    if len(jj) < c.get("min_samples", 100):
        raise ValueError(f"OBC STAR{u}: only {len(jj)} valid averages")
    h_t = np.zeros(len(jj))
    v_t = np.zeros(len(jj))
    for k in lag:
        sv = _gro_star_in_tracker(ctx, u, hr[jj - k], jj - k, c.get("aberration", True))
        h_t += np.arctan2(sv[:, 1], sv[:, 2]) / len(lag)
        v_t += np.arctan2(-sv[:, 0], sv[:, 2]) / len(lag)
    fh = _col(tl, cols[0])[m][ok][same] * GRO_FHST_KST_RAD
    fv = _col(tl, cols[1])[m][ok][same] * GRO_FHST_KST_RAD
    ctx.setdefault("notes", []).append(f"OBC STAR{u} {len(jj)} averages, {len(set(hr[jj].astype(int)))} stars")
    return _stat(np.concatenate([fh - h_t, fv - v_t]) / ARCSEC, c)


def gro_obc_los_error(ctx, c):
    """OBC STARDAT line of sight (OBC_TLM_LOS: XSC, YSC, ZSC = sqrt(1 - XSC^2 - YSC^2), in the axes of FHST
    LOS_FHST) minus the truth star direction in that frame averaged over the four samples of the STARAVG
    average it was computed from (arcsec, angle between the two). `min_samples` default 5."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_LOS.LOS_XSC", "OBC_TLM_LOS.LOS_YSC", "OBC_TLM_LOS.LOS_FHST", "OBC_TLM_LOS.LOS_VALID"]
    m, j = _gro_align(ctx, cols)
    ok = (_col(tl, cols[3])[m] > 0.5) & (j >= 6)
    units = _col(tl, cols[2])[m].astype(int) + 1
    errs = []
    for idx in np.nonzero(ok)[0]:
        u, jr = int(units[idx]), int(j[idx])
        hr = _col(tr, f"fhst{u}_hr")
        ks = [jr - k for k in (0, 2, 4, 6)]
        if hr[jr] <= 0 or any(hr[k] != hr[jr] for k in ks):
            continue
        sv = _gro_star_in_tracker(ctx, u, hr[ks], np.array(ks), c.get("aberration", True)).mean(axis=0)
        sv /= np.linalg.norm(sv)
        x, y = _col(tl, cols[0])[m][idx], _col(tl, cols[1])[m][idx]
        los = np.array([x, y, math.sqrt(max(0.0, 1.0 - x * x - y * y))])
        errs.append(math.acos(min(1.0, float(los @ sv))) / ARCSEC)
    if len(errs) < c.get("min_samples", 5):
        raise ValueError(f"OBC LOS: only {len(errs)} judged samples")
    ctx.setdefault("notes", []).append(f"OBC LOS {len(errs)} samples")
    return _stat(errs, c)


def gro_obc_position_error(ctx, c):
    """|OBC onboard ephemeris GROP (OBC_TLM_POS) - truth position| (m), max (or rms) over the valid samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_POS.GROP_X", "OBC_TLM_POS.GROP_Y", "OBC_TLM_POS.GROP_Z", "OBC_TLM_POS.GROP_VALID"]
    m, j = _gro_align(ctx, cols)
    ok = _col(tl, cols[3])[m] > 0.5
    p = np.stack([_col(tl, cc)[m] for cc in cols[:3]], axis=1)[ok]
    return _stat(np.linalg.norm(p - _truth_vec(tr, ["r_x", "r_y", "r_z"], j)[ok], axis=1), c)


def gro_obc_orient_error(ctx, c):
    """OBC ORIENT Earth-centre azimuth/elevation (OBC_TLM_ORIENT GEOAZ, GEOEL) minus the same from truth
    (-r in body axes: GEOAZ = atan2(-Q2, -Q1) in [0, 2 pi), GEOEL = acos(-Q3/|Q|), GRO-5.2.2.2-R5) (rad), inside
    [from_s, until_s]: ORIENT uses the attitude the ground loaded (Q1..Q4) until KININT exists, so the window
    must be one where the truth attitude equals it."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_ORIENT.GEOAZ", "OBC_TLM_ORIENT.GEOEL", "OBC_TLM_OCCULT.ORIENT_VALID"]
    m, j = _gro_align(ctx, cols[:2])
    t = _col(tl, "t_s")[m]
    ok = _time_window(c, t) & (t > 2.1)
    q = _truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
    rb = _quat_rotate_inv(q / np.linalg.norm(q, axis=1)[:, None], _truth_vec(tr, ["r_x", "r_y", "r_z"], j))
    az_t = np.mod(np.arctan2(-rb[:, 1], -rb[:, 0]), 2 * math.pi)
    el_t = np.arccos(-rb[:, 2] / np.linalg.norm(rb, axis=1))
    daz = (_col(tl, cols[0])[m] - az_t + math.pi) % (2 * math.pi) - math.pi
    return _stat(np.concatenate([daz[ok], (_col(tl, cols[1])[m] - el_t)[ok]]), c)


def gro_obc_occult_errors(ctx, c):
    """Samples where OBC OCCULT's OCSTATn (OBC_TLM_OCCULT) differs from truth: FHST n is occulted when the angle
    between its boresight (App. A.8, body) and the truth Earth centre is below asin(6500 km / |r|) + IFOV
    (IFOV 4 sqrt(2) deg, GRO-5.2.2.3-R2..R4). Samples within margin_rad (default 0.011: the 1e-2 rad accuracy
    of GRO-5.2.2.3-R1 plus the 1e-4 rad GEOAZ/GEOEL LSB) of the boundary, or outside [from_s, until_s], are not
    judged."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_OCCULT.OCSTAT1", "OBC_TLM_OCCULT.OCSTAT2", "OBC_TLM_OCCULT.ORIENT_VALID"]
    m, j = _gro_align(ctx, cols)
    t = _col(tl, "t_s")[m]
    ok = _time_window(c, t) & (_col(tl, cols[2])[m] > 0.5)
    q = _truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
    r = _truth_vec(tr, ["r_x", "r_y", "r_z"], j)
    rb = _quat_rotate_inv(q / np.linalg.norm(q, axis=1)[:, None], -r)
    rn = np.linalg.norm(r, axis=1)
    eang = np.arcsin(np.minimum(1.0, 6500e3 / rn))
    ifov = math.radians(4.0 * math.sqrt(2.0))
    bad = 0
    for u in (1, 2):
        bore = GRO_FHST_MOUNT[u - 1][2]  # tracker +Z (boresight) in body
        ang = np.arccos(np.clip(rb @ bore / rn, -1.0, 1.0))
        lim = eang + ifov
        sure = np.abs(ang - lim) > c.get("margin_rad", 0.011)
        exp = ang < lim
        got = _col(tl, cols[u - 1])[m] > 0.5
        bad += int(np.count_nonzero(ok & sure & (exp != got)))
        ctx.setdefault("notes", []).append(f"OCSTAT{u}: {int(np.count_nonzero(ok & sure & exp))} occulted samples")
    return float(bad)


def gro_obc_attitude_error(ctx, c):
    """Angle between the OBC's attitude estimate EPA (OBC_TLM_ATT: GCI -> body, Q1..Q3 vector, Q4 >= 0 scalar,
    Wertz A(q)) and truth (q_ib, body -> GCI) (arcsec), inside [from_s, until_s]. With `per_s`, the error
    divided by the time since from_s (default 0) is returned instead (a drift rate, arcsec/s)."""
    t, e, valid = _gro_att_body_error(ctx)
    ok = valid & _time_window(c, t)
    # the body error vector is 2 vec(dq) = 2 sin(angle / 2) axis
    half = np.clip(np.linalg.norm(e, axis=1) * ARCSEC / 2.0, 0.0, 1.0)
    ang = 2.0 * np.arcsin(half) / ARCSEC
    if c.get("per_s"):
        dt = t - c.get("from_s", 0.0)
        keep = ok & (dt > c.get("min_dt_s", 60.0))
        return _stat(ang[keep] / dt[keep], c)
    return _stat(ang[ok], c)


# ----------------------------------------------------------------------------- GRO: torques against independent estimates
GRO_MU = 3.986005e14        # GRO-2.2.5.3-R1
SOLAR_PRESSURE_1AU = 4.56e-6  # N/m2, fully absorbed (seed Sec 2.2.5.2)


def _gro_truth_arrays(ctx):
    tr = ctx["truth"]
    q = np.stack([_col(tr, k) for k in ("qw", "qx", "qy", "qz")], axis=1)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    vec = lambda p: np.stack([_col(tr, p + a) for a in ("x", "y", "z")], axis=1)  # noqa: E731
    return tr, q, vec


def _quat_rotate(q, v):
    """v_i = q_ib v_b for rows of q = (w, x, y, z)."""
    w, e = q[:, :1], q[:, 1:]
    t = 2.0 * np.cross(e, v)
    return v + w * t + np.cross(e, t)


def gro_torque_closed_form(ctx, c):
    """Largest |T_sim - T_ref| / max |T_ref| over the run for `kind` gravity_gradient (T = 3 mu / r^3 r_b x
    (I r_b), inertia from run.json config, mu of GRO-2.2.5.3-R1) or residual_dipole (T = m x B_body, m from
    the scenario's sim.residual_dipole_Am2), the reference computed here from truth position, attitude and
    field, independently of the simulator."""
    tr, q, vec = _gro_truth_arrays(ctx)
    kind = c["kind"]
    if kind == "gravity_gradient":
        I6 = ctx["run"]["config"]["inertia_kgm2"]
        I = np.array([[I6[0], -I6[3], -I6[4]], [-I6[3], I6[1], -I6[5]], [-I6[4], -I6[5], I6[2]]], dtype=float) \
            if c.get("products_negated") else np.array([[I6[0], I6[3], I6[4]], [I6[3], I6[1], I6[5]],
                                                         [I6[4], I6[5], I6[2]]], dtype=float)
        r_i = np.stack([_col(tr, k) for k in ("r_x", "r_y", "r_z")], axis=1)
        rn = np.linalg.norm(r_i, axis=1, keepdims=True)
        r_b = _quat_rotate_inv(q, r_i / rn)
        ref = 3.0 * GRO_MU / rn ** 3 * np.cross(r_b, r_b @ I.T)
        sim = vec("tgg_")
    elif kind == "residual_dipole":
        m = np.array(ctx["scenario"]["sim"]["residual_dipole_Am2"], dtype=float)
        B = np.stack([_col(tr, k) for k in ("bx", "by", "bz")], axis=1)
        ref = np.cross(np.broadcast_to(m, B.shape), B)
        sim = vec("tres_")
    else:
        raise ValueError(f"unknown kind {kind}")
    scale = float(np.max(np.linalg.norm(ref, axis=1)))
    if scale == 0.0:
        raise ValueError("reference torque is zero throughout")
    ctx.setdefault("notes", []).append(f"{kind}: max |T| {scale:.4g} N m")
    return float(np.max(np.linalg.norm(sim - ref, axis=1))) / scale


def _gro_surfaces(path=None):
    import csv as _csv
    path = path or os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "data", "gro", "app_b_surfaces.csv")
    with open(path) as f:
        rows = [r for r in _csv.DictReader(ln for ln in f if not ln.startswith("#"))]
    area = sum(float(r["area_m2"]) for r in rows)
    lever = max(math.sqrt(sum(float(r[k]) ** 2 for k in ("cx_m", "cy_m", "cz_m"))) for r in rows)
    return area, lever, max(float(r["cd"]) for r in rows)


def gro_torque_size(ctx, c):
    """max |T| of `kind` aero or srp as a fraction of an independent upper estimate: every App. B element
    facing the flow (Sun) at once with the largest lever arm, |T| <= q Cd A_sum L_max (aero; q = rho v^2 / 2
    with the scenario's rho at the orbit altitude `rho_kg_m3`, Vallado's exponential table value given in the
    scenario, and the truth speed) or P (1 + 1) A_sum L_max (SRP, full reflection doubling the pressure).
    The criterion asserts the fraction is in a window (it is a size check, not an exact one). For srp it
    also requires |T| = 0 in umbra (returned as +inf when not)."""
    tr, q, vec = _gro_truth_arrays(ctx)
    area, lever, cd = _gro_surfaces()
    lever += c.get("lever_margin_m", 2.0)  # moving arrays and the HGA boom
    if c["kind"] == "aero":
        v = np.linalg.norm(np.stack([_col(tr, k) for k in ("v_x", "v_y", "v_z")], axis=1), axis=1)
        bound = 0.5 * c["rho_kg_m3"] * float(np.max(v)) ** 2 * cd * area * lever
        T = np.linalg.norm(vec("taero_"), axis=1)
    elif c["kind"] == "srp":
        bound = SOLAR_PRESSURE_1AU * 2.0 * area * lever / 0.98 ** 2   # closest Earth-Sun distance 0.983 au
        T = np.linalg.norm(vec("tsrp_"), axis=1)
        if np.any(T[_col(tr, "shadow") > 0.5] != 0.0):
            return math.inf
    else:
        raise ValueError(f"unknown kind {c['kind']}")
    ctx.setdefault("notes", []).append(f"{c['kind']}: max |T| {np.max(T):.4g} N m, estimate bound {bound:.4g}")
    return float(np.max(T)) / bound


def gro_momentum_budget(ctx, c):
    """|H(t_end) - H(t0) - integral of the external torques (gg, aero, srp, torquers, residual, thrusters;
    body -> inertial with the truth attitude, trapezoid on the truth grid)| / integral of |T_ext| dt: the
    truth model's angular momentum against its own reported torques (wheel reaction is internal)."""
    tr, q, vec = _gro_truth_arrays(ctx)
    t = _col(tr, "t_s")
    T_b = sum(vec(p) for p in ("tgg_", "taero_", "tsrp_", "tmag_", "tres_", "tthr_"))
    T_i = _quat_rotate(q, T_b)
    dt = np.diff(t)[:, None]
    integral = np.sum(0.5 * (T_i[1:] + T_i[:-1]) * dt, axis=0)
    H = np.stack([_col(tr, k) for k in ("h_x", "h_y", "h_z")], axis=1)
    dH = H[-1] - H[0]
    norm = float(np.sum(0.5 * (np.linalg.norm(T_i[1:], axis=1) + np.linalg.norm(T_i[:-1], axis=1)) * dt[:, 0]))
    ctx.setdefault("notes", []).append(f"momentum: dH {np.linalg.norm(dH):.4g}, int T {np.linalg.norm(integral):.4g}")
    return float(np.linalg.norm(dH - integral)) / norm


# ----------------------------------------------------------------------------- GRO: attitude determination (issue 6)
def _gro_att_body_error(ctx, shift_s=0.0, times=None):
    """Body-axis attitude error of the OBC estimate: 2 vec(conj(q_true) (x) q_est) in arcsec (N x 3), with the
    OBC_TLM_ATT rows (EPA = x, y, z, w of the estimated q_ib, D-059) and truth at the same ticks. With `times`,
    the rows taken are the first OBC_TLM_ATT sample at or after each time + shift_s; returns (t, err, valid)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_ATT.EPA1", "OBC_TLM_ATT.EPA2", "OBC_TLM_ATT.EPA3", "OBC_TLM_ATT.EPA_VALID"]
    m, j = _gro_align(ctx, cols)
    t = _col(tl, "t_s")[m]
    v = np.stack([_col(tl, cc)[m] for cc in cols[:3]], axis=1)
    w = np.sqrt(np.maximum(0.0, 1.0 - np.sum(v * v, axis=1)))
    valid = _col(tl, cols[3])[m] > 0.5
    q = _truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
    q = q / np.linalg.norm(q, axis=1)[:, None]
    if times is not None:
        k = np.searchsorted(t, np.asarray(times) + shift_s - 1e-6)
        keep = k < len(t)
        k = k[keep]
        t, v, w, q, valid = t[k], v[k], w[k], q[k], valid[k]
    # conj(q_true) (x) q_est, Hamilton product of (w, x, y, z)
    aw, av = q[:, 0], -q[:, 1:]
    dw = aw * w - np.sum(av * v, axis=1)
    dv = aw[:, None] * v + w[:, None] * av + np.cross(av, v)
    sgn = np.where(dw < 0.0, -1.0, 1.0)
    return t, 2.0 * dv * sgn[:, None] / ARCSEC, valid


def _gro_attest_rows(ctx, cols):
    tl = ctx["telemetry"]
    m = np.ones(len(_col(tl, "t_s")), dtype=bool)
    for c in cols:
        m &= ~np.isnan(_col(tl, c))
    return _col(tl, "t_s")[m], np.stack([_col(tl, c)[m] for c in cols], axis=1)


def gro_attdet_axis_error(ctx, c):
    """Per-axis (ACAD body) error of the OBC attitude estimate against truth (arcsec) inside [from_s, until_s]:
    `stat` max (largest |e_i| over axes and samples) or rms (over all axes and samples); `axis` 0..2 for one;
    `after_update_s`: only samples at most that long after an applied ATTEST update (star data coming in)."""
    t, e, valid = _gro_att_body_error(ctx)
    ok = valid & _time_window(c, t)
    if "after_update_s" in c:  # only while the filter is being fed: an update at most that long ago
        tu, x = _gro_attest_rows(ctx, ["OBC_TLM_AEST.AE_UPDATE"])
        tu = tu[x[:, 0] > 0.5] + 0.512  # the KININT that applies it
        k = np.searchsorted(tu, t, side="right") - 1
        last = np.where(k >= 0, tu[np.maximum(k, 0)], -np.inf)
        ok &= (t - last) <= c["after_update_s"]
    e = e[ok]
    if "axis" in c:
        e = e[:, int(c["axis"])]
    return _stat(e.ravel(), c)


GRO_IRU_AXIS_CHANNELS = {"A": (1, 3, 5), "B": (2, 4, 6)}


def _gro_truth_drift(ctx, t, channels):
    """Truth IRU drift (rad/s) of the channel each axis uses, at times t (truth iru_b1..6)."""
    tr = ctx["truth"]
    tt = _col(tr, "t_s")
    return np.stack([np.interp(t, tt, _col(tr, f"iru_b{ch}")) for ch in channels], axis=1)


def _channels_at(c, t):
    """Channel per axis at each time: c["channels"] = [[t_from, "AAA"], [t2, "BAA"], ...] (default all A)."""
    sched = sorted(c.get("channels", [[0.0, "AAA"]]), key=lambda x: x[0])
    out = np.zeros((len(t), 3), dtype=int)
    for k, tk in enumerate(t):
        lab = "AAA"
        for t0, l in sched:
            if tk >= t0:
                lab = l
        out[k] = [GRO_IRU_AXIS_CHANNELS[ch][a] for a, ch in enumerate(lab)]
    return out


def gro_attdet_bias_error(ctx, c):
    """OBC gyro-drift compensation THETB (OBC_TLM_THETB) minus the truth drift of the IRU channel each axis
    uses (truth iru_b*, c["channels"] schedule), arcsec/s, max |.| (or rms) over axes inside the window."""
    t, th = _gro_attest_rows(ctx, ["OBC_TLM_THETB.THETB_X", "OBC_TLM_THETB.THETB_Y", "OBC_TLM_THETB.THETB_Z"])
    ok = _time_window(c, t)
    t, th = t[ok], th[ok]
    ch = _channels_at(c, t)
    tr = ctx["truth"]
    tt = _col(tr, "t_s")
    b = np.stack([np.array([np.interp(t[k], tt, _col(tr, f"iru_b{ch[k, a]}")) for k in range(len(t))])
                  for a in range(3)], axis=1)
    return _stat(((th - b) / ARCSEC).ravel(), c)


def _gro_attest_normalised(ctx, c):
    """Per ATTEST cycle in the window (with `updates_only`, only cycles with AE_UPDATE = 1): the attitude error e
    at the first KININT after it (the one that applies an update, 0.512 s later) divided by the filter's own
    sigma (OBC_TLM_ASIG: after the update, or propagated when there was none), and the drift error (THETB of
    the next cycle's frame, which holds this cycle's update, minus truth) divided by OBC_TLM_BSIG.
    Returns (t, za (N x 3), zb (N x 3))."""
    cols = ["OBC_TLM_AEST.AE_UPDATE", "OBC_TLM_ASIG.AE_SIG_AX", "OBC_TLM_ASIG.AE_SIG_AY", "OBC_TLM_ASIG.AE_SIG_AZ",
            "OBC_TLM_BSIG.AE_SIG_BX", "OBC_TLM_BSIG.AE_SIG_BY", "OBC_TLM_BSIG.AE_SIG_BZ",
            "OBC_TLM_THETB.THETB_X", "OBC_TLM_THETB.THETB_Y", "OBC_TLM_THETB.THETB_Z"]
    t, x = _gro_attest_rows(ctx, cols)
    ok = ((x[:, 0] > 0.5) | (not c.get("updates_only", False))) & _time_window(c, t)
    ok[-1] = False  # the drift needs the next cycle's THETB
    idx = np.nonzero(ok)[0]
    ta, e, valid = _gro_att_body_error(ctx, shift_s=0.5, times=t[idx])
    n = len(ta)
    idx = idx[:n]
    sa = np.maximum(x[idx, 1:4], 0.01)
    sb = np.maximum(x[idx, 4:7], 1e-5)
    thetb_next = x[idx + 1, 7:10]
    ch = _channels_at(c, t[idx])
    tr = ctx["truth"]
    tt = _col(tr, "t_s")
    b = np.stack([np.array([np.interp(t[idx][k] + 0.5, tt, _col(tr, f"iru_b{ch[k, a]}")) for k in range(n)])
                  for a in range(3)], axis=1)
    zb = ((thetb_next - b) / ARCSEC) / sb
    za = e / sa
    keep = valid
    return t[idx][keep], za[keep], zb[keep]


def gro_attdet_nees(ctx, c):
    """Average normalised estimation error squared per degree of freedom, mean over the update cycles in the
    window of sum_i (e_i / sigma_i)^2 / 3 for `state` attitude (default) or drift; 1 for a consistent filter."""
    _, za, zb = _gro_attest_normalised(ctx, c)
    z = zb if c.get("state", "attitude") == "drift" else za
    if len(z) == 0:
        raise ValueError("no ATTEST updates in the window")
    return float(np.mean(np.sum(z * z, axis=1) / 3.0))


def gro_attdet_within_3sigma(ctx, c):
    """Fraction of (cycle, axis) pairs with |e_i| <= 3 sigma_i (attitude, or `state` drift) in the window."""
    _, za, zb = _gro_attest_normalised(ctx, c)
    z = zb if c.get("state", "attitude") == "drift" else za
    if len(z) == 0:
        raise ValueError("no ATTEST updates in the window")
    return float(np.mean(np.abs(z) <= 3.0))


def gro_attest_count(ctx, c):
    """Number of ATTEST cycles (OBC_TLM_AEST rows) in the window matching every given field condition:
    c["where"] = {"AE_SENSOR": [0, 1], "AE_UPDATE": 1, ...} (a list = any of)."""
    tl = ctx["telemetry"]
    t = _col(tl, "t_s")
    m = ~np.isnan(_col(tl, "OBC_TLM_AEST.AE_CYCLES")) & _time_window(c, t)
    for k, v in c.get("where", {}).items():
        x = _col(tl, f"OBC_TLM_AEST.{k}")
        vals = v if isinstance(v, list) else [v]
        m &= np.isin(np.nan_to_num(x, nan=-1), vals)
    return int(np.count_nonzero(m))


def gro_attest_star_id_errors(ctx, c):
    """ATTEST cycles in the window whose identified star (AE_HR, the BSC HR of the catalogue entry matched)
    differs from the star the simulated tracker really tracks (truth fhst<n>_hr at that time): wrong
    identifications. Cycles without an FHST update are not counted."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    t, x = _gro_attest_rows(ctx, ["OBC_TLM_AEST.AE_SENSOR", "OBC_TLM_AEST.AE_VSD", "OBC_TLM_AEST.AE_HR"])
    ok = (x[:, 1] > 0.5) & (x[:, 0] < 1.5) & _time_window(c, t)
    tt = _col(tr, "t_s")
    bad = 0
    for k in np.nonzero(ok)[0]:
        u = int(round(x[k, 0])) + 1
        j = min(np.searchsorted(tt, t[k] - 1e-6), len(tt) - 1)
        # the average STARAVG took spans the last 1.024 s: the tracker must have held that star all along
        j0 = max(0, np.searchsorted(tt, t[k] - 1.2))
        hr = _col(tr, f"fhst{u}_hr")[j0:j + 1]
        if not np.all(hr == x[k, 2]):
            bad += 1
    return bad


def gro_attest_stars_identified(ctx, c):
    """Distinct stars (BSC HR in OBC_TLM_AEST.AE_HR) that gave applied ATTEST updates inside the window; stars
    already used before `exclude_before_s` are not counted (the stars found again after a slew)."""
    t, x = _gro_attest_rows(ctx, ["OBC_TLM_AEST.AE_UPDATE", "OBC_TLM_AEST.AE_HR"])
    upd = (x[:, 0] > 0.5) & (x[:, 1] > 0.5)
    before = set(x[upd & (t < c.get("exclude_before_s", -np.inf)), 1].astype(int).tolist())
    now = set(x[upd & _time_window(c, t), 1].astype(int).tolist())
    return len(now - before)


METRICS = {f.__name__: f for f in [
    gro_torque_closed_form, gro_torque_size, gro_momentum_budget,
    truth_max_abs, truth_min, telemetry_count_changes, telemetry_acks_expected, telemetry_params_equal, truth_max_abs_while_telemetry, telemetry_time_where, truth_max_abs_error, truth_max_abs_after, telemetry_ack_status, truth_first_time_below, telemetry_transition_time,
    telemetry_value_before, telemetry_final, telemetry_mode_sequence, telemetry_mode_entry,
    telemetry_value_at_mode_entry, truth_spin_phase_drift, time_in_final_mode, telemetry_seq_gaps, dead_nodes, node_dead_at, sim_time,
    gro_iru_residual, gro_iru_bias, gro_fss_error, gro_fss_presence_errors, gro_tam_error, gro_fhst_error, gro_fhst_stars,
    gro_tach_residual, gro_sclk_error, gro_eclipse_timing, run_value,
    gro_obc_rate_error, gro_obc_sun_error, gro_obc_field_error, gro_obc_wheel_error, gro_obc_star_error,
    gro_obc_los_error, gro_obc_position_error, gro_obc_orient_error, gro_obc_occult_errors,
    gro_obc_acks_expected, gro_obc_ack_count_error, gro_obc_attitude_error,
    gro_attdet_axis_error, gro_attdet_bias_error, gro_attdet_nees, gro_attdet_within_3sigma, gro_attest_count,
    gro_attest_star_id_errors, gro_attest_stars_identified]}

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
            ok = bool(OPS[entry["op"]](measured, c["limit"]))
        except (KeyError, IndexError, ValueError) as e:
            measured, ok = None, False
            entry["note"] = f"could not evaluate: {e}"
        if isinstance(measured, list) or measured is None:
            entry["measured"] = measured
        else:
            entry["measured"] = None if math.isnan(measured) else (measured if math.isfinite(measured) else str(measured))
        entry["pass"] = ok
        out.append(entry)
    return out
