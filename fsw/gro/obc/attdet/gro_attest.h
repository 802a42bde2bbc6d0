/*
 * gro_attest.h - GRO OBC attitude estimation ATTEST, filter core (seed Sec 5.2.3.4, L3749-4356 and
 * L4837-4985; digest D sec 1 (5.2.3.4), 2.4.1-2.4.7, 2.4.12-2.4.17, 2.5, 3 V12-V18, V33, 4).
 * Requirements: GRO-5.2.3.4-R1..R11, R13 (ST inhibit flags -> IENUPD), R35..R41, R43, R44.
 * The sensor selection (R12..R14: ST1, the FHST pointer and the FSS flag, TRY), the measurement models
 * (FHST correction / star identification / offset pointing R15-R27 with NFAIL, LSTID, NFOV, SCP11;
 * FSS compensation R28-R34) are NOT here: gro_attmeas owns them (D-069), produces a gro_attest_meas_t
 * for the sensor it selected and calls gro_attest_update() (see "Measurement-model interface" below).
 *
 * State: X = [psi; b], psi = small rotation from the estimated to the true ACAD body frame [rad],
 * b = residual drift in the compensated gyro output [rad/s] (digest D sec 2.4.1 sign note).
 *
 * Storage (seed 2.4.2): PM11, PM12, PM22 are 3x3 blocks stored COLUMNWISE in 9 doubles:
 * element k (0-based) <-> (row k % 3, col k / 3); PM111 = pm11[0], PM115 = pm11[4], ...
 * FM11, FM12 the same; W11 packed upper triangle row-wise (W111..W116 = w11[0..5]), W12 columnwise
 * (W121..W129 = w12[0..8]), W22 diagonal (W221..W223 = w22[0..2]).
 *
 * Cycle (every 32.768 s in SM, NPM, SRPM, SHM; R1, gro_attest_mode_runs), called by the node:
 *   1. gro_attest_begin(st, in)       Table 5-3 save (R4), A-0 AEOFF (R5), A-1 init (R6),
 *                                     A-2 TP/STM/W with the TPD cache (R7-R10), A-3 propagation (R11).
 *                                     Returns GRO_ATTEST_RUN when measurement processing may follow.
 *   2. gro_attmeas_step selects the sensor and builds its measurement (R12..R34); then
 *        gro_attest_update(st, sensor, &meas)   two passes (R35-R41), UPDATE = IENUPD (R39), or
 *        gro_attest_end_nomeas(st)              no usable sensor: no update this cycle (R14).
 *   3. KININT: gro_attest_take(st, se) returns UPDATE and SE1..6, and clears UPDATE (R3, KININT R12).
 *
 * Measurement-model interface (for the FHST / FSS helper):
 *   gro_attest_meas_t { h1[6], h2[6], z1, z2, r1, r2 }: sensitivity rows of the two scalar
 *   measurements in the 6-state error space (the seed's FHST/FSS models give h[3..5] = 0: H1 = XT x LS,
 *   H2 = YT x LS; FSS: FM1 x SV, FM2 x SV), residuals z = observed - computed (Z1, Z2), noise variances
 *   r = R1, R2 (> 0). gro_attest_update() then runs pass 1 with (h1, z1, r1) and pass 2 with
 *   (h2, z2, r2). A general h[3..5] != 0 is supported (X1 = PM11 ha + PM12 hb, X2 = PM21 ha + PM22 hb),
 *   which reduces to the seed's G-1/G-4 when hb = 0.
 *   Saved data for the models: st->saved (SEPA, RXS, VXS, VEXS, SIXS, WU, XPC, YPC, HEAD, SUNPS,
 *   STARU, OCSTATS, FHHAS, ..., TU). A-1 also resets the star-ID bookkeeping of gro_attmeas (NFAIL,
 *   LSTID, NFOV, FSS): st->init_done tells the caller that it ran.
 *
 * Every bad input is counted in the state and survived: non-finite / out-of-range inputs, a bad
 * propagation interval, a rejected measurement, a covariance that is not positive definite (the
 * pass is undone; a non-PD propagated covariance re-initialises the filter). No NaN enters the state.
 * All state lives in gro_attest_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef GRO_ATTEST_H
#define GRO_ATTEST_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_ATTEST_PERIOD_MS 32768u /* R1 */
#define GRO_ATTEST_NFHST 2

