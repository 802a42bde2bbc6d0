/*
 * hessi_ctrl.c - HESSI ACS mode control (Table 6-1 transitions, ground commands) and the mode
 * control laws of seed Sec 6.1-6.5 (digest H E-ACQ, E-PREC-C, E-PREC-F, E-SPINM, E-NORM-P, E-NORM-S,
 * E-IDLE, E-TRANS).
 *
 * Requirements: HESSI-5-R1..R8, HESSI-5.1-R1..R2, HESSI-5.2-R1, HESSI-5.3-R1, HESSI-5.4-R1,
 * HESSI-5.5-R1, HESSI-6.1-R1..R3, HESSI-6.2-R1, HESSI-6.2.1-R1, HESSI-6.2.2-R1..R4, HESSI-6.3-R1,
 * HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1, HESSI-6.6-R1..R10, HESSI-7.2-R2,
 * HESSI-7.3-R1, HESSI-4.4-R6.
 *
 * Decisions implemented here (for the decision log):
 *  - P-12 saturation: Precession/Spin |Mz| <= TQR_SAT_HIGH, Spin |(Mx, My)| <= TQR_SAT_HIGH jointly,
 *    Normal |Mz| <= TQR_SAT_POINT_LOW (OCR-04) and |(Mx, My)| <= TQR_SAT_SPIN_LOW jointly; final
 *    per-rod clip of I = SF_TQR*M to +-TQR_I_MAX; Idle exactly 0.
 *  - P-16: the fine chain (S low-pass, S derivative, omega low-pass, gamma low-pass) re-initialises on
 *    mode entry, on its sensor's SPI 0->1 and on an FSS<->SAS switch, at the steady state of a pure
 *    spin at Omega_hat through the first sample (ctrl_fine_init). For Omega_hat = 0 this is the
 *    literal P-16 start; at 15 rpm the literal start (derivative 0) would read the rotation of S_perp
 *    as a transverse rate Omega*|S_perp| and kick Mz by several A*m^2 (T-10).
 *    The coarse-law B-dot_z filter re-initialises on mode entry and then runs on every Precession
 *    cycle (B is always measured), so it is settled when the CSS law takes over.
 *  - P-17 guards, input plausibility (|B_f| <= 1e-3 T, |S| <= 1.001, |Omega_hat| <= 10 rad/s);
 *    P-18 SPIN_CTRL_ECLIPSE_ONLY: spin control only while no Sun sensor (FSS, SAS, CSS) sees the Sun.
 *  - DEVIATION D-042: Spin-mode (Mx, My) withheld by a Sun-hold gate (hessi_ctrl_spin_gate).
 *  - E-TRANS: beta = acos(S_z) of the active fine sensor (FSS, or SAS when sun_sensor_toggle = 1);
 *    in Normal the filtered gamma_f of this cycle (OCR-23); S_CSS only for the Prec 5-deg test under
 *    the coarse law; a beta condition (either sense, e.g. "NOT beta < 0.2 deg") is false while its
 *    sensor's SPI = 0; a rate condition (either sense) is false while omega_valid = 0.
 *  - Without a valid Omega_hat the laws use Omega_hat = 0 and the (Mx, My) spin laws are off.
 */
#include "hessi_ctrl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define HESSI_CTRL_PI 3.14159265358979323846
#define HESSI_CTRL_HALF_PI 1.57079632679489661923

/* One cycle's inputs after validation (seed Sec 4 outputs as used by Sec 6). File-scope type only. */
typedef struct {
    uint8_t b_ok;       /* B_f finite and plausible */
    uint8_t rate_ok;    /* omega_valid and Omega_hat finite and plausible */
    double omega;       /* Omega_hat used by the laws: the estimate if rate_ok, else 0 [rad/s] */
    uint8_t fine_id;    /* HESSI_CTRL_SRC_FSS or HESSI_CTRL_SRC_SAS (sun_sensor_toggle) */
    uint8_t fine_spi;   /* SPI of the active fine sensor, and its vector is usable */
    double s_fine[3];   /* active fine sensor Sun vector, before any bias [-] */
    uint8_t css_spi;    /* SPI_CSS and S_CSS usable */
    double s_css[3];    /* S_CSS [-] */
    uint8_t any_sun;    /* SPI_FSS or SPI_CSS or SPI_SAS as delivered (P-18 eclipse test) */
} hessi_ctrl_in_t;

/* ------------------------------------------------------------------ small helpers */

/* Zero a 3-vector if present. Seed Sec 6.5 (M = 0, I_M = 0); HESSI-6.5-R1. Units: caller's. */
static void ctrl_zero3(double v[3])
{
    int i;

    if (v != NULL) {
        for (i = 0; i < 3; i++) {
            v[i] = 0.0;
        }
    }
}

/* Clamp x to [lo, hi]; NaN -> lo. Seed Sec 6.2.2 / 6.4.1 (acos arguments); HESSI-6.2.2-R4,
 * HESSI-6.4.1-R2; P-17. Units: caller's. */
static double ctrl_clamp(double x, double lo, double hi)
{
    double y = x;

    if (!(y >= lo)) {
        y = lo;
    } else if (y > hi) {
        y = hi;
    } else {
        /* inside */
    }
    return y;
}

/* Symmetric limit |x| <= lim (lim < 0 or NaN treated as 0); non-finite x -> 0.
 * Seed Sec 6.2.1-6.4.2 "|M| <= M"; HESSI-6.2.1-R1, HESSI-6.2.2-R4, HESSI-6.4.1-R4; P-12. Units: caller's. */
static double ctrl_limit(double x, double lim)
{
    double l = (lim >= 0.0) ? lim : 0.0;
    double y = x;

    if (!isfinite(y)) {
        y = 0.0;
    } else if (y > l) {
        y = l;
    } else if (y < -l) {
        y = -l;
    } else {
        /* inside */
    }
    return y;
}

/* 1 if all n components are finite and |v_i| <= vmax. Seed Sec 4 outputs as used in Sec 6 (input
 * plausibility, DESIGN.md Sec 7 "bad input is normal input"); HESSI-7.2-R3 ranges; P-17. Units: caller's. */
