"""GRO simulator metrics: the sensor registers decoded from bus.log (telemetry.csv, engineering units of
fsw/icd/gro.dbc) against simulator truth (truth.csv) at the same simulation time (IRU, FSS, TAM, FHST, wheel
tachometers, SCLK, eclipse timing), and the environmental torques against independent estimates with the
momentum budget. The sensor metrics need truth at every tick (truth_period_s = the 128-ms tick)."""
import csv
import math
import os

import numpy as np

from .. import icd
from .core import column, metric, require, stat, window_end, window_start
from .gro_common import (ARCSEC, GRO_FHST_COUNT_LIMIT, GRO_FHST_KST_RAD, GRO_FSS_MOUNT, GRO_IRU_AXIS,
                         GRO_IRU_GYRO, GRO_IRU_LSB_RAD, GRO_IRU_MODULUS, GRO_SCLK_EPOCH_JD, GRO_TACH_MODULUS,
                         GRO_TACH_PERIOD_S, GRO_TACH_RAD_PER_COUNT, GRO_TICK_S, align, quat_rotate, quat_rotate_inv,
                         star_in_tracker, truth_vec)

GRO_MU = 3.986005e14        # GRO-2.2.5.3-R1
SOLAR_PRESSURE_1AU = 4.56e-6  # N/m2, fully absorbed (seed Sec 2.2.5.2)
SURFACES = os.path.join(icd.ROOT, "data", "gro", "app_b_surfaces.csv")


# ----------------------------------------------------------------------------- decoded counts vs truth
def _iru_increments(ctx, c):
    """Per IRU channel of the gyros in `gyros` (1..3; default all): (count increments over consecutive ticks
    in one range, the truth angle over each (trapezoid of the body rate on the channel's input axis) in the
    same counts, the LSB in rad, the tick lengths) - the measured and the expected side of a tick."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    chans = ["IRU_A.IRU_CH1", "IRU_A.IRU_CH2", "IRU_A.IRU_CH3", "IRU_A.IRU_CH4", "IRU_B.IRU_CH5", "IRU_B.IRU_CH6"]
    lows = ["IRU_B.IRU_LOW_G1", "IRU_B.IRU_LOW_G2", "IRU_B.IRU_LOW_G3"]
    m, j = align(ctx, chans + lows)
    t = column(tl, "t_s")[m]
    w = truth_vec(tr, ["wx", "wy", "wz"], j)
    dt = np.diff(t)
    consecutive = np.abs(dt - GRO_TICK_S) < 1e-6
    gyros = [g - 1 for g in c.get("gyros", [1, 2, 3])]
    for ch in range(6):
        g = GRO_IRU_GYRO[ch]
        if g not in gyros:
            continue
        N = column(tl, chans[ch])[m]
        low = column(tl, lows[g])[m]
        half, mod = float(GRO_IRU_MODULUS // 2), float(GRO_IRU_MODULUS)
        dn = (N[1:] - N[:-1] + half) % mod - half
        ok = consecutive & (low[1:] == low[:-1])
        lsb = np.where(low[1:] > 0.5, GRO_IRU_LSB_RAD[1], GRO_IRU_LSB_RAD[0])
        expect = 0.5 * (w[1:, GRO_IRU_AXIS[ch]] + w[:-1, GRO_IRU_AXIS[ch]]) * dt / lsb
        yield dn[ok], expect[ok], lsb[ok], dt[ok]


@metric
def gro_iru_residual(ctx, c):
    """IRU count increment over each tick minus truth (body rate, trapezoid over the tick, on the channel's
    input axis) in counts of the channel's LSB (range from IRU_B.IRU_LOW_Gn), over the channels of `gyros`
    (1..3; default all). With `remove_bias` (default true) each channel's mean residual (its turn-on bias,
    a unit error the OBC calibrates) is removed first. `stat`: max (default) or rms."""
    worst, sq, n = 0.0, 0.0, 0
    for dn, expect, _, _ in _iru_increments(ctx, c):
        r = dn - expect
        if len(r) == 0:
            continue
        require(r, {}, "IRU increments")  # a NaN would vanish in max() below
        if c.get("remove_bias", True):
            r = r - np.mean(r)
        worst = max(worst, float(np.max(np.abs(r))))
        sq += float(np.sum(r * r))
        n += len(r)
    if n == 0:
        raise ValueError("no consecutive IRU samples")
    ctx.setdefault("notes", []).append(f"IRU {n} increments")
    return worst if c.get("stat", "max") == "max" else math.sqrt(sq / n)


@metric
def gro_iru_bias(ctx, c):
    """Largest |mean residual| of the IRU count increments (gro_iru_residual without bias removal) over the
    channels of `gyros`, as a rate in arcsec/s: the turn-on bias seen on the bus (the mean of the increments
    telescopes, so quantisation adds at most one count over the whole run). Fails when a channel has fewer
    than min_samples (default 1) increments or a NaN one (the mean of none is no bias of 0)."""
    worst = 0.0
    n = 0
    for dn, expect, lsb, dt in _iru_increments(ctx, c):
        r = require((dn - expect) * lsb / dt, c, "IRU increments of a channel")
        worst = max(worst, abs(float(np.mean(r))) / ARCSEC)
        n += 1
    if n == 0:
        raise ValueError("no IRU channel judged")
    return worst


@metric
def gro_fss_error(ctx, c):
    """FSS head `head` (1, 2): |decoded alpha, beta - truth| (deg) over the samples with FSS_Hn_PRS = 1; truth
    = atan2 of the truth Sun vector (apparent, body) in the App. A.9 head frame. `stat`: max (default) or rms.
    Fails with fewer than `min_samples` (default 100) present samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    h = int(c["head"])
    cols = [f"FSS.FSS_H{h}_ALPHA", f"FSS.FSS_H{h}_BETA", f"FSS.FSS_H{h}_PRS"]
    m, j = align(ctx, cols)
    prs = column(tl, cols[2])[m] > 0.5
    if np.count_nonzero(prs) < c.get("min_samples", 100):
        raise ValueError(f"FSS head {h} present in only {np.count_nonzero(prs)} samples")
    s = truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j)[prs] @ GRO_FSS_MOUNT[h - 1].T
    a_t, b_t = np.arctan2(s[:, 0], s[:, 2]), np.arctan2(s[:, 1], s[:, 2])
    a_m, b_m = np.arctan(column(tl, cols[0])[m][prs]), np.arctan(column(tl, cols[1])[m][prs])
    e = np.degrees(np.concatenate([a_m - a_t, b_m - b_t]))
    ctx.setdefault("notes", []).append(f"FSS{h} {np.count_nonzero(prs)} samples")
    return stat(e, c, f"FSS head {h} errors")


