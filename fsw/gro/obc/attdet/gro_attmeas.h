/*
 * gro_attmeas.h - GRO OBC ATTEST measurement processing (seed Sec 5.2.3.4, L4358-4835; digest D sec 2.4.8,
 * 2.4.9, 2.4.10, 2.4.10b, 2.4.11, 2.4.14, 2.4.15). Requirements: GRO-5.2.3.4-R12..R34 (the filter core,
 * R35..R41, is gro_attest.[ch]).
 *
 * For one ATTEST cycle this module selects the sensor, builds the measurement and decides whether it may
 * be used; it produces, per pass k = 0, 1 (the seed's PASS 1, 2), the predicted value pred[k], the
 * observed value obs[k], the residual z[k] = obs[k] - pred[k] (Z1, Z2), the sensitivity row
 * h[k][0..5] = (H_k, 0, 0, 0) against the error state (psi, b) and its variance r[k] (R1, R2). It does
 * not touch the covariance: the filter hands in PM11 only for the acceptance window (R20).
 *
 * Sign convention (digest D sec 2.4.1 [CHK]): psi = small rotation from the estimated to the true body
 * frame; z ~= h . (psi, b).
 *
 * This module is the one owner of ATTEST's sensor selection (ST1, the FHST pointer of Table 5-4, the FSS flag,
 * TRY) and of the star-identification bookkeeping (NFAIL, LSTID, NFOV, SCP11); gro_attest is the filter core
 * only and takes the measurement of the sensor chosen here (D-069).
 * Sensor selection (2.4.8 [RECON], decision): candidates = (FHST(ptr), other FHST) if ST1 = 1, else
 * (FSS, FHST(ptr)) if FSS = 1 else (FHST(ptr), FSS). The first is the one that has gone longest without
 * providing data (the preferred sensor flag toggles whenever a sensor gives a valid measurement); the
 * second is tried (TRY = 2) only if the first gives none. An FHST is valid only if STARU = 1, OCSTATS = 0,
 * STARDAT produced an output and star identification gives ISC = 1 (a newly acquired star, ISC = -1,
 * is not used this cycle). The FSS is valid if SUNPS = 1, HEAD in {0,1}, XPC/YPC finite and inside the
 * DBC limits and SPZ > GRO_ATTMEAS_MIN_SPZ. IENUPD = 0 if the sensor's ST bit is set: the measurement is
 * still produced (and counts as the sensor's turn), the filter must not update P nor set UPDATE.
 *
 * FHST (2.4.9, R15..R19): VA = VXS + VEXS, VAV = A(SEPA) VA, XS = XSC - CI XT.VAV, YS = YSC - CI YT.VAV,
 * ZS = sqrt(1 - XS^2 - YS^2), LS = XS XT + YS YT + ZS ZT, H1 = XT x LS, H2 = YT x LS (before the delay
 * correction), LR = LS x WU, XS += TMD XT.LR, YS += TMD YT.LR; R = RU if XS^2 + YS^2 > RLM else RL.
 * Star ID (2.4.10, R20..R24): SCP11 = max EXPONENT(PM11_i) + 1 (EXPONENT = frexp exponent of |x|, zero
 * elements skipped; all zero -> VS1 = VLOW), VS1 = KS 2^((SCP11 - SCP11I)/2) (real halving), clamped to
 * [VLOW, VHIGH]; XTI = A^T XT, YTI = A^T YT; star n accepted iff ISL_n <= IS <= ISU_n, |XS - XTI.LSI_n| < VS1,
 * |YS - YTI.LSI_n| < VS1 and (decision) ZTI.LSI_n > 0 (the star is in front of the tracker, which
 * rejects the mirror image behind it that has the same X/Y projections). ISC != 1: NFAIL += 1,
 * LSTID = -1; ISC = 1: NFAIL = 0, a star other than LSTID -> LSTID = ISTR, ISC = -1. ISTR and LSTID are
 * 1-based catalogue positions (0 = none since init, -1 = last identification failed), as the seed.
 * Offset pointing (2.4.10b, R25..R27) for every FHST that was tried: skipped if OCSTATS, OVRFOV, TFSCAN
 * or (STARU = 1 and NFAIL <= NFALIM); else NFOV += 1 (wrap MAXFOV -> 1) and, if CMDBKT = 1, a break-track
 * request cbt[m] with HRFOV/VRFOV(m, NFOV) is raised for the caller to send.
 * FSS (2.4.11, R28..R34): as the digest F-1..F-11 with VE = VEXS (decision: saved copy, digest D 2.5 item
 * 13), SA = SIXS - RSN RXS, SV = A(SEPA) SA, XPE = XF.SV/ZF.SV, Z = (XP - XPE)/2, FM1 = (XF - XPE ZF)/(2 SPZ),
 * H1 = FM1 x SV, R1 = (1 + XPE^2)^2 RF/4 (and the Y twins).
 *
 * Fault handling: NULL pointers ignored (return GRO_ATTMEAS_EBADIN without a state change when s is
 * NULL). Non-finite or non-unit SEPA, non-finite vectors, a bad FHST index: n_bad_input, no measurement,
 * state unchanged. XSC/YSC non-finite, XS^2 + YS^2 >= 1, non-unit tracker axes: n_fhst_range. SPZ too
 * small or a non-finite FSS intermediate: n_fss_range. Outputs are never NaN (a rejected measurement has
 * z = h = pred = 0, r = 1; obs keeps the corrected XS, YS when they were computed). A configuration that fails gro_attmeas_cfg_check is not loaded (n_load_rejected).
 *
 * All state lives in gro_attmeas_state_t (caller owned); no statics, no heap, no I/O. The catalogue is
 * referenced by pointer (ROM table gro_star_table by default; a load may point at another validated
 * const table).
 */
