/*
 * hessi_filt.c - LP_a and BDF2 operators (digest H Sec 2 preamble; seed Sec 4.1.1, 6.1, 6.2.2).
 * Requirements: HESSI-4.1.1-R4, HESSI-6.1-R2, HESSI-6.2.2-R1; initialisation per PROPOSAL P-16.
 */
#include "hessi_filt.h"

#include <math.h>
#include <stddef.h>

/* Coefficients are usable when a >= 0, h > 0 and both finite (then 1 + a*h >= 1 > 0).
 * Seed Sec 4.1.1 (a_LP_MAG, h = 1/8 s); HESSI-4.1.1-R4, HESSI-6.1-R2. */
static int hessi_lp_coeff_ok(double a, double h)
{
    return (isfinite(a) && isfinite(h) && (a >= 0.0) && (h > 0.0)) ? 1 : 0;
}

/* Seed Sec 4.1.1; HESSI-4.1.1-R4; P-16. */
void hessi_lp_reset(hessi_lp_state_t *f)
{
    if (f != NULL) {
        f->y = 0.0;
        f->init = 0u;
    }
}

/* Seed Sec 4.1.1; HESSI-4.1.1-R4; explicit state, used for step responses from rest (U-02). */
void hessi_lp_preset(hessi_lp_state_t *f, double y0)
{
    if (f != NULL) {
        f->y = y0;
        f->init = 1u;
    }
}

/* LP_a: y[k] = (y[k-1] + a*h*x[k]) / (1 + a*h). Seed Sec 4.1.1, Sec 6.1 (OCR-02 unity DC gain);
 * HESSI-4.1.1-R4, HESSI-6.1-R2; P-16 first-sample initialisation. Units: a [rad/s], h [s]. */
double hessi_lp_step(hessi_lp_state_t *f, double a, double h, double x)
{
    double ah;

    if (f == NULL) {
        return 0.0;
    }
    if ((hessi_lp_coeff_ok(a, h) == 0) || !isfinite(x)) {
        return (f->init != 0u) ? f->y : 0.0;
    }
    if (f->init == 0u) {
        f->y = x; /* P-16: y[k-1] = x[k] */
        f->init = 1u;
    }
    ah = a * h;
    f->y = (f->y + ah * x) / (1.0 + ah);
    return f->y;
}

/* Seed Sec 4.1.1; HESSI-4.1.1-R4; P-16. */
void hessi_lp3_reset(hessi_lp3_state_t *f)
{
    int i;

    if (f != NULL) {
        for (i = 0; i < 3; i++) {
            f->y[i] = 0.0;
        }
        f->init = 0u;
    }
}

/* Seed Sec 4.1.1; HESSI-4.1.1-R4; explicit state. */
void hessi_lp3_preset(hessi_lp3_state_t *f, const double y0[3])
{
    int i;

    if ((f != NULL) && (y0 != NULL)) {
        for (i = 0; i < 3; i++) {
            f->y[i] = y0[i];
        }
        f->init = 1u;
    }
}

/* 3-vector LP_a. Seed Sec 4.1.1 (B_f), Sec 6.1 (B-dot_f); HESSI-4.1.1-R4, HESSI-6.1-R2; P-16. */
void hessi_lp3_step(hessi_lp3_state_t *f, double a, double h, const double x[3], double y[3])
{
    double xin[3];
    double ah;
    int i;
    int ok;

    if ((f == NULL) || (x == NULL) || (y == NULL)) {
        return;
    }
    ok = hessi_lp_coeff_ok(a, h);
    for (i = 0; i < 3; i++) {
        xin[i] = x[i];
        if (!isfinite(xin[i])) {
            ok = 0;
        }
    }
    if (ok == 0) {
        for (i = 0; i < 3; i++) {
            y[i] = (f->init != 0u) ? f->y[i] : 0.0;
        }
        return;
    }
    if (f->init == 0u) {
        for (i = 0; i < 3; i++) {
            f->y[i] = xin[i]; /* P-16 */
        }
        f->init = 1u;
    }
    ah = a * h;
    for (i = 0; i < 3; i++) {
        f->y[i] = (f->y[i] + ah * xin[i]) / (1.0 + ah);
        y[i] = f->y[i];
    }
}

/* Seed Sec 6.1; HESSI-6.1-R2; P-16. */
void hessi_d_reset(hessi_d_state_t *d)
{
    if (d != NULL) {
        d->x1 = 0.0;
        d->x2 = 0.0;
        d->init = 0u;
    }
}

/* BDF2: y[k] = (3 x[k] - 4 x[k-1] + x[k-2]) / (2h). Seed Sec 6.1, 6.2.2; HESSI-6.1-R2; P-16.
 * Units: h [s]; output [unit of x per s]. */
double hessi_d_step(hessi_d_state_t *d, double h, double x)
{
    double y;

    if (d == NULL) {
        return 0.0;
    }
    if (!isfinite(h) || !(h > 0.0) || !isfinite(x)) {
        return 0.0;
    }
    if (d->init == 0u) {
        d->x1 = x; /* P-16: both taps = x[k] -> derivative starts at 0 */
        d->x2 = x;
        d->init = 1u;
    }
    /* 3x - 4x1 + x2 written as 3(x - x1) - (x1 - x2): algebraically identical, and exactly 0 for a
     * constant input (no rounding residue from cancelling large terms) */
    y = (3.0 * (x - d->x1) - (d->x1 - d->x2)) / (2.0 * h);
    d->x2 = d->x1;
    d->x1 = x;
    return y;
}

/* Seed Sec 6.1; HESSI-6.1-R2; P-16. */
void hessi_d3_reset(hessi_d3_state_t *d)
{
    int i;

    if (d != NULL) {
        for (i = 0; i < 3; i++) {
            d->x1[i] = 0.0;
            d->x2[i] = 0.0;
        }
        d->init = 0u;
    }
}

/* 3-vector BDF2. Seed Sec 6.1 (B-dot of B_f); HESSI-6.1-R2; P-16. */
void hessi_d3_step(hessi_d3_state_t *d, double h, const double x[3], double y[3])
{
    double xin[3];
    int i;
    int ok;

    if ((d == NULL) || (x == NULL) || (y == NULL)) {
        return;
    }
    ok = (isfinite(h) && (h > 0.0)) ? 1 : 0;
    for (i = 0; i < 3; i++) {
        xin[i] = x[i];
        if (!isfinite(xin[i])) {
            ok = 0;
        }
    }
    if (ok == 0) {
        for (i = 0; i < 3; i++) {
            y[i] = 0.0;
        }
        return;
    }
    if (d->init == 0u) {
        for (i = 0; i < 3; i++) {
            d->x1[i] = xin[i];
            d->x2[i] = xin[i];
        }
        d->init = 1u;
    }
    for (i = 0; i < 3; i++) {
        y[i] = (3.0 * (xin[i] - d->x1[i]) - (d->x1[i] - d->x2[i])) / (2.0 * h); /* see hessi_d_step */
        d->x2[i] = d->x1[i];
        d->x1[i] = xin[i];
    }
}