@metric
def gro_fss_presence_errors(ctx, c):
    """Samples where FSS head `head` reports presence differently from truth: expected present when the
    spacecraft is lit and both truth angles are within half_fov_deg (32) of the boresight; samples within
    margin_deg (default 0.2) of the FOV edge or within guard_s (default 0.3 s) of a truth shadow transition
    are not judged. Fails with fewer than min_samples (default 1) judged samples or a NaN truth sample."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    h = int(c["head"])
    m, j = align(ctx, [f"FSS.FSS_H{h}_PRS"])
    prs = column(tl, f"FSS.FSS_H{h}_PRS")[m] > 0.5
    s = truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j) @ GRO_FSS_MOUNT[h - 1].T
    a, b = np.degrees(np.arctan2(s[:, 0], s[:, 2])), np.degrees(np.arctan2(s[:, 1], s[:, 2]))
    half, margin = c.get("half_fov_deg", 32.0), c.get("margin_deg", 0.2)
    inside = (s[:, 2] > 0) & (np.abs(a) <= half - margin) & (np.abs(b) <= half - margin)
    outside = (s[:, 2] <= 0) | (np.abs(a) > half + margin) | (np.abs(b) > half + margin)
    tt = column(tr, "t_s")
    shadow = column(tr, "shadow")
    edges = tt[np.nonzero(np.diff(shadow) != 0)[0] + 1]
    t = tt[j]
    near = np.zeros(len(t), dtype=bool)
    if len(edges):  # the nearest transition is the one before or the one after t
        k = np.searchsorted(edges, t)
        for e in (edges[np.maximum(k - 1, 0)], edges[np.minimum(k, len(edges) - 1)]):
            near |= np.abs(t - e) <= c.get("guard_s", 0.3)
    lit = shadow[j] < 0.5
    expect_on = inside & lit & ~near
    expect_off = (outside | ~lit) & ~near
    # a NaN truth Sun or shadow is neither inside nor outside: fail rather than leave it unjudged
    require(np.hstack([s, shadow[j][:, None]]), {}, f"FSS head {h} truth Sun and shadow")
    require(t[expect_on | expect_off], c, f"FSS head {h} judged samples")
    return float(np.count_nonzero(expect_on & ~prs) + np.count_nonzero(expect_off & prs))


@metric
def gro_tam_error(ctx, c):
    """TAM `unit` (1, 2): |decoded field - truth field in body| (nT, per axis; TAM axes = body) over the samples
    where the truth torquer dipoles are all zero (no coil coupling). `stat`: max (default) or rms."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    cols = [f"TAM{u}.TAM{u}_X", f"TAM{u}.TAM{u}_Y", f"TAM{u}.TAM{u}_Z", f"TAM{u}.TAM{u}_ON"]
    m, j = align(ctx, cols)
    on = column(tl, cols[3])[m] > 0.5
    dip = truth_vec(tr, ["mta_m1", "mta_m2", "mta_m3"], j)
    use = on & np.all(dip == 0.0, axis=1)
    if not np.any(use):
        raise ValueError(f"no TAM{u} sample with zero torquer dipoles")
    meas = np.stack([column(tl, cc)[m] for cc in cols[:3]], axis=1)[use]
    e = (meas - truth_vec(tr, ["bx", "by", "bz"], j)[use]) * 1e9
    return stat(e.ravel(), c, f"TAM{u} errors")


