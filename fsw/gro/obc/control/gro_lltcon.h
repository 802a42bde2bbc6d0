/*
 * gro_lltcon.h - GRO OBC low-level (ACT) thrust control law LLTCON (seed 000 Sec 5.2.4.2, lines
 * 5211-5411; digest E sec 1 GRO-5.2.4.2-R1..R15, sec 2.2, sec 5 items 2, 3, 7, 8, 12). Thruster drive
 * inhibit: GRO-1.2.2-R2. Decisions D-112 (sign of E), D-113 (multiple-firing reconstruction, LLCNT, bad
 * data, pairs), D-114 (defaults and the predicted TMM/VCM figures).
 *
 * Per axis i = X, Y, Z with LLF_i = 1 (R3..R8), parameters of set j = 1 (TMM) or 2 (VCM) (R9):
 *   SP_i = clamp(LKP_i * (-E_i), LPL_i)            (D-112: ATTERR's E is commanded minus actual; the
 *                                                   printed law needs actual minus commanded, see below)
 *   WF_i = LCC_i (WC_i - W_i + 2 PRE1_i + PRE2_i) - LCB_i PWF2_i - LCA_i PWF1_i; shift PRE/PWF
 *   S_i  = SP_i - LKR_i WF_i
 *   |S_i| >= 1 -> LH_i = 1; |S_i| < 1 - LHY_i -> LH_i = 0; CN_i = LH_i and S_i > 0; CP_i = LH_i and S_i < 0
 * Then one axis at most (R10..R13): the multiple firing algorithm (Figure 5-10, an image; reconstructed in
 * D-113 from the text "the same axis is controlled until C is 1 or control is no longer desired"):
 *   a = the selected axis (SS_a = 1) when SS_4 = 0
 *   if SS_4 = 1 or C <= 1 or CP_a = CN_a = 0: the transition algorithm (steps 1-13, printed Boolean
 *       equations in gro_lltcon_transition) selects the axis and sets C = CSL_a
 *   else C = C - 1 and the other axes are cleared (the same axis fires again)
 *   SS_4 = 0 -> one of the six commands (Figure 5-11): CP_a ? C.LLTP_a : C.LLTN_a; SS_4 = 1 -> none.
 * Result: an axis fires CSL cycles in a row while requested (CSL <= 1: re-arbitrated every cycle); two
 * requested axes alternate, three go roll -> pitch -> yaw (seed text; LL-3, LL-4).
 *
 * Sign (D-112): with E = commanded - actual (gro_atterr.h, E-3) the printed S = LKP E - LKR WF commands a
 * negative rotation (S > 0 -> CN) for a positive error, i.e. it drives the attitude away from the target while
 * the rate term (WF = commanded - actual rate) is right. The law is used with E_law = -E (one sign, inside
 * this module and gro_hltcon, the caller passes ATTERR's E unchanged); gains stay positive.
 * ACT pairs (Table 4-1, theta = 0, cant 29 deg, sim/devices/gro_thrusters): +X 1+2, -X 3+4, +Y 2+3, -Y 1+4,
 * +Z 2+4, -Z 1+3 (B side 5..8 the same pattern, bits 4..7); torques 60.15, 74.79, 33.34 N m.
 *
 * Interface for the caller (the executive, after THRUSTR, ATTERR and GYRCOMP, every 256 ms in modes 6, 7;
 * R1, R14: the command goes out in the same cycle):
 *   each cycle: gro_lltcon_input_t { E (gro_atterr_state_t.e), W (gro_gyro_state_t.w; NaN for an axis with
 *   gro_gyro_state_t.axis_bad or without rates_valid, so that axis fires nothing), WC
 *   (gro_thrustr_state_t.wc), LLF_i and the parameter set j (MODECON: Table 5-6 TMM LLF = 1 1 1, j = 1;
 *   VCM j = 2, LLF1 = 0 if B2ON, LLF2 = 0 if B1ON), the thruster drive inhibit (GRO-1.2.2-R2), the ACT side }
 *   mode entry (LLTINIT, Table 5-6): gro_lltcon_request_init; CSLX/Y/Z: gro_lltcon_set_csl; DBC tables:
 *   gro_lltcon_load.
 *   after the step: s->out: cmd (GRO_LLT_CMD_*, = OBC_ACT AXIS_CODE), valve_mask and on_time_ms for OBC_ACT
 *   (VALVE_MASK, ON_TIME); a new ACT_SEQ for each cycle with cmd != NONE (the PE restarts the pulse on a new
 *   seq, so back-to-back commands fire continuously); law_cmd = what the law chose (telemetry, also while
 *   inhibited).
 * Inhibit (GRO-1.2.2-R2): the law and its state run normally; cmd = NONE, valve_mask = 0; law_cmd shows what
 * it would have fired; LLCNT does not count. The caller also sets OBC_ACT INHIBIT.
 * LLCNT (R15, D-113): LLCNT_k = 1 at LLTINIT (as printed), + 1 for every cycle command k (order +X, -X, +Y,
 * -Y, +Z, -Z = AXIS_CODE 1..6) is issued; saturating.
 * Bad input (D-113): a non-finite E_i, W_i or WC_i of an LLF axis: that axis requests nothing this cycle and
 * its filter and relay state are held (counted); other axes run. An input set j other than 1, 2 or an LLF
 * other than 0, 1: the cycle is refused (no command, state held, counted).
 * All state lives in gro_lltcon_state_t; no statics, heap or I/O.
 */