#ifndef GRO_ATTMEAS_H
#define GRO_ATTMEAS_H

#include <stdint.h>

#include "gro_star_table.h"
#include "gro_stardat.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_ATTMEAS_NFHST 2
#define GRO_ATTMEAS_NFOV 5           /* HRFOV/VRFOV j = 1..5 */
#define GRO_ATTMEAS_NSTATE 6         /* psi(3), b(3) */
#define GRO_ATTMEAS_MAX_CAT 8192u    /* NCAMAX upper bound */
#define GRO_ATTMEAS_QNORM_TOL 1e-6   /* | |SEPA| - 1 | accepted */
#define GRO_ATTMEAS_AXIS_TOL 1e-6    /* unit length / orthogonality of FHST and FSS axes */
#define GRO_ATTMEAS_CAT_TOL 1e-9     /* | |LSI| - 1 | accepted at catalogue load */
#define GRO_ATTMEAS_MIN_SPZ 0.1      /* FSS: Sun must be within ~84 deg of the head boresight */
#define GRO_ATTMEAS_MAX_RFOV 2047    /* HRFOV/VRFOV [KST counts], 12-bit signed */
#define GRO_ATTMEAS_MAX_CI 1e-5      /* CI bound [s/km] (1/c = 3.34e-6) */
#define GRO_ATTMEAS_MAX_TMD 10.0     /* TMD bound [s] */
#define GRO_ATTMEAS_MAX_SPEED 100.0  /* |VXS|, |VEXS| bound [km/s] */
#define GRO_ATTMEAS_MAX_RATE 1.0     /* |WU| bound [rad/s] */

#define GRO_ATTMEAS_OK 0
#define GRO_ATTMEAS_EBADIN 1

/* Sensor identifiers (also the index of the ST inhibit bit: ST2, ST3, ST4 = st[1 + sensor]). */
#define GRO_ATTMEAS_FHST1 0u
#define GRO_ATTMEAS_FHST2 1u
#define GRO_ATTMEAS_FSS 2u
#define GRO_ATTMEAS_NONE 3u
#define GRO_ATTMEAS_NSENSOR 3

