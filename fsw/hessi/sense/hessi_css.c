/*
 * hessi_css.c - HESSI coarse Sun sensors: E-CSS (seed Sec 4.2).
 * Requirements: HESSI-4.2-R1..R9, HESSI-3.2-R8, HESSI-3.3-R1. Decisions: OCR-12, OCR-13, P-04, P-05.
 * See hessi_css.h for the algorithm summary.
 */
#include "hessi_css.h"

#include <math.h>
#include <stddef.h>

/* P-05 cant: cos e = sqrt(2/3), sin e = sqrt(1/3), e = atan(1/sqrt 2) = 35.26 deg [-]. */
#define HESSI_CSS_COS_E 0.81649658092772603273
#define HESSI_CSS_SIN_E 0.57735026918962576451

/* ---------------------------------------------------------------------------------------------
 * small vector helpers (no state)
 * ------------------------------------------------------------------------------------------- */

/* c = a x b [-]. Seed Sec 4.2 (E-CSS-2). */
static void hessi_css_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* 3x3 matrix, rows (a struct so that a const pointer to it is valid C99). Seed Sec 4.2. */
typedef struct {
    double m[3][3];
} hessi_css_m3_t;

/* det of the 3x3 matrix a (rows) [-]. Seed Sec 4.2 (k = 3, k >= 4). */
static double hessi_css_det3(const hessi_css_m3_t *a)
{
    const double (*m)[3] = a->m;

    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* Solve m x = b by Cramer's rule. Returns 0 (x untouched) if |det m| < HESSI_CSS_DET_MIN or the
 * determinant is not finite, else 1. Seed Sec 4.2 (k = 3 N^-1, k >= 4 (A^T A)^-1); E-CSS guard. */
static int hessi_css_solve3(const hessi_css_m3_t *a, const double b[3], double x[3])
{
    double det = hessi_css_det3(a);
    hessi_css_m3_t t;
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
        x[col] = hessi_css_det3(&t) / det;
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

    hessi_css_cross(n2, n1, c21);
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
        hessi_css_m3_t nm;
        double b[3];
        for (r = 0; r < 3; r++) {
            for (c = 0; c < 3; c++) {
                nm.m[r][c] = cfg->n[idx[r]][c];
            }
            b[r] = cur[r] / sf;
        }
        ok = hessi_css_solve3(&nm, b, raw);
    } else {
        /* HESSI-4.2-R7 / OCR-12: S = (A^T A)^-1 A^T I / sf with A = k x 3 */
        hessi_css_m3_t ata = { { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } } };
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
        ok = hessi_css_solve3(&ata, atb, raw);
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

