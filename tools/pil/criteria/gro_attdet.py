"""GRO OBC attitude determination metrics (issue 6): the ATTEST estimate against truth (per-axis error, gyro
drift THETB against the truth drift, normalised errors against the filter's own sigma: NEES and the 3-sigma
fraction) and ATTEST's bookkeeping (cycles by sensor and outcome, star identifications against the star the
simulated tracker really tracks)."""
import numpy as np

from . import chi2
from .core import column, metric, require, stat, time_mask
from .gro_common import ARCSEC, att_body_error

GRO_IRU_AXIS_CHANNELS = {"A": (1, 3, 5), "B": (2, 4, 6)}


def _attest_rows(ctx, cols):
    tl = ctx["telemetry"]
    m = np.ones(len(column(tl, "t_s")), dtype=bool)
    for c in cols:
        m &= ~np.isnan(column(tl, c))
    return column(tl, "t_s")[m], np.stack([column(tl, c)[m] for c in cols], axis=1)


@metric
def gro_attdet_axis_error(ctx, c):
    """Per-axis (ACAD body) error of the OBC attitude estimate against truth (arcsec) inside [from_s, until_s]:
    `stat` max (largest |e_i| over axes and samples) or rms (over all axes and samples); `axis` 0..2 for one;
    `after_update_s`: only samples at most that long after an applied ATTEST update (star data coming in)."""
    t, e, valid = att_body_error(ctx)
    ok = valid & time_mask(c, t)
    if "after_update_s" in c:  # only while the filter is being fed: an update at most that long ago
        tu, x = _attest_rows(ctx, ["OBC_TLM_AEST.AE_UPDATE"])
        tu = tu[x[:, 0] > 0.5] + 0.512  # the KININT that applies it
        k = np.searchsorted(tu, t, side="right") - 1
        last = np.where(k >= 0, tu[np.maximum(k, 0)], -np.inf)
        ok &= (t - last) <= c["after_update_s"]
    e = e[ok]
    if "axis" in c:
        e = e[:, int(c["axis"])]
    return stat(e.ravel(), c)


def _channels_at(c, t):
    """Channel per axis at each time: c["channels"] = [[t_from, "AAA"], [t2, "BAA"], ...] (default all A)."""
    sched = sorted(c.get("channels", [[0.0, "AAA"]]), key=lambda x: x[0])
    labels = ["AAA"] + [lab for _, lab in sched]
    which = np.zeros(len(t), dtype=int)  # index into labels: the last schedule entry started at or before t
    for n, (t0, _) in enumerate(sched, 1):
        which[np.asarray(t) >= t0] = n
    out = np.zeros((len(t), 3), dtype=int)
    for n in np.unique(which):
        out[which == n] = [GRO_IRU_AXIS_CHANNELS[ch][a] for a, ch in enumerate(labels[n])]
    return out


def _truth_drift(ctx, t, ch):
    """Truth IRU drift (rad/s, truth iru_b1..6 interpolated) at times t of the channel ch[k, a] each axis a uses."""
    tr = ctx["truth"]
    tt = column(tr, "t_s")
    b = np.zeros((len(t), 3))
    for a in range(3):
        for n in np.unique(ch[:, a]):
            sel = ch[:, a] == n
            b[sel, a] = np.interp(t[sel], tt, column(tr, f"iru_b{n}"))
    return b


@metric
def gro_attdet_bias_error(ctx, c):
    """OBC gyro-drift compensation THETB (OBC_TLM_THETB) minus the truth drift of the IRU channel each axis
    uses (truth iru_b*, c["channels"] schedule), arcsec/s, max |.| (or rms) over axes inside the window."""
    t, th = _attest_rows(ctx, ["OBC_TLM_THETB.THETB_X", "OBC_TLM_THETB.THETB_Y", "OBC_TLM_THETB.THETB_Z"])
    ok = time_mask(c, t)
    t, th = t[ok], th[ok]
    b = _truth_drift(ctx, t, _channels_at(c, t))
    return stat(((th - b) / ARCSEC).ravel(), c)


def _attest_normalised(ctx, c):
    """Per ATTEST cycle in the window (with `updates_only`, only cycles with AE_UPDATE = 1): the attitude error e
    at the first KININT after it (the one that applies an update, 0.512 s later) divided by the filter's own
    sigma (OBC_TLM_ASIG: after the update, or propagated when there was none), and the drift error (THETB of
    the next cycle's frame, which holds this cycle's update, minus truth) divided by OBC_TLM_BSIG.
    Returns (t, za (N x 3), zb (N x 3))."""
    cols = ["OBC_TLM_AEST.AE_UPDATE", "OBC_TLM_ASIG.AE_SIG_AX", "OBC_TLM_ASIG.AE_SIG_AY", "OBC_TLM_ASIG.AE_SIG_AZ",
            "OBC_TLM_BSIG.AE_SIG_BX", "OBC_TLM_BSIG.AE_SIG_BY", "OBC_TLM_BSIG.AE_SIG_BZ",
            "OBC_TLM_THETB.THETB_X", "OBC_TLM_THETB.THETB_Y", "OBC_TLM_THETB.THETB_Z"]
    t, x = _attest_rows(ctx, cols)
    ok = ((x[:, 0] > 0.5) | (not c.get("updates_only", False))) & time_mask(c, t)
    ok[-1] = False  # the drift needs the next cycle's THETB
    idx = np.nonzero(ok)[0]
    ta, e, valid = att_body_error(ctx, shift_s=0.5, times=t[idx])
    n = len(ta)
    idx = idx[:n]
    sa = np.maximum(x[idx, 1:4], 0.01)
    sb = np.maximum(x[idx, 4:7], 1e-5)
    thetb_next = x[idx + 1, 7:10]
    b = _truth_drift(ctx, t[idx] + 0.5, _channels_at(c, t[idx]))
    zb = ((thetb_next - b) / ARCSEC) / sb
    za = e / sa
    keep = valid
    return t[idx][keep], za[keep], zb[keep]


