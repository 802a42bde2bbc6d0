/*
 * hessi_sun.c - HESSI Sun sensor processing: E-CSS, E-FSS, E-SAS (seed Sec 4.2, 4.3, 4.4).
 * Requirements: HESSI-4.2-R1..R9, HESSI-4.3-R1..R8, HESSI-4.4-R1..R5, HESSI-3.2-R8, HESSI-3.3-R1,
 * HESSI-3.3-R2, HESSI-3.3-R5. Decisions: OCR-08..13, OCR-27, OCR-28, P-04, P-05, P-09, P-10.
 * See hessi_sun.h for the algorithm summary.
 */
#include "hessi_sun.h"

#include <math.h>
#include <stddef.h>

#define HESSI_SUN_PI 3.14159265358979323846   /* [rad] */
#define HESSI_SUN_TWO_PI 6.28318530717958647692 /* [rad] */
#define HESSI_SUN_NORM_MIN 1.0e-9               /* smallest vector length that is normalised [-] */

/* P-05 cant: cos e = sqrt(2/3), sin e = sqrt(1/3), e = atan(1/sqrt 2) = 35.26 deg [-]. */
#define HESSI_CSS_COS_E 0.81649658092772603273
#define HESSI_CSS_SIN_E 0.57735026918962576451

/* E-FSS constants of seed Sec 4.3 steps 4-5 [-] (reticle units; 1.4553 = n, 1.117898 = n^2 - 1,
 * 0.202644 = t^2, digest E-FSS): the defaults of hessi_fss_cfg_t. */
static const hessi_fss_cfg_t HESSI_FSS_CFG_DEFAULT = { 0.011, 0.176, 0.202644, 1.117898, 1.4553 };

/* The seed Sec 4.4 packet timing: the defaults of hessi_sas_cfg_t. */
static const hessi_sas_cfg_t HESSI_SAS_CFG_DEFAULT = { HESSI_SAS_H_S, HESSI_SAS_STALE_S };

/* ---------------------------------------------------------------------------------------------
 * small vector helpers (no state)
 * ------------------------------------------------------------------------------------------- */

/* Dot product a.b [-]. Seed Sec 4.2 (E-CSS-2). */
static double hessi_sun_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* c = a x b [-]. Seed Sec 4.2 (E-CSS-2). */
static void hessi_sun_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* |a| [-]. Seed Sec 4.2. */
static double hessi_sun_norm(const double a[3])
{
    return sqrt(hessi_sun_dot(a, a));
}

/* out = a/|a| if |a| is finite and > HESSI_SUN_NORM_MIN; returns 1 on success, 0 otherwise
 * (out untouched). Seed Sec 4.2 (normalisation, OCR-12), Sec 4.4 (P-10 fusion). */
static int hessi_sun_normalise(const double a[3], double out[3])
{
    double len = hessi_sun_norm(a);
    int i;

    if (!isfinite(len) || !(len > HESSI_SUN_NORM_MIN)) {
        return 0;
    }
    for (i = 0; i < 3; i++) {
        out[i] = a[i] / len;
    }
    return 1;
}

/* 3x3 matrix, rows (a struct so that a const pointer to it is valid C99). Seed Sec 4.2. */
typedef struct {
    double m[3][3];
} hessi_sun_m3_t;