/* Why a tried sensor gave no usable measurement (out.reason[try]). */
typedef enum {
    GRO_ATTMEAS_R_OK = 0,
    GRO_ATTMEAS_R_NOT_TRIED = 1,
    GRO_ATTMEAS_R_NO_DATA = 2,     /* STARU = 0 / SUNPS = 0 */
    GRO_ATTMEAS_R_OCCULTED = 3,    /* OCSTATS = 1 */
    GRO_ATTMEAS_R_STARDAT = 4,     /* STARDAT produced no output */
    GRO_ATTMEAS_R_RANGE = 5,       /* geometry / range fault */
    GRO_ATTMEAS_R_NO_MATCH = 6,    /* ISC = 0 */
    GRO_ATTMEAS_R_AMBIGUOUS = 7,   /* ISC > 1 */
    GRO_ATTMEAS_R_NEW_STAR = 8,    /* ISC = -1 */
    GRO_ATTMEAS_R_FOV_LIMIT = 9,   /* FSS XPC/YPC outside the limits */
    GRO_ATTMEAS_R_BAD_INPUT = 10
} gro_attmeas_reason_t;

typedef enum {
    GRO_ATTMEAS_CFG_OK = 0,
    GRO_ATTMEAS_CFG_NULL = 1,
    GRO_ATTMEAS_CFG_NONFINITE = 2,
    GRO_ATTMEAS_CFG_RANGE = 3,   /* a scalar DBC out of range */
    GRO_ATTMEAS_CFG_FLAG = 4,    /* a 0/1 flag not 0/1 */
    GRO_ATTMEAS_CFG_CATALOG = 5, /* NULL table, NCAMAX 0 or too big, |LSI| != 1, ISL > ISU */
    GRO_ATTMEAS_CFG_FOV = 6,     /* MAXFOV / NFOVO / HRFOV / VRFOV */
    GRO_ATTMEAS_CFG_AXES = 7     /* FSS head axes not a right-handed orthonormal triad */
} gro_attmeas_cfg_status_t;

/* ATTEST DBCs used here (digest D sec 2.4.14; defaults = the digest's suggested values). */
typedef struct {
    double ci;      /* CI = 1/c [s/km] */
    double tmd;     /* TMD, FHST measurement delay [s] */
    double rl, ru;  /* FHST variance near / far from the FOV centre [rad^2] */
    double rlm;     /* radius^2 threshold [-] */
    double ks;      /* KS, nominal acceptance window [rad] */
    double vlow, vhigh; /* window clamp [rad] */
    int32_t scp11i; /* SCP11I, nominal max exponent of PM11 */
    const gro_star_t *cat; /* catalogue (ISL, ISU, LSI) */
    uint32_t ncamax;       /* NCAMAX, entries used from cat */
    uint8_t nfalim;        /* NFALIM */
    uint8_t maxfov[GRO_ATTMEAS_NFHST]; /* MAXFOV_i, 1..5 */
    uint8_t nfovo[GRO_ATTMEAS_NFHST];  /* NFOVO_i, 1..MAXFOV_i */
    int16_t hrfov[GRO_ATTMEAS_NFHST][GRO_ATTMEAS_NFOV]; /* HRFOV_ij [KST counts] */
    int16_t vrfov[GRO_ATTMEAS_NFHST][GRO_ATTMEAS_NFOV]; /* VRFOV_ij [KST counts] */
    uint8_t ovrfov[GRO_ATTMEAS_NFHST]; /* OVRFOV_i */
    uint8_t tfscan[GRO_ATTMEAS_NFHST]; /* TFSCAN_i */
    uint8_t st[4];  /* ST1..ST4 (st[0] = ST1 configuration, st[1..3] = inhibit FHST1, FHST2, FSS) */
    double rf;      /* RF, FSS angle variance [rad^2] */
    double rsn;     /* RSN = 1 / mean Earth-Sun distance [1/km] */
    double xf[2][3], yf[2][3], zf[2][3]; /* FSS head axes in body (HEAD 0 = head 1) */
    double xpc_lo, xpc_hi, ypc_lo, ypc_hi; /* FSS tan limits */
} gro_attmeas_cfg_t;

/* The Table 5-3 saved inputs used here, plus PM11 and CMDBKT. */
typedef struct {
    double sepa[4];   /* SEPA, EPA (q4 scalar) ECI -> body */
    double rxs[3];    /* RXS = GROP [km] */
    double vxs[3];    /* VXS = GROV [km/s] */
    double vexs[3];   /* VEXS = VE, Earth orbital velocity [km/s] */
    double wu[3];     /* WU = W, body rates [rad/s] */
    double sixs[3];   /* SIXS = SI, Sun unit vector ECI */
    uint8_t staru[GRO_ATTMEAS_NFHST];   /* STARU = IVASD */
    uint8_t ocstats[GRO_ATTMEAS_NFHST]; /* OCSTAT */
    uint8_t sunps;    /* SUNPS = SUNPRS */
    uint8_t head;     /* HEAD = HN, 0 = head 1, 1 = head 2 */
    double xpc, ypc;  /* XPC = TA, YPC = TB */
    double pm11[3][3]; /* filter PM11 (propagated) [rad^2], for the window only */
    uint8_t cmdbkt;   /* CMDBKT */
} gro_attmeas_input_t;

