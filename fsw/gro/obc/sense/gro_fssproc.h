/*
 * gro_fssproc.h - GRO OBC fine Sun sensor processing, FSSPROC (seed Sec 5.2.1.2, L2784-2831;
 * digest C sec 2.3, sec 3, sec 5 T-FSS-1..5, sec 6 item 2).
 * Requirements: GRO-5.2.1.2-R1..R6.
 *
 * Every 32.768 s (R1; the scheduler's job: GRO_FSSPROC_PERIOD_MS):
 *   SUNPRS = presence bit of the selected head HN (0 = head 1, 1 = head 2; App. D HN1/HN2)
 *   if !SUNPRS: no further processing; TA, TB hold (R2, digest C sec 2.3 [REC])
 *   C_FSSA, C_FSSB = the head's 14-bit alpha / beta register counts (0..16383, frame FSS of
 *                    fsw/icd/gro.dbc). The seed's rad -> count step (R3),
 *                    C = (angle - B_CONV)/A_CONV, is done by the bus (D-048: the simulator sends
 *                    counts); gro_fss_rad_to_counts() keeps it for a radian interface.
 *   k = HN + 1  (0-based: cfg.af[HN])                                                     (R4)
 *   X = AF11k + AF12k C_FSSA + AF13k sin(AF14k C_FSSA + AF15k) + AF16k sin(AF17k C_FSSA + AF18k)
 *   Y = AF21k + AF22k C_FSSB + AF23k sin(AF24k C_FSSB + AF25k) + AF26k sin(AF27k C_FSSB + AF28k)
 *   TA = (AF19k + X)/(1 - AF19k X),  TB = (AF29k + Y)/(1 - AF29k Y)                        (R5)
 *   outputs HN, SUNPRS, TA, TB (R6).
 *
 * Array layout: cfg.af[head 0..1][axis 0 = alpha (i = 1), 1 = beta (i = 2)][j - 1 = 0..8].
 * Default coefficients (gro_fss_cfg_default): AF11 = AF21 = -0.62487, AF12 = AF22 = 7.628e-5, all
 * others 0, both heads: X = tan(alpha) exactly as the simulator encodes it (sim/devices/gro_fss.*,
 * count = round((tan alpha + 0.62487)/7.628e-5), ACE Table 6-3, D-048 K16). TA/TB are then within
 * half an LSB (3.8e-5) of tan(alpha), tan(beta).
 *
 * Fault handling (every case counted, outputs never NaN):
 *   NULL pointers: ignored. HN not 0/1, a count above 16383: the cycle is rejected (n_bad_input),
 *   TA/TB hold and SUNPRS is reported 0. 1 - AF19 X with |.| < GRO_FSS_MIN_DEN or a non-finite
 *   result: n_singular, TA/TB hold, SUNPRS reported 0 (ATTEST must not take held values as new).
 *   A configuration load that fails gro_fss_cfg_check leaves the active set unchanged
 *   (n_load_rejected).
 *
 * All state lives in gro_fss_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef GRO_FSSPROC_H
#define GRO_FSSPROC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_FSS_HEADS 2
#define GRO_FSS_NCOEF 9
#define GRO_FSS_MAX_COUNT 16383u      /* 14-bit alpha/beta registers (gro.dbc frame FSS) */
#define GRO_FSSPROC_PERIOD_MS 32768u  /* R1: 32.768 s = 256 bus ticks of 128 ms (D-048) */
#define GRO_FSS_MIN_DEN 1e-6          /* smallest |1 - AF19 X| accepted [-] (digest C sec 2.3 [REC]) */
#define GRO_FSS_MAX_AF9 1.0           /* |AF19|, |AF29| <= 1: alignment offsets up to 45 deg [-] */

/* gro_fss_cfg_check / gro_fss_load status */
typedef enum {
    GRO_FSS_CFG_OK = 0,
    GRO_FSS_CFG_NULL = 1,       /* NULL pointer */
    GRO_FSS_CFG_NONFINITE = 2,  /* a coefficient, B_CONV or A_CONV is NaN or Inf */
    GRO_FSS_CFG_AF9_RANGE = 3,  /* |AF19| or |AF29| > GRO_FSS_MAX_AF9 */
    GRO_FSS_CFG_A_CONV = 4      /* A_CONV == 0 */
} gro_fss_cfg_status_t;

