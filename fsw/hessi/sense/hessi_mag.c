/*
 * hessi_mag.c - HESSI magnetometer processing: E-MAG, LP, E-SPIN (seed Sec 4.1).
 * Requirements: HESSI-4.1.1-R1..R5, HESSI-4.1.2-R1..R6. Decisions: OCR-01 (P = 2*pi, full period),
 * OCR-07 (bias in tesla after scaling), OCR-26 (time as double seconds), P-02, P-07, P-13, P-14,
 * P-16, P-22. See hessi_mag.h for the algorithm summary.
 */
#include "hessi_mag.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"

#define HESSI_MAG_TWO_PI 6.283185307179586476925 /* [rad] */

/* P-07: A = I, F = 1.2e-5 T/V on each axis. Seed Sec 4.1.1 (A, F from the Ithaco ADP). */
const hessi_mag_cfg_t HESSI_MAG_CFG_DEFAULT = {
    { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } },
    { 1.2e-5, 1.2e-5, 1.2e-5 }
};

/* Seed Sec 4.1.1; HESSI-4.1.1-R2; P-07. */
void hessi_mag_cfg_default(hessi_mag_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = HESSI_MAG_CFG_DEFAULT;
    }
}

/* Finite A and F, F_j > 0 [T/V], |det A| >= HESSI_MAG_DET_A_MIN. Seed Sec 4.1.1; HESSI-4.1.1-R2;
 * P-07; DESIGN.md Sec 7. */
int hessi_mag_cfg_check(const hessi_mag_cfg_t *cfg)
{
    double det;
    int i;
    int j;

    if (cfg == NULL) {
        return HESSI_MAG_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (!isfinite(cfg->A[i][j])) {
                return HESSI_MAG_EINVAL;
            }
        }
        if (!isfinite(cfg->F[i]) || !(cfg->F[i] > 0.0)) {
            return HESSI_MAG_EINVAL;
        }
    }
    det = fsw_m3_det(cfg->A);
    if (!isfinite(det) || !(fabs(det) >= HESSI_MAG_DET_A_MIN)) {
        return HESSI_MAG_EINVAL;
    }
    return HESSI_MAG_OK;
}

/* Seed Sec 4.1.1; HESSI-4.1.1-R2; DESIGN.md Sec 7 (reject the whole load on any error). */
int hessi_mag_load(hessi_mag_state_t *s, const hessi_mag_cfg_t *cfg)
{
    if (s == NULL) {
        return HESSI_MAG_EINVAL;
    }
    if (hessi_mag_cfg_check(cfg) != HESSI_MAG_OK) {
        s->n_rejected_loads++;
        return HESSI_MAG_EINVAL;
    }
    s->cfg = *cfg;
    return HESSI_MAG_OK;
}

/* Zero one axis completely (estimate invalid). Seed Sec 4.1.2; HESSI-4.1.2-R6 (validity, P-14). */
static void hessi_spin_axis_reset(hessi_spin_axis_t *ax)
{
    ax->b_old = 0.0;
    ax->t_cand = 0.0;
    ax->t_cross_old1 = 0.0;
    ax->t_cross_old2 = 0.0;
    ax->omega = 0.0;
    ax->t_update = 0.0;
    ax->schmitt = 0;
    ax->have_old = 0u;
    ax->have_cand = 0u;
    ax->n_hist = 0u;
    ax->valid = 0u;
    ax->n_cross = 0u;
    ax->n_accept = 0u;
    ax->n_reject = 0u;
}

/* Seed Sec 4.1, Sec 5.1 (reboot); HESSI-4.1.1-R2, HESSI-5.1-R1; P-07. */
void hessi_mag_init(hessi_mag_state_t *s)
{
    if (s == NULL) {
        return;
    }
    s->cfg = HESSI_MAG_CFG_DEFAULT;
    s->n_rejected_loads = 0u;
    hessi_mag_reset(s);
}

/* Seed Sec 4.1, Sec 5.1 (reboot); HESSI-4.1.1-R4, HESSI-4.1.2-R6, HESSI-5.1-R1; P-16 (filters start
 * uninitialised). */
void hessi_mag_reset(hessi_mag_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    hessi_lp3_reset(&s->lp);
    for (i = 0; i < 3; i++) {
        s->b[i] = 0.0;
        s->bf[i] = 0.0;
    }
    s->b_perp = 0.0;
    hessi_spin_axis_reset(&s->axis[0]);
    hessi_spin_axis_reset(&s->axis[1]);
    s->omega_hat = 0.0;
    s->t_last_update = 0.0;
    s->omega_valid = 0u;
    s->stale = 0u;
    s->gated = 0u;
    s->crossings = 0u;
    s->n_cycles = 0u;
    s->n_gated = 0u;
    s->n_bad_input = 0u;
}

/* E-MAG: B = A*F*(V - C_TQR*I_prev) - b_T [T]. Seed Sec 4.1.1; HESSI-4.1.1-R1, -R2, -R3.
 * OCR-07: Table 7-1 MAG_BIAS_* are tesla, so the bias is subtracted after scaling
 * (equivalent to V_bias = (A*F)^-1 * b_T). P-22: MAG_BIAS_Z (id 48) completes the vector.
 * C_TQR(i,j) = param HESSI_P_TQR_COMP11 + 3*i + j (row i = MAG axis, column j = rod, 0-based). */