@metric
def gro_attdet_nees(ctx, c):
    """Average normalised estimation error squared per degree of freedom, mean over the update cycles in the
    window of sum_i (e_i / sigma_i)^2 / 3 for `state` attitude (default) or drift; 1 for a consistent filter."""
    _, za, zb = _attest_normalised(ctx, c)
    z = zb if c.get("state", "attitude") == "drift" else za
    if len(z) == 0:
        raise ValueError("no ATTEST updates in the window")
    z = require(z, c, "ATTEST normalised errors")
    return float(np.mean(np.sum(z * z, axis=1) / 3.0))


@metric
def gro_attdet_within_3sigma(ctx, c):
    """Fraction of (cycle, axis) pairs with |e_i| <= 3 sigma_i (attitude, or `state` drift) in the window."""
    _, za, zb = _attest_normalised(ctx, c)
    z = zb if c.get("state", "attitude") == "drift" else za
    if len(z) == 0:
        raise ValueError("no ATTEST updates in the window")
    z = require(z, c, "ATTEST normalised errors")  # a NaN is neither inside nor outside 3 sigma
    return float(np.mean(np.abs(z) <= 3.0))


@metric
def gro_attest_count(ctx, c):
    """Number of ATTEST cycles (OBC_TLM_AEST rows) in the window matching every given field condition:
    c["where"] = {"AE_SENSOR": [0, 1], "AE_UPDATE": 1, ...} (a list = any of). Fails when the window holds
    fewer than min_samples (default 1) OBC_TLM_AEST rows, or a `where` field is NaN on one of them: a count of
    0 is a finding only over telemetry that exists."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    m = ~np.isnan(column(tl, "OBC_TLM_AEST.AE_CYCLES")) & time_mask(c, t)
    require(t[m], c, "OBC_TLM_AEST rows", window=(c.get("from_s", "start"), c.get("until_s", "end")))
    rows = m.copy()
    for k, v in c.get("where", {}).items():
        x = column(tl, f"OBC_TLM_AEST.{k}")
        require(x[rows], {}, f"OBC_TLM_AEST.{k}")  # on every row of the window, not only those still matching
        vals = v if isinstance(v, list) else [v]
        m &= np.isin(np.nan_to_num(x, nan=-1), vals)
    return int(np.count_nonzero(m))


@metric
def gro_attest_star_id_errors(ctx, c):
    """ATTEST cycles in the window whose identified star (AE_HR, the BSC HR of the catalogue entry matched)
    differs from the star the simulated tracker really tracks (truth fhst<n>_hr at that time): wrong
    identifications. Cycles without an FHST update are not counted. Fails when the window holds fewer than
    min_samples (default 1) FHST cycles (with AE_VSD = 1): no identification is not a correct one."""
    tr = ctx["truth"]
    t, x = _attest_rows(ctx, ["OBC_TLM_AEST.AE_SENSOR", "OBC_TLM_AEST.AE_VSD", "OBC_TLM_AEST.AE_HR"])
    ok = (x[:, 1] > 0.5) & (x[:, 0] < 1.5) & time_mask(c, t)
    tt = column(tr, "t_s")
    k = np.nonzero(ok)[0]
    require(t[k], c, "ATTEST FHST cycles", window=(c.get("from_s", "start"), c.get("until_s", "end")))
    units = np.round(x[k, 0]).astype(int) + 1
    j = np.minimum(np.searchsorted(tt, t[k] - 1e-6), len(tt) - 1)
    # the average STARAVG took spans the last 1.024 s: the tracker must have held that star all along
    j0 = np.maximum(0, np.searchsorted(tt, t[k] - 1.2))
    bad = 0
    for u in np.unique(units):
        hr = column(tr, f"fhst{u}_hr")
        # first row of the run of equal values each row belongs to: the star held on [j0, j] is hr[j] from
        # run_start[j] on (a NaN breaks every run)
        change = np.concatenate([[True], hr[1:] != hr[:-1]])
        run_start = np.maximum.accumulate(np.where(change, np.arange(len(hr)), 0))
        sel = units == u
        ju, j0u, want = j[sel], j0[sel], x[k[sel], 2]
        held = (j0u > ju) | ((hr[ju] == want) & (run_start[ju] <= j0u))  # an empty span holds trivially
        bad += int(np.count_nonzero(~held))
    return bad


@metric
def gro_attest_stars_identified(ctx, c):
    """Distinct stars (BSC HR in OBC_TLM_AEST.AE_HR) that gave applied ATTEST updates inside the window; stars
    already used before `exclude_before_s` are not counted (the stars found again after a slew). Fails when
    the window holds no OBC_TLM_AEST row."""
    t, x = _attest_rows(ctx, ["OBC_TLM_AEST.AE_UPDATE", "OBC_TLM_AEST.AE_HR"])
    require(t[time_mask(c, t)], c, "OBC_TLM_AEST rows", window=(c.get("from_s", "start"), c.get("until_s", "end")))
    upd = (x[:, 0] > 0.5) & (x[:, 1] > 0.5)
    before = set(x[upd & (t < c.get("exclude_before_s", -np.inf)), 1].astype(int).tolist())
    now = set(x[upd & time_mask(c, t), 1].astype(int).tolist())
    return len(now - before)


# ----------------------------------------------------------------------------- consistency against chi-square
GRO_ATTEST_PERIOD_S = 32.768  # GRO-5.2.3.4-R1: one ATTEST cycle
GAUSS_3SIGMA_OUT = 0.0026997960632601866  # P(|z| > 3) of a standard normal: 1 - erf(3 / sqrt 2)


def _effective_cycles(c, n):
    """Independent samples a window of n consecutive ATTEST cycles holds: n x min(1, T / decorrelation_s).
    Errors of consecutive cycles are correlated (the filter forgets slowly, the Earth occultations carry one
    error through many cycles), so n cycles hold fewer independent samples; decorrelation_s (required, s) is
    the scenario's integrated correlation time of the statistic, derived before the run (D-086)."""
    tau = c.get("decorrelation_s")
    if tau is None or not tau > 0:
        raise ValueError("decorrelation_s (s, > 0) is required")
    return n * min(1.0, GRO_ATTEST_PERIOD_S / float(tau))


