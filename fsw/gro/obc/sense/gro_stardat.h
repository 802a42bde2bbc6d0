/*
 * gro_stardat.h - GRO OBC fixed-head star tracker data processing, STARDAT (seed Sec 5.2.1.3,
 * L2833-3070; digest C sec 2.4, sec 5 T-STARDAT-1..6 and T-FHST-E2E, sec 6 item 3, sec 7).
 * Requirements: GRO-5.2.1.3-R1..R11.
 *
 * Called by ATTEST every 32.768 s (R1) for the FHST m it selected (0-based here: 0 = FHST 1,
 * 1 = FHST 2), on ATTEST's saved inputs (R2): H = FHHAS_m, V = FHVAS_m [counts], TS = FHTS_m,
 * IS = FHMS_m, BES [gauss, body], MDS [counts, boom axes]; XT', YT', ZT', KF' = the FHST m DBCs.
 *
 * Calibration polynomial (R3), 19 terms, c = c[0..18] for c1..c19:
 *   F(H,V,X,c) = c1 + c2 V + c3 H + c4 X + c5 V^2 + c6 V H + c7 V X + c8 H^2 + c9 H X + c10 X^2
 *              + c11 V^3 + c12 V^2 H + c13 V^2 X + c14 V H^2 + c15 V H X + c16 V X^2 + c17 H^3
 *              + c18 H^2 X + c19 H X^2
 * Steps (R4..R9):
 *   1 HHT = F(H,V,TS,A) + H            VVT = F(H,V,TS,B) + V
 *   2 HHI = F(HHT,VVT,IS,C) + HHT      VVI = F(HHT,VVT,IS,D) + VVT
 *   3 BHF/BVF/BBF = BES . XT'/YT'/ZT';  (BHT,BVT,BBT) = (BHF,BVF,BBF) + KF' MDS
 *     HHM1 = F(HHI,VVI,BBT,EB) + HHI   VVM1 = F(HHI,VVI,BBT,FB) + VVI
 *   4 HHM2 = F(HHM1,VVM1,BHT,EH) + HHM1   VVM2 = F(HHM1,VVM1,BHT,FH) + VVM1
 *   5 HHM3 = F(HHM2,VVM2,BVT,EV) + HHM2   VVM3 = F(HHM2,VVM2,BVT,FV) + VVM2
 *     PHIM = KST HHM3, THETAM = KST VVM3 [rad]
 *   6 TPHI = PHIM(1 + PHIM^2 (1/3 + PHIM^2 2/15)), TTHETA likewise, X = TTHETA^2 + TPHI^2,
 *     ZSC = 1 - X/2 + 3/8 X^2 - 5/16 X^3, XSC = -ZSC TTHETA, YSC = ZSC TPHI.
 * R10: the DBCs are the BASD coefficients c*; the self coefficients of the H polynomials (c3 of
 *   A, C, EB, EH, EV) and of the V polynomials (c2 of B, D, FB, FH, FV) are used as c* - 1.0. The
 *   -1 is applied once, at load (digest C sec 2.4 [REC]); gro_stardat_state_t.coef holds the
 *   adjusted set, cfg.basd the loaded BASD values.
 * R11 outputs: IS, XSC, YSC, ZSC (the seed's list omits ZSC, digest C sec 7), XT, YT, ZT (of m).
 *
 * Frames and units (D-048 K17, D-054): FHST axes XT, YT, ZT (= boresight) as unit vectors in ACAD
 * body axes (the seed's input table says "ORC axis"; digest C sec 7: body). H, V are the bus's 12-bit signed counts of KST = 7 arcsec of the
 * angles H = atan2(y, z), V = atan2(-x, z) of the LOS (x, y, z) in FHST axes, so that with the
 * identity calibration (XSC, YSC, ZSC) ~ (-tan V, tan H, 1)/|.| reproduces the LOS.
 * Default DBCs (gro_stardat_cfg_default): every BASD set zero except the self coefficients = 1.0
 * (identity), KF = 0, KST = 3.3937e-5 rad/count, axes = App. A.8 mountings of sim/devices/gro_fhst:
 *   FHST 1: XT = (-1,-1,0)/sqrt2, YT = (0,0,1),  ZT = (-1, 1,0)/sqrt2
 *   FHST 2: XT = (-1, 1,0)/sqrt2, YT = (0,0,-1), ZT = (-1,-1,0)/sqrt2
 *
 * Fault handling (counted, outputs never NaN, previous outputs held):
 *   m > 1, a non-finite input: n_bad_input. A non-finite intermediate or |PHIM|, |THETAM| above
 *   GRO_STARDAT_MAX_ANGLE_RAD (the tangent series is meant for the 4 deg half-field): n_range.
 *   A configuration that fails gro_stardat_cfg_check is not loaded (n_load_rejected).
 *
 * All state lives in gro_stardat_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef GRO_STARDAT_H
#define GRO_STARDAT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_FHST_UNITS 2
#define GRO_STARDAT_NCOEF 19
#define GRO_STARDAT_NPOLY 10
#define GRO_STARDAT_PERIOD_MS 32768u    /* R1: 32.768 s (ATTEST cycle) */
#define GRO_STARDAT_MAX_ANGLE_RAD 0.2   /* |PHIM|, |THETAM| limit (decision; TFOV half = 0.0698) */
#define GRO_STARDAT_MAX_KST 1e-3        /* KST upper bound [rad/count] (7 arcsec = 3.39e-5) */
#define GRO_STARDAT_AXIS_TOL 1e-6       /* unit length / orthogonality tolerance of XT, YT, ZT */