#ifndef GRO_LLTCON_H
#define GRO_LLTCON_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_LLTCON_OK 0
#define GRO_LLTCON_EINVAL (-1)
#define GRO_LLT_AXES 3
#define GRO_LLT_SETS 2        /* j = 1 TMM, j = 2 VCM */
#define GRO_LLT_NCMD 6
#define GRO_LLT_CSL_MAX 65535 /* App. D CSLX/Y/Z range (gro_cmd_dict.tsv) */
#define GRO_LLT_ON_TIME_MAX_MS 2048u /* ACE long pulse (App. D), largest plausible pulse */
#define GRO_LLT_GAIN_MAX 1.0e6 /* plausibility bound of LKP [1/rad], LKR [s/rad], LPL [-] */

/* Commands; the value equals the OBC_ACT AXIS_CODE and LLCNT index + 1. */
typedef enum {
    GRO_LLT_CMD_NONE = 0,
    GRO_LLT_CMD_PX = 1, /* C.LLTP_X */
    GRO_LLT_CMD_NX = 2, /* C.LLTN_X */
    GRO_LLT_CMD_PY = 3, /* C.LLTP_Y */
    GRO_LLT_CMD_NY = 4, /* C.LLTN_Y */
    GRO_LLT_CMD_PZ = 5, /* C.LLTP_Z */
    GRO_LLT_CMD_NZ = 6  /* C.LLTN_Z */
} gro_llt_cmd_t;

/* One parameter set j (MODECON: LCA, LCB, LCC, LKP, LKR, LPL, LHY). */
typedef struct {
    double lca[GRO_LLT_AXES]; /* rate filter coefficient A [-]                          */
    double lcb[GRO_LLT_AXES]; /* rate filter coefficient B [-]                          */
    double lcc[GRO_LLT_AXES]; /* rate filter coefficient C [-] (unity DC: (1+A+B)/4)    */
    double lkp[GRO_LLT_AXES]; /* position gain [1/rad] (position dead band 1/LKP)       */
    double lkr[GRO_LLT_AXES]; /* rate gain [s/rad] (rate dead band 1/LKR)               */
    double lpl[GRO_LLT_AXES]; /* position limit [-] (capture rate (LPL - 1)/LKR)        */
    double lhy[GRO_LLT_AXES]; /* hysteresis [-], 0 <= LHY < 1                           */
} gro_lltcon_set_t;

typedef struct {
    gro_lltcon_set_t set[GRO_LLT_SETS];           /* [0] = j 1 TMM, [1] = j 2 VCM            */
    uint16_t csl[GRO_LLT_AXES];                   /* CSL_i cycles per selection (App. D: 0)  */
    uint8_t pair_mask[2][GRO_LLT_NCMD];           /* [side A 1-4 / B 5-8][cmd - 1] ACT bits  */
    uint16_t on_time_ms;                          /* pulse per command [ms], default 256     */
} gro_lltcon_cfg_t;

extern const gro_lltcon_cfg_t GRO_LLTCON_CFG_DEFAULT;

/* Copy GRO_LLTCON_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_lltcon_cfg_default(gro_lltcon_cfg_t *cfg);

typedef struct {
    double e[GRO_LLT_AXES];   /* E_i, ATTERR, commanded minus actual [rad]   */
    double w[GRO_LLT_AXES];   /* W_i, GYRCOMP compensated body rates [rad/s] */
    double wc[GRO_LLT_AXES];  /* WC_i, THRUSTR commanded rates [rad/s]       */
    uint8_t llf[GRO_LLT_AXES];/* LLF_i, MODECON: 1 = LLTCON controls axis i  */
    uint8_t set;              /* parameter set j: 1 TMM, 2 VCM (MODECON)     */
    uint8_t inhibit;          /* thruster drive inhibit (GRO-1.2.2-R2)       */
    uint8_t b_side;           /* 1 = redundant ACTs 5..8                     */
} gro_lltcon_input_t;

