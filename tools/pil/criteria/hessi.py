"""HESSI metrics: the mode sequence and mode entries (TLM_A.MODE, the run record's mode_log), the
Table 7-1 command acknowledgements and parameter read-back (CMD_ACK, TLM_PARAM: the ACK.* and P.<NAME>
columns of telemetry.csv), and the spin-rate stability of HESSI-3.2-R4."""
import math

import numpy as np

from .. import icd
from .core import column, metric, mode_entry_time, require, window_end, window_start


@metric
def telemetry_ack_status(ctx, c):
    """CMD_ACK status of the n-th (default first) acknowledgement of command `cmd` (a DBC name);
    0 = ACCEPTED, 2 = OUT_OF_RANGE, ... (hessi.dbc VAL_). Fails when the n-th acknowledgement never came
    (it used to read -1, which a "<=" limit would pass) or its status is NaN."""
    cid = icd.resolve_command(icd.load(ctx.get("spacecraft", "hessi")), c["cmd"])
    tl = ctx["telemetry"]
    ids = column(tl, "ACK.ID")
    st = column(tl, "ACK.STATUS")
    hits = st[ids == cid]
    n = c.get("nth", 0)
    if len(hits) <= n:
        raise ValueError(f"{c['cmd']}: {len(hits)} acknowledgements, no #{n}")
    return float(require(hits[n:n + 1], {}, f"{c['cmd']} acknowledgement status")[0])


@metric
def telemetry_acks_expected(ctx, c):
    """Number of expected acknowledgements ({seq, cmd, status} in `expect`) that are missing or
    carry another status; each expected command is matched by its CMD_SEQ and command id."""
    db = icd.load(ctx.get("spacecraft", "hessi"))
    tl = ctx["telemetry"]
    if not c["expect"]:
        raise ValueError("telemetry_acks_expected: no expected acknowledgements listed")
    seqs, ids, st = column(tl, "ACK.SEQ"), column(tl, "ACK.ID"), column(tl, "ACK.STATUS")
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


@metric
def telemetry_params_equal(ctx, c):
    """Number of telemetry parameters P.<NAME> whose last reported value differs from `expect`
    ({column: value}) by more than rel_tol * |value| + abs_tol (or was never reported)."""
    tl = ctx["telemetry"]
    rel, ab = c.get("rel_tol", 1e-6), c.get("abs_tol", 0.0)
    if not c["expect"]:
        raise ValueError("telemetry_params_equal: no parameters listed")
    bad = []
    for col, want in c["expect"].items():
        x = column(tl, col) if col in tl else np.zeros(0)
        x = x[~np.isnan(x)]
        if len(x) == 0 or abs(x[-1] - want) > rel * abs(want) + ab:
            bad.append(f"{col} = {x[-1] if len(x) else 'never reported'} (want {want})")
    if bad:
        print("  parameter mismatches: " + "; ".join(bad))
    return float(len(bad))


@metric
def telemetry_mode_sequence(ctx, c):
    """The modes in the order telemetry shows them (consecutive repeats merged), as a list. Fails when
    neither the run record's mode_log nor TLM_A.MODE holds a mode."""
    ml = ctx.get("run", {}).get("mode_log")
    if ml:
        seq = []
        for e in ml:
            if not seq or seq[-1] != e["mode"]:
                seq.append(int(e["mode"]))
        return seq
    x = column(ctx["telemetry"], "TLM_A.MODE")
    x = require(x[~np.isnan(x)], c, "TLM_A.MODE").astype(int)
    first = np.concatenate([[True], x[1:] != x[:-1]]) if len(x) else np.zeros(0, dtype=bool)
    return [int(v) for v in x[first]]


@metric
def telemetry_mode_entry(ctx, c):
    """Simulation time of the first entry into mode `mode` (inf if never). Fails when neither the run
    record's mode_log nor TLM_A.MODE holds a mode (inf would then mean "no data", not "never entered")."""
    if not ctx.get("run", {}).get("mode_log"):
        x = column(ctx["telemetry"], "TLM_A.MODE")
        require(x[~np.isnan(x)], c, "TLM_A.MODE")
    return mode_entry_time(ctx, c["mode"], c.get("nth", 0))


@metric
def telemetry_value_at_mode_entry(ctx, c):
    """Value of telemetry `column` on the first row at or after the entry into mode `mode`."""
    te = mode_entry_time(ctx, c["mode"], c.get("nth", 0))
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    x = column(tl, c["column"])
    idx = np.nonzero((t >= te) & ~np.isnan(x))[0]
    if not math.isfinite(te) or len(idx) == 0:
        raise ValueError(f"mode {c['mode']} never entered")
    return float(x[idx[0]])


