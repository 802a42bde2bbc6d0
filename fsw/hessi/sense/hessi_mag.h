/*
 * hessi_mag.h - HESSI three-axis magnetometer processing (seed Sec 4.1).
 *
 * (a) E-MAG field determination, seed Sec 4.1.1, HESSI-4.1.1-R1..R3:
 *        B = A * F * (V_B - C_TQR * I_prev) - b_T                                   [T]
 *     V_bias is expressed in tesla after scaling (OCR-07: Table 7-1 gives MAG_BIAS_X/Y in T);
 *     b_T = (MAG_BIAS_X, MAG_BIAS_Y, MAG_BIAS_Z) = params 5, 6, 48 (P-22).
 *     C_TQR(i,j) = TQR_COMPij = param 8 + 3*(i-1) + (j-1), row i = MAG axis, column j = rod.
 *     I_prev = the currents commanded in the previous cycle, i.e. flowing at the MAG sample (P-13).
 *     A (3x3, -) and F (diag, T/V) are a build-time calibration table (Ithaco ADP, P-07).
 * (b) single-pole low-pass B_f = LP_{a_LP_MAG}(B), seed Sec 4.1.1, HESSI-4.1.1-R4/R5 (A_LP_MAG, P-02).
 * (c) E-SPIN spin-rate estimator, seed Sec 4.1.2, HESSI-4.1.2-R1..R6, OCR-01, P-14:
 *     per axis c in {x, y}, on B_cf:
 *       - raw crossing (R1): sign(B_cf) != sign(B_cf_old); time by the spec interpolation (R2)
 *             t = t_c - B_cf*h / (B_cf - B_cf_old)
 *       - Schmitt confirmation (P-14): the state s_c in {+1,-1} flips only when B_cf*s_c < -B_HYS;
 *         the confirmed crossing time t_cross is the most recent raw crossing (the R2 interpolation
 *         between the two samples that straddle zero).
 *       - full period (OCR-01 recommendation): Omega_c = 2*pi / (t_cross - t_cross_old2), where
 *         t_cross_old2 is the confirmed crossing two sign changes earlier (same direction).
 *       - plausibility (P-14): accept only 0 < Omega_c <= 2 rad/s (Table 7-3 range).
 *       - field gate (P-14): if |B_perp_f| < B_PERP_MIN: clear crossing history, hold estimate.
 *       - B_cf_old = B_cf every cycle (R4).
 *     Omega_hat = mean of the valid axes, or the one valid axis (R5, P-14 validity).
 *
 * Module shape (issue 12): hessi_mag_cfg_t (calibration A, F) with hessi_mag_cfg_default /
 * hessi_mag_cfg_check / hessi_mag_load, caller-owned hessi_mag_state_t, hessi_mag_init /
 * hessi_mag_reset, one hessi_mag_step per 8 Hz cycle.
 * All state lives in hessi_mag_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef HESSI_MAG_H
#define HESSI_MAG_H

#include <stdint.h>

#include "hessi_filt.h"
#include "hessi_params.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_SPIN_EST_MAX_RADPS 2.0   /* plausibility upper bound [rad/s] (P-14, Table 7-3)      */
#define HESSI_SPIN_EST_STALE_S 600.0   /* no accepted update for longer -> stale flag [s] (E-SPIN) */

#define HESSI_MAG_OK 0         /* hessi_mag_cfg_check / hessi_mag_load: table accepted */
#define HESSI_MAG_EINVAL (-1)  /* table rejected (nothing changed) */
#define HESSI_MAG_DET_A_MIN 0.5 /* |det A| below this is not an alignment (a rotation has det 1) [-] */

/* MAG configuration: the calibration table (P-07; Ithaco ADP values, build-time, not uplinked;
 * digest H Sec 3 "(cfg)"). The Table 7-1 values the module uses (MAG_BIAS_*, TQR_COMPij, A_LP_MAG,
 * SPIN_EST_*) stay in hessi_params_t, passed to every step. */
typedef struct {
    double A[3][3]; /* alignment matrix, row = body axis, column = MAG axis [-] */
    double F[3];    /* diagonal scale factor per MAG axis [T/V] */
} hessi_mag_cfg_t;

/* Default calibration: A = I, F = 1.2e-5 T/V per axis (+-600 mG over +-5 V, P-07). */
extern const hessi_mag_cfg_t HESSI_MAG_CFG_DEFAULT;

/* Per-axis zero-crossing estimator state (seed Sec 4.1.2). */
typedef struct {
    double b_old;        /* B_cf_old, previous filtered sample [T] (R4) */
    double t_cand;       /* last raw zero crossing not yet confirmed by the Schmitt flip [s] */
    double t_cross_old1; /* most recent confirmed crossing [s] */
    double t_cross_old2; /* confirmed crossing before that: one full period back [s] (OCR-01) */
    double omega;        /* per-axis estimate Omega_c [rad/s]; held when no update */
    double t_update;     /* t_c of the last accepted estimate [s] */
    int8_t schmitt;      /* Schmitt sign state s_c: +1, -1, 0 = not yet acquired */
    uint8_t have_old;    /* 1 once b_old holds a sample */
    uint8_t have_cand;   /* 1 if t_cand holds a raw crossing since the last flip */
    uint8_t n_hist;      /* confirmed crossings in history, 0..2 */
    uint8_t valid;       /* 1 once a plausible full-period value was accepted */
    uint32_t n_cross;    /* telemetry: confirmed crossings detected */
    uint32_t n_accept;   /* telemetry: full-period values accepted */
    uint32_t n_reject;   /* telemetry: full-period values rejected as implausible */
} hessi_spin_axis_t;

