/*
 * gro_orient.h - GRO OBC spacecraft orientation ORIENT (seed Sec 5.2.2.2, L3365-3414; digest C
 * sec 2.9). Requirements: GRO-5.2.2.2-R1 .. R6.
 *
 * Every 2.048 s, after EPHEM and before OCCULT:
 *   EPO = QOA (x) EPA (printed form, gro_quat_mul), normalised           (R3)
 *   C   = EULERC(EPO) (ECI -> observatory body)
 *   RA/Dec of body +X = row 1 of C, of +Z = row 3 (digest C sec 2.9 REC; R2 has no equations):
 *       RA = atan2(C_r2, C_r1) in [0, 2pi), Dec = asin(C_r3)
 *   Q   = C * GROP (s/c position in body axes)                           (R4)
 *   GEOAZ = atan2(-Q2, -Q1) in [0, 2pi); GEOEL = acos(-Q3/|Q|) in [0, pi] (R5)
 *   GEOAZ, GEOEL quantised to the 1e-4 rad LSB (round to nearest; GEOAZ count 62832 -> 0) (R6)
 * Decision (digest C sec 7, sec 2.9): the printed Q1..Q3 expressions are the transposed (body ->
 * ECI) rotation, with a further sign typo in Q1; Q = EULERC(EPO) GROP is used instead, consistent
 * with EULERC, CEULER and the EPO composition. The printed ARCTAN(-Q2/-Q1) is four-quadrant.
 *
 * Bad input (NULL, NaN/Inf, | |q| - 1 | > cfg.qnorm_tol for EPA or QOA, |GROP| < cfg.min_r_km):
 * outputs held, valid unchanged, counted.
 *
 * Module shape (issue 12): gro_orient_cfg_t (const GRO_ORIENT_CFG_DEFAULT, gro_orient_cfg_default,
 * gro_orient_cfg_check, validated gro_orient_load) in the caller-owned gro_orient_state_t,
 * gro_orient_init, one gro_orient_step. QOA is the node's command variable (DBC) and is passed to the step.
 */
#ifndef GRO_ORIENT_H
#define GRO_ORIENT_H

#include <stdint.h>

#include "gro_icd_scales.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_ORIENT_LSB_RAD GRO_ICD_OBC_TLM_ORIENT_GEOAZ_SCALE /* GEOAZ / GEOEL LSB 1e-4 rad (GRO-5.2.2.2-R6; gro.dbc) */
#define GRO_ORIENT_QNORM_TOL 0.01  /* default accepted | |q| - 1 | for EPA and QOA [-] */
#define GRO_ORIENT_MIN_R_KM 1.0    /* default: |GROP| below this is rejected [km] */
#define GRO_ORIENT_QNORM_TOL_LIMIT 0.1 /* load limit of qnorm_tol [-] (as ATTERR, KININT) */
#define GRO_ORIENT_MIN_R_KM_LIMIT 6000.0 /* load limit of min_r_km [km]: below any orbit radius */

/* ORIENT input-plausibility limits (project DBCs; the seed's ORIENT has none). */
typedef struct {
    double qnorm_tol; /* accepted | |q| - 1 | of EPA and QOA [-], (0, 0.1]  */
    double min_r_km;  /* smallest accepted |GROP| [km], (0, 6000]              */
} gro_orient_cfg_t;

/* Defaults: qnorm_tol = GRO_ORIENT_QNORM_TOL, min_r_km = GRO_ORIENT_MIN_R_KM. */
extern const gro_orient_cfg_t GRO_ORIENT_CFG_DEFAULT;

typedef struct {
    gro_orient_cfg_t cfg; /* active limits                      */
    double epo[4];        /* observatory quaternion (R3), unit */
    double q_body_km[3];  /* GROP in observatory body axes (R4) */
    double geoaz_rad;     /* Earth-centre azimuth, quantised, [0, 2pi) (R5, R6) */
    double geoel_rad;     /* Earth-centre elevation from +Z, quantised, [0, pi] */
    uint16_t geoaz_cnt;   /* the same in LSB counts (telemetry) */
    uint16_t geoel_cnt;
    double ra_x_rad, dec_x_rad; /* RA/Dec of observatory +X (R2) */
    double ra_z_rad, dec_z_rad; /* RA/Dec of observatory +Z (R2) */
    uint8_t valid;              /* 1 after the first good step */
    uint32_t n_step;
    uint32_t n_bad_input;
    uint32_t n_load_ok;       /* accepted cfg loads */
    uint32_t n_load_rejected; /* rejected cfg loads */
} gro_orient_state_t;

/* Copy GRO_ORIENT_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_orient_cfg_default(gro_orient_cfg_t *cfg);
/* Validate: both finite, 0 < qnorm_tol <= GRO_ORIENT_QNORM_TOL_LIMIT, 0 < min_r_km <=
 * GRO_ORIENT_MIN_R_KM_LIMIT. Returns GRO_APPC_OK or GRO_APPC_EBADIN (also for NULL). */
int gro_orient_cfg_check(const gro_orient_cfg_t *cfg);
/* Validated load: GRO_APPC_OK, or GRO_APPC_EBADIN (rejected, counted, active cfg unchanged). */
int gro_orient_load(gro_orient_state_t *s, const gro_orient_cfg_t *cfg);

/* Power-on: default cfg, EPO = (0, 0, 0, 1), outputs 0, valid = 0, counters 0. */
void gro_orient_init(gro_orient_state_t *s);

/* One ORIENT execution. Returns 0 (GRO_APPC_OK) or GRO_APPC_EBADIN (outputs held, counted). */
int gro_orient_step(gro_orient_state_t *s, const double epa[4], const double qoa[4], const double grop_km[3]);

#ifdef __cplusplus
}
#endif

#endif /* GRO_ORIENT_H */