/* Sensor ids (Table 5-4 FHST pointer 1/2 -> FHST1/FHST2; FSS). */
typedef enum {
    GRO_ATTEST_FHST1 = 0,
    GRO_ATTEST_FHST2 = 1,
    GRO_ATTEST_FSS = 2,
    GRO_ATTEST_NONE = 3
} gro_attest_sensor_t;

/* gro_attest_begin() results. */
typedef enum {
    GRO_ATTEST_RUN = 0,     /* propagated; measurement processing may follow */
    GRO_ATTEST_OFF = 1,     /* AEOFF = 1: FLTINIT = 1, nothing else (R5) */
    GRO_ATTEST_SKIP = 2,    /* bad TU / NULL: cycle skipped (counted), state unchanged */
    GRO_ATTEST_NOMEAS = 3   /* propagated, but the saved attitude is unusable: no measurement */
} gro_attest_begin_t;

/* gro_attest_update() results. */
typedef enum {
    GRO_ATTEST_UPD_OK = 0,       /* both passes done; UPDATE = IENUPD */
    GRO_ATTEST_UPD_BADMEAS = 1,  /* non-finite h/z, r <= 0 / non-finite, U <= 0: rejected, nothing changed */
    GRO_ATTEST_UPD_NOTPD = 2,    /* covariance not PD after a pass: P restored, SE = 0, UPDATE = 0 */
    GRO_ATTEST_UPD_BADSENSOR = 3,/* sensor id invalid, or no cycle open (begin() did not return RUN, or it ended) */
    GRO_ATTEST_UPD_NULL = 4
} gro_attest_upd_t;

typedef enum {
    GRO_ATTEST_CFG_OK = 0,
    GRO_ATTEST_CFG_NULL = 1,
    GRO_ATTEST_CFG_PA0 = 2,     /* PA0 not finite or outside (0, GRO_ATTEST_P_MAX] */
    GRO_ATTEST_CFG_PG0 = 3,     /* PG0 not finite or outside (0, GRO_ATTEST_P_MAX] */
    GRO_ATTEST_CFG_VG = 4,      /* VG_i not finite or outside [0, GRO_ATTEST_VG_MAX] */
    GRO_ATTEST_CFG_VR = 5,      /* VR_i not finite or outside [0, GRO_ATTEST_VR_MAX] */
    GRO_ATTEST_CFG_TPSNOM = 6,  /* TPSNOM not finite or outside (0, TPMAX] */
    GRO_ATTEST_CFG_TPD = 7,     /* TPD not finite or outside [0, TPSNOM) */
    GRO_ATTEST_CFG_TPMAX = 8,   /* TPMAX not finite or outside [TPSNOM, GRO_ATTEST_TPMAX_MAX] */
    GRO_ATTEST_CFG_TFMOD = 9,   /* TFMOD not finite, negative, or 0 < TFMOD <= TPMAX */
    GRO_ATTEST_CFG_FLAG = 10    /* AEOFF, ST1..ST4 not 0/1 */
} gro_attest_cfg_status_t;

/* Default DBCs (the seed gives no values; digest D sec 2.4.14; decisions in the report / decisions.md). */
#define GRO_ATTEST_ARCSEC_RAD 4.84813681109536e-6
#define GRO_ATTEST_PA0_DEFAULT 1.0e-6        /* rad^2: 1 mrad (206") 1 sigma per axis            */
#define GRO_ATTEST_PG0_DEFAULT 2.35044e-13   /* (rad/s)^2: (0.1"/s)^2, 2.5 x the AIDR 0.04"/s      */
#define GRO_ATTEST_VG_DEFAULT 1.0e-13        /* rad^2/s: sigma_v 3.16e-7 rad/sqrt(s) (sim IRU)     */
#define GRO_ATTEST_VR_DEFAULT 1.0e-21        /* rad^2/s^3: 10 x (0.0003"/s over 6 h)^2 / 21600 s   */
#define GRO_ATTEST_TPSNOM_DEFAULT 32.768     /* s, the ATTEST period                               */
#define GRO_ATTEST_TPD_DEFAULT 0.1           /* s                                                  */
#define GRO_ATTEST_TPMAX_DEFAULT 655.36      /* s: 20 nominal cycles; longer gaps are clamped      */
#define GRO_ATTEST_TFMOD_DEFAULT 0.0         /* s: 0 = clock does not wrap (TU is a double [s])    */

