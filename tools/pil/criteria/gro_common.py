"""What the GRO metrics share: the constants (from the seed and fsw/icd/gro.dbc), the App. A mountings, the
alignment of telemetry rows with truth rows, quaternion rotations, the bright-star catalogue with
aberration into a tracker frame, and the body-axis error of the OBC's attitude estimate.

The geometry (mounting matrices, LSBs, the aberration formula) is written here from the seed (App. A,
Sec 1.2.1, Eq 2-12) and gro.dbc, independently of the simulator code."""
import csv
import math
import os

import numpy as np

from .. import icd
from .core import column

ARCSEC = math.pi / 648000.0

# ICD facts, read from fsw/icd/gro.dbc through tools/pil/icd.py (never copied): the signal's scale, bit width
# and range where the DBC states them as numbers, its message comment where it states them in words.
GRO_TICK_S = icd.tick_s("gro")                                 # STEP: "tick k (128 ms)"
_IRU_LSB = icd.comment_match("gro", "IRU_A", r"LSB ([\d.]+) arcsec \(high rate\) or ([\d.]+) arcsec \(low rate\)")
GRO_IRU_LSB_RAD = {0: float(_IRU_LSB.group(1)) * ARCSEC,      # high (0) / low (1) range (IRU_LOW_Gn); the
                   1: float(_IRU_LSB.group(2)) * ARCSEC}      # seed's Sec 1.2.1.2 0.8" and 0.05" per count
GRO_IRU_MODULUS = icd.modulus(icd.signal("gro", "IRU_A", "IRU_CH1"))        # 16-bit pulse counters (ch1..6)


def _same_for_all(values, what):
    """The one value every listed signal states (the metrics take one figure for all of them)."""
    if len(set(values)) != 1:
        raise ValueError(f"gro.dbc: {what} differ: {values}")
    return values[0]


_FHST_HV = [icd.signal("gro", f"FHST{u}", f"FHST{u}_{a}") for u in (1, 2) for a in "HV"]
GRO_FHST_KST_RAD = _same_for_all([s.scale for s in _FHST_HV], "FHST H/V scales")          # KST, 7 arcsec
GRO_FHST_COUNT_LIMIT = _same_for_all([icd.count_limit(s) for s in _FHST_HV], "FHST H/V ranges")  # +-2047
GRO_TACH_MODULUS = _same_for_all([icd.modulus(icd.signal("gro", "TACH", f"TACH{i}_COUNT")) for i in range(1, 5)],
                                 "TACH counter widths")                           # 12-bit up/down counters
GRO_TACH_RAD_PER_COUNT = 2.0 * math.pi / float(
    icd.comment_match("gro", "TACH", r"(\d+) counts per wheel revolution").group(1))
GRO_TACH_PERIOD_S = float(icd.comment_match("gro", "TACH", r"Every (\d+) ms").group(1)) / 1000.0
GRO_SCLK_EPOCH_JD = icd.gro_sclk_epoch_jd()                    # SCLK: seconds since 1957-09-01 0h

GRO_IRU_AXIS = [0, 0, 1, 1, 2, 2]                              # ch1..6 = XA, XB, YA, YB, ZA, ZB (App. A.7)
GRO_IRU_GYRO = [0, 2, 1, 2, 0, 1]                              # Table 5-1
_R2 = math.sqrt(0.5)
GRO_FSS_MOUNT = [np.array([[0.0, 1.0, 0.0], [-math.sin(math.radians(60)), 0.0, math.cos(math.radians(60))],
                           [math.cos(math.radians(60)), 0.0, math.sin(math.radians(60))]]),
                 np.array([[0.0, 1.0, 0.0], [math.sin(math.radians(2)), 0.0, math.cos(math.radians(2))],
                           [math.cos(math.radians(2)), 0.0, -math.sin(math.radians(2))]])]   # App. A.9
GRO_FHST_MOUNT = [np.array([[-_R2, -_R2, 0.0], [0.0, 0.0, 1.0], [-_R2, _R2, 0.0]]),
                  np.array([[-_R2, _R2, 0.0], [0.0, 0.0, -1.0], [-_R2, -_R2, 0.0]])]            # App. A.8
SPEED_OF_LIGHT = 299792458.0
EARTH_SPEED = 20.49552 * ARCSEC * SPEED_OF_LIGHT               # IAU 1976 constant of aberration (Eq 2-13 magnitude)
OBLIQUITY_J2000 = math.radians(23.4392911)
STAR_CATALOGUE = os.path.join(icd.ROOT, "data", "stars", "bsc5_v6.csv")


