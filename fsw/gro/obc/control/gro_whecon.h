/*
 * gro_whecon.h - GRO OBC wheel control and distribution (WHECON). Seed 000 Sec 5.2.4.5 (lines 5738-6014);
 * digest E sec 0, 1 (GRO-5.2.4.5-R1..R19), 2.5, 3, 4 (WH-1..WH-8), 5 items 1, 10, 11, 14; ACE Tables
 * 6-2/6-3 (digest G sec 2.8, 2.10) as placeholders; decisions D-101 (interface, conventions), D-102 (default
 * gains and limits, derived), D-103 (predicted NPM pointing). Requirements: GRO-5.2.4.5-R1..R19.
 *
 * What the caller supplies every WHECON cycle (512 ms in modes 1..5, after ATTERR, TACPRO (MOMCOMP),
 * ANTCON; Table 5-5), in gro_whecon_input_t:
 *   e[3]     E_X,Y,Z [rad] = gro_atterr_state_t.e: COMMANDED MINUS ACTUAL about the ACAD body axes
 *            (E = 2 q_err(1..3); a body that turned +x about Z from the command gives E_Z = -2 sin(x/2)).
 *            With that sign the law is restoring as printed: TE = WKP EE + WKI IE - WKR WW is a body torque
 *            demand along +E (towards the command) and against the rate; no sign change is applied.
 *   w[3]     W_X,Y,Z [rad/s] = gro_gyro_state_t.w (GYRCOMP compensated body rate, ACAD axes).
 *   hw[4]    HW_1..4 [ft lbf s] = gro_tacpro_state_t.hw (signed along each wheel's spin axis a_j).
 *   failw    FAILW 0 (none) or 1..4 (node variable: DBC/ground/SAFECON); > 4 rejected (see below).
 *   cmdwhe   CMDWHE (Table 5-6: 1 in NPM and NMM, 0 in SM, SRPM, SHM).
 *   acsint_ms ACSINT as Table 5-6 gives it, in ms (512 in modes 1..5); the law uses acsint_ms/1000 s in
 *            every product (the integrator, HWS) and ICNT = round(TRWINT / ACSINT) (digest E sec 5 item 11).
 *   WHEINIT is state: gro_whecon_request_init() (MODECON on entry to modes 1..5, Table 5-6); the next
 *   step initialises and clears it (R2, R5, R9, R10).
 * Outputs, in gro_whecon_state_t after each step:
 *   cnt[4]   C.WCT_j [counts], RND(TCOM_j KWC_j), the failed wheel 0, clamped to +-cnt_max (the RWEA
 *            12-bit register; the seed gives no clamp, digest E sec 2.5) -> OBC_RW frame.
 *   wct[4]   C.WCT_j / KWC_j [ft lbf]: the torque the counts stand for (the seed's truth-model value).
 *   send     1 if the commands are to be sent (CMDWHE = 1, R19); 0: compute but do not send.
 *   tw[4]    TW_j [ft lbf] after distribution and WTL; tf[3] TF_i [ft lbf] filtered body torque demand.
 *   wok[4]   WOK_j (1 good, 0 failed) -> SAFECON (R18); only WHEINIT sets them back to 1.
 * Sign convention of the wheels (D-101, as the simulator's sim/devices/gro_rwa): a positive count raises
 * HW_j along a_j; the body feels -A TW; DW = -A^-1 so that -A TW = TF.
 *
 * Bad input (counted, survived): a non-finite E, W or HW, or |HW_j| > hw_max, or ACSINT not 256 / 512:
 * the whole step is skipped - every law state (integrator, filter, HWS, ICNT, WHEINIT) unchanged - and
 * the wheel commands are ZEROED (cnt = wct = tw = tf = 0, cmd_valid = 0): a held command of a stale cycle
 * would keep torquing the body. FAILW > 4: the step runs with the last accepted FAILW (counted).
 *
 * Module shape (issue 12): gro_whecon_cfg_t (const GRO_WHECON_CFG_DEFAULT, gro_whecon_cfg_default,
 * gro_whecon_cfg_check, validated gro_whecon_load), caller-owned gro_whecon_state_t, gro_whecon_init,
 * gro_whecon_request_init, one gro_whecon_step per cycle. All state in the struct; no statics, heap, I/O.
 * Body momentum for MAGCON and telemetry: gro_wheel_body_momentum* in gro_wheel_geom.h.
 */
#ifndef GRO_WHECON_H
#define GRO_WHECON_H

#include <stdint.h>

#include "gro_wheel_geom.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_WHECON_OK 0
#define GRO_WHECON_EINVAL (-1)