/* Polynomial set index (first index of basd / coef): H sets are even, V sets odd. */
typedef enum {
    GRO_STARDAT_A = 0,  /* flat field + temperature, H */
    GRO_STARDAT_B = 1,  /* flat field + temperature, V */
    GRO_STARDAT_C = 2,  /* star intensity, H */
    GRO_STARDAT_D = 3,  /* star intensity, V */
    GRO_STARDAT_EB = 4, /* ZT field, H */
    GRO_STARDAT_FB = 5, /* ZT field, V */
    GRO_STARDAT_EH = 6, /* XT field, H */
    GRO_STARDAT_FH = 7, /* XT field, V */
    GRO_STARDAT_EV = 8, /* YT field, H */
    GRO_STARDAT_FV = 9  /* YT field, V */
} gro_stardat_poly_t;

typedef enum {
    GRO_STARDAT_CFG_OK = 0,
    GRO_STARDAT_CFG_NULL = 1,      /* NULL pointer */
    GRO_STARDAT_CFG_NONFINITE = 2, /* a DBC is NaN or Inf */
    GRO_STARDAT_CFG_KST = 3,       /* KST not in (0, GRO_STARDAT_MAX_KST] */
    GRO_STARDAT_CFG_AXES = 4       /* XT, YT, ZT of a unit not a right-handed orthonormal triad */
} gro_stardat_cfg_status_t;

/* STARDAT data base constants. */
typedef struct {
    double basd[GRO_STARDAT_NPOLY][GRO_FHST_UNITS][GRO_STARDAT_NCOEF]; /* BASD c*: [set][m][n-1] */
    double kf[GRO_FHST_UNITS][3][3]; /* KF_ijk as [k-1][i = FHST axis][j = boom axis] [G/count] */
    double kst;                      /* KST [rad/count] */
    double xt[GRO_FHST_UNITS][3];    /* XT_mi, FHST X axis in body [-] */
    double yt[GRO_FHST_UNITS][3];    /* YT_mi [-] */
    double zt[GRO_FHST_UNITS][3];    /* ZT_mi, boresight [-] */
} gro_stardat_cfg_t;

/* ATTEST's saved inputs (R2). */
typedef struct {
    double h[GRO_FHST_UNITS];  /* FHHAS_m [counts] */
    double v[GRO_FHST_UNITS];  /* FHVAS_m [counts] */
    double ts[GRO_FHST_UNITS]; /* FHTS_m temperature [degC, bus TEMP] */
    double is[GRO_FHST_UNITS]; /* FHMS_m intensity [0.01 mag, bus MAG counts] */
    double bes[3];             /* BES, Earth field in body [gauss] */
    double mds[3];             /* MDS, torquer dipoles in boom axes [counts] */
} gro_stardat_input_t;

/* Intermediate values of one computation (telemetry / test visibility). */
typedef struct {
    double hht, vvt, hhi, vvi;
    double bhf, bvf, bbf, bht, bvt, bbt;
    double hhm1, vvm1, hhm2, vvm2, hhm3, vvm3; /* [counts] */
    double phim, thetam;                       /* [rad] */
    double tphi, ttheta, x;
} gro_stardat_work_t;

/* STARDAT state and outputs. */
typedef struct {
    gro_stardat_cfg_t cfg;                                             /* loaded DBCs (BASD form) */
    double coef[GRO_STARDAT_NPOLY][GRO_FHST_UNITS][GRO_STARDAT_NCOEF]; /* used form (R10) */
    gro_stardat_work_t w; /* intermediates of the last successful computation */
    uint8_t fhst;         /* m of the last successful computation, 0/1 */
    uint8_t valid;        /* 1 if the last call produced outputs */
    double is;            /* IS output [0.01 mag] */
    double xsc, ysc, zsc; /* LOS in FHST axes [-] */
    double xt[3], yt[3], zt[3]; /* FHST m axes in body [-] */
    uint32_t n_cycles;        /* telemetry: calls with valid pointers */
    uint32_t n_computed;      /* telemetry: successful computations */
    uint32_t n_bad_input;     /* telemetry: m > 1 or non-finite input */
    uint32_t n_range;         /* telemetry: non-finite intermediate or angle above the limit */
    uint32_t n_load_ok;       /* telemetry: accepted configuration loads */
    uint32_t n_load_rejected; /* telemetry: rejected configuration loads */
} gro_stardat_state_t;

/* Identity calibration and the App. A axes (see above). Digest C sec 6 item 3. */
void gro_stardat_cfg_default(gro_stardat_cfg_t *cfg);

/* All finite; 0 < KST <= GRO_STARDAT_MAX_KST; per unit |XT|, |YT|, |ZT| = 1, pairwise
 * orthogonal and (XT x YT) . ZT > 0 within GRO_STARDAT_AXIS_TOL. */
gro_stardat_cfg_status_t gro_stardat_cfg_check(const gro_stardat_cfg_t *cfg);

/* Power-on: default DBCs loaded (adjusted coefficients computed), outputs 0, counters 0. */
void gro_stardat_init(gro_stardat_state_t *s);

/* Validated load: on OK stores the BASD set and computes coef with the R10 adjustment. */
gro_stardat_cfg_status_t gro_stardat_load(gro_stardat_state_t *s, const gro_stardat_cfg_t *cand);

/* F(H, V, X, c) of R3 (c[0..18] = c1..c19). Returns 0 for a NULL c. GRO-5.2.1.3-R3. */
double gro_stardat_poly(double h, double v, double x, const double c[GRO_STARDAT_NCOEF]);

/* One STARDAT computation for FHST m (0/1). GRO-5.2.1.3-R2, -R4..R9, -R11. */
void gro_stardat_step(gro_stardat_state_t *s, const gro_stardat_input_t *in, unsigned m);

#ifdef __cplusplus
}
#endif

#endif /* GRO_STARDAT_H */