/* MAG processing state (seed Sec 4.1) - one per node. */
typedef struct {
    hessi_mag_cfg_t cfg;        /* calibration in effect (RAM copy; changed only by hessi_mag_load) */
    uint32_t n_rejected_loads;  /* calibration loads rejected whole by hessi_mag_cfg_check [-] */
    hessi_lp3_state_t lp;       /* E-MAG low-pass state */
    double b[3];                /* B, calibrated field, body frame [T] */
    double bf[3];               /* B_f, filtered field [T] (Table 7-3 MAGx/y/z) */
    double b_perp;              /* |B_perp_f| = sqrt(B_xf^2 + B_yf^2) [T] */
    hessi_spin_axis_t axis[2];  /* 0 = from B_xf, 1 = from B_yf */
    double omega_hat;           /* Omega_hat [rad/s] (Table 7-3 spin_rate_est); 0 until valid */
    double t_last_update;       /* t_c of the last accepted per-axis update [s] */
    uint8_t omega_valid;        /* 1 after the first full-period value on either axis (P-14) */
    uint8_t stale;              /* 1 if valid but no accepted update for > HESSI_SPIN_EST_STALE_S */
    uint8_t gated;              /* 1 if this cycle was gated by SPIN_EST_BPERP_MIN */
    uint32_t crossings;         /* telemetry: confirmed crossings, both axes (wraps) */
    uint32_t n_cycles;          /* telemetry: processed cycles */
    uint32_t n_gated;           /* telemetry: cycles gated by |B_perp_f| < B_PERP_MIN */
    uint32_t n_bad_input;       /* telemetry: cycles skipped for non-finite input or h <= 0 */
} hessi_mag_state_t;

/* Copy HESSI_MAG_CFG_DEFAULT into a calibration table. Seed Sec 4.1.1; HESSI-4.1.1-R2; P-07. */
void hessi_mag_cfg_default(hessi_mag_cfg_t *cfg);

/* Validate a calibration table: every element finite, F_j > 0, |det A| >= HESSI_MAG_DET_A_MIN.
 * Returns HESSI_MAG_OK or HESSI_MAG_EINVAL (also for NULL). Seed Sec 4.1.1; HESSI-4.1.1-R2; P-07;
 * DESIGN.md Sec 7 (validated load). */
int hessi_mag_cfg_check(const hessi_mag_cfg_t *cfg);

/* Whole-table calibration load: validated by hessi_mag_cfg_check, then copied into s->cfg; on any
 * error nothing changes and n_rejected_loads is counted. Returns HESSI_MAG_OK / HESSI_MAG_EINVAL.
 * Seed Sec 4.1.1; HESSI-4.1.1-R2; DESIGN.md Sec 7. */
int hessi_mag_load(hessi_mag_state_t *s, const hessi_mag_cfg_t *cfg);

/* Power-on: default calibration (HESSI_MAG_CFG_DEFAULT), n_rejected_loads = 0, then hessi_mag_reset.
 * Seed Sec 4.1, 5.1; HESSI-4.1.1-R2, HESSI-5.1-R1. */
void hessi_mag_init(hessi_mag_state_t *s);

/* Reset the processing: outputs and counters zero, filters uninitialised (P-16), estimate invalid;
 * the calibration in effect and n_rejected_loads are kept. Seed Sec 4.1, 5.1; HESSI-4.1.1-R4,
 * HESSI-4.1.2-R6. */
void hessi_mag_reset(hessi_mag_state_t *s);

/* E-MAG field determination, pure: b_out = A*F*(volts - C_TQR*i_prev) - b_T [T], A and F from cfg.
 * volts [V] (MAG1..3), i_prev [A] (previous-cycle TQR commands, P-13). Seed Sec 4.1.1;
 * HESSI-4.1.1-R1, HESSI-4.1.1-R2, HESSI-4.1.1-R3; OCR-07, P-22. */
void hessi_mag_field(const hessi_params_t *p, const hessi_mag_cfg_t *cfg, const double volts[3],
                     const double i_prev[3], double b_out[3]);

/* Spec interpolation of the zero-crossing time, pure: t_c - b*h/(b - b_old) [s].
 * Returns t_c if b == b_old. Seed Sec 4.1.2; HESSI-4.1.2-R2. */
double hessi_mag_cross_time(double t_c, double b, double b_old, double h);

/* Clear the crossing history and the Schmitt state of one axis; the estimate is held.
 * Used by the field gate. Seed Sec 4.1.2; HESSI-4.1.2-R6 (P-14). */
void hessi_spin_axis_clear_history(hessi_spin_axis_t *ax);

/* One estimator cycle on one axis: b = B_cf [T], t_c [s], h [s], hys = B_HYS [T] (>= 0).
 * Seed Sec 4.1.2; HESSI-4.1.2-R1, -R2, -R3, -R4, -R6; OCR-01. */
void hessi_spin_axis_step(hessi_spin_axis_t *ax, double b, double t_c, double h, double hys);

/* One 8 Hz MAG cycle: E-MAG (calibration s->cfg), LP, field gate, E-SPIN on x and y, combined
 * estimate. volts [V], i_prev [A], t_c = SC_time of this sample [s] (double, OCR-26), h [s].
 * Non-finite input or h <= 0: the cycle is skipped (state held) and n_bad_input counted.
 * Seed Sec 4.1.1, 4.1.2; HESSI-4.1.1-R1..R5, HESSI-4.1.2-R1..R6. */
void hessi_mag_step(hessi_mag_state_t *s, const hessi_params_t *p, const double volts[3],
                    const double i_prev[3], double t_c, double h);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_MAG_H */
