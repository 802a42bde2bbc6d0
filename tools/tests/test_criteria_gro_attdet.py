"""tools/pil/criteria/gro_attdet.py on hand-made ATTEST telemetry and truth: the IRU channel schedule and the
drift error against it, the star identifications checked over the STARAVG span, cycle counts and stars
identified. Expected values by inspection of the synthetic data."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import gro_attdet  # noqa: E402

ARCSEC = np.pi / 648000.0
TICK = 0.128


def test_channel_schedule():
    # A channels are 1, 3, 5 (X, Y, Z), B channels 2, 4, 6; the schedule is sorted by start time
    c = {"channels": [[100.0, "BAA"], [0.0, "AAA"], [200.0, "BBB"]]}
    ch = gro_attdet._channels_at(c, np.array([0.0, 50.0, 100.0, 150.0, 250.0]))
    assert ch.tolist() == [[1, 3, 5], [1, 3, 5], [2, 3, 5], [2, 3, 5], [2, 4, 6]]
    assert gro_attdet._channels_at({}, np.array([-5.0, 5.0])).tolist() == [[1, 3, 5], [1, 3, 5]]  # default AAA


def test_bias_error_against_the_scheduled_channel():
    # truth drift of channel k is the constant k * 0.01 arcsec/s; THETB follows the scheduled channel with an
    # error of 0.001, -0.002, 0.003 arcsec/s on X, Y, Z
    t = np.round(np.arange(0, 400.0, TICK), 6)
    truth = {"t_s": t}
    truth.update({f"iru_b{k}": np.full(len(t), k * 0.01 * ARCSEC) for k in range(1, 7)})
    ta = np.array([32.768, 65.536, 131.072, 262.144])
    sched = {"channels": [[0.0, "AAA"], [100.0, "BAB"]]}
    want_ch = np.array([[1, 3, 5], [1, 3, 5], [2, 3, 6], [2, 3, 6]])
    err = np.array([0.001, -0.002, 0.003])
    th = (want_ch * 0.01 + err) * ARCSEC
    tl = {"t_s": ta, "OBC_TLM_THETB.THETB_X": th[:, 0], "OBC_TLM_THETB.THETB_Y": th[:, 1],
          "OBC_TLM_THETB.THETB_Z": th[:, 2]}
    ctx = {"truth": truth, "telemetry": tl}
    assert gro_attdet.gro_attdet_bias_error(ctx, sched) == pytest.approx(0.003, abs=1e-12)
    assert gro_attdet.gro_attdet_bias_error(ctx, dict(sched, stat="rms")) == \
        pytest.approx(np.sqrt(np.mean(err ** 2)), abs=1e-12)
    # with the default schedule (A channels throughout) the two late cycles are off by 0.01 on X and Z
    assert gro_attdet.gro_attdet_bias_error(ctx, {}) == pytest.approx(0.013, abs=1e-12)


def _attest_ctx():
    t = np.round(np.arange(0, 40.0, TICK), 6)
    fhst1 = np.where(t < 10.0, 5.0, 7.0)                  # FHST 1 tracks HR 5, then HR 7 from t = 10.0
    fhst2 = np.full(len(t), 9.0)
    #             t      sensor VSD  HR    update
    rows = [(5.12, 0, 1, 5, 1),     # held HR 5 over [3.92, 5.12]: right
            (10.496, 0, 1, 7, 1),   # the span [9.296, 10.496] still holds HR 5: wrong
            (12.032, 0, 1, 7, 1),   # right
            (20.096, 0, 1, 9, 1),   # FHST 1 never tracked HR 9: wrong
            (24.064, 1, 1, 9, 0),   # FHST 2 tracks HR 9: right (not applied)
            (28.032, 2, 1, 3, 0),   # FSS: not a star identification
            (32.0, 0, 0, 3, 0)]     # no valid measurement: not counted
    tl = {"t_s": np.array([r[0] for r in rows]),
          "OBC_TLM_AEST.AE_SENSOR": np.array([r[1] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_VSD": np.array([r[2] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_HR": np.array([r[3] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_UPDATE": np.array([r[4] for r in rows], dtype=float),
          "OBC_TLM_AEST.AE_CYCLES": np.arange(1.0, len(rows) + 1)}
    return {"truth": {"t_s": t, "fhst1_hr": fhst1, "fhst2_hr": fhst2}, "telemetry": tl}


def test_star_id_errors_over_the_staravg_span():
    ctx = _attest_ctx()
    assert gro_attdet.gro_attest_star_id_errors(ctx, {}) == 2
    assert gro_attdet.gro_attest_star_id_errors(ctx, {"from_s": 11.0}) == 1
    assert gro_attdet.gro_attest_star_id_errors(ctx, {"until_s": 10.0}) == 0
    # a tracker dropping its star for one tick inside the span makes the identification wrong
    ctx["truth"]["fhst1_hr"][np.searchsorted(ctx["truth"]["t_s"], 11.5)] = 0.0
    assert gro_attdet.gro_attest_star_id_errors(ctx, {}) == 3


def test_attest_counts_and_stars_identified():
    ctx = _attest_ctx()
    assert gro_attdet.gro_attest_count(ctx, {}) == 7
    assert gro_attdet.gro_attest_count(ctx, {"where": {"AE_SENSOR": [0, 1], "AE_UPDATE": 1}}) == 4
    assert gro_attdet.gro_attest_count(ctx, {"where": {"AE_SENSOR": 2}, "from_s": 25.0}) == 1
    assert gro_attdet.gro_attest_stars_identified(ctx, {}) == 3                        # HR 5, 7, 9 applied
    assert gro_attdet.gro_attest_stars_identified(ctx, {"exclude_before_s": 11.0}) == 1  # 9 only


# ----------------------------------------------------------------------------- chi-square consistency (D-086)
from tools.pil.criteria import chi2 as chi2mod  # noqa: E402

T_AE = 32.768  # ATTEST period: 256 ticks


def _nees_ctx(z_att, z_drift=None):
    """ATTEST cycles at k T (k = 1..N), update applied, sigma 2 arcsec per axis and 0.001 arcsec/s of drift;
    the OBC attitude 4 ticks later (the KININT that applies the update) off the truth (identity) by
    z_att[k] x 2 arcsec per axis; THETB of cycle k + 1 off the truth drift 0 by z_drift[k] x 0.001 arcsec/s."""
    z_att = np.asarray(z_att, dtype=float)
    n = len(z_att)
    z_drift = np.zeros((n, 3)) if z_drift is None else np.asarray(z_drift, dtype=float)
    t_ae = np.round(T_AE * np.arange(1, n + 2), 6)       # one more cycle: the last drift needs the next THETB
    t_att = np.round(t_ae + 0.512, 6)
    t = np.round(np.arange(0, t_ae[-1] + 2.0, TICK), 6)
    truth = {"t_s": t, "qw": np.ones(len(t)), "qx": np.zeros(len(t)), "qy": np.zeros(len(t)),
             "qz": np.zeros(len(t))}
    truth.update({f"iru_b{k}": np.zeros(len(t)) for k in range(1, 7)})
    e = np.vstack([z_att * 2.0, np.zeros((1, 3))]) * ARCSEC        # small rotation, 2 vec(q) = e
    thetb = np.vstack([np.zeros((1, 3)), z_drift * 0.001]) * ARCSEC  # row k + 1 holds cycle k's update
    tt = np.concatenate([t_ae, t_att])
    order = np.argsort(tt)
    nan = np.full(n + 1, np.nan)
    tl = {"t_s": tt[order]}

    def put(name, ae_vals, att_vals):
        tl[name] = np.concatenate([ae_vals, att_vals])[order]
    put("OBC_TLM_AEST.AE_UPDATE", np.ones(n + 1), nan)
    for a, ax in enumerate("XYZ"):
        put(f"OBC_TLM_ASIG.AE_SIG_A{ax}", np.full(n + 1, 2.0), nan)
        put(f"OBC_TLM_BSIG.AE_SIG_B{ax}", np.full(n + 1, 0.001), nan)
        put(f"OBC_TLM_THETB.THETB_{ax}", thetb[:, a], nan)
        put(f"OBC_TLM_ATT.EPA{a + 1}", nan, np.sin(e[:, a] / 2.0))
    put("OBC_TLM_ATT.EPA_VALID", nan, np.ones(n + 1))
    return {"truth": truth, "telemetry": tl}


def test_chi2_quantiles_against_tables():
    # chi-square tables (e.g. Abramowitz & Stegun Table 26.8): 3 dof 0.2158 / 9.348, 15 dof 6.262 / 27.488
    assert chi2mod.chi2_ppf(0.025, 3) == pytest.approx(0.2158, abs=1e-4)
    assert chi2mod.chi2_ppf(0.975, 3) == pytest.approx(9.348, abs=1e-3)
    assert chi2mod.chi2_ppf(0.025, 15) == pytest.approx(6.262, abs=1e-3)
    assert chi2mod.chi2_ppf(0.975, 15) == pytest.approx(27.488, abs=1e-3)
    # closed forms: 2 dof F = 1 - exp(-x/2); 4 dof F = 1 - exp(-x/2)(1 + x/2)
    assert chi2mod.chi2_cdf(3.0, 2) == pytest.approx(1 - math.exp(-1.5), abs=1e-12)
    assert chi2mod.chi2_cdf(7.0, 4) == pytest.approx(1 - math.exp(-3.5) * 4.5, abs=1e-12)
    lo, hi = chi2mod.nees_interval(5, 3)
    assert (lo, hi) == pytest.approx((6.262 / 15, 27.488 / 15), abs=1e-4)
    assert chi2mod.binom_cdf(1, 10, 0.1) == pytest.approx(0.9 ** 10 + 10 * 0.1 * 0.9 ** 9, abs=1e-12)


def test_nees_chi2_pass_fail_and_the_effective_sample_count():
    n = 40
    ones = np.ones((n, 3))
    alt = np.where(np.arange(n)[:, None] % 2 == 0, 1.0, -1.0) * ones  # |z| = 1 on every axis: mean NEES 1
    ctx = _nees_ctx(alt)
    c = {"decorrelation_s": T_AE}                                    # N_eff = N = 40, 120 dof
    # Wilson-Hilferty: F(k; k) = Phi((1 - (1 - 2/(9k))) / sqrt(2/(9k))) = Phi(0.04303) = 0.5172 for k = 120
    assert gro_attdet.gro_attdet_nees_chi2(ctx, c) == pytest.approx(0.5172, abs=2e-3)
    # N_eff = 2/3 (decorrelation 1.5 x 40 T): 2 dof, F = 1 - exp(-mean) in closed form
    c2 = {"decorrelation_s": 60.0 * T_AE}
    assert gro_attdet.gro_attdet_nees_chi2(ctx, c2) == pytest.approx(1 - math.exp(-1.0), abs=1e-9)
    # too pessimistic (errors half the sigma: mean 0.25) and overconfident (twice: mean 4): outside [0.025, 0.975]
    assert gro_attdet.gro_attdet_nees_chi2(_nees_ctx(0.5 * alt), c) < 1e-6
    assert gro_attdet.gro_attdet_nees_chi2(_nees_ctx(2.0 * alt), c) > 1 - 1e-6
    # the same pessimistic run with N_eff = 2/3: F = 1 - exp(-0.25) = 0.221 passes: few samples, wide interval
    assert gro_attdet.gro_attdet_nees_chi2(_nees_ctx(0.5 * alt), c2) == pytest.approx(1 - math.exp(-0.25), abs=1e-9)
    # the drift state: z = 1 on X only -> mean 1/3; 4 dof (N_eff 4/3): F = 1 - exp(-x/2)(1 + x/2), x = 4/3
    zd = np.zeros((n, 3))
    zd[:, 0] = 1.0
    cd = {"state": "drift", "decorrelation_s": 30.0 * T_AE}
    x = 4.0 / 3.0
    assert gro_attdet.gro_attdet_nees_chi2(_nees_ctx(alt, zd), cd) == \
        pytest.approx(1 - math.exp(-x / 2) * (1 + x / 2), abs=1e-6)


def test_nees_chi2_missing_data_fails():
    ctx = _nees_ctx(np.ones((40, 3)))
    with pytest.raises(ValueError, match="decorrelation_s"):
        gro_attdet.gro_attdet_nees_chi2(ctx, {})
    with pytest.raises(ValueError, match="min_samples"):               # 40 cycles, 50 asked for
        gro_attdet.gro_attdet_nees_chi2(ctx, {"decorrelation_s": T_AE, "min_samples": 50})
    with pytest.raises(ValueError, match="min_samples"):               # an empty window
        gro_attdet.gro_attdet_nees_chi2(ctx, {"decorrelation_s": T_AE, "from_s": 1e5})
    del ctx["telemetry"]["OBC_TLM_ASIG.AE_SIG_AY"]
    with pytest.raises(KeyError):
        gro_attdet.gro_attdet_nees_chi2(ctx, {"decorrelation_s": T_AE})


def test_3sigma_binomial_pass_fail_and_missing_data():
    n = 100
    p = 1.0 - math.erf(3.0 / math.sqrt(2.0))                       # 0.0027 outside 3 sigma
    z = np.ones((n, 3))
    c = {"decorrelation_s": T_AE}                                    # 300 independent samples
    assert gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z), c) == 1.0  # none outside
    z2 = z.copy()
    z2[10, 0] = z2[50, 2] = 4.0                                      # 2 of 300 outside
    want2 = 1 - (1 - p) ** 300 - 300 * p * (1 - p) ** 299
    assert gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z2), c) == pytest.approx(want2, abs=1e-9)
    assert want2 > 0.025                                             # passes
    z5 = z.copy()
    z5[[3, 20, 40, 60, 80], 1] = -3.5                                # 5 of 300 outside: P(X >= 5) ~ 0.0014
    want5 = 1 - sum(math.comb(300, i) * p ** i * (1 - p) ** (300 - i) for i in range(5))
    got5 = gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z5), c)
    assert got5 == pytest.approx(want5, abs=1e-9) and got5 < 0.025    # fails
    # the same 5 outside with decorrelation 10 T: n = 30, f = 5/300 -> k = round(0.5) = 0 effective: P = 1;
    # 7 outside: k = round(0.7) = 1, P(X >= 1) = 1 - (1 - p)^30
    assert gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z5), {"decorrelation_s": 10 * T_AE}) == 1.0
    z7 = z5.copy()
    z7[[5, 7], 0] = 5.0
    assert gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z7), {"decorrelation_s": 10 * T_AE}) == \
        pytest.approx(1 - (1 - p) ** 30, abs=1e-9)
    with pytest.raises(ValueError, match="min_samples"):
        gro_attdet.gro_attdet_3sigma_binom(_nees_ctx(z[:5]), c)
    ctx = _nees_ctx(z)
    del ctx["telemetry"]["OBC_TLM_BSIG.AE_SIG_BZ"]
    with pytest.raises(KeyError):
        gro_attdet.gro_attdet_3sigma_binom(ctx, dict(c, state="drift"))
