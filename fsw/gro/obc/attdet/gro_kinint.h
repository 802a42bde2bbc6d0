/*
 * gro_kinint.h - GRO OBC kinematic integration KININT (seed 000 Sec 5.2.3.2, lines 3519-3664;
 * digest D sec 0, 2.1, 2.2, 2.5). Requirements: GRO-5.2.3.2-R1 .. R13, GRO-5.2.3-R2,
 * GRO-5.2.3.1.2-R2, GRO-5.2.3.1.3-R2, GRO-5.2.3.1.4-R3, GRO-5.2.3.1.5-R3.
 *
 * Conventions (digest D sec 0, as gro_appc.h): EPA[0..2] = EPA1..3 vector part, EPA[3] = EPA4 scalar;
 * EULERC(EPA) = ECI -> ACAD body (v_body = C v_eci). THETA = the body frame's rotation over the step
 * (rad, ACAD axes, from GYROCOMP). SE1..3 = small rotation from the estimated to the true body frame
 * (rad); SE4..6 = residual drift left in the compensated gyro output (rad/s) (digest D sec 2.4.1).
 *
 * One step (gro_kinint_step), exactly the seed's order:
 *   K-1 B = 0.5 |THETA|                                               (R3)
 *   K-2 S = 0.5 (1 - B^2/6 + B^4/120), CB = 1 - B^2/2 + B^4/24        (R4)
 *   K-3/K-4 EPA_i = CB EPA_i + DA_i, DA from the previous EPA          (R5, R6)
 *       implemented as EPA = (S THETA, CB) (x) EPA with gro_quat_mul: the product's four rows are
 *       term for term CB EPA_i + DA_i of eq. K-3 (the product reads only the old EPA).
 *   K-5 EPA4 < 0 -> EPA = -EPA                                         (R7)
 *   K-6 E = 0.5 (3 - sum EPA_i^2), EPA = E EPA                         (R8)
 *   K-7 UPDATE = 0 -> done                                             (R9)
 *   K-8 K-1..K-6 again with THETA := SE1..3                            (R10)
 *   K-9 THETB += SE4..6                                                (R11)
 *   K-10 UPDATE = 0                                                    (R12)
 *
 * Rate (R1): the executive calls it every 512 ms in modes 1..5 and every 256 ms in modes 6, 7
 * (gro_sched.c, Table 5-5), right after GYROCOMP, before ATTEST and ATTERR (R2). acsint_ms = the
 * cycle (ACSINT) so the increment bound scales with the period; other values are rejected.
 *
 * Bad input (decisions, see the report):
 *   - THETA non-finite or |THETA| > rate_max * ACSINT: the gyro step is skipped (EPA held: zero
 *     increment, as GYROCOMP's THETC = 0 for a bad axis), counted; a pending update is still applied.
 *   - ATTEST estimate (gro_kinint_set_estimate) non-finite, |SE1..3| > se_att_max,
 *     |SE4..6| > se_bias_max: rejected whole, counted, UPDATE not set. An estimate whose
 *     THETB + SE4..6 would exceed thetb_max is rejected whole at application (counted, UPDATE = 0).
 *   - Attitude loads (DINIT / ground EPA): non-finite, zero, or | |q| - 1 | > qnorm_tol: rejected,
 *     counted, EPA held. Accepted ones are normalised exactly and sign-fixed (q4 >= 0).
 *   - A corrupted state EPA (non-finite or | |q| - 1 | > qnorm_tol at the start of a step, e.g. an
 *     external write) is replaced by the last good EPA, counted. A non-finite result is never stored.
 *
 * Module shape (issue 12): gro_kinint_cfg_t (const GRO_KININT_CFG_DEFAULT, gro_kinint_cfg_default,
 * gro_kinint_cfg_check, validated gro_kinint_load), caller-owned gro_kinint_state_t, gro_kinint_init,
 * one gro_kinint_step per cycle.
 *
 * All state lives in gro_kinint_state_t (caller owned): no statics, no heap, no I/O.
 */
#ifndef GRO_KININT_H
#define GRO_KININT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_KININT_OK 0
#define GRO_KININT_EINVAL (-1)

/* Config bounds (validated loads). */
#define GRO_KININT_RATE_MAX_LIMIT 1.0     /* rad/s: rate_max above this is refused (B <= 0.256 at 512 ms) */
#define GRO_KININT_SE_ATT_MAX_LIMIT 0.5   /* rad */
#define GRO_KININT_SE_BIAS_MAX_LIMIT 1e-3 /* rad/s */
#define GRO_KININT_THETB_MAX_LIMIT 1e-3   /* rad/s (= GRO_GYRO_THETB_MAX: GYROCOMP accepts the result) */
#define GRO_KININT_QNORM_TOL_LIMIT 0.1

typedef struct {
    double rate_max_rad_s;   /* |THETA| / ACSINT above this is a bad increment (default 0.1) [rad/s] */
    double se_att_max_rad;   /* |SE1..3| bound (default 0.1) [rad]                                  */
    double se_bias_max_rad_s;/* |SE4..6| bound (default 1e-4) [rad/s]                               */
    double thetb_max_rad_s;  /* |THETB| bound after an update (default 1e-3) [rad/s]                */
    double qnorm_tol;        /* accepted | |q| - 1 | of attitude loads and of the state (0.01) [-]  */
} gro_kinint_cfg_t;

