/*
 * gro_thrustr.h - GRO OBC thruster command processing THRUSTR (seed 000 Sec 5.2.4.3, lines 5413-5541;
 * digest E sec 1 GRO-5.2.4.3-R1..R9, sec 2.3, sec 5 items 5, 6). Decisions D-110, D-111.
 *
 * THRUSTR gives the commanded attitude DTCP (ECI -> commanded observatory axes, the same frame as ATTERR's
 * D; q[0..2] vector, q[3] scalar, EULERC(q) maps reference components to body components, gro_atterr.h) and
 * the commanded body rates WC for the thruster modes TMM (6) and VCM (7):
 *   TCPINIT = 1 (App. D TCPON; also power-on): DTCP = DINIT, WCS = WCI, TTURNS = TTURN, ITURN = 0,
 *               TCPINIT = 0                                                           (R2)
 *   ITURN = 1 if TF > TTURNS else 0                                                   (R3, D-110: the
 *               printed "if ITURN = 0 then ITURN = 1" toggle is OCR damage; the section's own introduction
 *               says the command turns once the flight time exceeds a given value)
 *   ITURN = 0: WC = 0, DTCP unchanged, exit                                           (R4, D-110: the
 *               printed "WC_i = WCS_i for i = 1 to 4" contradicts the introduction "the command rates are
 *               set to zero" and would command a rate to a non-turning target)
 *   ITURN = 1: B = 0.5 TSTH |WCS|, S = 0.5 (1 - B^2/6 + B^4/120), CB = 1 - B^2/2 + B^4/24,
 *              C_i = S WCS_i TSTH, DD = [C3 q2 - C2 q3 + C1 q4, -C3 q1 + C1 q3 + C2 q4,
 *              C2 q1 - C1 q2 + C3 q4, -C1 q1 - C2 q2 - C3 q3],  q = CB q + DD          (R5, D-111: the
 *              printed DD_3 "- C3 DTCP4" breaks the skew symmetry of Omega(w); + is the rigid-body
 *              kinematics q' = 0.5 Omega(w) q, proven by TH-2 against the exact rotation)
 *              q4 < 0 -> q = -q (R6); q = 0.5 (3 - |q|^2) q (R7); WC = WCS (R8)
 * Rate and order (R1): every 256 ms in modes 6 and 7, before ATTERR (the caller's schedule, Table 5-5).
 * Outputs (R9): dtcp -> gro_atterr_step(..., dtcp, ...) in modes 6, 7 (valid = 1 after the first step, which
 * always initialises at power-on: TCPINIT = 1); wc -> gro_lltcon / gro_hltcon input wc.
 *
 * Interface for the caller (the executive):
 *   ground commands (App. D): Q1..Q4 -> gro_thrustr_set_dinit (only a unit quaternion is taken: collect the
 *   four values, then call it once; anything else is refused with the state unchanged), WCX/WCY/WCZ ->
 *   gro_thrustr_set_wci, TTURN -> gro_thrustr_set_tturn, TCPON / TCPOFF -> gro_thrustr_set_tcpinit(1 / 0).
 *   None of them changes DTCP or WC until the next TCPINIT step: the seed latches WCI and TTURN at init.
 *   each cycle: gro_thrustr_step(s, TF) with TF = flight software time in seconds, in the same time base
 *   as TTURN (the App. D TTURN is "s since 0 UT": pass the spacecraft clock seconds of the day or change
 *   both together).
 * Bad input: a non-finite TF holds every output and is counted; setters refuse non-finite or out-of-range
 * values (counted, state unchanged). All state lives in gro_thrustr_state_t; no statics, heap or I/O.
 */
#ifndef GRO_THRUSTR_H
#define GRO_THRUSTR_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_THRUSTR_OK 0
#define GRO_THRUSTR_EINVAL (-1)
#define GRO_THRUSTR_TSTH_MAX 2.048       /* s: largest plausible sampling period (8 x 256 ms)            */
#define GRO_THRUSTR_WCI_LIMIT 0.1        /* rad/s: App. D WCX/WCY/WCZ range (gro_cmd_dict.tsv)           */
#define GRO_THRUSTR_QNORM_TOL_LIMIT 0.01 /* largest accepted | |DINIT| - 1 | tolerance                   */
#define GRO_THRUSTR_B_MAX 0.1            /* rad: half-angle per step where the series errors stay < 3e-10 */

typedef struct {
    double tsth;       /* TSTH sampling period [s], default 0.256 (Table 5-5)                          */
    double wci_max;    /* largest accepted |WCI_i| [rad/s], default 0.1 (App. D range)                */
    double qnorm_tol;  /* accepted | |DINIT| - 1 | [-], default 1e-6 (float32 uplink of a unit q: 1e-7) */
} gro_thrustr_cfg_t;