/* det of the 3x3 matrix a (rows) [-]. Seed Sec 4.2 (k = 3, k >= 4). */
static double hessi_sun_det3(const hessi_sun_m3_t *a)
{
    const double (*m)[3] = a->m;

    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* Solve m x = b by Cramer's rule. Returns 0 (x untouched) if |det m| < HESSI_CSS_DET_MIN or the
 * determinant is not finite, else 1. Seed Sec 4.2 (k = 3 N^-1, k >= 4 (A^T A)^-1); E-CSS guard. */
static int hessi_sun_solve3(const hessi_sun_m3_t *a, const double b[3], double x[3])
{
    double det = hessi_sun_det3(a);
    hessi_sun_m3_t t;
    int col;
    int r;
    int c;

    if (!isfinite(det) || !(fabs(det) >= HESSI_CSS_DET_MIN)) {
        return 0;
    }
    for (col = 0; col < 3; col++) {
        for (r = 0; r < 3; r++) {
            for (c = 0; c < 3; c++) {
                t.m[r][c] = (c == col) ? b[r] : a->m[r][c];
            }
        }
        x[col] = hessi_sun_det3(&t) / det;
    }
    return 1;
}

/* ---------------------------------------------------------------------------------------------
 * E-CSS (seed Sec 4.2)
 * ------------------------------------------------------------------------------------------- */

/* P-05 table: CSS 2j+1 / 2j+2 on array j at psi_j = j * 90 deg, n = (cos e cos psi, cos e sin psi,
 * +-sin e). Seed Sec 3.1, 4.2; HESSI-3.1-R3, HESSI-4.2-R1, HESSI-3.2-R8; P-05. */
void hessi_css_cfg_default(hessi_css_cfg_t *cfg)
{
    /* cos psi, sin psi for psi = 0, 90, 180, 270 deg, exact */
    static const double cpsi[4] = { 1.0, 0.0, -1.0, 0.0 };
    static const double spsi[4] = { 0.0, 1.0, 0.0, -1.0 };
    int j;

    if (cfg == NULL) {
        return;
    }
    for (j = 0; j < 4; j++) {
        cfg->n[2 * j][0] = HESSI_CSS_COS_E * cpsi[j];
        cfg->n[2 * j][1] = HESSI_CSS_COS_E * spsi[j];
        cfg->n[2 * j][2] = HESSI_CSS_SIN_E;
        cfg->n[2 * j + 1][0] = HESSI_CSS_COS_E * cpsi[j];
        cfg->n[2 * j + 1][1] = HESSI_CSS_COS_E * spsi[j];
        cfg->n[2 * j + 1][2] = -HESSI_CSS_SIN_E;
    }
}

/* Every component finite, every boresight a unit vector within HESSI_CSS_UNIT_TOL. Seed Sec 4.2;
 * HESSI-4.2-R1; P-05; DESIGN.md Sec 7. */
int hessi_css_cfg_check(const hessi_css_cfg_t *cfg)
{
    int i;

    if (cfg == NULL) {
        return HESSI_SUN_EINVAL;
    }
    for (i = 0; i < HESSI_CSS_COUNT; i++) {
        double len = hessi_sun_norm(cfg->n[i]);
        if (!isfinite(len) || !(fabs(len - 1.0) <= HESSI_CSS_UNIT_TOL)) {
            return HESSI_SUN_EINVAL; /* a non-finite component makes len non-finite */
        }
    }
    return HESSI_SUN_OK;
}

/* Seed Sec 4.2; HESSI-4.2-R1; DESIGN.md Sec 7 (reject the whole load on any error). */
int hessi_css_load(hessi_css_state_t *st, const hessi_css_cfg_t *cfg)
{
    if (st == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (hessi_css_cfg_check(cfg) != HESSI_SUN_OK) {
        st->n_rejected_loads++;
        return HESSI_SUN_EINVAL;
    }
    st->cfg = *cfg;
    return HESSI_SUN_OK;
}

/* Seed Sec 4.2, Sec 5.1 (reboot); HESSI-4.2-R1, HESSI-5.1-R1; P-05. */
void hessi_css_init(hessi_css_state_t *st)
{
    if (st == NULL) {
        return;
    }
    hessi_css_cfg_default(&st->cfg);
    st->n_rejected_loads = 0u;
    hessi_css_reset(st);
}

/* Seed Sec 4.2, Sec 5.1 (reboot); HESSI-4.2-R5 (no previous vector), HESSI-4.2-R8. */
void hessi_css_reset(hessi_css_state_t *st)
{
    int i;

    if (st == NULL) {
        return;
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = 0.0;
        st->s_prev[i] = 0.0;
    }
    st->s_prev[2] = 1.0; /* first-pass reference (0, 0, 1), digest E-CSS */
    st->spi = 0u;
    st->k = 0u;
    st->have_prev = 0u;
    st->sign_choice = HESSI_CSS_SIGN_NONE;
    st->n_degenerate = 0u;
    st->lit_mask = 0u;
    st->fallback = 0u;
    st->n_clamp = 0u;
    st->n_bad_input = 0u;
    st->n_cycles = 0u;
}

/* E-CSS-2 two-cone solution for lit boresights n1, n2 with currents i1, i2 [A], sf [A].
 * s_ref = previous Sun vector for the sign of S1. Returns 1 and the (unnormalised) vector in out,
 * or 0 if the pair is degenerate (|n2 x n1| or |n1 + n2| < HESSI_CSS_PAIR_MIN).
 * cos(phi) = |n1 + n2|/2 and sin(phi) = |n1 - n2|/2 are the spec's phi = acos(n1.n2)/2 for unit
 * boresights, written without acos. Seed Sec 4.2; HESSI-4.2-R5, HESSI-4.2-R9; OCR-13. */
static int hessi_css_two(hessi_css_state_t *st, const double n1[3], const double n2[3], double i1,
                         double i2, double sf, const double s_ref[3], double out[3])
{
    double c21[3]; /* n2 x n1 */
    double sum[3]; /* n1 + n2 */
    double dif[3]; /* n1 - n2 */
    double e1[3];
    double e2[3];
    double e3[3];
    double len1;
    double len2;
    double len3;
    double s1;
    double s2;
    double s3;
    double rad;
    int i;

    hessi_sun_cross(n2, n1, c21);
    for (i = 0; i < 3; i++) {
        sum[i] = n1[i] + n2[i];
        dif[i] = n1[i] - n2[i];
    }
    len1 = hessi_sun_norm(c21);
    len2 = hessi_sun_norm(sum);
    len3 = hessi_sun_norm(dif);
    if (!(len1 >= HESSI_CSS_PAIR_MIN) || !(len2 >= HESSI_CSS_PAIR_MIN) || !(len3 >= HESSI_CSS_PAIR_MIN) ||
        !isfinite(len1) || !isfinite(len2) || !isfinite(len3)) {
        return 0;
    }
    for (i = 0; i < 3; i++) {
        e1[i] = c21[i] / len1;
        e2[i] = sum[i] / len2;
        e3[i] = dif[i] / len3;
    }
    /* S2 = (I1 + I2)/(2 cos phi)/sf, 2 cos phi = |n1 + n2|; S3 = (I1 - I2)/(2 sin phi)/sf */
    s2 = (i1 + i2) / len2 / sf;
    s3 = (i1 - i2) / len3 / sf;
    rad = 1.0 - s2 * s2 - s3 * s3;
    if (!(rad > 0.0)) {
        if (rad < 0.0) {
            st->n_clamp++;
        }
        rad = 0.0; /* clamp: noise/albedo/sf error (digest E-CSS-2) */
    }
    s1 = sqrt(rad);
    if (hessi_sun_dot(e1, s_ref) < 0.0) {
        s1 = -s1;
        st->sign_choice = HESSI_CSS_SIGN_MINUS;
    } else {
        st->sign_choice = HESSI_CSS_SIGN_PLUS; /* e1 . S_prev >= 0, including 0 -> + */
    }
    for (i = 0; i < 3; i++) {
        out[i] = s1 * e1[i] + s2 * e2[i] + s3 * e3[i];
    }
    return 1;
}

/* Seed Sec 4.2; HESSI-4.2-R1..R9 (R3 strict threshold, R4 k = 1, R5 k = 2, R6 k = 3, R7 k >= 4,
 * R8 k = 0 hold), HESSI-3.2-R8, HESSI-3.3-R1; OCR-12, OCR-13; P-04 (sf_CSS), P-05 (geometry).
 * Units: current_a [A], CSS_THRESH [A], SF_CSS [A]. */
void hessi_css_step(hessi_css_state_t *st, const hessi_params_t *p, const double current_a[8])
{
    const hessi_css_cfg_t *cfg; /* boresights in effect */
    uint8_t idx[HESSI_CSS_COUNT]; /* lit sensor indices, 0-based, in sensor order */
    double cur[HESSI_CSS_COUNT];  /* their currents [A] */
    double thresh;                /* I_threshold [A] */
    double sf;                    /* sf_CSS [A] */
    double raw[3] = { 0.0, 0.0, 0.0 };
    double unit[3];
    const double *s_ref;
    uint8_t k = 0u;
    uint8_t bright = 0u; /* index into idx[] of the brightest lit sensor */
    int ok = 0;
    int bad = 0;
    int i;
    int r;
    int c;

    if ((st == NULL) || (p == NULL) || (current_a == NULL)) {
        return;
    }
    cfg = &st->cfg;
    st->n_cycles++;
    st->sign_choice = HESSI_CSS_SIGN_NONE;
    st->fallback = 0u;

    thresh = p->v[HESSI_P_CSS_THRESH];
    sf = p->v[HESSI_P_SF_CSS];
    if (!isfinite(thresh)) {
        thresh = HESSI_PARAM_DEFS[HESSI_P_CSS_THRESH].def;
        bad = 1;
    }
    if (!isfinite(sf) || !(sf > 0.0)) {
        sf = HESSI_PARAM_DEFS[HESSI_P_SF_CSS].def;
        bad = 1;
    }

    /* selection, HESSI-4.2-R3: strict I_i > I_threshold; non-finite currents are not lit */
    st->lit_mask = 0u;
    for (i = 0; i < HESSI_CSS_COUNT; i++) {
        double ci = current_a[i];
        if (!isfinite(ci)) {
            bad = 1;
        } else if (ci > thresh) {
            idx[k] = (uint8_t)i;
            cur[k] = ci;
            if ((k > 0u) && (ci > cur[bright])) {
                bright = k;
            }
            st->lit_mask = (uint8_t)(st->lit_mask | (uint8_t)(1u << (unsigned)i));
            k++;
        } else {
            /* not lit */
        }
    }
    if (bad != 0) {
        st->n_bad_input++;
    }
    st->k = k;

    if (k == 0u) {
        /* HESSI-4.2-R8 / OCR-12: SPI = 0, S_CSS held */
        st->spi = 0u;
        return;
    }
    st->spi = 1u;
    s_ref = st->s_prev; /* (0, 0, 1) until the first valid vector (set in hessi_css_reset) */

    if (k == 1u) {
        /* HESSI-4.2-R4 */
        for (i = 0; i < 3; i++) {
            raw[i] = cfg->n[idx[0]][i];
        }
        ok = 1;
    } else if (k == 2u) {
        /* HESSI-4.2-R5, E-CSS-2 */
        ok = hessi_css_two(st, cfg->n[idx[0]], cfg->n[idx[1]], cur[0], cur[1], sf, s_ref, raw);
    } else if (k == 3u) {
        /* HESSI-4.2-R6: S = N^-1 I / sf */
        hessi_sun_m3_t nm;
        double b[3];
        for (r = 0; r < 3; r++) {
            for (c = 0; c < 3; c++) {
                nm.m[r][c] = cfg->n[idx[r]][c];
            }
            b[r] = cur[r] / sf;
        }
        ok = hessi_sun_solve3(&nm, b, raw);
    } else {
        /* HESSI-4.2-R7 / OCR-12: S = (A^T A)^-1 A^T I / sf with A = k x 3 */
        hessi_sun_m3_t ata = { { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } } };
        double atb[3] = { 0.0, 0.0, 0.0 };
        uint8_t m;
        for (m = 0u; m < k; m++) {
            const double *nv = cfg->n[idx[m]];
            for (r = 0; r < 3; r++) {
                for (c = 0; c < 3; c++) {
                    ata.m[r][c] += nv[r] * nv[c];
                }
                atb[r] += nv[r] * cur[m] / sf;
            }
        }
        ok = hessi_sun_solve3(&ata, atb, raw);
    }

    /* normalise (digest E-CSS proposal); any failure -> brightest boresight (degenerate guard) */
    if ((ok == 0) || (hessi_sun_normalise(raw, unit) == 0)) {
        st->n_degenerate++;
        st->fallback = 1u;
        st->sign_choice = HESSI_CSS_SIGN_NONE;
        if (hessi_sun_normalise(cfg->n[idx[bright]], unit) == 0) {
            /* unusable calibration: nothing trustworthy to output, hold S and drop the SPI */
            st->spi = 0u;
            return;
        }
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = unit[i];
        st->s_prev[i] = unit[i];
    }
    st->have_prev = 1u;
}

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
    f = atan2(v_sin, v_cos) / HESSI_SUN_TWO_PI; /* (-0.5, 0.5] */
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

/* ---------------------------------------------------------------------------------------------
 * E-SAS (seed Sec 4.4)
 * ------------------------------------------------------------------------------------------- */

/* Seed Sec 4.4; HESSI-4.4-R1, HESSI-4.4-R5. */
void hessi_sas_cfg_default(hessi_sas_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = HESSI_SAS_CFG_DEFAULT;
    }
}