/* Defaults: rate_max 0.1 rad/s (about 3x the IRU high range of 2 deg/s, Sec 1.2.1.2; at 512 ms
 * B <= 0.0256 and the 3-term series is exact to 1e-13); se_att_max 0.1 rad (beyond the 8 deg FHST
 * field no correction can come from a star); se_bias_max 1e-4 rad/s (6x the IRU AIDR bound of
 * about 1.7e-5 rad/s); thetb_max 1e-3 rad/s (GRO_GYRO_THETB_MAX); qnorm_tol 0.01 (as ORIENT). */
extern const gro_kinint_cfg_t GRO_KININT_CFG_DEFAULT;

/* Copy GRO_KININT_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_kinint_cfg_default(gro_kinint_cfg_t *cfg);

typedef struct {
    gro_kinint_cfg_t cfg; /* RAM copy of the limits                                        */
    double epa[4];           /* EPA1..4: ECI -> ACAD body, unit, epa[3] >= 0 (output, R13)     */
    double epa_good[4];      /* last good EPA (restored if the state is found corrupted)       */
    double thetb[3];         /* THETB_X,Y,Z gyro drift compensation [rad/s] (output -> GYROCOMP) */
    double se[6];            /* SE1..6 latched from ATTEST                                     */
    uint8_t update;          /* UPDATE: 1 = SE pending (set by ATTEST, cleared here, R12)      */
    uint8_t thetb_changed;   /* 1 if THETB changed in the last step (push it to GYROCOMP)      */
    uint8_t valid;           /* 1 once an attitude has been loaded (DINIT / ground)             */
    /* telemetry counters (wrap) */
    uint32_t n_step;           /* steps run                                                   */
    uint32_t n_update;         /* ATTEST updates applied                                      */
    uint32_t n_bad_period;     /* steps rejected for ACSINT not 256 / 512 ms                  */
    uint32_t n_bad_theta;      /* gyro increments rejected (non-finite or too large)          */
    uint32_t n_bad_estimate;   /* ATTEST estimates rejected (set_estimate or at application)  */
    uint32_t n_bad_attitude;   /* attitude loads rejected (zero, NaN, not unit)               */
    uint32_t n_bad_bias;       /* ground THETB loads rejected                                 */
    uint32_t n_state_restored; /* corrupted state EPA replaced by the last good one           */
    uint32_t n_rejected_loads; /* config loads rejected                                       */
} gro_kinint_state_t;

/* Validate a config: all finite, 0 < rate_max <= 1, 0 < se_att_max <= 0.5,
 * 0 < se_bias_max <= 1e-3, 0 < thetb_max <= 1e-3, 0 < qnorm_tol <= 0.1. */
int gro_kinint_cfg_check(const gro_kinint_cfg_t *cfg);

/* Power-on: default config, EPA = (0, 0, 0, 1) (App. D DINIT default), THETB = 0, SE = 0,
 * UPDATE = 0, valid = 0, counters 0. */
void gro_kinint_init(gro_kinint_state_t *s);

/* Whole-table load; rejected entirely (counted) on any error. */
int gro_kinint_load(gro_kinint_state_t *s, const gro_kinint_cfg_t *cfg);

/* Attitude load (DINIT = App. D Q1..Q4 at initialisation, or a ground EPA, R13): q / |q| with
 * q4 >= 0; rejected (counted, EPA held) per the header. Sets valid = 1. */
int gro_kinint_set_attitude(gro_kinint_state_t *s, const double q[4]);
/* The same from the App. D float32 DINIT variables. */
int gro_kinint_set_attitude_f(gro_kinint_state_t *s, const float q[4]);

/* Ground THETB load (R13): all finite and |THETB_i| <= thetb_max, else rejected (counted). Also used
 * once at start-up to seed THETB from the GYROCOMP table. Sets thetb_changed. */
int gro_kinint_set_bias(gro_kinint_state_t *s, const double thetb[3]);

/* ATTEST output (GRO-5.2.3.4-R3, R39): se = SE1..6, update = UPDATE (0 or 1). update = 0 clears a
 * pending update; update = 1 latches SE for the next gro_kinint_step. Rejected per the header. */
int gro_kinint_set_estimate(gro_kinint_state_t *s, const double se[6], uint8_t update);

/* One KININT cycle (R3..R12) with GYROCOMP's THETA (rad) and ACSINT (256 or 512 ms). Returns
 * GRO_KININT_OK, or GRO_KININT_EINVAL if anything was rejected (see the header; EPA is always a
 * unit quaternion with epa[3] >= 0 afterwards). */
int gro_kinint_step(gro_kinint_state_t *s, const double theta[3], uint32_t acsint_ms);

/* The seed's propagation operator alone (K-1..K-6), for ATTEST/THRUSTR-style reuse and tests:
 * q := normalise(signfix((S th, CB) (x) q)). No validation beyond NULL; q must be finite. */
void gro_kinint_propagate(double q[4], const double th[3]);

#ifdef __cplusplus
}
#endif

#endif /* GRO_KININT_H */