static uint8_t ctrl_vec_ok(const double *v, int n, double vmax)
{
    int i;
    uint8_t ok = 1u;

    for (i = 0; i < n; i++) {
        if (!isfinite(v[i]) || (fabs(v[i]) > vmax)) {
            ok = 0u;
        }
    }
    return ok;
}

/* acos(S_z) with the argument clamped to [-1, 1] (P-17). Seed Sec 6.4.1 gamma, Sec 6.6 beta
 * (OCR-17); HESSI-6.4.1-R2, HESSI-6.6-R2..R7. Returns [rad]. */
static double ctrl_point_err(double sz)
{
    return acos(ctrl_clamp(sz, -1.0, 1.0));
}

/* Table 7-1 integer flag (POINT_CHECK, SPIN_CHECK, SPIN_CTRL_ECLIPSE_ONLY) as 0/1. Seed Sec 7.1;
 * HESSI-6.4.1-R3, HESSI-6.4.2-R1. */
static uint8_t ctrl_flag(double v)
{
    return (v >= 0.5) ? 1u : 0u;
}

/* ------------------------------------------------------------------ pure law helpers */

/* Seed Sec 6.2.2 dipole de-weighting; HESSI-6.2.2-R4. theta [rad] -> w [-]. */
double hessi_ctrl_deweight(double theta)
{
    double th;
    double w;

    if (!isfinite(theta)) {
        return 0.0;
    }
    th = ctrl_clamp(theta, 0.0, HESSI_CTRL_PI);
    if (th <= HESSI_CTRL_HALF_PI) {
        w = (2.0 / HESSI_CTRL_PI) * th;
    } else {
        w = 2.0 - (2.0 / HESSI_CTRL_PI) * th;
    }
    return ctrl_clamp(w, 0.0, 1.0);
}

/* Seed Sec 6.2.2 step 4 / Sec 6.4.1: Mz = w(theta)*(B_xf*tau_y - B_yf*tau_x)/(B_xf^2 + B_yf^2),
 * the least-squares solution of Mz*(-B_yf, B_xf) = tau, de-weighted, limited to +-m_lim.
 * HESSI-6.2.2-R4, HESSI-6.4.1-R4; P-12, P-17. Units: B [T], tau [N*m], Mz [A*m^2]. */
double hessi_ctrl_fine_mz(const double bf[3], const double s_f[2], const double tau[2], double m_lim,
                          double *theta_out, double *w_out, double *mz_unsat_out)
{
    double b2;
    double s2;
    double theta = 0.0;
    double w = 0.0;
    double mz = 0.0;

    if ((bf != NULL) && (s_f != NULL) && (tau != NULL)) {
        b2 = bf[0] * bf[0] + bf[1] * bf[1]; /* [T^2] */
        s2 = s_f[0] * s_f[0] + s_f[1] * s_f[1];
        if (isfinite(b2) && (b2 >= HESSI_CTRL_B2_MIN) && isfinite(s2)) {
            if (s2 < HESSI_CTRL_S2_MIN) {
                theta = HESSI_CTRL_HALF_PI; /* P-17: S_perp = 0 -> w = 1 */
            } else {
                theta = acos(ctrl_clamp((bf[0] * s_f[0] + bf[1] * s_f[1]) / sqrt(b2 * s2), -1.0, 1.0));
            }
            w = hessi_ctrl_deweight(theta);
            mz = w * (bf[0] * tau[1] - bf[1] * tau[0]) / b2;
            if (!isfinite(mz)) {
                mz = 0.0;
            }
        }
    }
    if (theta_out != NULL) {
        *theta_out = theta;
    }
    if (w_out != NULL) {
        *w_out = w;
    }
    if (mz_unsat_out != NULL) {
        *mz_unsat_out = mz;
    }
    return ctrl_limit(mz, m_lim);
}

/* Seed Sec 6.2.1 coarse precession: Mz = -k_A*Bdot_zf + k_P_CSS*sign(B_xf*S_y - B_yf*S_x),
 * |Mz| <= M_high, sign(0) = 0. HESSI-6.2.1-R1; OCR-25/P-12. Units: Bdot [T/s], B [T], Mz [A*m^2]. */
double hessi_ctrl_coarse_mz(const hessi_params_t *p, double bdot_zf, const double bf[3], const double s[3])
{
    double q;
    double sg;
    double mz;

    if ((p == NULL) || (bf == NULL) || (s == NULL)) {
        return 0.0;
    }
    q = bf[0] * s[1] - bf[1] * s[0];
    sg = (q > 0.0) ? 1.0 : ((q < 0.0) ? -1.0 : 0.0);
    mz = -p->v[HESSI_P_ACQ_GAIN] * bdot_zf + p->v[HESSI_P_COARSE_PREC_GAIN] * sg;
    return ctrl_limit(mz, p->v[HESSI_P_TQR_SAT_HIGH]);
}

/* Seed Sec 6.3 / 6.4.2 spin law (minimum-norm T_z = k_S*dOmega): Mx = k_S*dOmega*B_yf/b2,
 * My = -k_S*dOmega*B_xf/b2, scaled jointly to |(Mx, My)| <= m_lim (P-12); b2 < B2_MIN -> 0 (P-17).
 * HESSI-6.3-R1, HESSI-6.4.2-R1. Units: k_S [N*m*s], dOmega [rad/s], B [T], M [A*m^2]. */
void hessi_ctrl_spin_mxy(double k_s, double d_omega, const double bf[3], double m_lim, double mxy[2])
{
    double b2;
    double mx = 0.0;
    double my = 0.0;
    double n;
    double l = (m_lim >= 0.0) ? m_lim : 0.0;

    if (mxy == NULL) {
        return;
    }
    if (bf != NULL) {
        b2 = bf[0] * bf[0] + bf[1] * bf[1];
        if (isfinite(b2) && (b2 >= HESSI_CTRL_B2_MIN)) {
            mx = k_s * d_omega * bf[1] / b2;
            my = -k_s * d_omega * bf[0] / b2;
            n = sqrt(mx * mx + my * my);
            if (!isfinite(n)) {
                mx = 0.0;
                my = 0.0;
            } else if (n > l) {
                mx = mx * (l / n); /* n > l >= 0, so n > 0 */
                my = my * (l / n);
            } else {
                /* linear zone */
            }
        }
    }
    mxy[0] = mx;
    mxy[1] = my;
}

