/*
 * hessi_sun.h - HESSI Sun sensor processing: CSS (seed Sec 4.2), FSS (Sec 4.3), SAS (Sec 4.4).
 *
 * Requirements: HESSI-4.2-R1..R9, HESSI-4.3-R1..R8, HESSI-4.4-R1..R5, HESSI-3.2-R8, HESSI-3.3-R1,
 * HESSI-3.3-R2, HESSI-3.3-R5. Decisions: OCR-08..OCR-13, OCR-27, OCR-28, P-04, P-05, P-09, P-10.
 *
 * (a) E-CSS coarse Sun vector, seed Sec 4.2 (digest E-CSS, E-CSS-2):
 *       lit sensors: I_i > CSS_THRESH (strict, HESSI-4.2-R3); k = number lit; SPI_CSS = (k > 0)
 *       k = 0 : SPI_CSS = 0, S_CSS held (OCR-12, HESSI-4.2-R8)
 *       k = 1 : S_CSS = n_1                                        (HESSI-4.2-R4)
 *       k = 2 : two-cone solution E-CSS-2, S1 sign = sign(e1 . S_prev), 0 -> + (HESSI-4.2-R5)
 *       k = 3 : S_CSS = N^-1 I / sf_CSS                            (HESSI-4.2-R6)
 *       k >= 4: S_CSS = (A^T A)^-1 A^T I / sf_CSS, A = k x 3       (HESSI-4.2-R7, OCR-12)
 *       then S_CSS = S_CSS / |S_CSS|.
 *     S_prev = last valid S_CSS; (0, 0, 1) before the first one (digest E-CSS). The node may seed
 *     s_prev / have_prev with the FSS vector (digest proposal) by writing the fields directly.
 *     Degenerate guards: |det N| (k = 3) or |det A^T A| (k >= 4) < 1e-3, |n_2 x n_1| or
 *     |n_1 + n_2| < 1e-3 (k = 2), or a non-finite / zero-length result -> fallback to the boresight
 *     of the brightest lit sensor (counted in n_degenerate). For k = 3 the digest's intermediate
 *     "least-squares" fallback is skipped: det(N^T N) = det(N)^2 < 1e-6 < 1e-3, so it is singular
 *     whenever N is. The k = 2 radicand 1 - S2^2 - S3^2 is clamped at 0 (counted in n_clamp, OCR-13).
 *     Currents in A, CSS_THRESH (param 2) and SF_CSS (param 46) in A.
 *
 * (b) E-FSS fine Sun vector, seed Sec 4.3 (digest E-FSS), per axis (x: coarsex, sinx, cosx):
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
 * (c) E-SAS propagation and fusion, seed Sec 4.4 (digest E-SAS), every 8 Hz cycle:
 *       pair i (1..8) valid unless X_i == -128 or Y_i == -128           (HESSI-4.4-R3)
 *       dT_i  = SAS_DELAY - (i - 1) h + (t_now - t_read), h = 0.125 s  (OCR-27, HESSI-4.4-R5)
 *       phi_i = omega_hat dT_i                                          [rad]
 *       S_x,i = (X_i cos phi_i + Y_i sin phi_i)/128 (pi/180)            (HESSI-4.4-R4, OCR-28)
 *       S_y,i = (Y_i cos phi_i - X_i sin phi_i)/128 (pi/180)
 *       S_z,i = sqrt(1 - S_x,i^2 - S_y,i^2)
 *       S_SAS = normalised mean of the valid S_i; SPI_SAS = any valid    (P-10)
 *     t_read is the SC_time of the cycle in which the packet was received; with nominal timing
 *     (packet delivered at SAS_time + 2.5 s) t_read = t_packet + SAS_DELAY, so dT_1 = t_now -
 *     SAS_time exactly. SAS_DELAY stays the propagation parameter the spec defines (the ground can
 *     tune it); t_packet (SAS_time, pair 1) is kept for telemetry (latency = t_read - t_packet).
 *     Stale: no new packet for more than cfg.stale_s (default HESSI_SAS_STALE_S: t_now - t_read > 5 s)
 *     -> SPI_SAS = 0.
 *     t_now earlier than t_read by more than h/2 (clock jump): SPI_SAS = 0 that cycle, counted.
 *
 * Module shape (issue 12), one per sensor: hessi_<css|fss|sas>_cfg_t (CSS boresights, FSS reticle
 * constants, SAS packet timing) with _cfg_default / _cfg_check / _load, the caller-owned
 * hessi_<css|fss|sas>_state_t holding the configuration in effect, _init / _reset, one _step per
 * 8 Hz cycle (and hessi_sas_packet, the SAS packet input).
 * All state lives in caller-owned structs; no statics, no heap, no I/O. Bad input (NaN, Inf,
 * out-of-range codes, bad parameters) never produces a NaN output; it is counted in the state
 * (CSS, SAS) or reported in the output status (FSS, which is stateless).
 */