#define GRO_WHECON_DISTS (GRO_RW_FAILW_MAX + 1) /* DW_0 .. DW_4 */
#define GRO_WHECON_CNT_REG 2047   /* RWEA command register +-2047 counts (gro.dbc OBC_RW)          */
/* load plausibility bounds (a DBC outside is a typing error, not a design) */
#define GRO_WHECON_GAIN_MAX 1.0e6 /* |WKP|, |WKR| [ft lbf/rad, ft lbf/(rad/s)], |WKI|              */
#define GRO_WHECON_ANGLE_MAX 3.2  /* ELO, VEL, ETHRESH [rad]                                       */
#define GRO_WHECON_RATE_MAX 0.05  /* WL [rad/s] (above the FHST 0.3 deg/s and the IRU range)       */
#define GRO_WHECON_TORQUE_MAX 1.0 /* TL, WTL, TEX [ft lbf] (2047 counts = 0.638 ft lbf)           */
#define GRO_WHECON_FILT_MAX 4.0   /* |WCA..WCB2|                                                    */
#define GRO_WHECON_DW_MAX 5.0     /* |DW_ijk|                                                       */
#define GRO_WHECON_HW_MAX 600.0   /* |HW|, |HBIAS|, HWET [ft lbf s] (393 ft lbf s at 6000 rpm)      */

typedef struct {
    double wkp[3];     /* WKP_i proportional gain [ft lbf/rad]                                */
    double wki[3];     /* WKI_i integral gain [ft lbf/(rad s)]                                */
    double wkr[3];     /* WKR_i rate gain [ft lbf/(rad/s)]                                    */
    double elo[3];     /* ELO_i default error limits [rad]                                    */
    double ethresh;    /* ETHRESH variable-limit threshold on |E| [rad]                       */
    double vel[3];     /* VEL_i variable error limit constants [rad]                          */
    double wl[3];      /* WL_i rate limits [rad/s]                                            */
    double iel[3];     /* IEL_i integral limits [rad s]                                       */
    double tl[3];      /* TL_i body torque limits [ft lbf]                                    */
    double wca[3];     /* WCA_i  filter: TF = WCA TE + WCA1 TE1 + WCA2 TE2 - WCB1 TF1 - WCB2 TF2 [-] */
    double wca1[3];    /* WCA1_i [-]                                                          */
    double wca2[3];    /* WCA2_i [-]                                                          */
    double wcb1[3];    /* WCB1_i [-]                                                          */
    double wcb2[3];    /* WCB2_i [-]                                                          */
    double dw[GRO_WHECON_DISTS][GRO_RW_WHEELS][3]; /* DW_ijk, i = FAILW, j = wheel, k = body axis [-] */
    double hbias;      /* HBIAS null-space momentum bias [ft lbf s]                           */
    double kd;         /* KD momentum distribution gain [1/s] (the seed's "time constant")    */
    double wtl[4];     /* WTL_j wheel torque limits [ft lbf]                                  */
    double tex[4];     /* TEX_j friction estimates [ft lbf]                                   */
    double kwc[4];     /* KWC_j torque -> count scale [counts/ft lbf]                         */
    double hwet;       /* HWET failure threshold |HW - HWS| [ft lbf s]                        */
    double trwint;     /* TRWINT momentum-estimate resync interval [s]                        */
    double hw_max;     /* largest plausible |HW_j| [ft lbf s] (bad-input test)                */
    int32_t cnt_max;   /* command clamp [counts] (<= 2047)                                    */
} gro_whecon_cfg_t;

extern const gro_whecon_cfg_t GRO_WHECON_CFG_DEFAULT;

/* Copy GRO_WHECON_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_whecon_cfg_default(gro_whecon_cfg_t *cfg);

/* The D-102 NMM (slew) table into *cfg (NULL ignored): the default with WKP = 0.015 WKR, WKI = 0,
 * VEL = ETHRESH = ELO = 0.0333 rad (eigen-axis coast at 5e-4 rad/s, braking at TL inside VEL). Not a
 * seed table: for MODECON (or the ground) to load on NMM entry and to replace by the default on NPM
 * entry; the default alone slews at ~1.2e-4 rad/s (D-102). */
void gro_whecon_cfg_nmm(gro_whecon_cfg_t *cfg);

/* Inputs of one cycle (see the file comment for the source of each). */
typedef struct {
    double e[3];        /* E [rad], commanded minus actual (ATTERR)        */
    double w[3];        /* W [rad/s] (GYRCOMP)                              */
    double hw[4];       /* HW [ft lbf s] (TACPRO)                           */
    uint8_t failw;      /* FAILW 0..4                                       */
    uint8_t cmdwhe;     /* CMDWHE 0/1 (MODECON)                             */
    uint16_t acsint_ms; /* ACSINT [ms] (MODECON, Table 5-6)                 */
} gro_whecon_input_t;