/* D-042 Spin-mode Sun-hold gate (deviation from seed Sec 6.3 / E-SPINM), see hessi_ctrl.h.
 * HESSI-5.3-R1 ("while maintaining Sun-pointing"), HESSI-6.3-R1. Units: d_omega, omega_hat [rad/s],
 * B [T], S [-], beta [rad]. */
uint8_t hessi_ctrl_spin_gate(const hessi_params_t *p, double d_omega, double omega_hat, const double bf[3],
                             uint8_t sun_valid, const double s[3], double beta)
{
    double near_dom;
    uint8_t in_near;
    double gate;
    double away;

    if ((p == NULL) || (bf == NULL) || (s == NULL)) {
        return 0u;
    }
    near_dom = 2.0 * p->v[HESSI_P_DRATE_SPIN2NORM];
    in_near = (fabs(d_omega) < near_dom) ? 1u : 0u;
    if (sun_valid == 0u) {
        /* eclipse: nothing can hold the Sun; no spin torque while slow or near the band */
        return ((in_near != 0u) || (omega_hat < HESSI_CTRL_SPIN_GATE_OMEGA_ECL)) ? 1u : 0u;
    }
    gate = (in_near != 0u) ? 0.5 * p->v[HESSI_P_POINT_SPIN2NORM] : HESSI_CTRL_SPIN_GATE_BETA;
    /* > 0: the transverse torque -k_S*dOmega*B_zf*B_perp/b2 points away from S_perp */
    away = d_omega * bf[2] * (bf[0] * s[0] + bf[1] * s[1]);
    return ((away > 0.0) && (beta >= gate)) ? 1u : 0u;
}

/* Seed Sec 6.4.1 pointing hysteresis; HESSI-6.4.1-R3. gamma_f [rad]. */
uint8_t hessi_ctrl_point_hysteresis(const hessi_params_t *p, double gamma_f, uint8_t *point_check)
{
    uint8_t on;
    uint8_t pc;

    if ((p == NULL) || (point_check == NULL)) {
        return 0u;
    }
    pc = *point_check;
    on = ((gamma_f >= p->v[HESSI_P_POINT_HIGH]) ||
          ((gamma_f >= p->v[HESSI_P_POINT_LOW]) && (pc == 1u))) ? 1u : 0u;
    *point_check = on;
    return on;
}

/* Seed Sec 6.4.2 spin hysteresis; HESSI-6.4.2-R1. d_omega = Omega_S - Omega_hat [rad/s]. */
uint8_t hessi_ctrl_spin_hysteresis(const hessi_params_t *p, double d_omega, uint8_t *spin_check)
{
    uint8_t on;
    uint8_t sc;
    double a = fabs(d_omega);

    if ((p == NULL) || (spin_check == NULL)) {
        return 0u;
    }
    sc = *spin_check;
    on = ((a >= p->v[HESSI_P_DELTA_SPIN_HIGH]) ||
          ((a >= p->v[HESSI_P_DELTA_SPIN_LOW]) && (sc == 1u))) ? 1u : 0u;
    *spin_check = on;
    return on;
}

/* ------------------------------------------------------------------ filter state handling */

/* Fine chain: forget everything; the next run re-initialises (P-16). Seed Sec 6.2.2, 6.4.1;
 * HESSI-6.2.2-R1, R2, HESSI-6.4.1-R2. */
static void ctrl_fine_reset(hessi_fine_state_t *f)
{
    int i;

    for (i = 0; i < 2; i++) {
        hessi_lp_reset(&f->lp_s[i]);
        hessi_d_reset(&f->d_s[i]);
        hessi_lp_preset(&f->lp_w[i], 0.0); /* P-16: omega filters start at 0 */
        f->s_in[i] = 0.0;
        f->s_f[i] = 0.0;
        f->s_dot[i] = 0.0;
        f->w_raw[i] = 0.0;
    }
    hessi_lp_reset(&f->lp_gamma);
    f->theta = 0.0;
    f->deweight = 0.0;
    f->mz_unsat = 0.0;
    f->src = HESSI_CTRL_SRC_NONE;
    f->stepped = 0u;
}

/* Coarse B-dot_z filter reset (P-16: first derivative 0). Seed Sec 6.2.1; HESSI-6.2.1-R1. */
static void ctrl_coarse_reset(hessi_coarse_state_t *cs)
{
    hessi_d_reset(&cs->d_bz);
    hessi_lp_reset(&cs->lp_bz);
    cs->bdot_zf = 0.0;
}

/* Complex product (ar + j ai)(br + j bi) -> (*r, *i). Helper of ctrl_fine_init: seed Sec 6.2.2;
 * HESSI-6.2.2-R1, -R2; P-16. Dimensionless / caller's units. */
static void ctrl_cmul(double ar, double ai, double br, double bi, double *r, double *i)
{
    *r = ar * br - ai * bi;
    *i = ar * bi + ai * br;
}

/* Complex quotient (ar + j ai)/(br + j bi); returns 0 if |b|^2 < 1e-30. Helper of ctrl_fine_init:
 * seed Sec 6.2.2; HESSI-6.2.2-R1, -R2; P-16, P-17. Dimensionless / caller's units. */
static uint8_t ctrl_cdiv(double ar, double ai, double br, double bi, double *r, double *i)
{
    double d = br * br + bi * bi;

    if (!(d >= 1.0e-30)) {
        return 0u;
    }
    *r = (ar * br + ai * bi) / d;
    *i = (ai * br - ar * bi) / d;
    return 1u;
}

/* P-16 re-initialisation of the fine chain from the first sample (sx, sy), made consistent with the
 * spin: the states are set to the steady-state response of the chain to the pure-spin signal that
 * passes through this sample, c[k] = Sx + j*Sy rotating as z0^k, z0 = exp(-j*Omega_hat*h)
 * (S_perp rotates at -Omega in the body for an inertially fixed Sun, digest Sec 0). With
 *   H_a(z) = a*h*z/((1 + a*h)*z - 1)   (LP_a)   and   D(z) = (3 - 4/z + 1/z^2)/(2h)   (BDF2):
 *   S_f LP state  = H_high(z0)*c/z0,   BDF2 taps = H_high(z0)*c/z0, H_high(z0)*c/z0^2,
 *   omega LP state = H_low(z0)*(Omega - j*D(z0))*H_high(z0)*c/z0.
 * For Omega_hat = 0 this is exactly P-16 (LP state = x, both taps = x, omega filters 0). For
 * Omega_hat != 0 it removes the spurious transverse rate Omega_hat*|S_perp| (and the nutation-torque
 * transient k_N*...) that the literal P-16 start would produce at 15 rpm (T-10, S-08). Degenerate
 * coefficients fall back to the literal P-16 start. Seed Sec 6.2.2, 6.4.1; HESSI-6.2.2-R1, -R2; P-16.
 * Units: S [-], omega [rad/s], h [s]. */
