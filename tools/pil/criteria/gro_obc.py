"""GRO OBC metrics: the ground-command acknowledgements (OBC_CMD_ACK against the expected list the command-test
scenario carries), and the OBC's processed outputs in its telemetry (GYROCOMP rates, FSSPROC Sun, MAGPROC
field, TACPRO wheel momenta, STARAVG averages, STARDAT line of sight, onboard ephemeris, ORIENT, OCCULT, the
KININT attitude estimate) against simulator truth."""
import math

import numpy as np

from .. import gro_cmd
from .core import column, metric, require, stat, time_mask
from .gro_common import (ARCSEC, GRO_FHST_KST_RAD, GRO_FHST_MOUNT, GRO_FSS_MOUNT, align, att_body_error,
                         quat_rotate_inv, star_in_tracker, truth_vec)

GRO_WHEEL_INERTIA = 0.848035            # kg m2, the flight nominal I_rw (D-052; the truth wheels: D-133)
GRO_PREFILTER_DELAY_S = 2.0 / (2.0 * math.pi * 0.1)  # two first-order 0.1 Hz stages (seed 5.2.1.1): 3.183 s


# ----------------------------------------------------------------------------- ground commands
def _acks(ctx):
    """OBC_CMD_ACK frames in telemetry order: [(t, seq, opcode, status, value_bits)]."""
    tl = ctx["telemetry"]
    t, q = column(tl, "t_s"), column(tl, "OBC_CMD_ACK.ACK_SEQ")
    op, st, val = (column(tl, f"OBC_CMD_ACK.ACK_{k}") for k in ("OPCODE", "STATUS", "VALUE"))
    ok = ~np.isnan(q)
    return [(float(a), int(b), int(c), int(d), int(e)) for a, b, c, d, e in zip(t[ok], q[ok], op[ok], st[ok], val[ok])]


@metric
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
    n_counted = sum(1 for e in expect if "only" not in c or c["only"] in e.get("req", []))
    if n_counted == 0:  # nothing to judge: 0 mismatches would be no evidence
        raise ValueError(f"no expected acknowledgements{' tagged ' + c['only'] if 'only' in c else ''}")
    got = _acks(ctx)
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


@metric
def gro_obc_ack_count_error(ctx, c):
    """OBC_CMD_ACK frames in telemetry minus the GND_CMD frames the scenario's ground list puts on the bus
    (every frame, whatever its length, must be acknowledged once: GRO-D-R7)."""
    sent = sum(1 for g in gro_cmd.resolve_ground(ctx["scenario"]) for f in g["frames"]
               if f["id"] == gro_cmd.GND_CMD_ID)
    if sent == 0:
        raise ValueError("the scenario sends no GND_CMD frame")
    return float(len(_acks(ctx)) - sent)


# ----------------------------------------------------------------------------- OBC outputs against truth
@metric
def gro_obc_rate_error(ctx, c):
    """OBC GYROCOMP body rate W (OBC_TLM_RATE) minus truth (arcsec/s, every axis). W at t is the filtered count
    change over the last ACSINT (512 ms) / ACSINT, so the truth it is compared with is the mean truth body rate
    over [t - 0.512 - D, t - D], D = the prefilter's ramp delay, two first-order 0.1 Hz stages:
    2 / (2 pi 0.1 Hz) = 3.18 s (seed 5.2.1.1, GRO-5.2.1.1-R2). Samples before settle_s (default 60 s) are not
    judged. `stat`: max or rms."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_RATE.W_X", "OBC_TLM_RATE.W_Y", "OBC_TLM_RATE.W_Z", "OBC_TLM_RATE.W_VALID"]
    t = column(tl, "t_s")
    m = ~np.isnan(column(tl, cols[0]))
    t = t[m]
    w = np.stack([column(tl, cc)[m] for cc in cols[:3]], axis=1)
    ok = (column(tl, cols[3])[m] > 0.5) & (t >= c.get("settle_s", 60.0)) & time_mask(c, t)
    tt = column(tr, "t_s")
    wt = np.stack([column(tr, n) for n in ("wx", "wy", "wz")], axis=1)
    # mean over the window from the cumulative trapezoid of the truth rate
    cum = np.vstack([np.zeros((1, 3)), np.cumsum(0.5 * (wt[1:] + wt[:-1]) * np.diff(tt)[:, None], axis=0)])
    d, a = c.get("delay_s", GRO_PREFILTER_DELAY_S), 0.512
    t1, t0 = t[ok] - d, t[ok] - d - a
    ang = lambda x: np.stack([np.interp(x, tt, cum[:, i]) for i in range(3)], axis=1)  # noqa: E731
    ref = (ang(t1) - ang(t0)) / a
    return stat((w[ok] - ref).ravel() / ARCSEC, c)


@metric
def gro_obc_sun_error(ctx, c):
    """OBC FSSPROC Sun angles atan(TA), atan(TB) (OBC_TLM_SUN with SUNPRS = 1) minus the truth angles of the
    apparent Sun in the App. A.9 frame of the head the OBC used (FSS_HN) (deg). Fails with fewer than
    `min_samples` (default 5)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_SUN.FSS_TA", "OBC_TLM_SUN.FSS_TB", "OBC_TLM_SUN.FSS_SUNPRS", "OBC_TLM_SUN.FSS_HN"]
    m, j = align(ctx, cols)
    prs = column(tl, cols[2])[m] > 0.5
    if np.count_nonzero(prs) < c.get("min_samples", 5):
        raise ValueError(f"OBC Sun present in only {np.count_nonzero(prs)} samples")
    hn = column(tl, cols[3])[m][prs].astype(int)
    sb = truth_vec(tr, ["sun_bx", "sun_by", "sun_bz"], j)[prs]
    s = np.matmul(np.stack(GRO_FSS_MOUNT)[hn], sb[:, :, None])[:, :, 0]  # each sample in its head's frame
    a_t, b_t = np.arctan2(s[:, 0], s[:, 2]), np.arctan2(s[:, 1], s[:, 2])
    a_m, b_m = np.arctan(column(tl, cols[0])[m][prs]), np.arctan(column(tl, cols[1])[m][prs])
    ctx.setdefault("notes", []).append(f"OBC FSS {np.count_nonzero(prs)} samples")
    return stat(np.degrees(np.concatenate([a_m - a_t, b_m - b_t])), c)


