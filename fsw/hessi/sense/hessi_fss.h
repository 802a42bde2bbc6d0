/*
 * hessi_fss.h - HESSI fine Sun sensor (Adcole two-axis digital/analog): E-FSS fine Sun vector (seed
 * Sec 4.3).
 *
 * Requirements: HESSI-4.3-R1..R8, HESSI-3.3-R2. Decisions: OCR-08..OCR-11, OCR-39, P-09.
 *
 * E-FSS fine Sun vector, seed Sec 4.3 (digest E-FSS), per axis (x: coarsex, sinx, cosx):
 *       N_f = atan2(V_sin, V_cos)/(2 pi), + 1 if < 0 -> [0, 1)      (OCR-09, HESSI-4.3-R2)
 *       N_d = gray_to_binary(coarse)                                 (HESSI-4.3-R3)
 *       Nbar = N_d + 1 (N_f < 0.25), N_d - 1 (N_f >= 0.75), N_d      (HESSI-4.3-R3)
 *       N_i = floor(Nbar / 2); Nbar < 0 or > 63 -> invalid           (OCR-11)
 *       N = N_i + N_f                                                (OCR-10, HESSI-4.3-R4)
 *       X = 0.011 N_x - 0.176, Y = 0.011 N_y - 0.176                 (HESSI-4.3-R5)
 *       D = sqrt(0.202644 - 1.117898 (X^2 + Y^2)); D^2 <= 0 -> invalid
 *       alpha = atan(1.4553 X / D) + FSS_ALPHA0, beta = ... + FSS_BETA0 [rad] (HESSI-4.3-R6, P-09)
 *       S_z = 1/sqrt(1 + tan^2 alpha + tan^2 beta), S_x = S_z tan alpha, S_y = S_z tan beta (R7)
 *     Extra validity (project decisions): a coarse word > 63 (OCR-08), non-finite voltages, a fine
 *     signal amplitude sqrt(V_sin^2 + V_cos^2) < HESSI_FSS_MIN_AMPL_V, non-finite offsets.
 *     The FSS_SPI bit (HESSI-4.3-R8) is not an input here: the node ANDs it with 'valid'.
 *
 * Module shape (issue 12): hessi_fss_cfg_t (the seed Sec 4.3 reticle constants) with
 * hessi_fss_cfg_default, hessi_fss_cfg_check and hessi_fss_load; the caller-owned hessi_fss_state_t
 * holds the configuration in effect; hessi_fss_init / hessi_fss_reset; one hessi_fss_step per 8 Hz cycle.
 * The decode has no memory: every step overwrites the outputs of the state. Bad input (NaN, Inf,
 * out-of-range codes, bad parameters) never produces a NaN output; it is reported in the status.
 * No statics, no heap, no I/O.
 */
#ifndef HESSI_FSS_H
#define HESSI_FSS_H

#include <stdint.h>

#include "hessi_params.h"
#include "hessi_sun_common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_FSS_MIN_AMPL_V 0.05    /* min fine-signal amplitude, 1.25 % of A_fss = 4 V (P-09) [V] */

/* FSS decode status (hessi_fss_state_t.status). */
typedef enum {
    HESSI_FSS_OK = 0,          /* valid decode */
    HESSI_FSS_BAD_INPUT = 1,   /* non-finite voltage or NULL volts */
    HESSI_FSS_BAD_CODE = 2,    /* coarse word > 63 (OCR-08: 6-bit code) */
    HESSI_FSS_LOW_SIGNAL = 3,  /* fine amplitude < HESSI_FSS_MIN_AMPL_V */
    HESSI_FSS_NBAR_RANGE = 4,  /* Nbar < 0 or > 63 (OCR-11) */
    HESSI_FSS_SQRT_ARG = 5,    /* 0.202644 - 1.117898 (X^2 + Y^2) <= 0 */
    HESSI_FSS_BAD_PARAM = 6,   /* non-finite FSS_ALPHA0 / FSS_BETA0 */
    HESSI_FSS_NOT_FINITE = 7   /* non-finite result (cannot happen for in-range inputs; guard) */
} hessi_fss_status_t;

/* FSS configuration: the reticle constants of seed Sec 4.3 steps 4-5 (Adcole; digest E-FSS):
 * X = pitch*N - offset, D^2 = t2 - n2m1*(X^2 + Y^2), alpha = atan(n*X/D). Build-time, not uplinked;
 * FSS_ALPHA0/BETA0 (the offsets) are Table 7-1 (P-09). */