typedef struct {
    uint8_t cmd;          /* issued command gro_llt_cmd_t (NONE when inhibited)   */
    uint8_t law_cmd;      /* the law's choice, also while inhibited (telemetry)   */
    uint8_t valve_mask;   /* OBC_ACT VALVE_MASK for cmd (0 for NONE)              */
    uint16_t on_time_ms;  /* OBC_ACT ON_TIME for cmd (0 for NONE)                 */
} gro_lltcon_output_t;

typedef struct {
    gro_lltcon_cfg_t cfg;
    uint8_t lltinit;                 /* LLTINIT (MODECON)                         */
    uint8_t lh[GRO_LLT_AXES];        /* LH_i relay state                          */
    double pre1[GRO_LLT_AXES], pre2[GRO_LLT_AXES]; /* past rate errors [rad/s]    */
    double pwf1[GRO_LLT_AXES], pwf2[GRO_LLT_AXES]; /* past filtered [rad/s]       */
    double s[GRO_LLT_AXES];          /* S_i of the last computation [-]           */
    uint8_t cp[GRO_LLT_AXES], cn[GRO_LLT_AXES];    /* after arbitration           */
    uint8_t ss[4];                   /* SS_X, SS_Y, SS_Z, SS_4                    */
    uint8_t u, v;                    /* sequential logic state                    */
    uint16_t c;                      /* multiple firing counter C                 */
    uint32_t llcnt[GRO_LLT_NCMD];    /* LLCNT_1..6 (+X, -X, +Y, -Y, +Z, -Z)       */
    gro_lltcon_output_t out;
    uint32_t n_step;
    uint32_t n_fired;                /* cycles with a command issued              */
    uint32_t n_inhibited;            /* cycles whose law command was inhibited    */
    uint32_t n_bad_input;            /* axis-cycles with non-finite E, W or WC    */
    uint32_t n_bad_mode;             /* cycles refused: set not 1/2, LLF not 0/1  */
    uint32_t n_rejected_loads;       /* cfg loads and CSL commands refused        */
} gro_lltcon_state_t;

/* Every value finite; per set and axis: 0 <= LKP, LKR, LPL <= GRO_LLT_GAIN_MAX, 0 <= LHY < 1, LCC > 0, a
 * stable filter denominator (|LCB| < 1, |LCA| < 1 + LCB), unity DC gain within 1e-6 (4 LCC = 1 + LCA +
 * LCB); CSL <= 65535 (the type); pair masks non-zero and A side within bits 0..3, B side within 4..7;
 * 0 < on_time_ms <= 2048. Returns GRO_LLTCON_OK / GRO_LLTCON_EINVAL (also for NULL). */
int gro_lltcon_cfg_check(const gro_lltcon_cfg_t *cfg);

/* Power-on: default cfg, LLTINIT = 1, SS_4 = 1, U = V = 0, C = 0, LLCNT = 1, outputs none, counters 0. */
void gro_lltcon_init(gro_lltcon_state_t *s);

/* Whole-table load; refused entirely (counted, state unchanged) on any error. */
int gro_lltcon_load(gro_lltcon_state_t *s, const gro_lltcon_cfg_t *cfg);

/* LLTINIT = 1 (MODECON on TMM / VCM entry, Table 5-6). GRO-5.2.4.2-R2. */
void gro_lltcon_request_init(gro_lltcon_state_t *s);

/* CSL_axis = value (App. D CSLX/CSLY/CSLZ, axis 0..2); value outside 0..65535 or a bad axis: refused,
 * counted, unchanged. */
int gro_lltcon_set_csl(gro_lltcon_state_t *s, int axis, int32_t value);

/* The transition algorithm, steps 1-11 as printed: from the previous (U, V) and the requests R (roll), P
 * (pitch), Y (yaw), each 0/1, the new (U, V); (0,0) none, (0,1) X, (1,0) Y, (1,1) Z (SS_X = !U V,
 * SS_Y = U !V, SS_Z = U V, SS_4 = !U !V). Pure. GRO-5.2.4.2-R11. */
void gro_lltcon_transition(uint8_t *u, uint8_t *v, uint8_t r, uint8_t p, uint8_t y);

/* One 256-ms LLTCON cycle. GRO-5.2.4.2-R1..R15, GRO-1.2.2-R2. Returns GRO_LLTCON_EINVAL (no command,
 * state held, counted) for a refused cycle; GRO_LLTCON_OK otherwise (also when an axis had bad data). */
int gro_lltcon_step(gro_lltcon_state_t *s, const gro_lltcon_input_t *in);

#ifdef __cplusplus
}
#endif

#endif /* GRO_LLTCON_H */