/* Load limits. */
#define GRO_ATTEST_P_MAX 1.0e2       /* covariance diagonal limit for PA0, PG0, the PM11 override [rad^2] */
#define GRO_ATTEST_VG_MAX 1.0e-6     /* rad^2/s */
#define GRO_ATTEST_VR_MAX 1.0e-12    /* rad^2/s^3 */
#define GRO_ATTEST_TPMAX_MAX 86400.0 /* s */
/* Covariance sanity: a diagonal element above this after propagation (runaway) re-initialises. */
#define GRO_ATTEST_P_RUNAWAY 1.0e4

typedef struct {
    double pa0;       /* PA0 initial attitude-error variance [rad^2] */
    double pg0;       /* PG0 initial gyro-drift variance [(rad/s)^2] */
    double vg[3];     /* VG_i gyro white-noise drift n_v^2 [rad^2/s] (App. D VGX..VGZ) */
    double vr[3];     /* VR_i gyro random-walk n_u^2 [rad^2/s^3] (App. D VRX..VRZ) */
    double tpsnom;    /* TPSNOM nominal propagation interval [s] */
    double tpd;       /* TPD max |TP - TPS| that reuses FM/W [s] */
    double tpmax;     /* TPMAX largest TP used (project DBC): longer intervals are clamped [s] */
    double tfmod;     /* TFMOD OBC clock modulus [s]; 0 = no wrap */
    uint8_t aeoff;    /* AEOFF 1 = ATTEST off [-] */
    uint8_t st[4];    /* ST1..ST4 [-] (st[1..3] inhibit FHST1, FHST2, FSS -> IENUPD; ST1, the sensor configuration,
                         is the selection's (gro_attmeas, which gets the same ST1..ST4) and is only validated here) */
} gro_attest_cfg_t;

/* Table 5-3 inputs, sampled by the node after the producing modules ran (R4). */
typedef struct {
    double fhha[GRO_ATTEST_NFHST];  /* FHHA_i  (STARAVG) [counts] */
    double fhva[GRO_ATTEST_NFHST];  /* FHVA_i  [counts] */
    int16_t fhm[GRO_ATTEST_NFHST];  /* FHM_i   [0.01 mag] */
    int8_t fht[GRO_ATTEST_NFHST];   /* FHT_i   [degC] */
    uint8_t ivasd[GRO_ATTEST_NFHST];/* IVASD_i [-] */
    double epa[4];                  /* EPA_i (KININT) [-] q4 scalar */
    double be[3];                   /* BE_i (MAGPROC) [G] */
    double md[3];                   /* MD_i (MAGPROC) [counts] */
    double grop[3];                 /* GROP_i (EPHEM) [km] */
    double grov[3];                 /* GROV_i (EPHEM) [km/s] */
    double w[3];                    /* W_i (GYROCOMP) [rad/s] */
    uint8_t sunprs;                 /* SUNPRS (FSSPROC) */
    uint8_t hn;                     /* HN (FSSPROC) 0 head 1, 1 head 2 */
    double ta;                      /* TA = tan alpha */
    double tb;                      /* TB = tan beta */
    double si[3];                   /* SI_i Sun unit vector (EPHEM) */
    double ve[3];                   /* VE_i Earth orbital velocity (EPHEM) [km/s] */
    uint8_t ocstat[GRO_ATTEST_NFHST]; /* OCSTAT_i (OCCULT) */
    double tu;                      /* OBC clock TU [s] */
} gro_attest_input_t;