static void ctrl_fine_init(hessi_fine_state_t *f, const hessi_params_t *p, double omega, double h,
                           double sx, double sy)
{
    double ah_hi = p->v[HESSI_P_A_F_HIGH] * h;
    double ah_lo = p->v[HESSI_P_A_F_LOW] * h;
    double phi = omega * h;                   /* [rad] */
    double zr = cos(phi);                     /* z0 = zr + j*zi */
    double zi = -sin(phi);
    double hr, hi, lr, li;                    /* H_high(z0), H_low(z0) */
    double dr, di;                            /* D(z0) [1/s] */
    double cfr, cfi, c1r, c1i, c2r, c2i;      /* S_f at k, k-1, k-2 */
    double wr, wi, wfr, wfi, w1r, w1i;        /* omega, omega_f at k, omega_f at k-1 */
    double tr, ti;
    uint8_t ok;

    ok = ctrl_cdiv(ah_hi * zr, ah_hi * zi, (1.0 + ah_hi) * zr - 1.0, (1.0 + ah_hi) * zi, &hr, &hi);
    ok = (uint8_t)(ok & ctrl_cdiv(ah_lo * zr, ah_lo * zi, (1.0 + ah_lo) * zr - 1.0, (1.0 + ah_lo) * zi, &lr, &li));
    if (ok != 0u) {
        /* 1/z0 = conj(z0) on the unit circle; 1/z0^2 = conj(z0)^2 */
        dr = (3.0 - 4.0 * zr + (zr * zr - zi * zi)) / (2.0 * h);
        di = (4.0 * zi - 2.0 * zr * zi) / (2.0 * h);
        ctrl_cmul(hr, hi, sx, sy, &cfr, &cfi);
        ctrl_cmul(cfr, cfi, zr, -zi, &c1r, &c1i);
        ctrl_cmul(c1r, c1i, zr, -zi, &c2r, &c2i);
        /* omega = Omega*S_f - j*D*S_f */
        ctrl_cmul(dr, di, cfr, cfi, &tr, &ti);
        wr = omega * cfr + ti;
        wi = omega * cfi - tr;
        ctrl_cmul(lr, li, wr, wi, &wfr, &wfi);
        ctrl_cmul(wfr, wfi, zr, -zi, &w1r, &w1i);
        if (!isfinite(c1r) || !isfinite(c1i) || !isfinite(c2r) || !isfinite(c2i) || !isfinite(w1r) ||
            !isfinite(w1i)) {
            ok = 0u;
        }
    }
    ctrl_fine_reset(f);
    if (ok == 0u) {
        return; /* literal P-16: LP takes the first sample, taps = first sample, omega filters 0 */
    }
    hessi_lp_preset(&f->lp_s[0], c1r);
    hessi_lp_preset(&f->lp_s[1], c1i);
    (void)hessi_d_step(&f->d_s[0], h, c2r); /* taps: x[k-2] */
    (void)hessi_d_step(&f->d_s[0], h, c1r); /*       x[k-1] */
    (void)hessi_d_step(&f->d_s[1], h, c2i);
    (void)hessi_d_step(&f->d_s[1], h, c1i);
    hessi_lp_preset(&f->lp_w[0], w1r);
    hessi_lp_preset(&f->lp_w[1], w1i);
}

/* Run the fine chain once in this cycle (seed Sec 6.2.2 steps 1-3; Sec 6.4.1 with the FSS bias and
 * gamma/gamma_f in Normal). Re-initialises first when the feeding sensor differs from the last
 * cycle's (mode entry, SPI 0->1, FSS<->SAS switch: P-16). Requires in->fine_spi = 1.
 * HESSI-6.2.2-R1, -R2, -R3, HESSI-6.4.1-R1, -R2, -R6, HESSI-4.4-R6; OCR-21, OCR-03.
 * Units: S [-], S-dot [1/s], omega [rad/s], tau [N*m], gamma [rad]. */
static void ctrl_fine_run(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_ctrl_in_t *in, double h)
{
    hessi_fine_state_t *f = &c->fine;
    double a_hi = p->v[HESSI_P_A_F_HIGH];
    double a_lo = p->v[HESSI_P_A_F_LOW];
    double kp = p->v[HESSI_P_FINE_PREC_GAIN];
    double kn = p->v[HESSI_P_FINE_NUT_GAIN];
    double sx = in->s_fine[0];
    double sy = in->s_fine[1];
    double sz = in->s_fine[2];
    int i;

    if ((f->stepped != 0u) && (f->src == in->fine_id)) {
        return; /* already run in this cycle, in this mode */
    }
    if ((c->mode == HESSI_CTRL_MODE_NORMAL) && (in->fine_id == HESSI_CTRL_SRC_FSS)) {
        /* seed Sec 6.4.1: FSS bias removed in Normal only (OCR-21), S_z recomputed (P-17 sqrt guard) */
        double r;
        sx = sx - p->v[HESSI_P_FSS_BIAS_X];
        sy = sy - p->v[HESSI_P_FSS_BIAS_Y];
        r = 1.0 - sx * sx - sy * sy;
        sz = (r > 0.0) ? sqrt(r) : 0.0;
    }
    if (f->src != in->fine_id) {
        ctrl_fine_init(f, p, in->omega, h, sx, sy); /* P-16 (mode entry, SPI 0->1, FSS<->SAS) */
        f->n_resets++;
    }
    f->s_in[0] = sx;
    f->s_in[1] = sy;
    /* step 1: a_f_high low-pass, BDF2 derivative */
    for (i = 0; i < 2; i++) {
        f->s_f[i] = hessi_lp_step(&f->lp_s[i], a_hi, h, f->s_in[i]);
        f->s_dot[i] = hessi_d_step(&f->d_s[i], h, f->s_f[i]);
    }
    /* step 2: transverse rates from S-dot = S x omega with S_z ~ 1, then a_f_low */
    f->w_raw[0] = in->omega * f->s_f[0] + f->s_dot[1];
    f->w_raw[1] = in->omega * f->s_f[1] - f->s_dot[0];
    for (i = 0; i < 2; i++) {
        c->w_f[i] = hessi_lp_step(&f->lp_w[i], a_lo, h, f->w_raw[i]);
        /* step 3: desired torque (the seed's "o-hat"/"theta-hat" = tau, OCR-03) */
        c->tau[i] = kp * in->omega * f->s_f[i] - kn * c->w_f[i];
    }
    /* pointing error of the chain input; filtered in Normal (seed Sec 6.4.1, OCR-23) */
    c->gamma = ctrl_point_err(sz);
    if (c->mode == HESSI_CTRL_MODE_NORMAL) {
        c->gamma_f = hessi_lp_step(&f->lp_gamma, a_lo, h, c->gamma);
    } else {
        c->gamma_f = 0.0;
    }
    f->src = in->fine_id;
    f->stepped = 1u;
}