/* STARDAT outputs for one FHST (gro_stardat_state_t fields). */
typedef struct {
    double xsc, ysc;  /* LOS components on XT, YT [-] */
    double is;        /* intensity [0.01 mag] */
    double xt[3], yt[3], zt[3]; /* FHST axes in body */
} gro_attmeas_star_t;

/* One measurement (both passes). */
typedef struct {
    uint8_t vsd;       /* 1 = valid measurement (use it) */
    uint8_t sensor;    /* GRO_ATTMEAS_FHST1/FHST2/FSS or NONE */
    uint8_t ienupd;    /* 1 = update allowed (ST bit clear) */
    uint8_t tries;     /* TRY reached (1 or 2; 0 = nothing tried) */
    uint8_t tried[2];  /* sensors tried */
    uint8_t reason[2]; /* gro_attmeas_reason_t per try */
    double pred[2];    /* predicted XS, YS (FHST) / XPE, YPE (FSS) */
    double obs[2];     /* corrected XS, YS / XP, YP */
    double z[2];       /* Z1, Z2 */
    double h[2][GRO_ATTMEAS_NSTATE]; /* sensitivity rows */
    double r[2];       /* R1, R2 */
    /* FHST details (last FHST processed) */
    double xsa, ysa;   /* aberration corrections */
    double xsd, ysd;   /* time-delay corrections */
    double vs1;        /* acceptance window */
    int32_t isc;       /* ISC */
    int32_t istr;      /* ISTR (1-based) */
    uint16_t hr;       /* HR of ISTR (0 if none) */
} gro_attmeas_meas_t;

/* Break-track request for FHST i (R27). */
typedef struct {
    uint8_t pending;   /* 1 = send CBT this cycle (caller clears with gro_attmeas_cbt_ack) */
    uint8_t nfov;      /* NFOV used */
    int16_t h, v;      /* HRFOV, VRFOV [KST counts] */
    uint32_t n_sent;   /* requests raised */
} gro_attmeas_cbt_t;

typedef struct {
    gro_attmeas_cfg_t cfg;
    uint8_t fhst;      /* FHST pointer, 0 = FHST 1, 1 = FHST 2 */
    uint8_t fss;       /* FSS = 1: FSS is the preferred sensor */
    uint8_t nfail[GRO_ATTMEAS_NFHST]; /* NFAIL (saturating at 255) */
    int32_t lstid[GRO_ATTMEAS_NFHST]; /* LSTID */
    uint8_t nfov[GRO_ATTMEAS_NFHST];  /* NFOV */
    gro_attmeas_cbt_t cbt[GRO_ATTMEAS_NFHST];
    uint32_t age[GRO_ATTMEAS_NSENSOR]; /* cycles since the sensor last gave a valid measurement */
    uint32_t n_cycles;
    uint32_t n_valid[GRO_ATTMEAS_NSENSOR];
    uint32_t n_no_sensor;   /* cycles with no valid sensor */
    uint32_t n_id_fail;     /* ISC = 0 */
    uint32_t n_id_ambig;    /* ISC > 1 */
    uint32_t n_new_star;    /* ISC = -1 */
    uint32_t n_bad_input;
    uint32_t n_fhst_range;
    uint32_t n_fss_range;
    uint32_t n_load_ok;
    uint32_t n_load_rejected;
} gro_attmeas_state_t;

/* Digest D sec 2.4.14 suggested DBCs, FSS head axes of App. A.9, the generated catalogue (all entries),
 * HRFOV/VRFOV = (0,0), (+-1029, +-1029) counts (centre and the four 2-deg diagonal offsets). */