typedef struct {
    double pitch;  /* image-plane units per fine cycle, 0.011 [1/cycle] */
    double offset; /* image-plane offset of N = 0, 0.176 [-] (reticle units) */
    double t2;     /* t^2, 0.202644 [-] (reticle units squared) */
    double n2m1;   /* n^2 - 1, 1.117898 [-] */
    double n;      /* refractive index n, 1.4553 [-] */
} hessi_fss_cfg_t;

#define HESSI_FSS_N2M1_TOL 1.0e-5 /* relative consistency of n2m1 with n*n - 1 [-] */

/* E-FSS state: the configuration and the last decode (seed Sec 4.3). Index 0 = x axis (alpha),
 * 1 = y axis (beta). Every hessi_fss_step overwrites the outputs (the decode has no memory). */
typedef struct {
    hessi_fss_cfg_t cfg;     /* reticle constants in effect (changed only by hessi_fss_load) */
    uint32_t n_rejected_loads; /* loads rejected whole by hessi_fss_cfg_check [-] */
    double alpha, beta; /* aspect angles incl. FSS_ALPHA0/BETA0 [rad]; 0 if invalid */
    double s[3];        /* S_FSS unit vector, FSS frame = body frame (P-09), before FSS_BIAS [-]; 0 if invalid */
    uint8_t valid;      /* 1 = valid decode [-] */
    uint8_t nd[2];      /* N_d, binary value of the Gray word (6 bits) [-] */
    double nf[2];       /* N_f, fine fraction in [0, 1) [cycles] */
    double n[2];        /* N = N_i + N_f, total count [cycles] */
    double xy[2];       /* X, Y image-plane coordinates [-] (normalised units of the reticle) */
    uint8_t status;     /* hessi_fss_status_t [-] */
} hessi_fss_state_t;

/* 6-bit Gray code to binary: b5 = g5, b_i = b_{i+1} XOR g_i. Bits above bit 5 are ignored (the
 * range check is the caller's, see hessi_fss_step). Seed Sec 4.3 step 2; HESSI-4.3-R1, -R3; OCR-08. */
uint8_t hessi_gray_to_binary6(uint8_t gray);

/* The seed's reticle constants (Sec 4.3 steps 4-5): pitch 0.011, offset 0.176, t2 0.202644,
 * n2m1 1.117898, n 1.4553. Seed Sec 4.3; HESSI-4.3-R5, HESSI-4.3-R6. */
void hessi_fss_cfg_default(hessi_fss_cfg_t *cfg);

/* Validate the reticle constants: finite and > 0, n2m1 within HESSI_FSS_N2M1_TOL (relative) of
 * n*n - 1. Returns HESSI_SUN_OK or HESSI_SUN_EINVAL (also for NULL). Seed Sec 4.3; HESSI-4.3-R5, -R6. */
int hessi_fss_cfg_check(const hessi_fss_cfg_t *cfg);

/* Whole-table load: validated, then copied into st->cfg; on any error nothing changes and
 * n_rejected_loads is counted. Seed Sec 4.3; DESIGN.md Sec 7. */
int hessi_fss_load(hessi_fss_state_t *st, const hessi_fss_cfg_t *cfg);

/* Power-on: the seed's reticle constants, n_rejected_loads = 0, then hessi_fss_reset. Seed Sec 4.3, 5.1. */
void hessi_fss_init(hessi_fss_state_t *st);

/* Reset: outputs zero, valid = 0; configuration and n_rejected_loads kept. Seed Sec 4.3, 5.1. */
void hessi_fss_reset(hessi_fss_state_t *st);

/* One 8 Hz E-FSS cycle, seed Sec 4.3 steps 1-6, on the reticle constants st->cfg: decodes into the
 * outputs of st. gray_x/gray_y = coarsex/coarsey raw Gray words, volts = sinx, cosx, siny, cosy [V].
 * Parameters FSS_ALPHA0, FSS_BETA0 [rad] (P-09). valid = 0 (status != OK) if Nbar < 0 or > 63, the
 * sqrt argument <= 0 (OCR-11), or bad input.
 * Seed Sec 4.3; HESSI-4.3-R1..R7, HESSI-3.3-R2; OCR-08..OCR-11, OCR-39, P-09. */
void hessi_fss_step(hessi_fss_state_t *st, const hessi_params_t *p, uint8_t gray_x, uint8_t gray_y,
                    const double volts[4]);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_FSS_H */