@metric
def gro_obc_field_error(ctx, c):
    """OBC MAGPROC field BE (OBC_TLM_FIELD, gauss, with BE_VALID) minus the truth field in body axes (nT, per
    axis), inside the optional [from_s, until_s] window."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_FIELD.BE_X", "OBC_TLM_FIELD.BE_Y", "OBC_TLM_FIELD.BE_Z", "OBC_TLM_FIELD.BE_VALID"]
    m, j = align(ctx, cols)
    t = column(tl, "t_s")[m]
    ok = (column(tl, cols[3])[m] > 0.5) & time_mask(c, t)
    be = np.stack([column(tl, cc)[m] for cc in cols[:3]], axis=1)[ok] * 1e-4  # G -> T
    return stat((be - truth_vec(tr, ["bx", "by", "bz"], j)[ok]).ravel() * 1e9, c)


@metric
def gro_obc_wheel_error(ctx, c):
    """OBC TACPRO wheel momenta HW (OBC_TLM_WHEEL, N m s) minus I_rw x the truth speed relative to the body
    (N m s), max over the four wheels, with I_rw = 0.848035 kg m2 the nominal that the flight KWS is built on:
    GRO-5.2.1.4-R6's HW = KWS NW against the truth wheel angle. Not the truth momentum: the truth wheels have
    their own inertias (D-133, +-1 %), a difference R6's equation cannot see."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = [f"OBC_TLM_WHEEL.HW{i}" for i in range(1, 5)]
    m, j = align(ctx, cols)
    t = column(tl, "t_s")[m]
    ok = t >= c.get("settle_s", 1.0)
    e = [(column(tl, cols[i])[m] - GRO_WHEEL_INERTIA * column(tr, f"ws{i + 1}")[j])[ok] for i in range(4)]
    return stat(np.concatenate(e), c)