void gro_attmeas_cfg_default(gro_attmeas_cfg_t *cfg);
gro_attmeas_cfg_status_t gro_attmeas_cfg_check(const gro_attmeas_cfg_t *cfg);
/* Power-on: default DBCs, then gro_attmeas_reset. */
void gro_attmeas_init(gro_attmeas_state_t *s);
gro_attmeas_cfg_status_t gro_attmeas_load(gro_attmeas_state_t *s, const gro_attmeas_cfg_t *cand);
/* The FLTINIT part of eq. A-1 (GRO-5.2.3.4-R6): NFAIL = 0, LSTID = 0, NFOV = NFOVO, FSS = 0. */
void gro_attmeas_reset(gro_attmeas_state_t *s);

/* SCP11 = max EXPONENT(PM11_ij) + 1 (GRO-5.2.3.4-R20): frexp exponent of |PM11_ij|, zero and non-finite
 * elements skipped; none (or NULL) -> GRO_ATTMEAS_SCP11_NONE. */
#define GRO_ATTMEAS_SCP11_NONE (-16384)
int gro_attmeas_scp11(const double pm11[3][3]);

/* Acceptance window VS1 from PM11 (GRO-5.2.3.4-R20): KS 2^((SCP11 - SCP11I)/2) clamped to [VLOW, VHIGH];
 * every PM11 element zero -> VLOW; a non-finite PM11 -> VHIGH. */
double gro_attmeas_window(const gro_attmeas_cfg_t *cfg, const double pm11[3][3]);

/* FHST m (0/1) data correction + identification + offset pointing on STARDAT output st
 * (GRO-5.2.3.4-R15..R27). Fills out (vsd = 1 iff ISC = 1 after R24). Does not toggle the preference. */
int gro_attmeas_fhst(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, unsigned m,
                     const gro_attmeas_star_t *st, gro_attmeas_meas_t *out);

/* FSS data compensation (GRO-5.2.3.4-R28..R34). */
int gro_attmeas_fss(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, gro_attmeas_meas_t *out);

/* Offset-pointing coordinate selection for FHST m (GRO-5.2.3.4-R25..R27), normally called by
 * gro_attmeas_fhst / gro_attmeas_process (after the identification, which updates NFAIL). */
void gro_attmeas_offset(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, unsigned m);

/* Whole measurement processing of one cycle (GRO-5.2.3.4-R12..R14): select, call STARDAT (sd, sdin)
 * for a tried FHST with STARU = 1 and OCSTATS = 0, correct/identify or compensate, toggle the preferred
 * sensor after a valid measurement. Returns GRO_ATTMEAS_OK (out filled; out->vsd tells whether to
 * update) or EBADIN (out zeroed, state unchanged). */
int gro_attmeas_process(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, gro_stardat_state_t *sd,
                        const gro_stardat_input_t *sdin, gro_attmeas_meas_t *out);

/* FHST pointer of Table 5-4 (DBC/GND): fhst 1 or 2 (the tracker tried first next cycle with ST1 = 1, the
 * one paired with the FSS with ST1 = 0). Returns 0, or -1 (counted in n_bad_input) for another value. */
int gro_attmeas_set_fhst(gro_attmeas_state_t *s, unsigned fhst);

/* STARDAT alone (the Table 5-5 STARDAT slot when ATTEST did not run this cycle: AEOFF, or no attitude yet):
 * the FHST whose star data STARDAT processes. usable[m] != 0: FHST m has a valid average (IVASD) and is not
 * occulted (OCSTATS = 0); last: the unit processed the previous time (0/1). The unit after `last` is
 * taken first, else `last` again; returns 0 or 1, or -1 when neither is usable. This rule is not
 * ATTEST's (gro_attmeas_process: longest without a valid measurement, FHST pointer, TRY): with ATTEST
 * off nothing is measured, so the trackers simply alternate (D-075). Kept here so that one module
 * holds every FHST selection rule of the OBC. */
int gro_attmeas_stardat_alone_unit(const uint8_t usable[2], unsigned last);

/* Caller sent CBT for FHST m: clears cbt[m].pending. */
void gro_attmeas_cbt_ack(gro_attmeas_state_t *s, unsigned m);

#ifdef __cplusplus
}
#endif

#endif /* GRO_ATTMEAS_H */