extern const gro_thrustr_cfg_t GRO_THRUSTR_CFG_DEFAULT;

/* Copy GRO_THRUSTR_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_thrustr_cfg_default(gro_thrustr_cfg_t *cfg);

typedef struct {
    gro_thrustr_cfg_t cfg;
    /* ground-commanded inputs (App. D) */
    double dinit[4];      /* DINIT, unit, default (0, 0, 0, 1)                                     */
    double wci[3];        /* WCI [rad/s], default 0                                                */
    double tturn;         /* TTURN [s, caller's time base], default 0                              */
    uint8_t tcpinit;      /* TCPINIT, 1 at power-on (App. D TCPON default T)                       */
    /* state */
    double dtcp[4];       /* DTCP: ECI -> commanded observatory axes, q4 >= 0, |q| = 1 (-> ATTERR) */
    double wcs[3];        /* WCS saved turn rates [rad/s]                                          */
    double tturns;        /* TTURNS [s]                                                            */
    uint8_t iturn;        /* ITURN (0 hold, 1 turning)                                             */
    double wc[3];         /* WC commanded body rates [rad/s] (-> LLTCON, HLTCON)                   */
    uint8_t valid;        /* 1 after the first TCPINIT step                                        */
    uint32_t n_step;
    uint32_t n_turn;           /* steps that propagated DTCP                                       */
    uint32_t n_bad_tf;         /* non-finite TF                                                    */
    uint32_t n_rejected_dinit; /* DINIT not a unit quaternion (refused)                            */
    uint32_t n_rejected_wci;   /* WCI non-finite or out of range (refused)                         */
    uint32_t n_rejected_tturn; /* TTURN non-finite or negative (refused)                           */
    uint32_t n_rejected_loads; /* cfg loads refused                                                */
} gro_thrustr_state_t;

/* 0 < tsth <= 2.048; 0 <= wci_max <= 0.1 and 0.5 tsth sqrt(3) wci_max <= GRO_THRUSTR_B_MAX;
 * 0 < qnorm_tol <= 0.01; all finite. Returns GRO_THRUSTR_OK / GRO_THRUSTR_EINVAL (also for NULL). */
int gro_thrustr_cfg_check(const gro_thrustr_cfg_t *cfg);

/* Power-on: default cfg, DINIT = DTCP = (0, 0, 0, 1), WCI = WCS = WC = 0, TTURN = TTURNS = 0,
 * TCPINIT = 1, ITURN = 0, valid = 0, counters 0. */
void gro_thrustr_init(gro_thrustr_state_t *s);

/* Whole-table load; refused entirely (counted, state unchanged) on any error. WCI already held must also
 * satisfy the new wci_max. */
int gro_thrustr_load(gro_thrustr_state_t *s, const gro_thrustr_cfg_t *cfg);

/* TCPINIT = 1 (App. D TCPON). GRO-5.2.4.3-R2. */
void gro_thrustr_request_init(gro_thrustr_state_t *s);

/* TCPINIT = flag (TCPON 1 / TCPOFF 0); other values refused. */
int gro_thrustr_set_tcpinit(gro_thrustr_state_t *s, uint8_t flag);

/* 1 if q is four finite values with | |q| - 1 | <= tol (the DINIT acceptance rule; pure). */
int gro_thrustr_quat_is_unit(const double q[4], double tol);

/* DINIT = q / |q| if gro_thrustr_quat_is_unit(q, cfg.qnorm_tol), else refused (counted, unchanged). */
int gro_thrustr_set_dinit(gro_thrustr_state_t *s, const double q[4]);

/* WCI = w if every |w_i| <= cfg.wci_max and finite, else refused (counted, unchanged). */
int gro_thrustr_set_wci(gro_thrustr_state_t *s, const double w[3]);

/* TTURN = t if finite and >= 0, else refused (counted, unchanged). */
int gro_thrustr_set_tturn(gro_thrustr_state_t *s, double t);

/* One 256-ms THRUSTR cycle at flight time tf [s]. GRO-5.2.4.3-R2..R9. Returns GRO_THRUSTR_EINVAL
 * (outputs held, counted) for a non-finite tf or NULL state. */
int gro_thrustr_step(gro_thrustr_state_t *s, double tf);

/* The R5..R7 update of q (4 values, in place) for one step tsth at body rate wcs (pure; used by the step). */
void gro_thrustr_propagate(double q[4], const double wcs[3], double tsth);

#ifdef __cplusplus
}
#endif

#endif /* GRO_THRUSTR_H */