/* Mode entry (any cause): P-19 step 5 - the new mode's timers and filters reset (P-16),
 * point_check = POINT_CHECK, spin_check = SPIN_CHECK; leaving Idle clears to_idle_flag.
 * Returns 1 if the mode changed. Seed Sec 6.6; HESSI-6.6-R8, HESSI-7.3-R1, HESSI-6.4.1-R3, HESSI-6.4.2-R1. */
static uint8_t ctrl_enter_mode(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode)
{
    if (mode == c->mode) {
        return 0u;
    }
    if (c->mode == HESSI_CTRL_MODE_IDLE) {
        c->to_idle_flag = 0u; /* any exit from Idle (E-TRANS) */
    }
    c->mode = mode;
    c->t_in_mode = 0.0;
    c->acq2norm_timer = 0.0;
    hessi_acq_reset(&c->acq);
    c->fine.src = HESSI_CTRL_SRC_NONE; /* next run (also in this cycle) re-initialises the chain (P-16) */
    ctrl_coarse_reset(&c->coarse);
    c->point_check = ctrl_flag(p->v[HESSI_P_POINT_CHECK]);
    c->spin_check = ctrl_flag(p->v[HESSI_P_SPIN_CHECK]);
    c->n_transitions++;
    return 1u;
}

/* ------------------------------------------------------------------ public API */

/* Seed Sec 5.1 (wake-up mode), Sec 7.1 (MODE_COMMAND, POINT_CHECK, SPIN_CHECK defaults), Sec 7.2;
 * HESSI-5.1-R1, HESSI-7.2-R2; T-09. */
void hessi_ctrl_init(hessi_ctrl_state_t *c, const hessi_params_t *p)
{
    double mc;

    if (c == NULL) {
        return;
    }
    (void)memset(c, 0, sizeof(*c));
    c->mode = HESSI_CTRL_MODE_ACQ;
    c->point_check = 1u;
    c->spin_check = 1u;
    if (p != NULL) {
        mc = p->v[HESSI_P_MODE_COMMAND];
        if ((mc >= 1.0) && (mc <= 5.0)) {
            c->mode = (uint8_t)mc; /* integral 1..5 by the parameter table validation */
        }
        c->point_check = ctrl_flag(p->v[HESSI_P_POINT_CHECK]);
        c->spin_check = ctrl_flag(p->v[HESSI_P_SPIN_CHECK]);
    }
    c->to_idle_flag = 0u;
    c->ground_mode = 0u;
    hessi_acq_init(&c->acq);
    ctrl_fine_reset(&c->fine);
    ctrl_coarse_reset(&c->coarse);
}

/* Seed Sec 5.5, Sec 6.6 (Table 6-1 ground paths), Sec 7.2 (ground_mode holds the mode);
 * HESSI-5.5-R1, HESSI-6.6-R4, -R5, -R7, -R8, HESSI-7.2-R2, HESSI-7.3-R1; P-20. */
