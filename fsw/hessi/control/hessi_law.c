/*
 * hessi_law.c - HESSI ACS mode control laws of seed Sec 6.1-6.5 (digest H E-ACQ, E-PREC-C, E-PREC-F,
 * E-SPINM, E-NORM-P, E-NORM-S, E-IDLE); the mode logic is hessi_ctrl.c.
 *
 * Requirements: HESSI-5-R2..R8, HESSI-6.1-R1..R3, HESSI-6.2-R1, HESSI-6.2.1-R1, HESSI-6.2.2-R1..R4,
 * HESSI-6.3-R1, HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1, HESSI-4.4-R6.
 *
 * Decisions implemented here (for the decision log):
 *  - P-12 saturation: Precession/Spin |Mz| <= TQR_SAT_HIGH, Spin |(Mx, My)| <= TQR_SAT_HIGH jointly,
 *    Normal |Mz| <= TQR_SAT_POINT_LOW (OCR-04) and |(Mx, My)| <= TQR_SAT_SPIN_LOW jointly (the final
 *    per-rod current clip and Idle's exact 0 are hessi_ctrl's).
 *  - P-16: the fine chain (S low-pass, S derivative, omega low-pass, gamma low-pass) re-initialises on
 *    mode entry, on its sensor's SPI 0->1 and on an FSS<->SAS switch, at the steady state of a pure
 *    spin at Omega_hat through the first sample (law_fine_init). For Omega_hat = 0 this is the
 *    literal P-16 start; at 15 rpm the literal start (derivative 0) would read the rotation of S_perp
 *    as a transverse rate Omega*|S_perp| and kick Mz by several A*m^2 (T-10).
 *    The coarse-law B-dot_z filter re-initialises on mode entry and then runs on every Precession
 *    cycle (B is always measured), so it is settled when the CSS law takes over.
 *  - P-17 guards; P-18 SPIN_CTRL_ECLIPSE_ONLY: spin control only while no Sun sensor (FSS, SAS, CSS)
 *    sees the Sun.
 *  - DEVIATION D-041: Acquisition holds the dipole at 0 at reboot spin rates (ACQ_REBOOT_RATE).
 *  - DEVIATION D-042: Spin-mode (Mx, My) withheld by a Sun-hold gate (hessi_law_spin_gate).
 *  - Without a valid Omega_hat the laws use Omega_hat = 0 and the (Mx, My) spin laws are off.
 */
#include "hessi_law.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define HESSI_LAW_PI 3.14159265358979323846
#define HESSI_LAW_HALF_PI 1.57079632679489661923

/* ------------------------------------------------------------------ small helpers */

/* Zero a 3-vector if present. Seed Sec 6.5 (M = 0, I_M = 0); HESSI-6.5-R1. Units: caller's. */
static void law_zero3(double v[3])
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
static double law_clamp(double x, double lo, double hi)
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
static double law_limit(double x, double lim)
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

/* acos(S_z) with the argument clamped to [-1, 1] (P-17). Seed Sec 6.4.1 gamma, Sec 6.6 beta
 * (OCR-17); HESSI-6.4.1-R2, HESSI-6.6-R2..R7. Returns [rad]. */
double hessi_law_point_err(double sz)
{
    return acos(law_clamp(sz, -1.0, 1.0));
}

/* Table 7-1 integer flag (POINT_CHECK, SPIN_CHECK, SPIN_CTRL_ECLIPSE_ONLY) as 0/1. Seed Sec 7.1;
 * HESSI-6.4.1-R3, HESSI-6.4.2-R1. */
static uint8_t law_flag(double v)
{
    return (v >= 0.5) ? 1u : 0u;
}

/* ------------------------------------------------------------------ pure law helpers */

/* Seed Sec 6.2.2 dipole de-weighting; HESSI-6.2.2-R4. theta [rad] -> w [-]. */
double hessi_law_deweight(double theta)
{
    double th;
    double w;

    if (!isfinite(theta)) {
        return 0.0;
    }
    th = law_clamp(theta, 0.0, HESSI_LAW_PI);
    if (th <= HESSI_LAW_HALF_PI) {
        w = (2.0 / HESSI_LAW_PI) * th;
    } else {
        w = 2.0 - (2.0 / HESSI_LAW_PI) * th;
    }
    return law_clamp(w, 0.0, 1.0);
}

