/*
 * gro_magcon.h - GRO OBC magnetic control law, momentum unloading (MAGCON). Seed 000 Sec 5.2.4.4 (lines
 * 5543-5736); digest E sec 0, 1 (GRO-5.2.4.4-R1..R13), 2.4, 3, 4 (MG-1..MG-6), 5 item 9; ACE Table 6-3
 * (digest G sec 2.11) as placeholders; decisions D-101 (interface), D-104 (conflicts of digest E item 9),
 * D-105 (defaults, unloading time constant). Requirements: GRO-5.2.4.4-R1..R13.
 *
 * What the caller supplies every MAGCON cycle (512 ms = TSML in modes 1, 2, 4, 5, after MAGPROC and
 * TACPRO; Table 5-5), in gro_magcon_input_t:
 *   be[3], be_valid  BE [G] = gro_magproc_state_t.be / .be_valid: the Earth field along the ACAD body axes
 *                    (TAM axes = body nominally, sim/devices/gro_tam), torquer coupling KB MD removed.
 *   hw[4]            HW [ft lbf s] = gro_tacpro_state_t.hw.
 *   failw            FAILW 0..4 (the same node variable WHECON gets); > 4 rejected (last accepted used).
 *   cmdmag           CMDMAG (Table 5-6: 1 in NPM only).
 *   MAGINIT is state: gro_magcon_request_init() (MODECON on entry to SM, NPM, SRPM, SHM; Table 5-6).
 * Outputs, in gro_magcon_state_t after each step:
 *   cnt[3]   MTORQ_i [counts], torquer axes: RND(MTORQ_i XTDE_i) clamped to +-KMD -> OBC_MTA frame
 *            (digest E sec 2.4 [CONFLICT]: the bus carries counts; D-104).
 *   ml[3]    C.ML_i = MTORQ_i / XTDE_i [A m^2] (the seed's truth-model value).
 *   send     1 if the commands are to be sent (CMDMAG = 1 and a good step, R13); SM: 0.
 *   h[3]     body wheel momentum H = A THW [ft lbf s]; hd[3] HD [N m s]; m[3] commanded dipole, body [A m^2].
 * Law (D-104 resolves the printed placement): every cycle COUNTER_i += 1; peaks follow H_i; when
 * COUNTER_i > DCYLMT: PEAKP, PEAKN *= EADT2, HCENT *= EADT1, COUNTER = 0 and then
 * HCENT_i += TSML CENT (PEAKP_i + PEAKN_i) DCYLMT (one integration step of length TSML DCYLMT);
 * HCENT clamped to +-XLIM every cycle; HD = (H + CENFLAG HCENT) 1.35582; M = -KM (BE x HD) (the seed's
 * per-axis KM_i applied after the cross product); MTORQ = KBT M.
 * The torque m x B_T (B_T = 1e-4 BE tesla) is then -KM 1e-4 |BE|^2 HD_perp: it unloads (D-105).
 *
 * Bad input (counted, survived): be_valid = 0 or a non-finite BE, a non-finite or |HW| > hw_max: the step is
 * skipped (peaks, HCENT, COUNTER, MAGINIT unchanged) and the dipole commands ZEROED (cnt = ml = 0,
 * cmd_valid = 0, send = 0): no unloading for a cycle is harmless, a stale dipole is not.
 *
 * Module shape (issue 12): gro_magcon_cfg_t (const GRO_MAGCON_CFG_DEFAULT, gro_magcon_cfg_default,
 * gro_magcon_cfg_check, validated gro_magcon_load), caller-owned gro_magcon_state_t, gro_magcon_init,
 * gro_magcon_request_init, one gro_magcon_step per cycle. All state in the struct; no statics, heap, I/O.
 */
#ifndef GRO_MAGCON_H
#define GRO_MAGCON_H

#include <stdint.h>

#include "gro_wheel_geom.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_MAGCON_OK 0
#define GRO_MAGCON_EINVAL (-1)

#define GRO_MAGCON_FTLBFS_TO_NMS 1.35582 /* the seed's constant (R9), ft lbf s -> N m s        */
#define GRO_MAGCON_KMD_REG 2047          /* TDE command register +-2047 counts (gro.dbc OBC_MTA) */
#define GRO_MAGCON_KM_MAX 1.0e4          /* |KM| [1/(s G T)]                                     */
#define GRO_MAGCON_KBT_TOL 1.0e-3        /* |KBT KBT^T - I| element tolerance (a rotation)       */
#define GRO_MAGCON_BE_MAX 1.0            /* |BE_i| [G] plausible (ACE range +-0.9 G)             */