int hessi_ctrl_ground_mode(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t ground_mode)
{
    if ((c == NULL) || (p == NULL)) {
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (ground_mode == 0u) {
        c->ground_mode = 0u; /* release: autonomous logic resumes, mode unchanged */
        return HESSI_CTRL_ACCEPTED;
    }
    if (ground_mode > HESSI_CTRL_MODE_IDLE) {
        c->n_ground_rejected++; /* range-checked by the node; defensive */
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (ground_mode == c->mode) {
        c->ground_mode = ground_mode; /* hold the current mode; no re-entry, flag kept */
        return HESSI_CTRL_ACCEPTED;
    }
    if ((ground_mode == HESSI_CTRL_MODE_IDLE) || (c->mode == HESSI_CTRL_MODE_IDLE)) {
        (void)ctrl_enter_mode(c, p, ground_mode);
        if (ground_mode == HESSI_CTRL_MODE_IDLE) {
            c->to_idle_flag = 0u; /* ground-commanded Idle entry (Table 7-4) */
        }
        c->ground_mode = ground_mode;
        return HESSI_CTRL_ACCEPTED;
    }
    c->n_ground_rejected++; /* not a Table 6-1 ground path (P-20) */
    return HESSI_CTRL_NOT_ALLOWED;
}

/* Seed Sec 7.1 (MODE_COMMAND*), Sec 7.2 ("mode_command simply initializes the mode");
 * HESSI-7.2-R2, HESSI-7.3-R1. */
void hessi_ctrl_mode_command(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode)
{
    if ((c == NULL) || (p == NULL)) {
        return;
    }
    if ((mode < HESSI_CTRL_MODE_ACQ) || (mode > HESSI_CTRL_MODE_IDLE) || (c->ground_mode != 0u)) {
        c->n_mode_cmd_ignored++;
        return;
    }
    if (ctrl_enter_mode(c, p, mode) != 0u) {
        if (mode == HESSI_CTRL_MODE_IDLE) {
            c->to_idle_flag = 0u; /* commanded, not autonomous */
        }
    }
}

/* ------------------------------------------------------------------ cycle */

/* Validate this cycle's sensor picture (seed Sec 4 -> Sec 6, Table 7-2) and pick the fine sensor
 * (sun_sensor_toggle: HESSI-4.4-R6, HESSI-6.4.1-R6, HESSI-7.2-R3). Counts bad inputs; P-17.
 * Units: B [T], Omega [rad/s], S [-]. */
static void ctrl_inputs(hessi_ctrl_state_t *c, const hessi_sense_t *s, uint8_t toggle, hessi_ctrl_in_t *in)
{
    const double *sv;
    uint8_t spi;
    int i;

    in->b_ok = ctrl_vec_ok(s->bf, 3, HESSI_CTRL_B_MAX);
    if (in->b_ok == 0u) {
        c->n_bad_input++;
    }
    in->omega = 0.0;
    in->rate_ok = 0u;
    if (!isfinite(s->omega_hat) || (fabs(s->omega_hat) > HESSI_CTRL_OMEGA_MAX)) {
        c->n_bad_input++;
    } else if (s->omega_valid != 0u) {
        in->omega = s->omega_hat;
        in->rate_ok = 1u;
    } else {
        /* estimate not yet valid: rate conditions false, laws use Omega_hat = 0 */
    }
    if (toggle > 1u) {
        c->n_bad_input++; /* range-checked by the node; defensive: primary sensor */
    }
    if (toggle == 1u) {
        in->fine_id = HESSI_CTRL_SRC_SAS;
        sv = s->s_sas;
        spi = s->spi_sas;
    } else {
        in->fine_id = HESSI_CTRL_SRC_FSS;
        sv = s->s_fss;
        spi = s->spi_fss;
    }
    in->fine_spi = (spi != 0u) ? 1u : 0u;
    if ((in->fine_spi != 0u) && (ctrl_vec_ok(sv, 3, HESSI_CTRL_S_MAX) == 0u)) {
        c->n_bad_input++;
        in->fine_spi = 0u;
    }
    in->css_spi = (s->spi_css != 0u) ? 1u : 0u;
    if ((in->css_spi != 0u) && (ctrl_vec_ok(s->s_css, 3, HESSI_CTRL_S_MAX) == 0u)) {
        c->n_bad_input++;
        in->css_spi = 0u;
    }
    for (i = 0; i < 3; i++) {
        in->s_fine[i] = (in->fine_spi != 0u) ? sv[i] : 0.0;
        in->s_css[i] = (in->css_spi != 0u) ? s->s_css[i] : 0.0;
    }
    in->any_sun = ((s->spi_fss != 0u) || (s->spi_css != 0u) || (s->spi_sas != 0u)) ? 1u : 0u;
}

/* P-19 step 4: the autonomous Table 6-1 transitions of the current mode, with the E-TRANS
 * definitions and precedence. Returns the next mode (= current if none) and *flag (Table 7-4).
 * Seed Sec 6.6, Table 6-1, Table 7-4; HESSI-6.6-R1..R9, HESSI-7.3-R1; OCR-15, OCR-16, OCR-23,
 * OCR-24, OCR-37; P-15. Units: beta [rad], Omega [rad/s], t [s]. */
static uint8_t ctrl_transitions(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_ctrl_in_t *in,
                                double h, uint8_t *flag)
{
    uint8_t next = c->mode;
    double d_om = fabs(p->v[HESSI_P_NORM_SPIN_COM] - in->omega); /* |Omega_S - Omega_hat| */
    uint8_t cond;
    uint8_t in_band;

    *flag = 0u;
    switch (c->mode) {
    case HESSI_CTRL_MODE_ACQ:
        /* Acq -> Normal: beta < POINT_ACQ2NORM AND Omega > RATE_ACQ2NORM, the whole condition held
         * continuously for TIME_ACQ2NORM (OCR-37); tested before Acq -> Prec */
        cond = ((in->fine_spi != 0u) && (c->beta_pt < p->v[HESSI_P_POINT_ACQ2NORM]) &&
                (in->rate_ok != 0u) && (in->omega > p->v[HESSI_P_RATE_ACQ2NORM])) ? 1u : 0u;
        if (cond != 0u) {
            c->acq2norm_timer += h;
        } else {
            c->acq2norm_timer = 0.0;
        }
        if ((cond != 0u) && (c->acq2norm_timer >= p->v[HESSI_P_TIME_ACQ2NORM])) {
            next = HESSI_CTRL_MODE_NORMAL;
        } else if (c->t_in_mode >= p->v[HESSI_P_TIME_ACQ2PREC]) {
            /* "time since LV release" = time since the first Acquisition cycle (OCR-24): the cycle
             * at t_entry + 9000 s (cycle 72000 counting the entry cycle as 0, T-01) */
            next = HESSI_CTRL_MODE_PREC;
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_PREC:
        in_band = ((in->rate_ok != 0u) && (d_om < p->v[HESSI_P_DRATE_PREC2NORM])) ? 1u : 0u;
        if ((in->fine_spi != 0u) && (c->beta_pt < p->v[HESSI_P_POINT_PREC2NORM]) && (in_band != 0u)) {
            next = HESSI_CTRL_MODE_NORMAL;
        } else if ((in->rate_ok != 0u) && (in_band == 0u)) {
            /* Prec -> Idle (flag 2): beta < POINT_PREC2IDLE (P-15) AND NOT in band; beta from the
             * fine sensor, or from S_CSS while the coarse law runs */
            uint8_t bv = 0u;
            double b5 = 0.0;
            if (in->fine_spi != 0u) {
                bv = 1u;
                b5 = c->beta_pt;
            } else if (in->css_spi != 0u) {
                bv = 1u;
                b5 = c->beta_css;
            } else {
                /* no Sun sensor: beta condition false */
            }
            if ((bv != 0u) && (b5 < p->v[HESSI_P_POINT_PREC2IDLE])) {
                next = HESSI_CTRL_MODE_IDLE;
                *flag = 2u;
            }
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_NORMAL:
        /* flag 3 (pointing, on this cycle's gamma_f, only while SPI = 1) before flag 4 (rate) */
        if ((in->fine_spi != 0u) && (c->fine.stepped != 0u) &&
            (c->gamma_f > p->v[HESSI_P_POINT_NORM2IDLE])) {
            next = HESSI_CTRL_MODE_IDLE;
            *flag = 3u;
        } else if ((in->rate_ok != 0u) && (d_om >= p->v[HESSI_P_DRATE_NORM2IDLE])) {
            next = HESSI_CTRL_MODE_IDLE;
            *flag = 4u;
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_SPIN:
        /* both exits need the rate in band AND a beta measurement (SPI = 1) */
        in_band = ((in->rate_ok != 0u) && (d_om < p->v[HESSI_P_DRATE_SPIN2NORM])) ? 1u : 0u;
        if ((in_band != 0u) && (in->fine_spi != 0u)) {
            if (c->beta_pt < p->v[HESSI_P_POINT_SPIN2NORM]) {
                next = HESSI_CTRL_MODE_NORMAL;
            } else {
                next = HESSI_CTRL_MODE_IDLE;
                *flag = 5u;
            }
        }
        break;
    case HESSI_CTRL_MODE_IDLE:
        /* exit by ground command only (HESSI-5.5-R1, HESSI-6.6-R8) */
        break;
    default:
        break;
    }
    return next;
}

/* P-19 step 6: the control law of the current mode into m[3] [A*m^2]. Seed Sec 6.1-6.5;
 * HESSI-5-R2..R8, HESSI-6.1-R1..R3, HESSI-6.2-R1, HESSI-6.2.1-R1, HESSI-6.2.2-R1..R4, HESSI-6.3-R1,
 * HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1; OCR-04, OCR-31; P-12, P-17, P-18. */
static void ctrl_law(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_sense_t *s,
                     const hessi_ctrl_in_t *in, double h, double m[3])
{
    double m_high = p->v[HESSI_P_TQR_SAT_HIGH];
    double mxy[2] = {0.0, 0.0};
    double d_om = p->v[HESSI_P_NORM_SPIN_COM] - in->omega; /* Omega_S - Omega_hat [rad/s] */

    ctrl_zero3(m);
    c->fine_source = HESSI_CTRL_SRC_NONE;
    c->point_on = 0u;
    c->spin_on = 0u;
    switch (c->mode) {
    case HESSI_CTRL_MODE_ACQ:
        /* seed Sec 6.1 (hessi_acq: modified B-dot, vector limit) */
        if (in->b_ok != 0u) {
            hessi_acq_step(&c->acq, p, s->bf, h, m, NULL);
        }
        /* DEVIATION D-041 (ACQ_REBOOT_RATE > 0): sec 5.1 says the MAG spin estimate tells a reboot
         * (~15 rpm) from a release (~3 deg/s). While a valid Omega_hat is above ACQ_REBOOT_RATE the
         * spacecraft is already spinning and pointed: no dipole, so the B-dot law neither spins it
         * down toward ACQ_SPIN_COM nor walks the spin axis off the Sun (its transverse torque
         * 60|B_z| drifted beta past the Normal->Idle bound, in eclipse for up to 30 min) while the
         * Table 6-1 Acq->Normal test runs. The law keeps running so its filters stay current.
         * 0 = the spec. HESSI-5.1-R2, HESSI-6.6-R2. */
        if (p->v[HESSI_P_ACQ_REBOOT_RATE] > 0.0 && in->rate_ok != 0u &&
            in->omega > p->v[HESSI_P_ACQ_REBOOT_RATE]) {
            ctrl_zero3(m);
            c->reboot_hold = 1u;
        } else {
            c->reboot_hold = 0u;
        }
        break;
    case HESSI_CTRL_MODE_PREC:
        /* seed Sec 6.2: the B-dot_z filter runs every cycle; Mx = My = 0 (Table 5-1) */
        if (in->b_ok != 0u) {
            double d = hessi_d_step(&c->coarse.d_bz, h, s->bf[2]);
            c->coarse.bdot_zf = hessi_lp_step(&c->coarse.lp_bz, p->v[HESSI_P_A_F_LOW], h, d);
        }
        if (in->fine_spi != 0u) {
            ctrl_fine_run(c, p, in, h); /* seed Sec 6.2.2 */
            c->fine_source = in->fine_id;
            if (in->b_ok != 0u) {
                m[2] = hessi_ctrl_fine_mz(s->bf, c->fine.s_f, c->tau, m_high, &c->fine.theta,
                                          &c->fine.deweight, &c->fine.mz_unsat);
            }
        } else if (in->css_spi != 0u) {
            c->fine_source = HESSI_CTRL_SRC_CSS; /* seed Sec 6.2.1 */
            if (in->b_ok != 0u) {
                m[2] = hessi_ctrl_coarse_mz(p, c->coarse.bdot_zf, s->bf, in->s_css);
            }
        } else {
            /* both SPI = 0: eclipse, no current (HESSI-6.2-R1) */
        }
        break;
    case HESSI_CTRL_MODE_SPIN:
        /* seed Sec 6.3: (Mx, My) spin law, |(Mx, My)| <= M_high; Mz = fine law (0 if SPI = 0);
         * (Mx, My) withheld by the D-042 Sun-hold gate */
        if (in->fine_spi != 0u) {
            ctrl_fine_run(c, p, in, h);
            c->fine_source = in->fine_id;
            if (in->b_ok != 0u) {
                m[2] = hessi_ctrl_fine_mz(s->bf, c->fine.s_f, c->tau, m_high, &c->fine.theta,
                                          &c->fine.deweight, &c->fine.mz_unsat);
            }
        }
        if ((in->rate_ok != 0u) && (in->b_ok != 0u) &&
            (hessi_ctrl_spin_gate(p, d_om, in->omega, s->bf, in->fine_spi, in->s_fine, c->beta_pt) == 0u)) {
            hessi_ctrl_spin_mxy(p->v[HESSI_P_SPIN_GAIN], d_om, s->bf, m_high, mxy);
            m[0] = mxy[0];
            m[1] = mxy[1];
            c->spin_on = 1u;
        }
        break;
    case HESSI_CTRL_MODE_NORMAL:
        /* seed Sec 6.4.1: pointing with hysteresis, |Mz| <= M_low_P (OCR-04); SPI = 0 -> Mz = 0 and
         * point_check unchanged */
        if (in->fine_spi != 0u) {
            ctrl_fine_run(c, p, in, h); /* normally already run before the transition test */
            c->fine_source = in->fine_id;
            c->point_on = hessi_ctrl_point_hysteresis(p, c->gamma_f, &c->point_check);
            if ((c->point_on != 0u) && (in->b_ok != 0u)) {
                m[2] = hessi_ctrl_fine_mz(s->bf, c->fine.s_f, c->tau, p->v[HESSI_P_TQR_SAT_POINT_LOW],
                                          &c->fine.theta, &c->fine.deweight, &c->fine.mz_unsat);
            }
        }
        /* seed Sec 6.4.2: spin with hysteresis, |(Mx, My)| <= M_low_S; P-18 eclipse-only option;
         * without a valid Omega_hat the test is not run (spin_check unchanged) */
        if (((ctrl_flag(p->v[HESSI_P_SPIN_CTRL_ECLIPSE_ONLY]) == 0u) || (in->any_sun == 0u)) &&
            (in->rate_ok != 0u)) {
            if ((hessi_ctrl_spin_hysteresis(p, d_om, &c->spin_check) != 0u) && (in->b_ok != 0u)) {
                hessi_ctrl_spin_mxy(p->v[HESSI_P_SPIN_GAIN], d_om, s->bf, p->v[HESSI_P_TQR_SAT_SPIN_LOW], mxy);
                m[0] = mxy[0];
                m[1] = mxy[1];
                c->spin_on = 1u;
            }
        }
        break;
    case HESSI_CTRL_MODE_IDLE:
        /* seed Sec 6.5: M = 0 */
        break;
    default:
        break;
    }
}

/* One 8 Hz cycle: P-19 steps 4 (transitions), 5 (mode-entry resets), 6 (law), then the current
 * scaling and clip. Seed Sec 6.1-6.6; requirements as listed in hessi_ctrl.h.
 * Units: h [s], m_out [A*m^2], i_out [A]. */
void hessi_ctrl_step(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_sense_t *s,
                     uint8_t sun_sensor_toggle, double h, double m_out[3], double i_out[3])
{
    hessi_ctrl_in_t in;
    double m[3] = {0.0, 0.0, 0.0};
    double sf;
    double i_max;
    uint8_t next;
    uint8_t flag = 0u;
    uint8_t clipped = 0u;
    int i;

    ctrl_zero3(m_out);
    ctrl_zero3(i_out);
    if ((c == NULL) || (p == NULL)) {
        return;
    }
    ctrl_zero3(c->m_cmd);
    ctrl_zero3(c->i_cmd);
    if ((s == NULL) || !isfinite(h) || !(h > 0.0)) {
        c->n_bad_input++;
        return;
    }
    if ((c->mode < HESSI_CTRL_MODE_ACQ) || (c->mode > HESSI_CTRL_MODE_IDLE)) {
        c->n_bad_input++; /* corrupted mode: safe hold */
        (void)ctrl_enter_mode(c, p, HESSI_CTRL_MODE_IDLE);
        c->to_idle_flag = 0u;
    }

    ctrl_inputs(c, s, sun_sensor_toggle, &in);
    c->fine.stepped = 0u;

    /* pointing errors of this cycle (E-TRANS beta, OCR-17) */
    c->beta_valid = in.fine_spi;
    c->beta_pt = (in.fine_spi != 0u) ? ctrl_point_err(in.s_fine[2]) : 0.0;
    c->beta_css = (in.css_spi != 0u) ? ctrl_point_err(in.s_css[2]) : 0.0;

    /* Normal tests this cycle's gamma_f: run its fine chain before the transition test */
    if ((c->mode == HESSI_CTRL_MODE_NORMAL) && (in.fine_spi != 0u)) {
        ctrl_fine_run(c, p, &in, h);
    }

    /* step 4: autonomous transitions, suppressed by a ground hold (P-20) */
    if (c->ground_mode == 0u) {
        next = ctrl_transitions(c, p, &in, h, &flag);
        /* step 5: mode entry */
        if (ctrl_enter_mode(c, p, next) != 0u) {
            c->n_autonomous++;
            if (next == HESSI_CTRL_MODE_IDLE) {
                c->to_idle_flag = flag; /* 2..5 */
            }
        }
    } else {
        c->acq2norm_timer = 0.0; /* persistence is observed under autonomous control only */
    }

    /* step 6: the law of the (new) mode */
    ctrl_law(c, p, s, &in, h, m);
    c->t_in_mode += h; /* 0 during a mode's first cycle, k*h in its k-th following cycle */
    if (c->fine.stepped == 0u) {
        c->fine.src = HESSI_CTRL_SRC_NONE; /* chain idle this cycle: next run re-initialises (P-16) */
        c->w_f[0] = 0.0;
        c->w_f[1] = 0.0;
        c->tau[0] = 0.0;
        c->tau[1] = 0.0;
        c->gamma = 0.0;
        c->gamma_f = 0.0;
    }

    /* outputs: finite, I = SF_TQR * M, per-rod clip +-TQR_I_MAX (P-06, Table 7-3) */
    for (i = 0; i < 3; i++) {
        if (!isfinite(m[i])) {
            ctrl_zero3(m);
            c->n_bad_input++;
            break;
        }
    }
    sf = p->v[HESSI_P_SF_TQR];
    i_max = p->v[HESSI_P_TQR_I_MAX];
    if (!(i_max >= 0.0) || !isfinite(i_max)) {
        i_max = 0.0;
    }
    for (i = 0; i < 3; i++) {
        double cur = 0.0; /* [A] */
        if (c->mode != HESSI_CTRL_MODE_IDLE) {
            cur = sf * m[i];
            if (!isfinite(cur)) {
                cur = 0.0;
            } else if (cur > i_max) {
                cur = i_max;
                clipped = 1u;
            } else if (cur < -i_max) {
                cur = -i_max;
                clipped = 1u;
            } else {
                /* inside */
            }
        } else {
            m[i] = 0.0; /* seed Sec 6.5: exactly zero */
        }
        c->m_cmd[i] = m[i];
        c->i_cmd[i] = cur;
        if (m_out != NULL) {
            m_out[i] = m[i];
        }
        if (i_out != NULL) {
            i_out[i] = cur;
        }
    }
    if (clipped != 0u) {
        c->n_clip++;
    }
}