/* Table 5-3 saved copies, the only data used during the cycle (R4). Validity decisions: a non-finite
 * item is saved as 0 and the sensors depending on it are marked without data. */
typedef struct {
    double fhhas[GRO_ATTEST_NFHST], fhvas[GRO_ATTEST_NFHST];
    int16_t fhms[GRO_ATTEST_NFHST];
    int8_t fhts[GRO_ATTEST_NFHST];
    uint8_t staru[GRO_ATTEST_NFHST]; /* STARU_i = IVASD_i, forced 0 on bad FHST/attitude/ephemeris/rate data */
    double sepa[4];                  /* SEPA_i (normalised copy of EPA) */
    double bes[3], mds[3];
    double rxs[3], vxs[3];
    double wu[3];
    uint8_t sunps;                   /* SUNPS, forced 0 on bad FSS/attitude/ephemeris data */
    uint8_t head;                    /* HEAD */
    double xpc, ypc;
    double sixs[3], vexs[3];
    uint8_t ocstats[GRO_ATTEST_NFHST];
    double tu;
    uint8_t sepa_ok;                 /* 1 = EPA finite with |q| in [0.9, 1.1] */
} gro_attest_saved_t;

/* Measurement from one sensor: the two scalar measurements of R35 (see the interface note above). */
typedef struct {
    double h1[6], h2[6]; /* H1, H2 (h[3..5] = 0 for the seed's models) */
    double z1, z2;       /* Z1, Z2 residuals [rad or the model's unit] */
    double r1, r2;       /* R1, R2 variances, > 0 */
} gro_attest_meas_t;

typedef struct {
    gro_attest_cfg_t cfg;
    gro_attest_saved_t saved;
    /* Filter (storage form, seed 2.4.2) */
    double pm11[9], pm12[9], pm22[9];
    double fm11[9], fm12[9];
    double w11[6], w12[9], w22[3];
    double tps;       /* TPS last interval the STM/W were computed for [s] */
    double tus;       /* TUS TU at the last covariance propagation [s] */
    double tp;        /* TP of this cycle [s] */
    double se[6];     /* SE1..SE6 (rad, rad/s) -> KININT */
    /* Table 5-4 flags of the filter (the selection's FHST pointer, FSS flag and TRY are gro_attmeas's) */
    uint8_t fltinit;  /* FLTINIT 1 = initialise at next cycle */
    uint8_t ienupd;   /* IENUPD */
    uint8_t pass;     /* PASS 1/2 (0 = none yet this cycle) */
    uint8_t update;   /* UPDATE -> KININT */
    uint8_t vsd;      /* VSD 1 = valid measurement processed this cycle */
    uint8_t running;  /* 1 between gro_attest_begin() == RUN and the end of the cycle */
    uint8_t init_done; /* 1 if A-1 ran in this cycle's gro_attest_begin(): the caller resets the star-ID
                          bookkeeping of gro_attmeas (NFAIL, LSTID, NFOV, FSS; GRO-5.2.3.4-R6) */
    double x1[3], x2[3], u, k[6];    /* last pass: X1, X2, U, K1..6 (telemetry) */
    /* telemetry counters */
    uint32_t n_cycles;       /* gro_attest_begin() calls */
    uint32_t n_init;         /* A-1 initialisations */
    uint32_t n_stm;          /* STM/W recomputations */
    uint32_t n_updates;      /* gro_attest_update() with UPDATE = 1 */
    uint32_t n_inhibited;    /* measurements processed with IENUPD = 0 */
    uint32_t n_nomeas;       /* cycles that ended without a valid sensor (R14) */
    uint32_t n_bad_input;    /* NULL / non-finite / out-of-range input items, bad setter values */
    uint32_t n_bad_tp;       /* TP <= 0 (skipped) or > TPMAX (clamped) */
    uint32_t n_bad_meas;     /* measurements rejected (non-finite, r <= 0, U <= 0) */
    uint32_t n_not_pd;       /* passes undone because P lost positive definiteness */
    uint32_t n_reinit;       /* re-initialisations forced by a bad propagated covariance */
    uint32_t n_load_ok;
    uint32_t n_load_rejected;
    uint32_t n_override;     /* accepted PM11 diagonal overrides (App. D PM111/PM115/PM119) */
    uint32_t n_bias_reset;   /* gro_attest_reset_bias_axis() calls accepted */
} gro_attest_state_t;