def align(ctx, cols):
    """Telemetry rows where every column in `cols` is present, and the truth row index at each of their
    times (truth.csv must hold every tick). Returns (telemetry mask, truth index array)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    tt = column(tl, "t_s")
    m = np.ones(len(tt), dtype=bool)
    for c in cols:
        m &= ~np.isnan(column(tl, c))
    if not np.any(m):
        raise ValueError(f"no telemetry rows with {cols}")
    us_tl = np.round(tt[m] * 1e6).astype(np.int64)
    us_tr = np.round(column(tr, "t_s") * 1e6).astype(np.int64)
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


def truth_vec(tr, names, j):
    """Truth columns `names` at rows j as an N x len(names) array."""
    return np.stack([column(tr, n)[j] for n in names], axis=1)


def quat_rotate_inv(q, v):
    """v_b = conj(q_ib) v_i for rows of q = (w, x, y, z) and v (N x 3)."""
    w, e = q[:, :1], -q[:, 1:]
    t = 2.0 * np.cross(e, v)
    return v + w * t + np.cross(e, t)


def quat_rotate(q, v):
    """v_i = q_ib v_b for rows of q = (w, x, y, z)."""
    w, e = q[:, :1], q[:, 1:]
    t = 2.0 * np.cross(e, v)
    return v + w * t + np.cross(e, t)


_STARS = {}


def star_units():
    """BSC number -> GCI (J2000) unit vector (seed Eq 2-11) from data/stars/bsc5_v6.csv."""
    if not _STARS:
        with open(STAR_CATALOGUE) as f:
            rows = (line for line in f if not line.startswith("#"))
            for r in csv.DictReader(rows):
                ra, de = math.radians(float(r["ra_deg"])), math.radians(float(r["dec_deg"]))
                _STARS[int(r["hr"])] = (math.cos(de) * math.cos(ra), math.cos(de) * math.sin(ra), math.sin(de))
    return _STARS


def star_in_tracker(ctx, u, hr, jj, aberration=True):
    """Unit vectors (N x 3) of the catalogue stars `hr` (BSC numbers) in the App. A.8 frame of FHST `u` at
    the truth rows jj: aberrated (Eq 2-12, first order) with the Earth's velocity (Eq 2-13: speed
    c * 20.49552", direction R x W, R = Earth -> Sun, W = J2000 ecliptic pole) plus the truth spacecraft
    velocity unless `aberration` is false, then rotated with the truth attitude."""
    tr = ctx["truth"]
    stars = star_units()
    hr_used, row = np.unique(np.asarray(hr).astype(np.int64), return_inverse=True)  # each star looked up once
    u0 = np.array([stars[int(k)] for k in hr_used], dtype=float).reshape(-1, 3)[row.ravel()]
    if aberration:
        W = np.array([0.0, -math.sin(OBLIQUITY_J2000), math.cos(OBLIQUITY_J2000)])
        R = truth_vec(tr, ["esun_x", "esun_y", "esun_z"], jj)
        ve = np.cross(R, W)
        ve = EARTH_SPEED * ve / np.linalg.norm(ve, axis=1)[:, None]
        V = ve + truth_vec(tr, ["v_x", "v_y", "v_z"], jj)
        u0 = u0 + V / SPEED_OF_LIGHT
        u0 = u0 / np.linalg.norm(u0, axis=1)[:, None]
    q = truth_vec(tr, ["qw", "qx", "qy", "qz"], jj)
    q = q / np.linalg.norm(q, axis=1)[:, None]
    return quat_rotate_inv(q, u0) @ GRO_FHST_MOUNT[u - 1].T


def att_body_error(ctx, shift_s=0.0, times=None):
    """Body-axis attitude error of the OBC estimate: 2 vec(conj(q_true) (x) q_est) in arcsec (N x 3), with the
    OBC_TLM_ATT rows (EPA = x, y, z, w of the estimated q_ib, D-059) and truth at the same ticks. With `times`,
    the rows taken are the first OBC_TLM_ATT sample at or after each time + shift_s; returns (t, err, valid)."""
    tl, tr = ctx["telemetry"], ctx["truth"]
    cols = ["OBC_TLM_ATT.EPA1", "OBC_TLM_ATT.EPA2", "OBC_TLM_ATT.EPA3", "OBC_TLM_ATT.EPA_VALID"]
    m, j = align(ctx, cols)
    t = column(tl, "t_s")[m]
    v = np.stack([column(tl, cc)[m] for cc in cols[:3]], axis=1)
    w = np.sqrt(np.maximum(0.0, 1.0 - np.sum(v * v, axis=1)))
    valid = column(tl, cols[3])[m] > 0.5
    q = truth_vec(tr, ["qw", "qx", "qy", "qz"], j)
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