@metric
def time_in_final_mode(ctx, c):
    """Seconds spent in `mode` from its last entry to the end of the run (0 if the run does not end
    in it). Fails without a mode_log in the run record."""
    seq_t = ctx.get("run", {}).get("mode_log") or []
    if not seq_t:
        raise ValueError("run.json has no mode_log")
    if not seq_t or seq_t[-1]["mode"] != c["mode"]:
        return 0.0
    i = len(seq_t) - 1
    while i > 0 and seq_t[i - 1]["mode"] == c["mode"]:
        i -= 1
    return float(ctx["run"]["sim_seconds"] - seq_t[i]["t_s"])


@metric
def truth_spin_phase_drift(ctx, c):
    """HESSI-3.2-R4 spin-rate stability (digest S-05): the largest |integral over 10 revolutions of
    (w_z(t) - w_z(t0)) dt| over windows [t0, t0 + 10*2*pi/NORM_SPIN_COM] that start every truth sample
    after the window start and lie wholly in sunlight; arcsec. With "sunlit_only": false every window
    counts, eclipse included (seed Table 3-1 states the 180 arcsec requirement with no sunlight
    condition; only its 125 arcsec capability is "while in Sun")."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    wz = column(tr, "wz")
    lit = column(tr, "sunlit")  # no sunlit column is missing data, not "lit throughout"
    T = c.get("revs", 10) * 2 * math.pi / c.get("omega_s", 1.57)
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1])
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (wz[1:] + wz[:-1]) * np.diff(t))])
    i = np.nonzero((t >= t0) & (t + T <= t1))[0]
    j = np.searchsorted(t, t[i] + T)  # each window ends on the first sample at or after its start + T
    i, j = i[j < len(t)], j[j < len(t)]
    if c.get("sunlit_only", True):
        dark = np.concatenate([[0], np.cumsum(~(lit > 0.5))])  # samples not lit before each index
        lit_through = dark[j + 1] - dark[i] == 0
        i, j = i[lit_through], j[lit_through]
    if len(i) == 0:
        raise ValueError("no 10-revolution window" + (" wholly in sunlight" if c.get("sunlit_only", True) else ""))
    drift = np.abs((cum[j] - cum[i]) - wz[i] * (t[j] - t[i]))
    worst = float(np.max(require(drift, c, "10-revolution windows")))  # a NaN rate is no stability
    return worst * 180.0 / math.pi * 3600.0


@metric
def telemetry_modes_after_entry(ctx, c):
    """The modes from the first (nth) entry into `mode` to the end of the run, in order (consecutive
    repeats merged), from the run record's mode_log (every TLM_A.MODE change): e.g. [4] when Normal,
    once entered, is never left. Fails when the run has no mode_log or `mode` is never entered."""
    ml = ctx.get("run", {}).get("mode_log") or []
    if not ml:
        raise ValueError("run.json has no mode_log")
    te = mode_entry_time(ctx, c["mode"], c.get("nth", 0))
    if not math.isfinite(te):
        raise ValueError(f"mode {c['mode']} never entered")
    seq = []
    for e in ml:
        if e["t_s"] >= te and (not seq or seq[-1] != e["mode"]):
            seq.append(int(e["mode"]))
    return seq


@metric
def truth_max_abs_once_below(ctx, c):
    """max |truth[columns]| * scale over [t_below, t1], where t_below is the first truth sample in [t0, t1]
    from which every column * scale stays below `below` for `envelope_s` (default 0: that one sample):
    "once the requirement is met, it is met at all times" for a window that opens on an error the scenario
    itself starts above the bound (e.g. a reboot 0.3 deg off the Sun, HESSI-3.2-R3). envelope_s = one
    revolution keeps a trough of the once-per-revolution coning of +Z_B from opening the window early.
    The time from t0 to t_below goes to the notes. Fails on an empty window, a NaN sample in it, or when
    the columns never come below `below` for envelope_s."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1] if len(t) else 0.0)
    m = (t >= t0) & (t <= t1)
    if not np.any(m):
        raise ValueError(f"empty window [{t0}, {t1}]")
    x = np.vstack([np.abs(column(tr, col)[m]) for col in c["columns"]]) * c.get("scale", 1.0)
    if np.any(np.isnan(x)):
        raise ValueError(f"{int(np.count_nonzero(np.isnan(x)))} NaN samples in [{t0}, {t1}]")
    worst = np.max(x, axis=0)
    tw = t[m]
    env = c.get("envelope_s", 0.0)
    above = np.concatenate([[0], np.cumsum(worst >= c["below"])])  # samples at or above before each index
    jend = np.searchsorted(tw, tw + env, side="right")  # one past the last sample in [t_i, t_i + env]
    ok = (above[jend] - above[np.arange(len(tw))] == 0) & (tw + env <= tw[-1])
    under = np.nonzero(ok)[0]
    if len(under) == 0:
        raise ValueError(f"never below {c['below']} for {env} s in [{t0}, {t1}]")
    tb = float(tw[under[0]])
    ctx.setdefault("notes", []).append(f"first below {c['below']} at t = {tb:.0f} s ({tb - t0:.0f} s after t0)")
    print(f"  first below {c['below']} at t = {tb:.0f} s ({tb - t0:.0f} s after the window start)")
    return float(np.max(worst[under[0]:]))
