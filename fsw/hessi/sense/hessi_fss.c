/*
 * hessi_fss.c - HESSI fine Sun sensor: E-FSS (seed Sec 4.3).
 * Requirements: HESSI-4.3-R1..R8, HESSI-3.3-R2. Decisions: OCR-08..OCR-11, OCR-39, P-09.
 * See hessi_fss.h for the algorithm summary.
 */
#include "hessi_fss.h"

#include <math.h>
#include <stddef.h>

#define HESSI_FSS_TWO_PI 6.28318530717958647692 /* [rad] */

/* E-FSS constants of seed Sec 4.3 steps 4-5 [-] (reticle units; 1.4553 = n, 1.117898 = n^2 - 1,
 * 0.202644 = t^2, digest E-FSS): the defaults of hessi_fss_cfg_t. */
static const hessi_fss_cfg_t HESSI_FSS_CFG_DEFAULT = { 0.011, 0.176, 0.202644, 1.117898, 1.4553 };

/* ---------------------------------------------------------------------------------------------
 * E-FSS (seed Sec 4.3)
 * ------------------------------------------------------------------------------------------- */

/* b = g ^ (g >> 1) ^ ... ^ (g >> 5) on the low 6 bits, i.e. b5 = g5, b_i = b_{i+1} XOR g_i.
 * Seed Sec 4.3 step 2 ("decimal equivalent of the 6-bit gray code"); HESSI-4.3-R1, HESSI-4.3-R3;
 * OCR-08. */
uint8_t hessi_gray_to_binary6(uint8_t gray)
{
    unsigned g = (unsigned)gray & 0x3Fu;
    unsigned b = g;
    unsigned sh;

    for (sh = 1u; sh < 6u; sh++) {
        b ^= g >> sh;
    }
    return (uint8_t)(b & 0x3Fu);
}

/* One FSS axis, seed Sec 4.3 steps 1-3: N_f (OCR-09), N_d, Nbar, N_i = floor(Nbar/2) (OCR-11),
 * N = N_i + N_f (OCR-10). Writes nd, nf, n; returns the status. Units: v_sin, v_cos [V], N [cycles].
 * HESSI-4.3-R2, HESSI-4.3-R3, HESSI-4.3-R4. */
static hessi_fss_status_t hessi_fss_axis(uint8_t gray, double v_sin, double v_cos, uint8_t *nd,
                                         double *nf, double *n)
{
    double f;
    int nbar;

    *nd = hessi_gray_to_binary6(gray);
    *nf = 0.0;
    *n = 0.0;
    if (!isfinite(v_sin) || !isfinite(v_cos)) {
        return HESSI_FSS_BAD_INPUT;
    }
    if (gray > 63u) {
        return HESSI_FSS_BAD_CODE;
    }
    if (!(sqrt(v_sin * v_sin + v_cos * v_cos) >= HESSI_FSS_MIN_AMPL_V)) {
        return HESSI_FSS_LOW_SIGNAL;
    }
    f = atan2(v_sin, v_cos) / HESSI_FSS_TWO_PI; /* (-0.5, 0.5] */
    if (f < 0.0) {
        f += 1.0;
    }
    if (f >= 1.0) {
        f = 0.0; /* rounding of -tiny + 1; both branches decode to the same N */
    }
    *nf = f;
    nbar = (int)*nd;
    if (f < 0.25) {
        nbar += 1;
    } else if (f >= 0.75) {
        nbar -= 1;
    } else {
        /* 0.25 <= N_f < 0.75: Nbar = N_d */
    }
    if ((nbar < 0) || (nbar > 63)) {
        return HESSI_FSS_NBAR_RANGE;
    }
    *n = (double)(nbar / 2) + f; /* nbar >= 0: integer division = floor */
    return HESSI_FSS_OK;
}

/* Invalid FSS output: zero vector and angles (consumers gate on valid / SPI_FSS). Seed Sec 4.3. */
static void hessi_fss_invalidate(hessi_fss_state_t *out, hessi_fss_status_t status)
{
    out->alpha = 0.0;
    out->beta = 0.0;
    out->s[0] = 0.0;
    out->s[1] = 0.0;
    out->s[2] = 0.0;
    out->valid = 0u;
    out->status = (uint8_t)status;
}

/* Seed Sec 4.3 steps 4-5; HESSI-4.3-R5, HESSI-4.3-R6. */
void hessi_fss_cfg_default(hessi_fss_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = HESSI_FSS_CFG_DEFAULT;
    }
}

/* Finite and > 0; n2m1 consistent with n (relative HESSI_FSS_N2M1_TOL). Seed Sec 4.3; HESSI-4.3-R5,
 * HESSI-4.3-R6; DESIGN.md Sec 7. */