/* h_s, stale_s finite and > 0. Seed Sec 4.4; DESIGN.md Sec 7. */
int hessi_sas_cfg_check(const hessi_sas_cfg_t *cfg)
{
    if (cfg == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (!isfinite(cfg->h_s) || !(cfg->h_s > 0.0) || !isfinite(cfg->stale_s) || !(cfg->stale_s > 0.0)) {
        return HESSI_SUN_EINVAL;
    }
    return HESSI_SUN_OK;
}

/* Seed Sec 4.4; DESIGN.md Sec 7 (reject the whole load on any error). */
int hessi_sas_load(hessi_sas_state_t *st, const hessi_sas_cfg_t *cfg)
{
    if (st == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (hessi_sas_cfg_check(cfg) != HESSI_SUN_OK) {
        st->n_rejected_loads++;
        return HESSI_SUN_EINVAL;
    }
    st->cfg = *cfg;
    return HESSI_SUN_OK;
}

/* Seed Sec 4.4, Sec 5.1 (reboot). */
void hessi_sas_init(hessi_sas_state_t *st)
{
    if (st == NULL) {
        return;
    }
    st->cfg = HESSI_SAS_CFG_DEFAULT;
    st->n_rejected_loads = 0u;
    hessi_sas_reset(st);
}

/* Seed Sec 4.4, Sec 5.1 (reboot); HESSI-4.4-R3 (no packet = no solution). */
void hessi_sas_reset(hessi_sas_state_t *st)
{
    int i;

    if (st == NULL) {
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->x[i] = (int8_t)HESSI_SAS_NONE;
        st->y[i] = (int8_t)HESSI_SAS_NONE;
        st->spi_i[i] = 0u;
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = 0.0;
    }
    st->t_packet = 0.0;
    st->have = 0u;
    st->spi = 0u;
    st->n_valid = 0u;
    st->t_read = 0.0;
    st->latency = 0.0;
    st->age = 0.0;
    st->stale = 0u;
    st->n_packets = 0u;
    st->n_stale = 0u;
    st->n_bad_input = 0u;
    st->n_bad_time = 0u;
    st->n_cycles = 0u;
}

/* Seed Sec 4.4 (packet of 8 pairs, 1 s, delivered 2.5 s after pair 1); HESSI-4.4-R1, -R2, -R5;
 * OCR-27 (t_read recorded so dT_i can include the time since the read), P-10 (SAS_time = pair 1).
 * Units: counts [1/128 deg], t_packet, t_read [s]. */
void hessi_sas_packet(hessi_sas_state_t *st, const int8_t x[8], const int8_t y[8], double t_packet,
                      double t_read)
{
    int i;

    if (st == NULL) {
        return;
    }
    if ((x == NULL) || (y == NULL) || !isfinite(t_packet) || !isfinite(t_read)) {
        st->n_bad_input++;
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->x[i] = x[i];
        st->y[i] = y[i];
    }
    st->t_packet = t_packet;
    st->t_read = t_read;
    st->latency = t_read - t_packet;
    st->have = 1u;
    st->stale = 0u;
    st->n_packets++;
}

/* Seed Sec 4.4 propagation logic; HESSI-4.4-R3 (-128 = no solution), HESSI-4.4-R4 (rotation
 * through omega_hat dT about Z, counts -> rad, S_z), HESSI-4.4-R5 / OCR-27 (per-pair dT_i plus time
 * since read), HESSI-3.2-R5, HESSI-3.3-R5; OCR-28 (X/128 deg in rad as direction cosine, S_z
 * renormalised); P-10 (normalised mean, SPI = any valid).
 * Units: omega_hat [rad/s], t_now [s], SAS_DELAY [s], counts [1/128 deg]. */
void hessi_sas_step(hessi_sas_state_t *st, const hessi_params_t *p, double omega_hat, double t_now)
{
    const double k_rad = HESSI_SUN_PI / (180.0 * 128.0); /* [rad/count] */
    double sum[3] = { 0.0, 0.0, 0.0 };
    double fused[3];
    double delay;
    double t_since;
    uint8_t nv = 0u;
    int i;

    if (st == NULL) {
        return;
    }
    st->n_cycles++;
    st->spi = 0u;
    st->n_valid = 0u;
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->spi_i[i] = 0u;
    }
    if (p == NULL) {
        st->n_bad_input++;
        return;
    }
    if (st->have == 0u) {
        return; /* no packet yet: SPI_SAS = 0 */
    }
    delay = p->v[HESSI_P_SAS_DELAY];
    if (!isfinite(omega_hat) || !isfinite(t_now) || !isfinite(delay)) {
        st->n_bad_input++;
        return;
    }
    t_since = t_now - st->t_read;
    if (t_since < -0.5 * st->cfg.h_s) {
        /* time ran backwards or a packet from the future: dT unknown, do not propagate */
        st->n_bad_time++;
        return;
    }
    if (t_since < 0.0) {
        t_since = 0.0; /* rounding of a same-cycle read */
    }
    st->age = delay + t_since;
    if (t_since > st->cfg.stale_s) {
        if (st->stale == 0u) {
            st->n_stale++;
        }
        st->stale = 1u;
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        double xi = (double)st->x[i];
        double yi = (double)st->y[i];
        double dt;
        double phi;
        double cp;
        double sp;
        double sx;
        double sy;
        double rad;
        if ((st->x[i] == (int8_t)HESSI_SAS_NONE) || (st->y[i] == (int8_t)HESSI_SAS_NONE)) {
            continue; /* SPI_SAS_i = 0 */
        }
        dt = delay - (double)i * st->cfg.h_s + t_since; /* dT_i [s], i 0-based = pair i+1 */
        phi = omega_hat * dt;                             /* [rad] */
        cp = cos(phi);
        sp = sin(phi);
        sx = (xi * cp + yi * sp) * k_rad;
        sy = (yi * cp - xi * sp) * k_rad;
        rad = 1.0 - sx * sx - sy * sy; /* >= 1 - 2 (128 k_rad)^2 > 0.999 */
        if (!isfinite(rad) || !(rad > 0.0)) {
            continue; /* cannot happen for int8 counts; guard */
        }
        sum[0] += sx;
        sum[1] += sy;
        sum[2] += sqrt(rad);
        st->spi_i[i] = 1u;
        nv++;
    }
    st->n_valid = nv;
    if (nv == 0u) {
        return; /* S held, SPI_SAS = 0 */
    }
    if (hessi_sun_normalise(sum, fused) == 0) {
        st->n_bad_input++;
        st->n_valid = 0u;
        for (i = 0; i < HESSI_SAS_PAIRS; i++) {
            st->spi_i[i] = 0u;
        }
        return;
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = fused[i];
    }
    st->spi = 1u;
}