#ifndef HESSI_SUN_H
#define HESSI_SUN_H

#include <stdint.h>

#include "hessi_params.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_CSS_COUNT 8            /* number of coarse Sun sensors (HESSI-3.1-R3)            [-] */
#define HESSI_CSS_DET_MIN 1.0e-3     /* |det| guard for N (k = 3) and A^T A (k >= 4) (E-CSS)   [-] */
#define HESSI_CSS_PAIR_MIN 1.0e-3    /* |n2 x n1|, |n1 + n2| guard for k = 2 (E-CSS)           [-] */
#define HESSI_FSS_MIN_AMPL_V 0.05    /* min fine-signal amplitude, 1.25 % of A_fss = 4 V (P-09) [V] */
#define HESSI_SAS_PAIRS 8            /* pairs per SAS packet (HESSI-4.4-R1)                    [-] */
#define HESSI_SAS_H_S 0.125          /* spacing of the pairs, IDPU 8 Hz (HESSI-4.4-R1)         [s] */
#define HESSI_SAS_STALE_S 5.0        /* no new packet for longer -> stale, SPI_SAS = 0         [s] */
#define HESSI_SAS_NONE (-128)        /* count value meaning "no solution" (HESSI-4.4-R3)       [-] */

/* k = 2 sign choice telemetry values (hessi_css_state_t.sign_choice). */
#define HESSI_CSS_SIGN_NONE 0u  /* not a k = 2 solution this cycle */
#define HESSI_CSS_SIGN_PLUS 1u  /* S1 >= 0 chosen (e1 . S_prev >= 0) */
#define HESSI_CSS_SIGN_MINUS 2u /* S1 < 0 chosen */

#define HESSI_SUN_OK 0          /* *_cfg_check / *_load: table accepted */
#define HESSI_SUN_EINVAL (-1)   /* table rejected (nothing changed) */
#define HESSI_CSS_UNIT_TOL 1.0e-6 /* a boresight must be a unit vector: ||n_i| - 1| <= this [-] */

/* CSS configuration: boresights n_i, unit vectors in the body frame, row i-1 = CSS i (P-05 table).
 * Build-time calibration, not uplinked (digest Sec 3 "(cfg)"). CSS_THRESH and SF_CSS are Table 7-1. */
typedef struct {
    double n[8][3]; /* [-] */
} hessi_css_cfg_t;