/* Seed Sec 6.2.2 step 4 / Sec 6.4.1: Mz = w(theta)*(B_xf*tau_y - B_yf*tau_x)/(B_xf^2 + B_yf^2),
 * the least-squares solution of Mz*(-B_yf, B_xf) = tau, de-weighted, limited to +-m_lim.
 * HESSI-6.2.2-R4, HESSI-6.4.1-R4; P-12, P-17. Units: B [T], tau [N*m], Mz [A*m^2]. */
double hessi_law_fine_mz(const double bf[3], const double s_f[2], const double tau[2], double m_lim,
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
        if (isfinite(b2) && (b2 >= HESSI_LAW_B2_MIN) && isfinite(s2)) {
            if (s2 < HESSI_LAW_S2_MIN) {
                theta = HESSI_LAW_HALF_PI; /* P-17: S_perp = 0 -> w = 1 */
            } else {
                theta = acos(law_clamp((bf[0] * s_f[0] + bf[1] * s_f[1]) / sqrt(b2 * s2), -1.0, 1.0));
            }
            w = hessi_law_deweight(theta);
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
    return law_limit(mz, m_lim);
}

/* Seed Sec 6.2.1 coarse precession: Mz = -k_A*Bdot_zf + k_P_CSS*sign(B_xf*S_y - B_yf*S_x),
 * |Mz| <= M_high, sign(0) = 0. HESSI-6.2.1-R1; OCR-25/P-12. Units: Bdot [T/s], B [T], Mz [A*m^2]. */
double hessi_law_coarse_mz(const hessi_params_t *p, double bdot_zf, const double bf[3], const double s[3])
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
    return law_limit(mz, p->v[HESSI_P_TQR_SAT_HIGH]);
}

/* Seed Sec 6.3 / 6.4.2 spin law (minimum-norm T_z = k_S*dOmega): Mx = k_S*dOmega*B_yf/b2,
 * My = -k_S*dOmega*B_xf/b2, scaled jointly to |(Mx, My)| <= m_lim (P-12); b2 < B2_MIN -> 0 (P-17).
 * HESSI-6.3-R1, HESSI-6.4.2-R1. Units: k_S [N*m*s], dOmega [rad/s], B [T], M [A*m^2]. */
void hessi_law_spin_mxy(double k_s, double d_omega, const double bf[3], double m_lim, double mxy[2])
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
        if (isfinite(b2) && (b2 >= HESSI_LAW_B2_MIN)) {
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

/* D-042 Spin-mode Sun-hold gate (deviation from seed Sec 6.3 / E-SPINM), see hessi_law.h.
 * HESSI-5.3-R1 ("while maintaining Sun-pointing"), HESSI-6.3-R1. Units: d_omega, omega_hat [rad/s],
 * B [T], S [-], beta [rad]. */
uint8_t hessi_law_spin_gate(const hessi_params_t *p, double d_omega, double omega_hat, const double bf[3],
                            uint8_t sun_valid, const double s[3], double beta)
{
    double near_dom;
    uint8_t in_near;
    double gate;
    double away;

    if ((p == NULL) || (bf == NULL) || (s == NULL)) {
        return 0u;
    }
    if (!(p->v[HESSI_P_SPIN_SUN_GATE_BETA] > 0.0)) {
        return 0u; /* SPIN_SUN_GATE_BETA = 0: no gate, the spec's E-SPINM law (D-042) */
    }
    near_dom = 2.0 * p->v[HESSI_P_DRATE_SPIN2NORM];
    in_near = (fabs(d_omega) < near_dom) ? 1u : 0u;
    if (sun_valid == 0u) {
        /* eclipse: nothing can hold the Sun; no spin torque while slow or near the band */
        return ((in_near != 0u) || (omega_hat < HESSI_LAW_SPIN_GATE_OMEGA_ECL)) ? 1u : 0u;
    }
    gate = (in_near != 0u) ? 0.5 * p->v[HESSI_P_POINT_SPIN2NORM] : p->v[HESSI_P_SPIN_SUN_GATE_BETA];
    /* > 0: the transverse torque -k_S*dOmega*B_zf*B_perp/b2 points away from S_perp */
    away = d_omega * bf[2] * (bf[0] * s[0] + bf[1] * s[1]);
    return ((away > 0.0) && (beta >= gate)) ? 1u : 0u;
}

/* Seed Sec 6.4.1 pointing hysteresis; HESSI-6.4.1-R3. gamma_f [rad]. */
uint8_t hessi_law_point_hysteresis(const hessi_params_t *p, double gamma_f, uint8_t *point_check)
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
uint8_t hessi_law_spin_hysteresis(const hessi_params_t *p, double d_omega, uint8_t *spin_check)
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
static void law_fine_reset(hessi_law_fine_t *f)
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
    f->src = HESSI_LAW_SRC_NONE;
    f->stepped = 0u;
}