typedef struct {
    gro_whecon_cfg_t cfg;
    uint8_t wheinit;        /* WHEINIT                                               */
    uint8_t failw;          /* FAILW used by the last step                           */
    /* law state */
    double pee[3], pie[3];  /* PEE_i past limited error [rad], PIE_i past integral [rad s] */
    double te1[3], te2[3];  /* TE1_i, TE2_i torque filter inputs [ft lbf]           */
    double tf1[3], tf2[3];  /* TF1_i, TF2_i filter outputs [ft lbf]                 */
    double phws[4];         /* PHWS_j past estimated wheel momentum [ft lbf s]      */
    double ptw[4];          /* PTW_j past wheel torque [ft lbf]                      */
    int32_t icnt;           /* ICNT cycles to the next PHWS resync                   */
    /* outputs of the last step */
    double ee[3];           /* EE_i limited error [rad]                              */
    double ie[3];           /* IE_i integral error [rad s]                           */
    double te[3];           /* TE_i torque demand [ft lbf]                           */
    double tf[3];           /* TF_i filtered, limited demand [ft lbf]                */
    double hdis;            /* HDIS [ft lbf] (0 when FAILW != 0)                     */
    double tw[4];           /* TW_j [ft lbf]                                         */
    double tcom[4];         /* TCOM_j = TW_j + TEX_j sign(HW_j) [ft lbf]             */
    double hws[4];          /* HWS_j [ft lbf s]                                      */
    int32_t cnt[4];         /* C.WCT_j [counts]                                      */
    double wct[4];          /* C.WCT_j / KWC_j [ft lbf]                              */
    uint8_t wok[4];         /* WOK_j                                                 */
    uint8_t send;           /* 1 = send the commands (CMDWHE = 1 and a good step)    */
    uint8_t cmd_valid;      /* 1 = cnt computed by the last step                     */
    uint32_t n_step;
    uint32_t n_bad_input;   /* steps skipped: non-finite / implausible E, W, HW      */
    uint32_t n_bad_acsint;  /* steps skipped: ACSINT not 256 / 512 ms                */
    uint32_t n_bad_failw;   /* FAILW > 4 (last accepted FAILW used)                  */
    uint32_t n_cnt_clamped; /* wheel-cycles with |RND(TCOM KWC)| > cnt_max           */
    uint32_t n_wok_drop;    /* WOK_j 1 -> 0 transitions                              */
    uint32_t n_rejected_loads;
} gro_whecon_state_t;

/* Every value finite; WKP, WKR > 0, WKI >= 0 (all <= GAIN_MAX); 0 < ELO, VEL, ETHRESH <= 3.2 rad;
 * 0 < WL <= 0.05 rad/s; IEL >= 0; 0 < TL, WTL <= 1 ft lbf; 0 <= TEX <= 1 ft lbf; |filter coefficients|
 * <= 4 and each axis's DC gain (WCA+WCA1+WCA2)/(1+WCB1+WCB2) defined (denominator > 1e-6) and the filter
 * stable (|WCB2| < 1, |WCB1| < 1 + WCB2); |DW| <= 5 and row k of DW_k zero (k = 1..4); |HBIAS| <= 600;
 * 0 <= KD <= 0.1 1/s; 0 < KWC <= 1e5 counts/ft lbf; 0 < HWET <= 600; 0.512 <= TRWINT <= 3600 s;
 * 0 < hw_max <= 600; 0 < cnt_max <= 2047. GRO_WHECON_OK / _EINVAL (NULL too). */
int gro_whecon_cfg_check(const gro_whecon_cfg_t *cfg);

/* Power-on: default DBCs, WHEINIT = 1, FAILW = 0, WOK = 1, outputs 0, counters 0. */
void gro_whecon_init(gro_whecon_state_t *s);

/* Validated whole-table load; rejected entirely (counted, state unchanged) on any error. */
int gro_whecon_load(gro_whecon_state_t *s, const gro_whecon_cfg_t *cfg);

/* WHEINIT = 1 (MODECON on mode entry, Table 5-6). GRO-5.2.4.5-R2. */
void gro_whecon_request_init(gro_whecon_state_t *s);

/* One WHECON cycle. GRO-5.2.4.5-R2..R19. Returns GRO_WHECON_OK, or GRO_WHECON_EINVAL for a skipped
 * step (bad input; commands zeroed) - a FAILW > 4 alone still runs (with the last FAILW) and returns OK. */
int gro_whecon_step(gro_whecon_state_t *s, const gro_whecon_input_t *in);

/* RND(A) = sign(A) floor(|A| + 0.5) (seed Sec 5.2.4.4/5.2.4.5), saturated to +-INT32_MAX. */
int32_t gro_whecon_rnd(double a);

#ifdef __cplusplus
}
#endif

#endif /* GRO_WHECON_H */