def _normalised_checked(ctx, c):
    """The normalised errors of the window (_attest_normalised) of `state` attitude (default) or drift,
    N x 3, refused when fewer than min_samples cycles (default 10) or any value is not finite."""
    _, za, zb = _attest_normalised(ctx, c)
    z = zb if c.get("state", "attitude") == "drift" else za
    need = int(c.get("min_samples", 10))
    if len(z) < need:
        raise ValueError(f"{len(z)} ATTEST cycles in the window, fewer than min_samples {need}")
    if not np.all(np.isfinite(z)):
        raise ValueError("non-finite normalised error in the window")
    return z


@metric
def gro_attdet_nees_chi2(ctx, c):
    """Chi-square consistency of ATTEST's covariance: the mean NEES per degree of freedom (as gro_attdet_nees)
    over the N cycles of the window, placed in its distribution for a consistent filter. With N_eff
    independent samples (_effective_cycles) of 3 dof the mean is chi-square(3 N_eff) / (3 N_eff); the metric
    returns the cumulative probability F = chi2_cdf(3 N_eff x mean, 3 N_eff), so a two-sided 95 % test is
    op "in" [0.025, 0.975] (F < 0.025: the covariance is too pessimistic; F > 0.975: overconfident). The mean,
    N, N_eff and the interval of the mean go to the notes."""
    z = _normalised_checked(ctx, c)
    mean = float(np.mean(np.sum(z * z, axis=1) / 3.0))
    neff = _effective_cycles(c, len(z))
    k = 3.0 * neff
    lo, hi = chi2.nees_interval(neff, 3)
    ctx.setdefault("notes", []).append(
        f"ATTEST {c.get('state', 'attitude')} NEES {mean:.3f} over {len(z)} cycles (N_eff {neff:.1f}): "
        f"95 % interval [{lo:.3f}, {hi:.3f}]")
    return chi2.chi2_cdf(k * mean, k)


@metric
def gro_attdet_3sigma_binom(ctx, c):
    """Per-axis errors outside the filter's 3 sigma (|e_i| > 3 sigma_i, `state` attitude or drift) against the
    Gaussian figure: of n = round(3 N_eff) independent (cycle, axis) samples (_effective_cycles) a consistent
    filter has X ~ binomial(n, 0.0027) outside. The observed fraction outside f counts as k = round(f n)
    independent samples; the metric returns P(X >= k), the probability of at least that many for a
    consistent filter (1 when none is outside): op ">=" 0.025 is a one-sided 97.5 % test."""
    z = _normalised_checked(ctx, c)
    f_out = float(np.mean(np.abs(z) > 3.0))
    n = max(1, int(round(3.0 * _effective_cycles(c, len(z)))))
    k = int(round(f_out * n))
    p = 1.0 - chi2.binom_cdf(k - 1, n, GAUSS_3SIGMA_OUT)
    ctx.setdefault("notes", []).append(
        f"ATTEST {c.get('state', 'attitude')} {100 * (1 - f_out):.2f} % inside 3 sigma over {len(z)} cycles "
        f"(n = {n} independent samples, {k} outside)")
    return p