@metric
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
    m, j = align(ctx, cols)
    hr = require(column(tr, f"fhst{u}_hr")[j], {}, f"truth fhst{u}_hr")  # NaN > 0 is false: no silent skip
    # a star in the outer rim of the +-4 deg TFOV reads the clamped +-2047-count register (+-3.98 deg): not judged
    clamp = GRO_FHST_COUNT_LIMIT * GRO_FHST_KST_RAD * (1.0 - 1e-9)
    unclamped = (np.abs(column(tl, cols[0])[m]) < clamp) & (np.abs(column(tl, cols[1])[m]) < clamp)
    track = (column(tl, cols[2])[m] > 0.5) & (hr > 0) & unclamped
    if np.count_nonzero(track) < c.get("min_samples", 100):
        raise ValueError(f"FHST{u} tracked in only {np.count_nonzero(track)} samples")
    jj = j[track]
    s = star_in_tracker(ctx, u, hr[track], jj, c.get("aberration", True))
    h_t, v_t = np.arctan2(s[:, 1], s[:, 2]), np.arctan2(-s[:, 0], s[:, 2])
    e = np.concatenate([column(tl, cols[0])[m][track] - h_t, column(tl, cols[1])[m][track] - v_t]) / ARCSEC
    ctx.setdefault("notes", []).append(f"FHST{u} {np.count_nonzero(track)} samples, {len(set(hr[track]))} stars")
    return stat(e, c, f"FHST{u} errors")


