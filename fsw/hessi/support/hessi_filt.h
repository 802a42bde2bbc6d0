/*
 * hessi_filt.h - the two recurring HESSI discrete operators (digest H Sec 2 preamble).
 *
 * LP_a : single-pole low-pass, backward Euler of a/(s+a), unity DC gain:
 *          y[k] = (y[k-1] + a*h*x[k]) / (1 + a*h)        z-form a*h*z / ((1 + a*h)*z - 1)
 *        Seed Sec 4.1.1 (MAG filter), Sec 6.1 (a_f_low on B-dot, with the missing h restored, OCR-02),
 *        Sec 6.2.2 / 6.4.1 (a_f_high, a_f_low). Requirements HESSI-4.1.1-R4, HESSI-6.1-R2.
 * D    : BDF2 derivative, exact for quadratics:
 *          y[k] = (3*x[k] - 4*x[k-1] + x[k-2]) / (2*h)  z-form (3z^2 - 4z + 1)/(2h z^2)
 *        Seed Sec 6.1, Sec 6.2.2. Requirement HESSI-6.1-R2, HESSI-6.2.2-R1.
 * Initialisation [PROPOSAL P-16]: after a reset the first sample initialises the LP state to
 * y[k-1] = x[k] (so the first output is x[k]) and both D taps to x[k] (so the first derivative is 0).
 *
 * Pure functions on small caller-owned state structs: no statics, no heap, no I/O.
 * Units: x and y carry the caller's unit; a [rad/s]; h [s]; D output is [unit/s].
 */
#ifndef HESSI_FILT_H
#define HESSI_FILT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 1-D low-pass state. */
typedef struct {
    double y;     /* last output y[k-1] [unit of x] */
    uint8_t init; /* 0 = next sample initialises (P-16) */
} hessi_lp_state_t;

/* 3-vector low-pass state (same coefficient on each component). */
typedef struct {
    double y[3];
    uint8_t init;
} hessi_lp3_state_t;

/* 1-D BDF2 derivative state. */
typedef struct {
    double x1;    /* x[k-1] [unit] */
    double x2;    /* x[k-2] [unit] */
    uint8_t init; /* 0 = next sample initialises both taps (P-16) */
} hessi_d_state_t;

/* 3-vector BDF2 derivative state. */
typedef struct {
    double x1[3];
    double x2[3];
    uint8_t init;
} hessi_d3_state_t;

/* Mark the LP uninitialised: the next hessi_lp_step() output equals its input (P-16). */
void hessi_lp_reset(hessi_lp_state_t *f);
/* Preset the LP state y[k-1] = y0 (e.g. a step response from rest). */
void hessi_lp_preset(hessi_lp_state_t *f, double y0);
/* One LP_a step; a [rad/s] >= 0, h [s] > 0. Returns y[k]. Invalid a/h or a non-finite x leave the
 * state unchanged and return the held output (0 if never initialised). HESSI-4.1.1-R4, HESSI-6.1-R2. */
double hessi_lp_step(hessi_lp_state_t *f, double a, double h, double x);

void hessi_lp3_reset(hessi_lp3_state_t *f);
void hessi_lp3_preset(hessi_lp3_state_t *f, const double y0[3]);
/* 3-vector LP_a step; y may alias x. Any non-finite component holds the whole vector. */
void hessi_lp3_step(hessi_lp3_state_t *f, double a, double h, const double x[3], double y[3]);

/* Mark the derivative uninitialised: the next output is 0 and both taps take that sample (P-16). */
void hessi_d_reset(hessi_d_state_t *d);
/* One BDF2 step; h [s] > 0. Returns dx/dt [unit/s]. Invalid h or non-finite x: returns 0, state kept.
 * HESSI-6.1-R2. */
double hessi_d_step(hessi_d_state_t *d, double h, double x);

void hessi_d3_reset(hessi_d3_state_t *d);
/* 3-vector BDF2 step; y may alias x. */
void hessi_d3_step(hessi_d3_state_t *d, double h, const double x[3], double y[3]);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_FILT_H */