/* E-CSS state and outputs (seed Sec 4.2) - one per node. */
typedef struct {
    hessi_css_cfg_t cfg;     /* boresights in effect (RAM copy; changed only by hessi_css_load) */
    uint32_t n_rejected_loads; /* boresight loads rejected whole by hessi_css_cfg_check [-] */
    double s[3];           /* S_CSS, unit Sun vector, body frame [-]; 0 until the first solution, held at k = 0 */
    uint8_t spi;           /* SPI_CSS: 1 if at least one sensor is above threshold [-] */
    uint8_t k;             /* number of lit sensors this cycle, 0..8 [-] */
    uint8_t have_prev;     /* 1 once s_prev holds a valid S_CSS [-] */
    double s_prev[3];      /* last valid S_CSS for the k = 2 sign choice [-]; (0,0,1) used while have_prev = 0 */
    uint8_t sign_choice;   /* HESSI_CSS_SIGN_* of this cycle's k = 2 solution [-] */
    uint32_t n_degenerate; /* telemetry: degenerate-geometry fallbacks to the brightest boresight [-] */
    uint8_t lit_mask;      /* bit i-1 set if CSS i is lit this cycle [-] */
    uint8_t fallback;      /* 1 if this cycle's S_CSS came from the degenerate fallback [-] */
    uint32_t n_clamp;      /* telemetry: k = 2 radicands clamped at 0 [-] */
    uint32_t n_bad_input;  /* telemetry: cycles with a non-finite current or a bad CSS_THRESH/SF_CSS [-] */
    uint32_t n_cycles;     /* telemetry: processed cycles [-] */
} hessi_css_state_t;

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

/* SAS configuration: packet timing (seed Sec 4.4). Build-time, not uplinked; SAS_DELAY is Table 7-1. */
typedef struct {
    double h_s;     /* spacing of the pairs in a packet, IDPU 8 Hz: HESSI_SAS_H_S [s] */
    double stale_s; /* no new packet for longer -> stale, SPI_SAS = 0: HESSI_SAS_STALE_S [s] */
} hessi_sas_cfg_t;

/* E-SAS state and outputs (seed Sec 4.4) - one per node. */
typedef struct {
    hessi_sas_cfg_t cfg;  /* timing in effect (changed only by hessi_sas_load) */
    uint32_t n_rejected_loads; /* loads rejected whole by hessi_sas_cfg_check [-] */
    int8_t x[8], y[8];    /* last packet's counts, pair 1..8 [counts, 1/128 deg] */
    double t_packet;      /* SAS_time of the last packet (pair 1) [s] */
    uint8_t have;         /* 1 once a packet was accepted [-] */
    double s[3];          /* fused S_SAS, propagated to t_now, body frame (P-10) [-]; 0 until valid, held otherwise */
    uint8_t spi;          /* SPI_SAS: any valid pair, packet not stale, good inputs [-] */
    uint8_t n_valid;      /* valid pairs fused this cycle, 0..8 [-] */
    uint8_t spi_i[8];     /* SPI_SAS_i per pair this cycle [-] */
    double t_read;        /* SC_time at which the last packet was received [s] */
    double latency;       /* t_read - t_packet of the last packet (nominal 2.5 s) [s] */
    double age;           /* dT_1 = SAS_DELAY + (t_now - t_read), age of pair 1 this cycle [s] */
    uint8_t stale;        /* 1 if t_now - t_read > cfg.stale_s [-] */
    uint32_t n_packets;   /* telemetry: packets accepted [-] */
    uint32_t n_stale;     /* telemetry: packets that went stale (counted once per packet) [-] */
    uint32_t n_bad_input; /* telemetry: rejected packets / cycles with non-finite time, rate or SAS_DELAY [-] */
    uint32_t n_bad_time;  /* telemetry: cycles with t_now earlier than t_read by more than h/2 (SPI = 0) [-] */
    uint32_t n_cycles;    /* telemetry: processed cycles [-] */
} hessi_sas_state_t;

/* Fill the P-05 CSS boresight table: arrays at psi = 0, 90, 180, 270 deg, boresights canted
 * +-35.26 deg (atan(1/sqrt 2)) out of the array plane, odd CSS +Z, even CSS -Z.
 * Seed Sec 3.1, 4.2; HESSI-3.1-R3, HESSI-4.2-R1; P-05. */
void hessi_css_cfg_default(hessi_css_cfg_t *cfg);

/* Validate a boresight table: every component finite, every |n_i| within HESSI_CSS_UNIT_TOL of 1.
 * Returns HESSI_SUN_OK or HESSI_SUN_EINVAL (also for NULL). Seed Sec 4.2; HESSI-4.2-R1; P-05. */
int hessi_css_cfg_check(const hessi_css_cfg_t *cfg);

