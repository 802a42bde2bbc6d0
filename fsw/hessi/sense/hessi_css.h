/*
 * hessi_css.h - HESSI coarse Sun sensors (8 CSS): E-CSS coarse Sun vector (seed Sec 4.2).
 *
 * Requirements: HESSI-4.2-R1..R9, HESSI-3.2-R8, HESSI-3.3-R1. Decisions: OCR-12, OCR-13, P-04, P-05.
 *
 * E-CSS coarse Sun vector, seed Sec 4.2 (digest E-CSS, E-CSS-2):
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
 * Module shape (issue 12): hessi_css_cfg_t (the P-05 boresights) with hessi_css_cfg_default,
 * hessi_css_cfg_check and hessi_css_load; the caller-owned hessi_css_state_t holds the
 * configuration in effect; hessi_css_init / hessi_css_reset; one hessi_css_step per 8 Hz cycle.
 * All state lives in hessi_css_state_t (caller owned); no statics, no heap, no I/O. Bad input (NaN,
 * Inf, bad parameters or calibration) never produces a NaN output; it is counted in the state.
 */
#ifndef HESSI_CSS_H
#define HESSI_CSS_H

#include <stdint.h>

#include "hessi_params.h"
#include "hessi_sun_common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_CSS_COUNT 8            /* number of coarse Sun sensors (HESSI-3.1-R3)            [-] */
#define HESSI_CSS_DET_MIN 1.0e-3     /* |det| guard for N (k = 3) and A^T A (k >= 4) (E-CSS)   [-] */
#define HESSI_CSS_PAIR_MIN 1.0e-3    /* |n2 x n1|, |n1 + n2| guard for k = 2 (E-CSS)           [-] */
#define HESSI_CSS_UNIT_TOL 1.0e-6 /* a boresight must be a unit vector: ||n_i| - 1| <= this [-] */

/* k = 2 sign choice telemetry values (hessi_css_state_t.sign_choice). */
#define HESSI_CSS_SIGN_NONE 0u  /* not a k = 2 solution this cycle */
#define HESSI_CSS_SIGN_PLUS 1u  /* S1 >= 0 chosen (e1 . S_prev >= 0) */
#define HESSI_CSS_SIGN_MINUS 2u /* S1 < 0 chosen */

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

#ifdef __cplusplus
}
#endif

#endif /* HESSI_CSS_H */
