#!/usr/bin/env python3
"""Linear single-axis model of the GRO OBC WHECON loop (seed Sec 5.2.4.5) with the D-102 default gains.

Written before any closed-loop run, to derive the NPM pointing prediction of D-103. Independent of the
flight code: the control law is re-written here from the seed's equations (trapezoid integrator, PID,
second-order torque filter), the plant is a rigid body I theta'' = u + d with the torque held over each
0.512 s cycle (zero-order hold) and applied `delay` cycles after the error sample.

Prints, per axis: closed-loop pole radius, gain and phase margins (loop broken at the torque), the
error amplitude per N m of a sinusoidal disturbance at twice orbital rate (gravity gradient of an
inertially fixed attitude), the steady error for a constant disturbance (must be 0: integral action)
and the rms gain |T| from attitude-estimate error to truth attitude at a few frequencies.
Units: SI inside (kg m^2, N m, rad); gains are converted from the DBC units ft lbf.
"""
import numpy as np

FTLBF = 1.3558179483314004          # N m per ft lbf (and kg m^2 per slug ft^2)
T = 0.512                           # ACSINT [s]
INERTIA = {"X": 54696.0, "Y": 82440.0, "Z": 100991.0}   # Table P-1, kg m^2
WN, ZETA, A_INT = 0.1, 1.0 / np.sqrt(2.0), 0.05          # D-102 design: (s^2 + 2 zeta wn s + wn^2)(s + a)
WF = 1.0                                                  # torque filter cut-off [rad/s]
N_ORBIT = 1.144e-3                                        # 350 km mean motion [rad/s]


NMM = False                                               # --nmm: the D-102 NMM table


def gains(i_si):
    """PID gains in SI from the pole placement of D-102 (NPM default), or the NMM table (WKP = 0.015 WKR, WKI = 0)."""
    kp = i_si * (WN**2 + 2 * ZETA * WN * A_INT)
    kr = i_si * (2 * ZETA * WN + A_INT)
    ki = i_si * WN**2 * A_INT
    if NMM:
        return 0.015 * kr, 0.0, kr
    return kp, ki, kr


def filt():
    """Tustin second-order Butterworth, cut-off prewarped at WF: (b0, b1, b2, a1, a2)."""
    k = np.tan(WF * T / 2)
    nrm = 1 / (1 + np.sqrt(2) * k + k * k)
    b0 = k * k * nrm
    return b0, 2 * b0, b0, 2 * (k * k - 1) * nrm, (1 - np.sqrt(2) * k + k * k) * nrm


def loop(z, i_si, delay):
    """Open-loop transfer L(z) from plant-input torque back to controller torque (sign: u = -L y)."""
    kp, ki, kr = gains(i_si)
    b0, b1, b2, a1, a2 = filt()
    zi = 1 / z
    # plant: ZOH double integrator, theta(z)/u(z) = T^2 (z + 1) / (2 I (z - 1)^2); rate sampled exactly:
    # omega(z)/u(z) = T / (I (z - 1))
    p_th = T**2 * (z + 1) / (2 * i_si * (z - 1) ** 2)
    p_w = T / (i_si * (z - 1))
    c_int = ki * T / 2 * (1 + zi) / (1 - zi)
    tf = (b0 + b1 * zi + b2 * zi**2) / (1 + a1 * zi + a2 * zi**2)
    # the error is E = -theta (commanded minus actual, target 0), W = omega
    return tf * ((kp + c_int) * p_th + kr * p_w) * zi**delay


def margins(i_si, delay):
    """Crossover [rad/s], phase margin [deg], gain margin [dB] of L(e^jwT) up to Nyquist."""
    w = np.logspace(-5, np.log10(np.pi / T) - 1e-6, 200000)
    l = loop(np.exp(1j * w * T), i_si, delay)
    mag = np.abs(l)
    ic = np.where(np.diff(np.sign(mag - 1)))[0]
    wc = w[ic[-1]]
    pm = 180 + np.degrees(np.angle(l[ic[-1]]))  # angle in (-180, 180]: the margin to -180 deg
    ip = np.where(np.diff(np.sign(np.sin(np.angle(l)))) != 0)[0]
    gm = [1 / mag[k] for k in ip if np.cos(np.angle(l[k])) < 0 and w[k] > wc]
    return wc, pm, (20 * np.log10(min(gm)) if gm else np.inf)


def error_per_disturbance(w, i_si, delay):
    """|e/d| [rad per N m] for a disturbance torque at frequency w (rad/s)."""
    z = np.exp(1j * w * T)
    p_th = T**2 * (z + 1) / (2 * i_si * (z - 1) ** 2)
    return np.abs(p_th / (1 + loop(z, i_si, delay)))


def comp_sens(w, i_si, delay):
    """|T| from an attitude-estimate error to the truth attitude (the loop follows the estimate)."""
    z = np.exp(1j * w * T)
    kp, ki, kr = gains(i_si)
    b0, b1, b2, a1, a2 = filt()
    zi = 1 / z
    p_th = T**2 * (z + 1) / (2 * i_si * (z - 1) ** 2)
    c_int = ki * T / 2 * (1 + zi) / (1 - zi)
    tf = (b0 + b1 * zi + b2 * zi**2) / (1 + a1 * zi + a2 * zi**2)
    cpos = tf * (kp + c_int) * zi**delay * p_th
    return np.abs(cpos / (1 + loop(z, i_si, delay)))


def main():
    print("filter b0 b1 b2 a1 a2 =", ["%.10f" % v for v in filt()])
    for ax, i_si in INERTIA.items():
        kp, ki, kr = gains(i_si)
        print(f"{ax}: WKP {kp / FTLBF:.4f} ft lbf/rad  WKI {ki / FTLBF:.5f} ft lbf/(rad s)  WKR {kr / FTLBF:.3f} ft lbf/(rad/s)")
        for d in (0, 1):
            wc, pm, gm = margins(i_si, d)
            e2n = error_per_disturbance(2 * N_ORBIT, i_si, d)
            e0 = error_per_disturbance(1e-7, i_si, d)
            t = [comp_sens(w, i_si, d) for w in (1e-3, 1e-2, 0.1, 0.3, 1.0)]
            wg = np.logspace(-4, np.log10(np.pi / T) - 1e-6, 20000)
            tg = comp_sens(wg, i_si, d)
            print(f"   delay {d}: crossover {wc:.4f} rad/s, PM {pm:.1f} deg, GM {gm:.1f} dB; |e/d| at 2n "
                  f"{e2n:.3e} rad/(N m) = {e2n * 206264.8:.2f} arcsec/(N m); at DC {e0:.2e};"
                  f" |T| at 1e-3,1e-2,0.1,0.3,1 rad/s = {', '.join('%.3f' % v for v in t)};"
                  f" peak |T| {tg.max():.3f} at {wg[tg.argmax()]:.4f} rad/s")


if __name__ == "__main__":
    import sys
    NMM = "--nmm" in sys.argv[1:]
    main()