/* Whole-table boresight load: validated, then copied into st->cfg; on any error nothing changes and
 * n_rejected_loads is counted. Seed Sec 4.2; HESSI-4.2-R1; DESIGN.md Sec 7. */
int hessi_css_load(hessi_css_state_t *st, const hessi_css_cfg_t *cfg);

/* Power-on: P-05 boresights (hessi_css_cfg_default), n_rejected_loads = 0, then hessi_css_reset.
 * Seed Sec 4.2, 5.1; HESSI-4.2-R1, HESSI-5.1-R1. */
void hessi_css_init(hessi_css_state_t *st);

/* Reset: S_CSS = 0, SPI = 0, no previous vector, counters 0; boresights and n_rejected_loads kept.
 * Seed Sec 4.2, 5.1; HESSI-4.2-R5, HESSI-4.2-R8. */
void hessi_css_reset(hessi_css_state_t *st);

/* One 8 Hz E-CSS cycle on the boresights st->cfg. current_a = CSS1..CSS8 currents [A]. Parameters:
 * CSS_THRESH [A], SF_CSS [A] (a non-finite / non-positive value is counted and replaced by the
 * launch default). Seed Sec 4.2; HESSI-4.2-R1..R9, HESSI-3.2-R8, HESSI-3.3-R1; OCR-12, OCR-13,
 * P-04, P-05. */
void hessi_css_step(hessi_css_state_t *st, const hessi_params_t *p, const double current_a[8]);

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

/* The packet timing of seed Sec 4.4: h_s = HESSI_SAS_H_S, stale_s = HESSI_SAS_STALE_S. Seed Sec 4.4;
 * HESSI-4.4-R1, HESSI-4.4-R5. */
void hessi_sas_cfg_default(hessi_sas_cfg_t *cfg);

/* Validate: h_s and stale_s finite and > 0. Returns HESSI_SUN_OK or HESSI_SUN_EINVAL (also for NULL).
 * Seed Sec 4.4. */
int hessi_sas_cfg_check(const hessi_sas_cfg_t *cfg);

/* Whole-table load: validated, then copied into st->cfg; on any error nothing changes and
 * n_rejected_loads is counted. Seed Sec 4.4; DESIGN.md Sec 7. */
int hessi_sas_load(hessi_sas_state_t *st, const hessi_sas_cfg_t *cfg);

/* Power-on: default timing, n_rejected_loads = 0, then hessi_sas_reset. Seed Sec 4.4, 5.1. */
void hessi_sas_init(hessi_sas_state_t *st);

/* Reset: no packet, S_SAS = 0, SPI = 0, counters 0; timing and n_rejected_loads kept. Seed Sec 4.4,
 * 5.1; HESSI-4.4-R3. */
void hessi_sas_reset(hessi_sas_state_t *st);

/* Store one SAS packet: x, y = SASx1..8, SASy1..8 [counts], t_packet = SAS_time of pair 1 [s],
 * t_read = SC_time of the cycle in which the packet was received [s]. A non-finite time rejects
 * the packet (counted in n_bad_input; the previous packet stays in use).
 * Seed Sec 4.4; HESSI-4.4-R1, HESSI-4.4-R2, HESSI-4.4-R5; OCR-27, P-10. */
void hessi_sas_packet(hessi_sas_state_t *st, const int8_t x[8], const int8_t y[8], double t_packet,
                      double t_read);

/* One 8 Hz E-SAS cycle (timing st->cfg): propagate each valid pair of the stored packet to t_now through
 * omega_hat dT_i about Z_B, fuse (normalised mean), SPI_SAS = any valid. omega_hat [rad/s],
 * t_now = SC_time of this cycle [s], SAS_DELAY [s] from p. Non-finite omega_hat / t_now /
 * SAS_DELAY: SPI_SAS = 0, S held, counted. Seed Sec 4.4; HESSI-4.4-R1..R5, HESSI-3.2-R5,
 * HESSI-3.3-R5; OCR-27, OCR-28, P-10. */
void hessi_sas_step(hessi_sas_state_t *st, const hessi_params_t *p, double omega_hat, double t_now);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_SUN_H */
