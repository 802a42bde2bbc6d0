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
    after the window start and lie wholly in sunlight; arcsec."""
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
    dark = np.concatenate([[0], np.cumsum(~(lit > 0.5))])  # samples not lit before each index
    lit_through = dark[j + 1] - dark[i] == 0
    i, j = i[lit_through], j[lit_through]
    if len(i) == 0:
        raise ValueError("no 10-revolution window wholly in sunlight")
    drift = np.abs((cum[j] - cum[i]) - wz[i] * (t[j] - t[i]))
    worst = float(np.max(require(drift, c, "10-revolution windows")))  # a NaN rate is no stability
    return worst * 180.0 / math.pi * 3600.0