void gro_attest_cfg_default(gro_attest_cfg_t *cfg);
gro_attest_cfg_status_t gro_attest_cfg_check(const gro_attest_cfg_t *cfg);

/* Power-on: default DBCs, FLTINIT = 1, FHST = 1, FSS = 0, UPDATE = 0, P = diag(PA0, PG0), counters 0. */
void gro_attest_init(gro_attest_state_t *s);

/* Validated DBC load (active set unchanged on failure, counted). Does not reset the filter. */
gro_attest_cfg_status_t gro_attest_load(gro_attest_state_t *s, const gro_attest_cfg_t *cand);

/* R1: ATTEST runs in ACADM 1 SM, 2 NPM, 4 SRPM, 5 SHM; not in 3 NMM, 6 TMM, 7 VCM (nor 8, 9). */
int gro_attest_mode_runs(int32_t acadm);

/* FLTINIT = 1 (MODECON on SM/NPM/SRPM/SHM entry, Table 5-6): the next cycle re-initialises (R6). */
void gro_attest_request_init(gro_attest_state_t *s);

/* Ground override of the PM11 diagonal (App. D PM111/PM115/PM119): axis 0..2, value in
 * (0, GRO_ATTEST_P_MAX] rad^2. The axis' off-diagonal PM11 and PM12 terms are zeroed so that P stays
 * positive definite. Returns 0, or -1 (counted) on a bad axis / value. */
int gro_attest_set_pm11_diag(gro_attest_state_t *s, unsigned axis, double value);

/* A gyro channel change (IGY) replaces that axis' drift: its drift variance restarts at PG0 and its
 * correlations (PM22 row/column, PM12 column) are zeroed, so P stays positive definite (D-069).
 * Returns 0, or -1 (counted) on a bad axis. */
int gro_attest_reset_bias_axis(gro_attest_state_t *s, unsigned axis);

/* The measurement processing (gro_attmeas) found no usable sensor this cycle: ends the cycle without an
 * update, counted in n_nomeas (R14). */
void gro_attest_end_nomeas(gro_attest_state_t *s);

/* Step 1 of a cycle: R4 save, R5, R6, R7-R11. */
gro_attest_begin_t gro_attest_begin(gro_attest_state_t *s, const gro_attest_input_t *in);

/* R35-R41: the two passes for the sensor gro_attmeas selected (FHST1, FHST2 or FSS) while a cycle is open.
 * IENUPD = 0 if that sensor's ST bit is 1 (R13): SE is computed, P is not reduced, UPDATE = 0. VSD = 1.
 * Ends the cycle, except on GRO_ATTEST_UPD_BADMEAS (the caller may still end it with end_nomeas). */
gro_attest_upd_t gro_attest_update(gro_attest_state_t *s, gro_attest_sensor_t sensor, const gro_attest_meas_t *m);

/* One scalar pass (G-1..G-5, C-1/C-2, U-0) on the current P and SE; pass 1 or 2, ienupd 0/1.
 * Exposed for the tests and for models that need a single scalar. No PD check here. */
gro_attest_upd_t gro_attest_scalar_pass(gro_attest_state_t *s, unsigned pass, const double h[6], double z, double r,
                                        unsigned ienupd);

/* KININT side: returns UPDATE (1 = se[] holds SE1..6 to apply), copies SE, clears UPDATE. */
int gro_attest_take(gro_attest_state_t *s, double se[6]);

/* Full 6x6 covariance, row-major p[r*6+c], from the storage form (telemetry and tests). */
void gro_attest_cov6(const gro_attest_state_t *s, double p[36]);

/* 1 if the 6x6 covariance is finite, symmetric and positive definite (Cholesky). */
int gro_attest_cov_pd(const gro_attest_state_t *s);

#ifdef __cplusplus
}
#endif

#endif /* GRO_ATTEST_H */