@metric
def gro_obc_star_error(ctx, c):
    """OBC STARAVG averages FHHA, FHVA of FHST `unit` (OBC_TLM_STARn with IVASD = 1) minus the mean of the truth
    star angles (H = atan2(y, z), V = atan2(-x, z) in the App. A.8 frame, as gro_fhst_error) at the four
    256-ms samples the average holds (arcsec). The star is the one truth tracks at all four samples;
    averages spanning a star change are not judged."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    u = int(c["unit"])
    cols = [f"OBC_TLM_STAR{u}.STAR{u}_FHHA", f"OBC_TLM_STAR{u}.STAR{u}_FHVA", f"OBC_TLM_STAR{u}.STAR{u}_IVASD"]
    m, j = align(ctx, cols)
    ok = (column(tl, cols[2])[m] > 0.5) & time_mask(c, column(tl, "t_s")[m])
    ok &= j >= 6
    jj = j[ok]
    hr = column(tr, f"fhst{u}_hr")
    if len(jj):  # (none: the min_samples check below says so)
        require(hr[jj], {}, f"truth fhst{u}_hr at the STAR{u} averages")  # NaN > 0 is false: no silent skip
    lag = [0, 2, 4, 6]  # ticks of 128 ms back to the four samples
    same = np.all([hr[jj - k] == hr[jj] for k in lag], axis=0) & (hr[jj] > 0)
    jj = jj[same]
    if len(jj) < c.get("min_samples", 100):
        raise ValueError(f"OBC STAR{u}: only {len(jj)} valid averages")
    h_t = np.zeros(len(jj))
    v_t = np.zeros(len(jj))
    for k in lag:
        sv = star_in_tracker(ctx, u, hr[jj - k], jj - k, c.get("aberration", True))
        h_t += np.arctan2(sv[:, 1], sv[:, 2]) / len(lag)
        v_t += np.arctan2(-sv[:, 0], sv[:, 2]) / len(lag)
    fh = column(tl, cols[0])[m][ok][same] * GRO_FHST_KST_RAD
    fv = column(tl, cols[1])[m][ok][same] * GRO_FHST_KST_RAD
    ctx.setdefault("notes", []).append(f"OBC STAR{u} {len(jj)} averages, {len(set(hr[jj].astype(int)))} stars")
    return stat(np.concatenate([fh - h_t, fv - v_t]) / ARCSEC, c)


@metric
def gro_obc_los_error(ctx, c):
    """OBC STARDAT line of sight (OBC_TLM_LOS: XSC, YSC, ZSC = sqrt(1 - XSC^2 - YSC^2), in the axes of FHST
    LOS_FHST) minus the truth star direction in that frame averaged over the four samples of the STARAVG
    average it was computed from (arcsec, angle between the two) inside [from_s, until_s]. `min_samples` default 5."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_LOS.LOS_XSC", "OBC_TLM_LOS.LOS_YSC", "OBC_TLM_LOS.LOS_FHST", "OBC_TLM_LOS.LOS_VALID"]
    m, j = align(ctx, cols)
    ok = (column(tl, cols[3])[m] > 0.5) & (j >= 6) & time_mask(c, column(tl, "t_s")[m])  # from_s / until_s
    units = column(tl, cols[2])[m].astype(int) + 1
    rows = np.nonzero(ok)[0]
    ks = j[rows][:, None] - np.array([0, 2, 4, 6])  # truth rows of the four samples of each average
    mean_sv = np.zeros((len(rows), 3))
    judged = np.zeros(len(rows), dtype=bool)
    for u in np.unique(units[rows]):
        sel = units[rows] == u
        hr = require(column(tr, f"fhst{u}_hr")[ks[sel]], {}, f"truth fhst{u}_hr at the LOS samples")
        keep = ~(hr[:, 0] <= 0) & ~np.any(hr != hr[:, :1], axis=1)  # one star tracked at all four samples
        sel[sel] = keep
        sv = star_in_tracker(ctx, int(u), hr[keep].ravel(), ks[sel].ravel(), c.get("aberration", True))
        mean_sv[sel] = sv.reshape(-1, 4, 3).mean(axis=1)
        judged |= sel
    sv, rows = mean_sv[judged], rows[judged]
    # 1-D dot products (x.dot(x) in np.linalg.norm, los @ sv) row by row: the stacked matmul computes each as
    # the same BLAS dot the per-sample loop used, so the angles are the same to the last bit
    dot = lambda a, b: np.matmul(a[:, None, :], b[:, :, None])[:, 0, 0]  # noqa: E731
    sv = sv / np.sqrt(dot(sv, sv))[:, None]
    x, y = column(tl, cols[0])[m][rows], column(tl, cols[1])[m][rows]
    zz = 1.0 - x * x - y * y
    los = np.stack([x, y, np.sqrt(np.where(zz > 0.0, zz, 0.0))], axis=1)
    d = require(dot(los, sv), c, "OBC LOS judged samples", 5)  # before the clamp, which would read NaN as 1
    errs = [math.acos(v) / ARCSEC for v in np.where(d < 1.0, d, 1.0).tolist()]
    ctx.setdefault("notes", []).append(f"OBC LOS {len(errs)} samples")
    return stat(errs, c)