/* FSSPROC data base constants (DBC, ground loadable). */
typedef struct {
    double af[GRO_FSS_HEADS][2][GRO_FSS_NCOEF]; /* AF_ijk: [k-1][i-1][j-1], units per term [-],[1/count],[rad] */
    double b_conv; /* B_CONV [rad] (rad -> count helper only) */
    double a_conv; /* A_CONV [rad/count] (rad -> count helper only) */
} gro_fss_cfg_t;

/* One FSS frame as received (both heads every frame, D-048 K18). */
typedef struct {
    uint16_t alpha[GRO_FSS_HEADS]; /* FSS_Hn_ALPHA [counts, 0..16383] */
    uint16_t beta[GRO_FSS_HEADS];  /* FSS_Hn_BETA [counts, 0..16383] */
    uint8_t prs[GRO_FSS_HEADS];    /* FSS_Hn_PRS, nonzero = Sun present [-] */
} gro_fss_input_t;

/* FSSPROC state and outputs (one per OBC). */
typedef struct {
    gro_fss_cfg_t cfg;   /* active DBC set */
    uint8_t hn;          /* HN output: head used in the last cycle, 0 = head 1, 1 = head 2 [-] */
    uint8_t sunprs;      /* SUNPRS output: Sun present and TA/TB computed this cycle [-] */
    uint8_t valid;       /* 1 once TA/TB hold a computed value [-] */
    double ta;           /* TA = tan(alpha), FSS head frame [-]; held when not computed */
    double tb;           /* TB = tan(beta) [-] */
    double x;            /* X (calibrated tan before the AF19 rotation) of the last computation [-] */
    double y;            /* Y [-] */
    uint32_t n_cycles;        /* telemetry: calls with valid pointers */
    uint32_t n_computed;      /* telemetry: cycles that produced TA/TB */
    uint32_t n_no_sun;        /* telemetry: cycles skipped for SUNPRS = 0 (R2) */
    uint32_t n_bad_input;     /* telemetry: cycles rejected for HN > 1 or a count > 16383 */
    uint32_t n_singular;      /* telemetry: cycles rejected for |1 - AF19 X| small or non-finite TA/TB */
    uint32_t n_load_ok;       /* telemetry: accepted configuration loads */
    uint32_t n_load_rejected; /* telemetry: rejected configuration loads */
} gro_fss_state_t;

/* Default DBCs: tan-linear identity calibration matching the bus (see the header comment);
 * B_CONV = 0, A_CONV = 7.628e-5 rad/count. Seed Sec 5.2.1.2; digest C sec 6 item 2. */
void gro_fss_cfg_default(gro_fss_cfg_t *cfg);

/* Validate a DBC set: all finite, |AF19|, |AF29| <= 1, A_CONV != 0. GRO-5.2.1.2-R4, -R5. */
gro_fss_cfg_status_t gro_fss_cfg_check(const gro_fss_cfg_t *cfg);

/* Power-on: default DBCs, outputs 0, HN = 1 (head 2, App. D default HN2), counters 0. */
void gro_fss_init(gro_fss_state_t *s);

/* Validated load: on GRO_FSS_CFG_OK the candidate becomes active (n_load_ok), otherwise the
 * active set is unchanged (n_load_rejected, unless s is NULL). */
gro_fss_cfg_status_t gro_fss_load(gro_fss_state_t *s, const gro_fss_cfg_t *cand);

/* R3: C = (angle - B_CONV)/A_CONV [counts] for a radian interface. Returns 0 if cfg is NULL,
 * the angle is not finite or A_CONV is 0. GRO-5.2.1.2-R3. */
double gro_fss_rad_to_counts(const gro_fss_cfg_t *cfg, double angle_rad);

/* The calibration of one axis of one head on a count value c: X (axis 0) or Y (axis 1) before the
 * AF19/AF29 rotation. Returns 0 for a bad head/axis index, a NULL cfg or a non-finite c.
 * GRO-5.2.1.2-R4. */
double gro_fss_calibrate(const gro_fss_cfg_t *cfg, unsigned head, unsigned axis, double c);

/* One FSSPROC cycle on the FSS frame `in` with head select hn (0/1). GRO-5.2.1.2-R2, -R4, -R5, -R6. */
void gro_fss_step(gro_fss_state_t *s, const gro_fss_input_t *in, unsigned hn);

#ifdef __cplusplus
}
#endif

#endif /* GRO_FSSPROC_H */