@metric
def gro_fhst_stars(ctx, c):
    """Number of different stars FHST `unit` tracked (truth fhstN_hr while the frame says TRACK)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    m, j = align(ctx, [f"FHST{u}.FHST{u}_TRACK"])
    hr = require(column(tr, f"fhst{u}_hr")[j], {}, f"truth fhst{u}_hr")  # NaN > 0 is false: no silent skip
    track = (column(tl, f"FHST{u}.FHST{u}_TRACK")[m] > 0.5) & (hr > 0)
    return float(len(set(hr[track].astype(int))))


@metric
def gro_tach_residual(ctx, c):
    """Wheel tach count increments (mod 4096 -> -2048..2047, the 12-bit counter of gro.dbc) minus truth: the wheel
    angle relative to the body over the sample interval (trapezoid on the truth speeds at every tick), in counts
    of 2 pi / 60 rad (60 counts per revolution, gro.dbc TACH); max over the four wheels and all consecutive
    samples (256 ms apart, the TACH period). Fails with fewer than min_samples (default 1) increments of a
    wheel or a NaN one (max() would skip it)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = [f"TACH.TACH{i}_COUNT" for i in range(1, 5)]
    m, j = align(ctx, cols)
    t = column(tl, "t_s")[m]
    tt = column(tr, "t_s")
    worst = 0.0
    ok = np.abs(np.diff(t) - GRO_TACH_PERIOD_S) < 1e-6
    for i in range(4):
        ws = column(tr, f"ws{i + 1}")
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (ws[1:] + ws[:-1]) * np.diff(tt))])  # angle since t0
        ang = cum[j]
        N = column(tl, cols[i])[m]
        half, mod = float(GRO_TACH_MODULUS // 2), float(GRO_TACH_MODULUS)
        dn = (N[1:] - N[:-1] + half) % mod - half
        r = require((dn - np.diff(ang) / GRO_TACH_RAD_PER_COUNT)[ok], c, f"TACH{i + 1} increments")
        worst = max(worst, float(np.max(np.abs(r))))
    return worst


@metric
def gro_sclk_error(ctx, c):
    """|SCLK_S + SCLK_FRAC - (seconds from 1957-09-01 0h to the run epoch + simulation time)| (s), max."""
    tl = ctx["telemetry"]
    t = column(tl, "t_s")
    s, f = column(tl, "SCLK.SCLK_S"), column(tl, "SCLK.SCLK_FRAC")
    ok = ~np.isnan(s) & ~np.isnan(f)
    if not np.any(ok):
        raise ValueError("no SCLK frames")
    epoch = (float(ctx["run"]["epoch_jd_tt"]) - GRO_SCLK_EPOCH_JD) * 86400.0
    e = (s[ok] - math.floor(epoch)) + f[ok] - ((epoch - math.floor(epoch)) + t[ok])
    return float(np.max(np.abs(e)))


@metric
def gro_eclipse_timing(ctx, c):
    """Largest |time of a Sun-presence transition on the bus - the nearest truth shadow transition of the same
    sense| (s). `sensor`: fss (either head present) or css (any cell count > 0). Raises when the bus shows a
    different number of transitions than truth, or when truth has fewer than `min_transitions` (default 2)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    if c["sensor"] == "fss":
        cols = ["FSS.FSS_H1_PRS", "FSS.FSS_H2_PRS"]
        m, _ = align(ctx, cols)
        lit = (column(tl, cols[0])[m] > 0.5) | (column(tl, cols[1])[m] > 0.5)
    else:
        cols = [f"CSS.CSS{i}_COUNT" for i in range(1, 5)]
        m, _ = align(ctx, cols)
        lit = np.any(np.stack([column(tl, cc)[m] for cc in cols], axis=1) > 0, axis=1)
    t = column(tl, "t_s")[m]
    tt = column(tr, "t_s")
    sh = require(column(tr, "shadow"), {}, "truth shadow")  # a NaN would read as two transitions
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


# ----------------------------------------------------------------------------- torques against independent estimates
def _truth_arrays(ctx):
    tr = ctx["truth"]
    q = np.stack([column(tr, k) for k in ("qw", "qx", "qy", "qz")], axis=1)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    vec = lambda p: np.stack([column(tr, p + a) for a in ("x", "y", "z")], axis=1)  # noqa: E731
    return tr, q, vec


@metric
def gro_torque_closed_form(ctx, c):
    """Largest |T_sim - T_ref| / max |T_ref| over the run for `kind` gravity_gradient (T = 3 mu / r^3 r_b x
    (I r_b), inertia from run.json config, mu of GRO-2.2.5.3-R1) or residual_dipole (T = m x B_body, m from
    the scenario's sim.residual_dipole_Am2), the reference computed here from truth position, attitude and
    field, independently of the simulator."""
    tr, q, vec = _truth_arrays(ctx)
    kind = c["kind"]
    if kind == "gravity_gradient":
        I6 = ctx["run"]["config"]["inertia_kgm2"]
        I = np.array([[I6[0], -I6[3], -I6[4]], [-I6[3], I6[1], -I6[5]], [-I6[4], -I6[5], I6[2]]], dtype=float) \
            if c.get("products_negated") else np.array([[I6[0], I6[3], I6[4]], [I6[3], I6[1], I6[5]],
                                                         [I6[4], I6[5], I6[2]]], dtype=float)
        r_i = np.stack([column(tr, k) for k in ("r_x", "r_y", "r_z")], axis=1)
        rn = np.linalg.norm(r_i, axis=1, keepdims=True)
        r_b = quat_rotate_inv(q, r_i / rn)
        ref = 3.0 * GRO_MU / rn ** 3 * np.cross(r_b, r_b @ I.T)
        sim = vec("tgg_")
    elif kind == "residual_dipole":
        m = np.array(ctx["scenario"]["sim"]["residual_dipole_Am2"], dtype=float)
        B = np.stack([column(tr, k) for k in ("bx", "by", "bz")], axis=1)
        ref = np.cross(np.broadcast_to(m, B.shape), B)
        sim = vec("tres_")
    else:
        raise ValueError(f"unknown kind {kind}")
    scale = float(np.max(np.linalg.norm(ref, axis=1)))
    if scale == 0.0:
        raise ValueError("reference torque is zero throughout")
    ctx.setdefault("notes", []).append(f"{kind}: max |T| {scale:.4g} N m")
    return float(np.max(np.linalg.norm(sim - ref, axis=1))) / scale


def _surfaces(path=None):
    with open(path or SURFACES) as f:
        rows = [r for r in csv.DictReader(ln for ln in f if not ln.startswith("#"))]
    area = sum(float(r["area_m2"]) for r in rows)
    lever = max(math.sqrt(sum(float(r[k]) ** 2 for k in ("cx_m", "cy_m", "cz_m"))) for r in rows)
    return area, lever, max(float(r["cd"]) for r in rows)


@metric
def gro_torque_size(ctx, c):
    """max |T| of `kind` aero or srp as a fraction of an independent upper estimate: every App. B element
    facing the flow (Sun) at once with the largest lever arm, |T| <= q Cd A_sum L_max (aero; q = rho v^2 / 2
    with the scenario's rho at the orbit altitude `rho_kg_m3`, Vallado's exponential table value given in the
    scenario, and the truth speed) or P (1 + 1) A_sum L_max (SRP, full reflection doubling the pressure).
    The criterion asserts the fraction is in a window (it is a size check, not an exact one). For srp it
    also requires |T| = 0 in umbra (returned as +inf when not)."""
    tr, q, vec = _truth_arrays(ctx)
    area, lever, cd = _surfaces()
    lever += c.get("lever_margin_m", 2.0)  # moving arrays and the HGA boom
    if c["kind"] == "aero":
        v = np.linalg.norm(np.stack([column(tr, k) for k in ("v_x", "v_y", "v_z")], axis=1), axis=1)
        bound = 0.5 * c["rho_kg_m3"] * float(np.max(v)) ** 2 * cd * area * lever
        T = np.linalg.norm(vec("taero_"), axis=1)
    elif c["kind"] == "srp":
        bound = SOLAR_PRESSURE_1AU * 2.0 * area * lever / 0.98 ** 2   # closest Earth-Sun distance 0.983 au
        T = np.linalg.norm(vec("tsrp_"), axis=1)
        if np.any(T[column(tr, "shadow") > 0.5] != 0.0):
            return math.inf
    else:
        raise ValueError(f"unknown kind {c['kind']}")
    ctx.setdefault("notes", []).append(f"{c['kind']}: max |T| {np.max(T):.4g} N m, estimate bound {bound:.4g}")
    return float(np.max(T)) / bound


@metric
def gro_momentum_budget(ctx, c):
    """|H(t_end) - H(t0) - integral of the external torques (gg, aero, srp, torquers, residual, thrusters;
    body -> inertial with the truth attitude, trapezoid on the truth grid)| / integral of |T_ext| dt: the
    truth model's angular momentum against its own reported torques (wheel reaction is internal)."""
    tr, q, vec = _truth_arrays(ctx)
    t = column(tr, "t_s")
    T_b = sum(vec(p) for p in ("tgg_", "taero_", "tsrp_", "tmag_", "tres_", "tthr_"))
    T_i = quat_rotate(q, T_b)
    dt = np.diff(t)[:, None]
    integral = np.sum(0.5 * (T_i[1:] + T_i[:-1]) * dt, axis=0)
    H = np.stack([column(tr, k) for k in ("h_x", "h_y", "h_z")], axis=1)
    dH = H[-1] - H[0]
    norm = float(np.sum(0.5 * (np.linalg.norm(T_i[1:], axis=1) + np.linalg.norm(T_i[:-1], axis=1)) * dt[:, 0]))
    ctx.setdefault("notes", []).append(f"momentum: dH {np.linalg.norm(dH):.4g}, int T {np.linalg.norm(integral):.4g}")
    if not norm > 0.0:  # no external torque at all: nothing to budget (and a ZeroDivisionError evaluate() missed)
        raise ValueError("no external torque in truth: the budget has no scale")
    return float(np.linalg.norm(dH - integral)) / norm


# ----------------------------------------------------------------------------- thrust on the orbit (issue 14, D-130)
G0 = 9.80665  # m/s2, the Isp convention


def _burn_prediction(ctx, c):
    """The impulse-predicted burn from the criterion's `burn` figures alone (not the run): `thrusters` x
    `thrust_N` for `on_time_s` of open valve plus `ramp_s` (the trapezoid's (t_fall - t_rise) / 2), `isp_s`,
    `mass0_kg`: impulse J, propellant J / (Isp g0), Delta v = Isp g0 ln(m0 / m1) (rocket equation)."""
    b = c["burn"]
    J = b["thrusters"] * b["thrust_N"] * (b["on_time_s"] + b.get("ramp_s", 0.0))
    dm = J / (b["isp_s"] * G0)
    m0 = b["mass0_kg"]
    return J, dm, b["isp_s"] * G0 * math.log(m0 / (m0 - dm))


@metric
def gro_burn_sma_change(ctx, c):
    """|Delta a_meas - Delta a_pred| / Delta a_pred for a burn from `t0_s` to `t1_s` (truth after the
    thrust has ended). Delta a_meas: the change of truth `sma_energy_m` (-mu / 2E in the orbit's gravity field,
    D-130) between the last sample at or before t0_s and the first at or after t1_s. Delta a_pred =
    2 a^2 v Delta v cos(theta) / mu (Gauss, circular orbit), Delta v from the criterion's thrust, Isp, mass and
    duration (_burn_prediction), a = sma_energy_m, v = |v| and theta the angle between the thrust axis
    (burn `axis_b`, default +Z_B: the OATs) and the velocity, all at the burn start on truth. mu = the orbit's
    (sim::kMuEarth, 3.986004418e14)."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    i0 = np.nonzero(t <= c["t0_s"] + 1e-9)[0]
    i1 = np.nonzero(t >= c["t1_s"] - 1e-9)[0]
    if len(i0) == 0 or len(i1) == 0:
        raise ValueError("truth does not cover the burn window")
    i0, i1 = int(i0[-1]), int(i1[0])
    a = require(column(tr, "sma_energy_m")[[i0, i1]], {}, "truth sma_energy_m", 2)
    v = truth_vec(tr, ("v_x", "v_y", "v_z"), [i0])
    q = truth_vec(tr, ("qw", "qx", "qy", "qz"), [i0])
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    axis = quat_rotate(q, np.array([c["burn"].get("axis_b", [0.0, 0.0, 1.0])], dtype=float))[0]
    vn = float(np.linalg.norm(v[0]))
    cos_t = float(np.dot(axis, v[0]) / (np.linalg.norm(axis) * vn))
    mu = 3.986004418e14
    J, dm, dv = _burn_prediction(ctx, c)
    pred = 2.0 * a[0] ** 2 * vn * dv * cos_t / mu
    meas = a[1] - a[0]
    ctx.setdefault("notes", []).append(f"impulse {J:.1f} N s, dv {dv:.4f} m/s, cos {cos_t:.6f}: "
                                       f"Delta a predicted {pred:.2f} m, measured {meas:.2f} m")
    return abs(meas - pred) / abs(pred)


@metric
def gro_burn_mass(ctx, c):
    """|(m(t0_s) - m(t1_s)) - J / (Isp g0)| / (J / (Isp g0)): the truth mass drop over the burn against the
    propellant the criterion's impulse needs (_burn_prediction)."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    m = column(tr, "mass_kg")
    i0 = np.nonzero(t <= c["t0_s"] + 1e-9)[0]
    i1 = np.nonzero(t >= c["t1_s"] - 1e-9)[0]
    if len(i0) == 0 or len(i1) == 0:
        raise ValueError("truth does not cover the burn window")
    drop = require(m[[int(i0[-1]), int(i1[0])]], {}, "truth mass_kg", 2)
    _, dm, _ = _burn_prediction(ctx, c)
    ctx.setdefault("notes", []).append(f"propellant predicted {dm:.6f} kg, truth {drop[0] - drop[1]:.6f} kg")
    return abs((drop[0] - drop[1]) - dm) / dm


# ----------------------------------------------------------------------------- thruster control on truth
def _truth_attitude_offset_deg(tr):
    """Per-axis rotation of the truth attitude from its first sample, 2 vec(conj(q0) q) in body axes of the
    first sample (deg; the small-angle rotation vector, exact in direction, 2 sin(phi/2) in size), and the
    truth time."""
    q = np.stack([column(tr, n) for n in ("qw", "qx", "qy", "qz")], axis=1)
    q0 = q[0] * np.array([1.0, -1.0, -1.0, -1.0])  # conjugate of the first attitude
    w0, v0 = q0[0], q0[1:]
    w, v = q[:, 0], q[:, 1:]
    # vector part of q0 (x) q = w0 v + w v0 + v0 x v; the sign of the scalar fixes the short way round
    vec = w0 * v + w[:, None] * v0[None, :] + np.cross(v0[None, :], v)
    sca = w0 * w - v @ v0
    vec = np.where((sca < 0.0)[:, None], -vec, vec)
    return column(tr, "t_s"), 2.0 * vec * 180.0 / math.pi


@metric
def gro_truth_attitude_offset(ctx, c):
    """max |rotation of the truth attitude from its t = 0 attitude| about body axis `axis` (0 X, 1 Y, 2 Z) over
    [t0, t1], in deg (2 vec(conj(q0) q), the small-angle rotation vector). For a hold of the initial attitude
    (THRUSTR's DTCP = DINIT = the uplinked initial attitude, WC = 0) this is the truth pointing error."""
    tr = ctx["truth"]
    t, off = _truth_attitude_offset_deg(tr)
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1])
    m = (t >= t0) & (t <= t1)
    x = require(off[m, int(c["axis"])], c, "attitude offset", window=(t0, t1))
    return float(np.max(np.abs(x)))