void hessi_mag_field(const hessi_params_t *p, const hessi_mag_cfg_t *cfg, const double volts[3],
                     const double i_prev[3], double b_out[3])
{
    double u[3];    /* TQR-compensated MAG voltage [V] */
    double bias[3]; /* b_T [T] */
    int i;
    int j;

    if ((p == NULL) || (cfg == NULL) || (volts == NULL) || (i_prev == NULL) || (b_out == NULL)) {
        return;
    }
    for (i = 0; i < 3; i++) {
        double v_tqr = 0.0; /* V_TQR = C_TQR * I_M [V] */
        for (j = 0; j < 3; j++) {
            v_tqr += p->v[HESSI_P_TQR_COMP11 + 3 * i + j] * i_prev[j];
        }
        u[i] = volts[i] - v_tqr;
    }
    bias[0] = p->v[HESSI_P_MAG_BIAS_X];
    bias[1] = p->v[HESSI_P_MAG_BIAS_Y];
    bias[2] = p->v[HESSI_P_MAG_BIAS_Z];
    for (i = 0; i < 3; i++) {
        double acc = 0.0; /* [T] */
        for (j = 0; j < 3; j++) {
            acc += cfg->A[i][j] * cfg->F[j] * u[j];
        }
        b_out[i] = acc - bias[i];
    }
}

/* t_cross = t_c - b*h/(b - b_old) [s]. Seed Sec 4.1.2; HESSI-4.1.2-R2. */
double hessi_mag_cross_time(double t_c, double b, double b_old, double h)
{
    double den = b - b_old; /* [T] */

    if (!(fabs(den) > 0.0)) {
        return t_c;
    }
    return t_c - (b * h) / den;
}

/* Field gate action: clear crossing history and Schmitt state, hold the estimate.
 * Seed Sec 4.1.2; HESSI-4.1.2-R6 (P-14). */
void hessi_spin_axis_clear_history(hessi_spin_axis_t *ax)
{
    if (ax == NULL) {
        return;
    }
    ax->schmitt = 0;
    ax->have_cand = 0u;
    ax->n_hist = 0u;
}

/* Confirmed crossing at t_cross [s]: full-period estimate and plausibility gate.
 * Seed Sec 4.1.2; HESSI-4.1.2-R3 (P = 2*pi over the full period, OCR-01), HESSI-4.1.2-R6. */
static void hessi_spin_axis_confirm(hessi_spin_axis_t *ax, double t_cross, double t_c)
{
    ax->n_cross++;
    if (ax->n_hist >= 2u) {
        double period = t_cross - ax->t_cross_old2; /* one full period [s] */
        double w = -1.0;                            /* candidate Omega_c [rad/s] */
        if (period > 0.0) {
            w = HESSI_MAG_TWO_PI / period;
        }
        if (isfinite(w) && (w > 0.0) && (w <= HESSI_SPIN_EST_MAX_RADPS)) {
            ax->omega = w;
            ax->valid = 1u;
            ax->t_update = t_c;
            ax->n_accept++;
        } else {
            ax->n_reject++;
        }
    }
    ax->t_cross_old2 = ax->t_cross_old1;
    ax->t_cross_old1 = t_cross;
    if (ax->n_hist < 2u) {
        ax->n_hist++;
    }
}

/* Seed Sec 4.1.2; HESSI-4.1.2-R1 (sign test), -R2 (interpolation), -R3 (rate), -R4 (B_old every
 * cycle), -R6 (Schmitt hysteresis, P-14). Units: b [T], t_c [s], h [s], hys [T].
 * Design (decision log): the spec's sign test marks raw crossings; each is timed with the R2
 * interpolation between the two straddling samples. The Schmitt state confirms a crossing only when
 * the field is beyond -hys on the other side; the confirmed time is the last raw crossing before the
 * flip. This keeps the interpolation between straddling samples (bounded error <= h) instead of
 * extrapolating from two samples past zero, which with noise at 0.035 rad/s gave single-estimate
 * errors up to ~6 % in a scratch model (vs ~0.2 % for this form). With hys = 0 it reduces exactly to
 * the literal spec sign test. */