typedef struct {
    gro_wheel_geom_t geom; /* CALPHAW, SALPHAW, CBETAW, SBETAW [-]                            */
    double km[3];       /* KM_i gain [1/(s G T)]: BE [G] x HD [N m s] times KM gives A m^2        */
    double kbt[3][3];   /* KBT_ij body -> torquer axes [-] (row i = torquer axis i in body)  */
    double xtde[3];     /* XTDE_i [counts/(A m^2)]                                            */
    int32_t kmd;        /* KMD command limit [counts]                                         */
    uint8_t cenflag;    /* CENFLAG 1 = dump H + HCENT, 0 = dump H [-]                         */
    double cent;        /* CENT centering constant [1/s]                                      */
    int32_t dcylmt;     /* DCYLMT cycles between peak decays (decay when COUNTER > DCYLMT) [-] */
    double eadt1;       /* EADT1 HCENT decay factor per decay [-]                             */
    double eadt2;       /* EADT2 peak decay factor per decay [-]                              */
    double xlim;        /* XLIM |HCENT| limit [ft lbf s]                                      */
    double tsml;        /* TSML sampling period [s] (0.512)                                   */
    double hw_max;      /* largest plausible |HW_j| [ft lbf s] (bad-input test)               */
} gro_magcon_cfg_t;

extern const gro_magcon_cfg_t GRO_MAGCON_CFG_DEFAULT;

/* Copy GRO_MAGCON_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_magcon_cfg_default(gro_magcon_cfg_t *cfg);

typedef struct {
    double be[3];      /* BE [G], ACAD body (MAGPROC)  */
    uint8_t be_valid;  /* MAGPROC be_valid             */
    double hw[4];      /* HW [ft lbf s] (TACPRO)       */
    uint8_t failw;     /* FAILW 0..4                   */
    uint8_t cmdmag;    /* CMDMAG 0/1 (MODECON)         */
} gro_magcon_input_t;

typedef struct {
    gro_magcon_cfg_t cfg;
    uint8_t maginit;        /* MAGINIT                                       */
    uint8_t failw;          /* FAILW used by the last step                   */
    double peakp[3];        /* PEAKP_i [ft lbf s]                            */
    double peakn[3];        /* PEAKN_i [ft lbf s]                            */
    double hcent[3];        /* HCENT_i [ft lbf s]                            */
    int32_t counter[3];     /* COUNTER_i [cycles]                            */
    double h[3];            /* H body wheel momentum [ft lbf s]              */
    double hd[3];           /* HD [N m s]                                    */
    double m[3];            /* M commanded dipole, body [A m^2]              */
    double mtorq[3];        /* MTORQ before rounding, torquer axes [A m^2]   */
    int32_t cnt[3];         /* MTORQ_i [counts]                              */
    double ml[3];           /* C.ML_i [A m^2]                                */
    uint8_t send;           /* 1 = send (CMDMAG = 1 and a good step)         */
    uint8_t cmd_valid;      /* 1 = cnt computed by the last step             */
    uint32_t n_step;
    uint32_t n_bad_field;   /* steps skipped: BE invalid / non-finite / > 1 G */
    uint32_t n_bad_hw;      /* steps skipped: HW non-finite / implausible    */
    uint32_t n_bad_failw;   /* FAILW > 4                                     */
    uint32_t n_clamped;     /* axis-cycles with |RND| > KMD                  */
    uint32_t n_rejected_loads;
} gro_magcon_state_t;

/* Geometry as gro_wheel_geom_check; every value finite; 0 < KM_i <= 1e4; KBT a rotation (|KBT KBT^T - I|
 * <= 1e-3 per element); 0 < XTDE_i <= 100; 0 < KMD <= 2047; CENFLAG 0/1; 0 <= CENT <= 1; 1 <= DCYLMT <=
 * 1e6; 0 < EADT1, EADT2 <= 1; 0 <= XLIM <= 600; 0 < TSML <= 10 s; 0 < hw_max <= 600. OK / EINVAL. */
int gro_magcon_cfg_check(const gro_magcon_cfg_t *cfg);

/* Power-on: default DBCs, MAGINIT = 1, FAILW = 0, outputs 0, counters 0. */
void gro_magcon_init(gro_magcon_state_t *s);

/* Validated whole-table load; rejected entirely (counted, state unchanged) on any error. */
int gro_magcon_load(gro_magcon_state_t *s, const gro_magcon_cfg_t *cfg);

/* MAGINIT = 1 (MODECON, Table 5-6). GRO-5.2.4.4-R2. */
void gro_magcon_request_init(gro_magcon_state_t *s);

/* One MAGCON cycle. GRO-5.2.4.4-R2..R13. GRO_MAGCON_OK, or _EINVAL for a skipped step (commands zeroed). */
int gro_magcon_step(gro_magcon_state_t *s, const gro_magcon_input_t *in);

#ifdef __cplusplus
}
#endif

#endif /* GRO_MAGCON_H */