@metric
def gro_truth_first_time_inside(ctx, c):
    """First truth time >= t0 at which |truth[column]| * scale < threshold (the first entry into a band, e.g. the
    body rate into the thruster law's rate dead band); inf if never. Fails on an empty window or a NaN sample."""
    tr = ctx["truth"]
    t = column(tr, "t_s")
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1])
    m = (t >= t0) & (t <= t1)
    x = np.abs(require(column(tr, c["column"])[m], c, c["column"], window=(t0, t1))) * c.get("scale", 1.0)
    inside = np.nonzero(x < c["threshold"])[0]
    return float(t[m][inside[0]]) if len(inside) else math.inf


@metric
def gro_obc_aerr_max(ctx, c):
    """max |OBC_TLM_AERR.AERR_<axis>| (ATTERR's E, commanded minus the OBC's estimated attitude) over [t0, t1] in
    deg, AERR_VALID samples only: the thruster law's own attitude error (what the law's limit-cycle prediction is
    about), next to the truth criteria that add the estimate's error."""
    tl = ctx["telemetry"]
    ax = "XYZ"[int(c["axis"])]
    t = column(tl, "t_s")
    x = column(tl, f"OBC_TLM_AERR.AERR_{ax}")
    ok = column(tl, "OBC_TLM_AERR.AERR_VALID") > 0.5
    t0, t1 = window_start(ctx, c), window_end(ctx, c, t[-1])
    m = ~np.isnan(x) & ok & (t >= t0) & (t <= t1)
    return float(np.max(np.abs(require(x[m], c, f"AERR_{ax}", window=(t0, t1))))) * 180.0 / math.pi