void hessi_spin_axis_step(hessi_spin_axis_t *ax, double b, double t_c, double h, double hys)
{
    double t_cross;

    if (ax == NULL) {
        return;
    }
    if (!isfinite(b) || !isfinite(t_c) || !isfinite(h) || !isfinite(hys)) {
        return;
    }
    if (hys < 0.0) {
        hys = 0.0;
    }
    if (ax->have_old != 0u) {
        /* R1: raw sign change between B_cf_old and B_cf (sign(0) = 0 counts as "reached zero") */
        if (((ax->b_old > 0.0) && (b <= 0.0)) || ((ax->b_old < 0.0) && (b >= 0.0))) {
            ax->t_cand = hessi_mag_cross_time(t_c, b, ax->b_old, h); /* R2 */
            ax->have_cand = 1u;
        }
    }
    if (ax->schmitt == 0) {
        /* acquire the Schmitt state without recording a crossing */
        if (b > hys) {
            ax->schmitt = 1;
            ax->have_cand = 0u;
        } else if (b < -hys) {
            ax->schmitt = -1;
            ax->have_cand = 0u;
        } else {
            /* inside the band: keep waiting */
        }
    } else if ((b * (double)ax->schmitt) < -hys) {
        ax->schmitt = (int8_t)(-ax->schmitt);
        if (ax->have_cand != 0u) {
            t_cross = ax->t_cand;
        } else {
            /* not reachable in normal operation (a flip implies a raw crossing since the last flip);
             * fall back to the literal R2 formula on the flipping sample */
            t_cross = hessi_mag_cross_time(t_c, b, ax->b_old, h);
        }
        ax->have_cand = 0u;
        hessi_spin_axis_confirm(ax, t_cross, t_c);
    } else {
        /* no confirmed crossing this cycle */
    }
    ax->b_old = b; /* R4 */
    ax->have_old = 1u;
}

/* Combined estimate: mean of the valid axes, or the single valid axis. Seed Sec 4.1.2;
 * HESSI-4.1.2-R5, HESSI-4.1.2-R6 (validity, P-14). */
static void hessi_mag_combine(hessi_mag_state_t *s, double t_c)
{
    const hessi_spin_axis_t *ax = &s->axis[0];
    const hessi_spin_axis_t *ay = &s->axis[1];

    if ((ax->valid != 0u) && (ay->valid != 0u)) {
        s->omega_hat = 0.5 * (ax->omega + ay->omega);
        s->omega_valid = 1u;
    } else if (ax->valid != 0u) {
        s->omega_hat = ax->omega;
        s->omega_valid = 1u;
    } else if (ay->valid != 0u) {
        s->omega_hat = ay->omega;
        s->omega_valid = 1u;
    } else {
        s->omega_valid = 0u; /* omega_hat keeps its initial 0 */
    }
    s->stale = ((s->omega_valid != 0u) && ((t_c - s->t_last_update) > HESSI_SPIN_EST_STALE_S)) ? 1u : 0u;
}

/* One MAG cycle. Seed Sec 4.1.1, 4.1.2; HESSI-4.1.1-R1..R5 (A_LP_MAG = id 43, P-02),
 * HESSI-4.1.2-R1..R6 (SPIN_EST_HYST = id 50, SPIN_EST_BPERP_MIN = id 51, P-14).
 * Units: volts [V], i_prev [A], t_c [s], h [s]. */
void hessi_mag_step(hessi_mag_state_t *s, const hessi_params_t *p, const double volts[3],
                    const double i_prev[3], double t_c, double h)
{
    double b[3];
    double hys;
    double bmin;
    uint32_t acc_before;
    uint32_t cross_before;
    int i;
    int ok = 1;

    if ((s == NULL) || (p == NULL) || (volts == NULL) || (i_prev == NULL)) {
        return;
    }
    for (i = 0; i < 3; i++) {
        if (!isfinite(volts[i]) || !isfinite(i_prev[i])) {
            ok = 0;
        }
    }
    if (!isfinite(t_c) || !isfinite(h) || !(h > 0.0)) {
        ok = 0;
    }
    if (ok == 0) {
        s->n_bad_input++;
        return;
    }
    s->n_cycles++;

    /* (a) E-MAG, (b) LP with a_LP_MAG; P-16: the first sample initialises the filter */
    hessi_mag_field(p, &s->cfg, volts, i_prev, b);
    hessi_lp3_step(&s->lp, p->v[HESSI_P_A_LP_MAG], h, b, s->bf);
    for (i = 0; i < 3; i++) {
        s->b[i] = b[i];
    }
    s->b_perp = sqrt(s->bf[0] * s->bf[0] + s->bf[1] * s->bf[1]);

    /* (c) E-SPIN */
    hys = p->v[HESSI_P_SPIN_EST_HYST];
    bmin = p->v[HESSI_P_SPIN_EST_BPERP_MIN];
    acc_before = s->axis[0].n_accept + s->axis[1].n_accept;
    cross_before = s->axis[0].n_cross + s->axis[1].n_cross;
    if (s->b_perp < bmin) {
        /* P-14 field gate: no update, clear history, hold the estimate; R4 still applies */
        s->gated = 1u;
        s->n_gated++;
        for (i = 0; i < 2; i++) {
            hessi_spin_axis_clear_history(&s->axis[i]);
            s->axis[i].b_old = s->bf[i];
            s->axis[i].have_old = 1u;
        }
    } else {
        s->gated = 0u;
        for (i = 0; i < 2; i++) {
            hessi_spin_axis_step(&s->axis[i], s->bf[i], t_c, h, hys);
        }
    }
    if ((s->axis[0].n_accept + s->axis[1].n_accept) != acc_before) {
        s->t_last_update = t_c;
    }
    s->crossings += (s->axis[0].n_cross + s->axis[1].n_cross) - cross_before; /* unsigned, wrap-safe */
    hessi_mag_combine(s, t_c);
}