@metric
def gro_obc_position_error(ctx, c):
    """|OBC onboard ephemeris GROP (OBC_TLM_POS) - truth position| (m), max (or rms) over the valid samples."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_POS.GROP_X", "OBC_TLM_POS.GROP_Y", "OBC_TLM_POS.GROP_Z", "OBC_TLM_POS.GROP_VALID"]
    m, j = align(ctx, cols)
    ok = column(tl, cols[3])[m] > 0.5
    p = np.stack([column(tl, cc)[m] for cc in cols[:3]], axis=1)[ok]
    return stat(np.linalg.norm(p - truth_vec(tr, ["r_x", "r_y", "r_z"], j)[ok], axis=1), c)


@metric
def gro_obc_orient_error(ctx, c):
    """OBC ORIENT Earth-centre azimuth/elevation (OBC_TLM_ORIENT GEOAZ, GEOEL) minus the same from truth
    (-r in body axes: GEOAZ = atan2(-Q2, -Q1) in [0, 2 pi), GEOEL = acos(-Q3/|Q|), GRO-5.2.2.2-R5) (rad), inside
    [from_s, until_s]: ORIENT uses the attitude the ground loaded (Q1..Q4) until KININT exists, so the window
    must be one where the truth attitude equals it."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_ORIENT.GEOAZ", "OBC_TLM_ORIENT.GEOEL", "OBC_TLM_OCCULT.ORIENT_VALID"]
    m, j = align(ctx, cols[:2])
    t = column(tl, "t_s")[m]
    ok = time_mask(c, t) & (t > 2.1)
    q = truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
    rb = quat_rotate_inv(q / np.linalg.norm(q, axis=1)[:, None], truth_vec(tr, ["r_x", "r_y", "r_z"], j))
    az_t = np.mod(np.arctan2(-rb[:, 1], -rb[:, 0]), 2 * math.pi)
    el_t = np.arccos(-rb[:, 2] / np.linalg.norm(rb, axis=1))
    daz = (column(tl, cols[0])[m] - az_t + math.pi) % (2 * math.pi) - math.pi
    return stat(np.concatenate([daz[ok], (column(tl, cols[1])[m] - el_t)[ok]]), c)


@metric
def gro_obc_occult_errors(ctx, c):
    """Samples where OBC OCCULT's OCSTATn (OBC_TLM_OCCULT) differs from truth: FHST n is occulted when the angle
    between its boresight (App. A.8, body) and the truth Earth centre is below asin(6500 km / |r|) + IFOV
    (IFOV 4 sqrt(2) deg, GRO-5.2.2.3-R2..R4). Samples within margin_rad (default 0.011: the 1e-2 rad accuracy
    of GRO-5.2.2.3-R1 plus the 1e-4 rad GEOAZ/GEOEL LSB) of the boundary, or outside [from_s, until_s], are not
    judged. Fails when fewer than min_samples (default 1) samples are judged for either tracker, or the truth
    attitude or position is NaN on a sample in the window: 0 errors over no judged sample is no evidence."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_OCCULT.OCSTAT1", "OBC_TLM_OCCULT.OCSTAT2", "OBC_TLM_OCCULT.ORIENT_VALID"]
    m, j = align(ctx, cols)
    t = column(tl, "t_s")[m]
    ok = time_mask(c, t) & (column(tl, cols[2])[m] > 0.5)
    q = truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
    r = truth_vec(tr, ["r_x", "r_y", "r_z"], j)
    require(np.hstack([q, r])[ok], {}, "OCCULT samples with ORIENT_VALID (truth q, r)",
            window=(c.get("from_s", "start"), c.get("until_s", "end")))
    rb = quat_rotate_inv(q / np.linalg.norm(q, axis=1)[:, None], -r)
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
        got = column(tl, cols[u - 1])[m] > 0.5
        require(t[ok & sure], c, f"OCSTAT{u} judged samples")
        bad += int(np.count_nonzero(ok & sure & (exp != got)))
        ctx.setdefault("notes", []).append(f"OCSTAT{u}: {int(np.count_nonzero(ok & sure & exp))} occulted samples")
    return float(bad)


@metric
def gro_obc_attitude_error(ctx, c):
    """Angle between the OBC's attitude estimate EPA (OBC_TLM_ATT: GCI -> body, Q1..Q3 vector, Q4 >= 0 scalar,
    Wertz A(q)) and truth (q_ib, body -> GCI) (arcsec), inside [from_s, until_s]. With `per_s`, the error
    divided by the time since from_s (default 0) is returned instead (a drift rate, arcsec/s)."""
    t, e, valid = att_body_error(ctx)
    ok = valid & time_mask(c, t)
    # the body error vector is 2 vec(dq) = 2 sin(angle / 2) axis
    half = np.clip(np.linalg.norm(e, axis=1) * ARCSEC / 2.0, 0.0, 1.0)
    ang = 2.0 * np.arcsin(half) / ARCSEC
    if c.get("per_s"):
        dt = t - c.get("from_s", 0.0)
        keep = ok & (dt > c.get("min_dt_s", 60.0))
        return stat(ang[keep] / dt[keep], c)
    return stat(ang[ok], c)
