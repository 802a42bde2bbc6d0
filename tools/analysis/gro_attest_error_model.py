#!/usr/bin/env python3
"""Independent linear error model of GRO ATTEST in the gro-attdet-hold and gro-attdet-slew geometries (D-086):
the numbers the consistency and accuracy criteria of those scenarios are derived from, before the run.

Not the flight code and not the simulator: the truth error of a Monte Carlo population evolves with the
simulator's IRU figures as the seed gives them (angle white noise sigma_v^2 = 1e-13 rad^2/s, rate random walk
from the AIDR 0.0003"/s over 6 h, turn-on bias 0.04"/s 1 sigma, Sec 1.2.1.2), the FHST average error is
10"/sqrt(4) per axis (Sec 1.2.1.1, STARAVG's 4 samples); the filter is the seed's six-state ATTEST (Phi, Q of
GRO-5.2.3.4-R9/R10, scalar passes R35-R40) with its DBCs (PA0, PG0, VG, VR, R). Geometry: the two FHSTs of
App. A.8 alternate, each measuring the two axes normal to its boresight, star on the boresight; no update in
the Earth occultations (--gaps). Per run the figures the scenario metrics compute (mean NEES per dof over the
cycles of the window, errors outside 3 sigma, the rms error), and over the runs their spread: the effective
number of independent samples N_eff = 2 / (3 var(mean NEES)) (the variance of the mean of N_eff chi2(3)/3),
which gives the criteria's decorrelation_s = window / N_eff, and the false-alarm rate of the metrics' tests.

    tools/analysis/gro_attest_error_model.py hold --gaps 3342:5603,8946:11207,14582:16843
    tools/analysis/gro_attest_error_model.py slew --gap0 4060
Needs numpy only; the chi-square and binomial functions are tools/pil/criteria/chi2.py's.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "pil", "criteria"))
from chi2 import binom_cdf, chi2_cdf  # noqa: E402

AS = np.pi / 648000.0
T = 32.768
SV2 = 1e-13                                    # simulator sigma_v^2, rad^2/s
SU2 = (0.0003 * AS / np.sqrt(21600.0)) ** 2    # simulator sigma_u^2, rad^2/s^3
B0 = 0.04 * AS                                 # simulator turn-on bias 1 sigma, rad/s
R_TRUE = (10.0 * AS) ** 2 / 4.0                # STARAVG average of four 10" samples
P3 = 0.0026997960632601866                     # P(|z| > 3)
S2 = np.sqrt(0.5)
H_FHST = {0: np.array([[0, 0, 1], [S2, S2, 0]]), 1: np.array([[0, 0, 1], [S2, -S2, 0]])}


def q_matrix(vg, vr):
    q = np.zeros((6, 6))
    q[:3, :3] = (vg * T + vr * T ** 3 / 3.0) * np.eye(3)
    q[:3, 3:] = q[3:, :3] = -vr * T ** 2 / 2.0 * np.eye(3)
    q[3:, 3:] = vr * T * np.eye(3)
    return q


def simulate(a):
    rng = np.random.default_rng(a.rng_seed)
    n = int(a.duration // T)
    t = (np.arange(n) + 1) * T
    phi = np.eye(6)
    phi[:3, 3:] = -T * np.eye(3)
    qf = q_matrix(a.vg, a.vr)
    lt = np.linalg.cholesky(q_matrix(SV2, SU2) + 1e-40 * np.eye(6))
    p = np.diag([a.pa0] * 3 + [a.pg0] * 3)
    e = np.zeros((a.runs, 6))
    e[:, :3] = np.array([60.0, -45.0, 30.0]) * AS      # the scenarios' uplinked attitude error
    e[:, 3:] = B0 * rng.standard_normal((a.runs, 3))
    gaps = a.gap_list
    sens, skip, reinit = 0, 0, False
    sig, err = [], []
    for k in range(n):
        p = phi @ p @ phi.T + qf
        e = e @ phi.T + rng.standard_normal((a.runs, 6)) @ lt.T
        if a.case == "slew" and 1800.0 <= t[k] < 2720.0:
            sig.append(np.sqrt(np.diag(p))); err.append(e.copy())   # ATTEST off (AEOFF): not judged
            continue
        if a.case == "slew" and t[k] >= 2720.0 and not reinit:
            e[:, 1] += 1e-4 * 0.7854 * rng.standard_normal(a.runs)  # 45 deg about Y x low-range scale error
            p = np.diag([a.pa0] * 3 + [a.pg0] * 3)                   # FLTINIT, THETB kept
            reinit, skip = True, 2                                   # each new star: first sighting not used
        blind = any(g0 <= t[k] <= g1 for g0, g1 in gaps)
        if skip > 0:
            skip -= 1
            sens = 1 - sens
        elif not blind:
            for h in H_FHST[sens]:
                hh = np.concatenate([h, np.zeros(3)])
                u = hh @ p @ hh + a.r
                kk = p @ hh / u
                z = e @ hh + np.sqrt(R_TRUE) * rng.standard_normal(a.runs)
                e = e - np.outer(z, kk)
                p = p - np.outer(kk, hh @ p)
            sens = 1 - sens
        sig.append(np.sqrt(np.diag(p)))
        err.append(e.copy())
    return t, np.array(sig), np.array(err)


def report(a, t, sig, err):
    w = t >= a.t0
    for name, sl, tau in (("attitude", slice(0, 3), a.tau_att), ("drift", slice(3, 6), a.tau_drift)):
        z = err[w][:, :, sl] / sig[w][:, None, sl]
        nees = np.mean(np.sum(z * z, axis=2) / 3.0, axis=0)
        n = z.shape[0]
        neff_spread = 2.0 / (3.0 * np.var(nees))
        neff = n * min(1.0, T / tau)
        k = 3.0 * neff
        f = np.array([chi2_cdf(k * m, k) for m in nees])
        ntr = max(1, int(round(3 * neff)))
        fo = np.mean(np.abs(z) > 3.0, axis=(0, 2))
        pb = np.array([1.0 - binom_cdf(int(round(x * ntr)) - 1, ntr, P3) for x in fo])
        print(f"{name}: {n} cycles from {a.t0:.0f} s; mean NEES over runs {nees.mean():.3f}, 2.5/50/97.5 % "
              f"{np.percentile(nees, [2.5, 50, 97.5]).round(3).tolist()}; N_eff from the spread {neff_spread:.1f} "
              f"(decorrelation {n * T / neff_spread:.0f} s); with decorrelation_s {tau:.0f}: N_eff {neff:.1f}, "
              f"NEES test false alarms {np.mean((f < 0.025) | (f > 0.975)):.3f}, 3-sigma test {np.mean(pb < 0.025):.3f}; "
              f"inside 3 sigma mean {1 - fo.mean():.4f}, 2.5 % {np.percentile(1 - fo, 2.5):.4f}")
    acc = w & ~np.array([any(g0 <= x <= g1 for g0, g1 in a.gap_list) for x in t])
    rms = np.sqrt(np.mean(err[acc][:, :, :3] ** 2, axis=(0, 2))) / AS
    rms_all = np.sqrt(np.mean(err[w][:, :, :3] ** 2, axis=(0, 2))) / AS
    print(f"attitude rms per run while updates come in: median {np.median(rms):.2f}, 97.5 / 99.5 % "
          f"{np.percentile(rms, 97.5):.2f} / {np.percentile(rms, 99.5):.2f}, max {rms.max():.2f} arcsec; with the "
          f"occultations: median {np.median(rms_all):.2f}, 99.5 % {np.percentile(rms_all, 99.5):.2f} arcsec")
    wd = t >= a.drift_from
    if wd.any():
        # the DERIVED-ATTDET-DRIFT statistic: per run, max over axes and cycles of |drift error| from drift_from
        dmax = np.max(np.abs(err[wd][:, :, 3:]), axis=(0, 2)) / AS
        print(f"drift error max per run from {a.drift_from:.0f} s: median {np.median(dmax):.5f}, 97.5 / 99.5 % "
              f"{np.percentile(dmax, 97.5):.5f} / {np.percentile(dmax, 99.5):.5f}, max {dmax.max():.5f} arcsec/s")
    print(f"filter sigma at the end: attitude {(sig[-1, :3] / AS).round(2).tolist()} arcsec, drift "
          f"{(sig[-1, 3:] / AS).round(5).tolist()} arcsec/s")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=["hold", "slew"])
    ap.add_argument("--runs", type=int, default=2000)
    ap.add_argument("--rng-seed", type=int, default=1)
    ap.add_argument("--vg", type=float, default=1e-13)
    ap.add_argument("--vr", type=float, default=1e-21)
    ap.add_argument("--pa0", type=float, default=1e-6)
    ap.add_argument("--pg0", type=float, default=2.35044e-13)
    ap.add_argument("--r", type=float, default=(5.0 * AS) ** 2, help="filter FHST variance (RL = RU), rad^2")
    ap.add_argument("--gaps", default="", help="hold: occultations t0:t1,... (s)")
    ap.add_argument("--gap0", type=float, default=4060.0, help="slew: both trackers blind from here to the end")
    ap.add_argument("--tau-att", type=float, default=1200.0)
    ap.add_argument("--tau-drift", type=float, default=6800.0)
    ap.add_argument("--drift-from", type=float, default=None,
                    help="window start of the drift max statistic (s; default hold 1800, slew 4550)")
    a = ap.parse_args()
    if a.case == "hold":
        a.duration, a.t0 = 17024.0, 600.0
        a.drift_from = 1800.0 if a.drift_from is None else a.drift_from
        a.gap_list = [tuple(float(x) for x in g.split(":")) for g in a.gaps.split(",") if g]
    else:
        a.duration, a.t0 = 5504.0, 3000.0
        a.drift_from = 4550.0 if a.drift_from is None else a.drift_from
        a.gap_list = [(a.gap0, 1e9)]
    report(a, *simulate(a))


if __name__ == "__main__":
    main()