/* Coarse B-dot_z filter reset (P-16: first derivative 0). Seed Sec 6.2.1; HESSI-6.2.1-R1. */
static void law_coarse_reset(hessi_law_coarse_t *cs)
{
    hessi_d_reset(&cs->d_bz);
    hessi_lp_reset(&cs->lp_bz);
    cs->bdot_zf = 0.0;
}

/* Complex product (ar + j ai)(br + j bi) -> (*r, *i). Helper of law_fine_init: seed Sec 6.2.2;
 * HESSI-6.2.2-R1, -R2; P-16. Dimensionless / caller's units. */
static void law_cmul(double ar, double ai, double br, double bi, double *r, double *i)
{
    *r = ar * br - ai * bi;
    *i = ar * bi + ai * br;
}

/* Complex quotient (ar + j ai)/(br + j bi); returns 0 if |b|^2 < 1e-30. Helper of law_fine_init:
 * seed Sec 6.2.2; HESSI-6.2.2-R1, -R2; P-16, P-17. Dimensionless / caller's units. */
static uint8_t law_cdiv(double ar, double ai, double br, double bi, double *r, double *i)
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
static void law_fine_init(hessi_law_fine_t *f, const hessi_params_t *p, double omega, double h,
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

    ok = law_cdiv(ah_hi * zr, ah_hi * zi, (1.0 + ah_hi) * zr - 1.0, (1.0 + ah_hi) * zi, &hr, &hi);
    ok = (uint8_t)(ok & law_cdiv(ah_lo * zr, ah_lo * zi, (1.0 + ah_lo) * zr - 1.0, (1.0 + ah_lo) * zi, &lr, &li));
    if (ok != 0u) {
        /* 1/z0 = conj(z0) on the unit circle; 1/z0^2 = conj(z0)^2 */
        dr = (3.0 - 4.0 * zr + (zr * zr - zi * zi)) / (2.0 * h);
        di = (4.0 * zi - 2.0 * zr * zi) / (2.0 * h);
        law_cmul(hr, hi, sx, sy, &cfr, &cfi);
        law_cmul(cfr, cfi, zr, -zi, &c1r, &c1i);
        law_cmul(c1r, c1i, zr, -zi, &c2r, &c2i);
        /* omega = Omega*S_f - j*D*S_f */
        law_cmul(dr, di, cfr, cfi, &tr, &ti);
        wr = omega * cfr + ti;
        wi = omega * cfi - tr;
        law_cmul(lr, li, wr, wi, &wfr, &wfi);
        law_cmul(wfr, wfi, zr, -zi, &w1r, &w1i);
        if (!isfinite(c1r) || !isfinite(c1i) || !isfinite(c2r) || !isfinite(c2i) || !isfinite(w1r) ||
            !isfinite(w1i)) {
            ok = 0u;
        }
    }
    law_fine_reset(f);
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
static void law_fine_run(hessi_law_state_t *l, const hessi_params_t *p, uint8_t mode, const hessi_law_in_t *in,
                         double h)
{
    hessi_law_fine_t *f = &l->fine;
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
    if ((mode == HESSI_CTRL_MODE_NORMAL) && (in->fine_id == HESSI_LAW_SRC_FSS)) {
        /* seed Sec 6.4.1: FSS bias removed in Normal only (OCR-21), S_z recomputed (P-17 sqrt guard) */
        double r;
        sx = sx - p->v[HESSI_P_FSS_BIAS_X];
        sy = sy - p->v[HESSI_P_FSS_BIAS_Y];
        r = 1.0 - sx * sx - sy * sy;
        sz = (r > 0.0) ? sqrt(r) : 0.0;
    }
    if (f->src != in->fine_id) {
        law_fine_init(f, p, in->omega, h, sx, sy); /* P-16 (mode entry, SPI 0->1, FSS<->SAS) */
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
        l->w_f[i] = hessi_lp_step(&f->lp_w[i], a_lo, h, f->w_raw[i]);
        /* step 3: desired torque (the seed's "o-hat"/"theta-hat" = tau, OCR-03) */
        l->tau[i] = kp * in->omega * f->s_f[i] - kn * l->w_f[i];
    }
    /* pointing error of the chain input; filtered in Normal (seed Sec 6.4.1, OCR-23) */
    l->gamma = hessi_law_point_err(sz);
    if (mode == HESSI_CTRL_MODE_NORMAL) {
        l->gamma_f = hessi_lp_step(&f->lp_gamma, a_lo, h, l->gamma);
    } else {
        l->gamma_f = 0.0;
    }
    f->src = in->fine_id;
    f->stepped = 1u;
}

/* ------------------------------------------------------------------ public API */

/* Seed Sec 5.1 (power-on), Sec 7.1 (POINT_CHECK, SPIN_CHECK defaults); HESSI-5.1-R1, HESSI-6.4.1-R3,
 * HESSI-6.4.2-R1; P-16. */
void hessi_law_init(hessi_law_state_t *l, const hessi_params_t *p)
{
    if (l == NULL) {
        return;
    }
    (void)memset(l, 0, sizeof(*l));
    l->point_check = 1u;
    l->spin_check = 1u;
    if (p != NULL) {
        l->point_check = law_flag(p->v[HESSI_P_POINT_CHECK]);
        l->spin_check = law_flag(p->v[HESSI_P_SPIN_CHECK]);
    }
    hessi_acq_init(&l->acq);
    law_fine_reset(&l->fine);
    law_coarse_reset(&l->coarse);
}

/* Mode entry, P-19 step 5: the new mode's filters reset (P-16), point_check = POINT_CHECK,
 * spin_check = SPIN_CHECK. Seed Sec 6.6; HESSI-6.4.1-R3, HESSI-6.4.2-R1, HESSI-6.6-R1..R9; P-16. */
void hessi_law_reset(hessi_law_state_t *l, const hessi_params_t *p)
{
    if (l == NULL) {
        return;
    }
    hessi_acq_reset(&l->acq);
    l->fine.src = HESSI_LAW_SRC_NONE; /* next run (also in this cycle) re-initialises the chain (P-16) */
    law_coarse_reset(&l->coarse);
    if (p != NULL) {
        l->point_check = law_flag(p->v[HESSI_P_POINT_CHECK]);
        l->spin_check = law_flag(p->v[HESSI_P_SPIN_CHECK]);
    }
}

/* Start of a cycle: fine chain not yet run; Normal runs it before the transition test (its gamma_f is
 * the one Table 6-1 tests, OCR-23). Seed Sec 6.4.1, 6.6; HESSI-6.4.1-R2, HESSI-6.6-R5. */
void hessi_law_begin_cycle(hessi_law_state_t *l, const hessi_params_t *p, uint8_t mode,
                           const hessi_law_in_t *in, double h)
{
    if ((l == NULL) || (p == NULL) || (in == NULL)) {
        return;
    }
    l->fine.stepped = 0u;
    if ((mode == HESSI_CTRL_MODE_NORMAL) && (in->fine_spi != 0u)) {
        law_fine_run(l, p, mode, in, h);
    }
}

/* P-19 step 6: the control law of the current mode into m[3] [A*m^2], then the end-of-cycle handling
 * of an idle fine chain. Seed Sec 6.1-6.5; HESSI-5-R2..R8, HESSI-6.1-R1..R3, HESSI-6.2-R1,
 * HESSI-6.2.1-R1, HESSI-6.2.2-R1..R4, HESSI-6.3-R1, HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1,
 * HESSI-6.5-R1; OCR-04, OCR-31; P-12, P-16, P-17, P-18; D-041, D-042. */
void hessi_law_step(hessi_law_state_t *l, const hessi_params_t *p, uint8_t mode, const hessi_sense_t *s,
                    const hessi_law_in_t *in, double beta_pt, double h, double m[3])
{
    double m_high = p->v[HESSI_P_TQR_SAT_HIGH];
    double mxy[2] = {0.0, 0.0};
    double d_om = p->v[HESSI_P_NORM_SPIN_COM] - in->omega; /* Omega_S - Omega_hat [rad/s] */

    law_zero3(m);
    l->fine_source = HESSI_LAW_SRC_NONE;
    l->point_on = 0u;
    l->spin_on = 0u;
    switch (mode) {
    case HESSI_CTRL_MODE_ACQ:
        /* seed Sec 6.1 (hessi_acq: modified B-dot, vector limit) */
        if (in->b_ok != 0u) {
            hessi_acq_step(&l->acq, p, s->bf, h, m, NULL);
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
            law_zero3(m);
            l->reboot_hold = 1u;
        } else {
            l->reboot_hold = 0u;
        }
        break;
    case HESSI_CTRL_MODE_PREC:
        /* seed Sec 6.2: the B-dot_z filter runs every cycle; Mx = My = 0 (Table 5-1) */
        if (in->b_ok != 0u) {
            double d = hessi_d_step(&l->coarse.d_bz, h, s->bf[2]);
            l->coarse.bdot_zf = hessi_lp_step(&l->coarse.lp_bz, p->v[HESSI_P_A_F_LOW], h, d);
        }
        if (in->fine_spi != 0u) {
            law_fine_run(l, p, mode, in, h); /* seed Sec 6.2.2 */
            l->fine_source = in->fine_id;
            if (in->b_ok != 0u) {
                m[2] = hessi_law_fine_mz(s->bf, l->fine.s_f, l->tau, m_high, &l->fine.theta,
                                         &l->fine.deweight, &l->fine.mz_unsat);
            }
        } else if (in->css_spi != 0u) {
            l->fine_source = HESSI_LAW_SRC_CSS; /* seed Sec 6.2.1 */
            if (in->b_ok != 0u) {
                m[2] = hessi_law_coarse_mz(p, l->coarse.bdot_zf, s->bf, in->s_css);
            }
        } else {
            /* both SPI = 0: eclipse, no current (HESSI-6.2-R1) */
        }
        break;
    case HESSI_CTRL_MODE_SPIN:
        /* seed Sec 6.3: (Mx, My) spin law, |(Mx, My)| <= M_high; Mz = fine law (0 if SPI = 0);
         * (Mx, My) withheld by the D-042 Sun-hold gate */
        if (in->fine_spi != 0u) {
            law_fine_run(l, p, mode, in, h);
            l->fine_source = in->fine_id;
            if (in->b_ok != 0u) {
                m[2] = hessi_law_fine_mz(s->bf, l->fine.s_f, l->tau, m_high, &l->fine.theta,
                                         &l->fine.deweight, &l->fine.mz_unsat);
            }
        }
        if ((in->rate_ok != 0u) && (in->b_ok != 0u) &&
            (hessi_law_spin_gate(p, d_om, in->omega, s->bf, in->fine_spi, in->s_fine, beta_pt) == 0u)) {
            hessi_law_spin_mxy(p->v[HESSI_P_SPIN_GAIN], d_om, s->bf, m_high, mxy);
            m[0] = mxy[0];
            m[1] = mxy[1];
            l->spin_on = 1u;
        }
        break;
    case HESSI_CTRL_MODE_NORMAL:
        /* seed Sec 6.4.1: pointing with hysteresis, |Mz| <= M_low_P (OCR-04); SPI = 0 -> Mz = 0 and
         * point_check unchanged */
        if (in->fine_spi != 0u) {
            law_fine_run(l, p, mode, in, h); /* normally already run before the transition test */
            l->fine_source = in->fine_id;
            l->point_on = hessi_law_point_hysteresis(p, l->gamma_f, &l->point_check);
            if ((l->point_on != 0u) && (in->b_ok != 0u)) {
                m[2] = hessi_law_fine_mz(s->bf, l->fine.s_f, l->tau, p->v[HESSI_P_TQR_SAT_POINT_LOW],
                                         &l->fine.theta, &l->fine.deweight, &l->fine.mz_unsat);
            }
        }
        /* seed Sec 6.4.2: spin with hysteresis, |(Mx, My)| <= M_low_S; P-18 eclipse-only option;
         * without a valid Omega_hat the test is not run (spin_check unchanged) */
        if (((law_flag(p->v[HESSI_P_SPIN_CTRL_ECLIPSE_ONLY]) == 0u) || (in->any_sun == 0u)) &&
            (in->rate_ok != 0u)) {
            if ((hessi_law_spin_hysteresis(p, d_om, &l->spin_check) != 0u) && (in->b_ok != 0u)) {
                hessi_law_spin_mxy(p->v[HESSI_P_SPIN_GAIN], d_om, s->bf, p->v[HESSI_P_TQR_SAT_SPIN_LOW], mxy);
                m[0] = mxy[0];
                m[1] = mxy[1];
                l->spin_on = 1u;
            }
        }
        break;
    case HESSI_CTRL_MODE_IDLE:
        /* seed Sec 6.5: M = 0 */
        break;
    default:
        break;
    }
    if (l->fine.stepped == 0u) {
        l->fine.src = HESSI_LAW_SRC_NONE; /* chain idle this cycle: next run re-initialises (P-16) */
        l->w_f[0] = 0.0;
        l->w_f[1] = 0.0;
        l->tau[0] = 0.0;
        l->tau[1] = 0.0;
        l->gamma = 0.0;
        l->gamma_f = 0.0;
    }
}