int hessi_fss_cfg_check(const hessi_fss_cfg_t *cfg)
{
    if (cfg == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (!isfinite(cfg->pitch) || !isfinite(cfg->offset) || !isfinite(cfg->t2) || !isfinite(cfg->n2m1) ||
        !isfinite(cfg->n)) {
        return HESSI_SUN_EINVAL;
    }
    if (!(cfg->pitch > 0.0) || !(cfg->offset > 0.0) || !(cfg->t2 > 0.0) || !(cfg->n2m1 > 0.0) ||
        !(cfg->n > 0.0)) {
        return HESSI_SUN_EINVAL;
    }
    if (!(fabs(cfg->n2m1 - (cfg->n * cfg->n - 1.0)) <= HESSI_FSS_N2M1_TOL * cfg->n2m1)) {
        return HESSI_SUN_EINVAL;
    }
    return HESSI_SUN_OK;
}

/* Seed Sec 4.3; DESIGN.md Sec 7 (reject the whole load on any error). */
int hessi_fss_load(hessi_fss_state_t *st, const hessi_fss_cfg_t *cfg)
{
    if (st == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (hessi_fss_cfg_check(cfg) != HESSI_SUN_OK) {
        st->n_rejected_loads++;
        return HESSI_SUN_EINVAL;
    }
    st->cfg = *cfg;
    return HESSI_SUN_OK;
}

/* Seed Sec 4.3, Sec 5.1 (reboot). */
void hessi_fss_init(hessi_fss_state_t *st)
{
    if (st == NULL) {
        return;
    }
    st->cfg = HESSI_FSS_CFG_DEFAULT;
    st->n_rejected_loads = 0u;
    hessi_fss_reset(st);
}

/* Seed Sec 4.3, Sec 5.1 (reboot): no decode yet. */
void hessi_fss_reset(hessi_fss_state_t *st)
{
    int i;

    if (st == NULL) {
        return;
    }
    st->alpha = 0.0;
    st->beta = 0.0;
    for (i = 0; i < 3; i++) {
        st->s[i] = 0.0;
    }
    st->valid = 0u;
    for (i = 0; i < 2; i++) {
        st->nd[i] = 0u;
        st->nf[i] = 0.0;
        st->n[i] = 0.0;
        st->xy[i] = 0.0;
    }
    st->status = 0u;
}

/* Seed Sec 4.3 steps 1-6; HESSI-4.3-R1..R7, HESSI-3.3-R2; OCR-08..OCR-11, OCR-39; P-09.
 * Units: volts [V], alpha/beta [rad], X/Y reticle units, N [cycles]. */
void hessi_fss_step(hessi_fss_state_t *out, const hessi_params_t *p, uint8_t gray_x, uint8_t gray_y,
                    const double volts[4])
{
    const hessi_fss_cfg_t *cfg;
    hessi_fss_status_t st;
    double x;
    double y;
    double d2;
    double d;
    double a0;
    double b0;
    double ta;
    double tb;
    double sz;
    int i;

    if (out == NULL) {
        return;
    }
    cfg = &out->cfg;
    for (i = 0; i < 2; i++) {
        out->nd[i] = 0u;
        out->nf[i] = 0.0;
        out->n[i] = 0.0;
        out->xy[i] = 0.0;
    }
    if ((p == NULL) || (volts == NULL)) {
        hessi_fss_invalidate(out, HESSI_FSS_BAD_INPUT);
        return;
    }
    st = hessi_fss_axis(gray_x, volts[0], volts[1], &out->nd[0], &out->nf[0], &out->n[0]);
    if (st == HESSI_FSS_OK) {
        st = hessi_fss_axis(gray_y, volts[2], volts[3], &out->nd[1], &out->nf[1], &out->n[1]);
    }
    if (st != HESSI_FSS_OK) {
        hessi_fss_invalidate(out, st);
        return;
    }
    /* step 4: image-plane coordinates, HESSI-4.3-R5 */
    x = cfg->pitch * out->n[0] - cfg->offset;
    y = cfg->pitch * out->n[1] - cfg->offset;
    out->xy[0] = x;
    out->xy[1] = y;
    /* step 5: aspect angles, HESSI-4.3-R6 (OCR-11 guard on the sqrt argument) */
    d2 = cfg->t2 - cfg->n2m1 * (x * x + y * y);
    if (!(d2 > 0.0)) {
        hessi_fss_invalidate(out, HESSI_FSS_SQRT_ARG);
        return;
    }
    a0 = p->v[HESSI_P_FSS_ALPHA0];
    b0 = p->v[HESSI_P_FSS_BETA0];
    if (!isfinite(a0) || !isfinite(b0)) {
        hessi_fss_invalidate(out, HESSI_FSS_BAD_PARAM);
        return;
    }
    d = sqrt(d2);
    out->alpha = atan(cfg->n * x / d) + a0;
    out->beta = atan(cfg->n * y / d) + b0;
    /* step 6: unit vector, HESSI-4.3-R7 */
    ta = tan(out->alpha);
    tb = tan(out->beta);
    sz = 1.0 / sqrt(1.0 + ta * ta + tb * tb);
    out->s[0] = sz * ta;
    out->s[1] = sz * tb;
    out->s[2] = sz;
    if (!isfinite(out->alpha) || !isfinite(out->beta) || !isfinite(out->s[0]) || !isfinite(out->s[1]) ||
        !isfinite(out->s[2])) {
        hessi_fss_invalidate(out, HESSI_FSS_NOT_FINITE);
        return;
    }
    out->valid = 1u;
    out->status = (uint8_t)HESSI_FSS_OK;
}

