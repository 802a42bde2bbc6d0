/*
 * gro_hltcon.h - GRO OBC high-level (OAT, delta-V) thrust control law HLTCON (seed 000 Sec 5.2.4.1, lines
 * 4988-5208; digest E sec 1 GRO-5.2.4.1-R1..R17, sec 2.1, sec 5 items 3, 4, 7, 11, 12). Decisions D-112
 * (sign of E), D-115 (countdown in ms, HLCNT, DELVTB, bad data, bank predicate), D-116 (defaults and the
 * predicted VCM figures).
 *
 * Axes i = 1 roll (X), 2 pitch (Y); OATs 1..4 = A, B, C, D (Table 4-1: A at +X, B -X, C +Y, D -Y, thrust
 * +Z_B, 169.48 N m each: A -> -Y, B -> +Y, C -> +X, D -> -X torque). Off-pulsing (disabling) OAT 1 gives +Y
 * (pitch) torque, 2 -Y, 4 +X (roll), 3 -X (the seed's rules R11..R13; sim/devices/gro_thrusters).
 *   HLTINIT: RS_i = W_i, IH_i = 0, RS2_i = 0, DELVT = DELVTG + DELVK1, DELVTB = DELVTG + DELVK2   (R2)
 *   ICTL_1..4 = 1; B1ON = 0 -> ICTL1 = ICTL2 = 0; B2ON = 0 -> ICTL3 = ICTL4 = 0                   (R3, R4)
 *   roll if B2ON, pitch if B1ON (R5):
 *     RS += DW IH; RS1 = clamp(KRE (W - RS), RL1); RS2 = clamp(RS2 + KIRE RS1, RL2); RS += RS1 + RS2
 *     ERR = HKP (-E) - HKR (WC - RS)                   (R6..R10; D-112: -E, ATTERR's E is cmd - act)
 *     IH = +1: ERR > -D3 -> IH = 0, else off-pulse the +torque OAT (roll 4, pitch 1)         (R11)
 *     IH = -1: ERR <  D3 -> IH = 0, else off-pulse the -torque OAT (roll 3, pitch 2)         (R12)
 *     IH =  0: |ERR| >= D1 -> ERR < 0: IH = +1 and off-pulse +; else IH = -1 and off-pulse -   (R13)
 *   DELVT -= ACSINT; DELVT <= 0 -> ICTL_1..4 = 0, ACADMDT = 6 (request TMM)                     (R14)
 *   ICNTL_i = ICTL_i (R15); HLCNT (R16, D-115); DELVTB for the backup timer (R17, D-115).
 *
 * Interface for the caller (the executive, every 256 ms in VCM only, after THRUSTR, ATTERR, GYRCOMP; R1):
 *   before commanding VCM: gro_hltcon_burn_allowed(B1ON, B2ON) must be 1 (a burn with both banks off is
 *   refused by the caller: it would count down with every OAT disabled); DELVTG from the ground:
 *   gro_hltcon_set_delvtg; DBC table: gro_hltcon_load; VCM entry (HLTINIT, Table 5-6):
 *   gro_hltcon_request_init.
 *   each cycle: gro_hltcon_input_t { E (gro_atterr_state_t.e[0..1]), W (gro_gyro_state_t.w[0..1]; NaN for an
 *   axis with axis_bad or without rates_valid: no off-pulse on it), WC
 *   (gro_thrustr_state_t.wc[0..1]), B1ON, B2ON (App. D commands), inhibit (GRO-1.2.2-R2) }.
 *   after the step: s->icntl[0..3] -> OBC_OAT ICNTL bits 0..3 (OAT A..D) with BANK1 = B1ON, BANK2 = B2ON,
 *   ARM = 1 while the burn runs; s->acadmdt = 6 -> MODECON (VCM -> TMM, priority 4); at the HLTINIT cycle
 *   (s->timer_load_new = 1) OBC_OAT TIMER_LOAD = s->timer_load (0.128 s counts, rounded up; a new OAT_SEQ),
 *   later frames 65535 (no change).
 * Inhibit (GRO-1.2.2-R2): the law runs (estimator, IH, countdown, ACADMDT) but icntl = 0 (no valve opens);
 *   law_icntl keeps what it would command. The caller also sets OBC_OAT OAT_INHIBIT.
 * Bad input (D-115): a non-finite E, W or WC of a controlled axis: that axis off-pulses nothing this cycle
 *   (its OATs stay enabled: the burn goes on at full thrust) and its estimator state and IH are held with
 *   IH = 0 (counted); the countdown continues.
 * All state lives in gro_hltcon_state_t; no statics, heap or I/O.
 */
#ifndef GRO_HLTCON_H
#define GRO_HLTCON_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_HLTCON_OK 0
#define GRO_HLTCON_EINVAL (-1)
#define GRO_HLT_AXES 2
#define GRO_HLT_OATS 4
#define GRO_HLT_ACADMDT_TMM 6
#define GRO_HLT_TIMER_LSB_S 0.128     /* OBC_OAT TIMER_LOAD LSB (gro.dbc)                   */
#define GRO_HLT_TIMER_MAX_COUNTS 65534u /* 65535 = no change                               */
#define GRO_HLT_DELVT_MAX_S 8388.0    /* largest DELVTB the timer holds (65534 x 0.128 s)   */
#define GRO_HLT_GAIN_MAX 1.0e6        /* plausibility bound of HKP, HKR, D1, D3             */
#define GRO_HLT_RATE_MAX 0.1          /* rad/s: bound of DW, RL1, RL2 [rad/s]               */

typedef struct {
    double hkp[GRO_HLT_AXES];   /* position gain [-] (ERR in rad)                           */
    double hkr[GRO_HLT_AXES];   /* rate gain [s]                                             */
    double d1[GRO_HLT_AXES];    /* dead-zone switch-on limit [rad of ERR]                    */
    double d3[GRO_HLT_AXES];    /* dead-zone switch-off limit [rad of ERR], 0 <= D3 <= D1    */
    double dw[GRO_HLT_AXES];    /* rate change per off-pulse cycle [rad/s]                   */
    double kre[GRO_HLT_AXES];   /* estimated rate error scale factor [-], 0 < KRE <= 1       */
    double kire[GRO_HLT_AXES];  /* integral estimated rate error scale factor [-], 0..1      */
    double rl1[GRO_HLT_AXES];   /* limit of RS1 [rad/s]                                      */
    double rl2[GRO_HLT_AXES];   /* limit of RS2 [rad/s]                                      */
    double delvk1;              /* DELVK1 OBC thrust counter bias [s]                        */
    double delvk2;              /* DELVK2 hardware backup timer bias [s]                     */
    uint16_t acsint_ms;         /* ACSINT [ms], 256 in VCM (Table 5-6)                       */
} gro_hltcon_cfg_t;

extern const gro_hltcon_cfg_t GRO_HLTCON_CFG_DEFAULT;

/* Copy GRO_HLTCON_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_hltcon_cfg_default(gro_hltcon_cfg_t *cfg);

typedef struct {
    double e[GRO_HLT_AXES];   /* E_X, E_Y from ATTERR, commanded minus actual [rad] */
    double w[GRO_HLT_AXES];   /* W_X, W_Y from GYRCOMP [rad/s]                       */
    double wc[GRO_HLT_AXES];  /* WC_X, WC_Y from THRUSTR [rad/s]                     */
    uint8_t b1on;             /* pitch bank (OATs 1, 2) on                           */
    uint8_t b2on;             /* roll bank (OATs 3, 4) on                            */
    uint8_t inhibit;          /* thruster drive inhibit (GRO-1.2.2-R2)               */
} gro_hltcon_input_t;

typedef struct {
    gro_hltcon_cfg_t cfg;
    double delvtg;                 /* DELVTG commanded thrusting time [s] (ground)            */
    uint8_t hltinit;               /* HLTINIT (MODECON)                                       */
    double rs[GRO_HLT_AXES];       /* RS_i rate estimate [rad/s]                              */
    double rs2[GRO_HLT_AXES];      /* RS2_i integral rate error estimate [rad/s]              */
    int8_t ih[GRO_HLT_AXES];       /* IH_i in {-1, 0, +1}                                     */
    double err[GRO_HLT_AXES];      /* ERR_i of the last computation [rad]                     */
    int64_t delvt_ms;              /* DELVT [ms] (D-115: integer, exact countdown)            */
    double delvt;                  /* DELVT [s] = delvt_ms / 1000 (telemetry)                 */
    double delvtb;                 /* DELVTB [s]                                              */
    uint16_t timer_load;           /* ceil(DELVTB / 0.128 s) counts                           */
    uint8_t timer_load_new;        /* 1 in the HLTINIT cycle: send TIMER_LOAD                 */
    uint8_t icntl[GRO_HLT_OATS];   /* ICNTL_1..4 issued (1 enabled, 0 disabled / off-pulsed)  */
    uint8_t law_icntl[GRO_HLT_OATS]; /* what the law commands (also while inhibited)          */
    uint8_t acadmdt;               /* 6 = request TMM (burn over), else 0                     */
    uint32_t hlcnt[GRO_HLT_OATS];  /* HLCNT_i: cycles with ICNTL_i = 1 (D-115), cumulative    */
    uint32_t n_offpulse[GRO_HLT_OATS]; /* cycles OAT i was off-pulsed while DELVT > 0 (cumulative) */
    uint32_t n_step;
    uint32_t n_burn_cycles;        /* cycles with DELVT > 0 after the countdown (cumulative)  */
    uint32_t n_bad_input;          /* axis-cycles with non-finite E, W, WC                    */
    uint32_t n_bad_flags;          /* cycles refused: a flag not 0/1                          */
    uint32_t n_no_bank;            /* cycles stepped with both banks off                      */
    uint32_t n_rejected_loads;     /* cfg loads and DELVTG commands refused                   */
} gro_hltcon_state_t;

/* Every value finite; per axis 0 <= HKP, HKR, D1 <= GRO_HLT_GAIN_MAX, 0 <= D3 <= D1, 0 <= DW, RL1, RL2
 * <= 0.1 rad/s, 0 < KRE <= 1, 0 <= KIRE <= 1; 0 <= DELVK1, DELVK2 <= 60 s; 0 < acsint_ms <= 2048.
 * Returns GRO_HLTCON_OK / GRO_HLTCON_EINVAL (also for NULL). */
int gro_hltcon_cfg_check(const gro_hltcon_cfg_t *cfg);

/* Power-on: default cfg, DELVTG = 0, HLTINIT = 1, estimator and IH 0, DELVT = DELVTB = 0, ICNTL = 0,
 * ACADMDT = 0, counters 0. */
void gro_hltcon_init(gro_hltcon_state_t *s);

/* Whole-table load; refused entirely (counted, state unchanged) on any error, also when the held DELVTG
 * with the new DELVK1/DELVK2 would exceed GRO_HLT_DELVT_MAX_S. */
int gro_hltcon_load(gro_hltcon_state_t *s, const gro_hltcon_cfg_t *cfg);

/* HLTINIT = 1 (MODECON on VCM entry, Table 5-6). GRO-5.2.4.1-R2. */
void gro_hltcon_request_init(gro_hltcon_state_t *s);

/* DELVTG = t [s] if finite, 0 < t and t + max(DELVK1, DELVK2) <= GRO_HLT_DELVT_MAX_S; else refused
 * (counted, unchanged). Takes effect at the next HLTINIT. */
int gro_hltcon_set_delvtg(gro_hltcon_state_t *s, double t);

/* 1 if a burn may be commanded: at least one bank on (B1ON or B2ON = 1); 0 otherwise. Pure. */
int gro_hltcon_burn_allowed(uint8_t b1on, uint8_t b2on);

/* TIMER_LOAD counts for a backup time t [s]: ceil(t / 0.128), clamped to 0..65534. Pure. */
uint16_t gro_hltcon_timer_counts(double t);

/* One 256-ms HLTCON cycle. GRO-5.2.4.1-R1..R17, GRO-1.2.2-R2. Returns GRO_HLTCON_EINVAL (every ICNTL 0,
 * state held, counted) when a flag is not 0/1 or in is NULL; GRO_HLTCON_OK otherwise. */
int gro_hltcon_step(gro_hltcon_state_t *s, const gro_hltcon_input_t *in);

#ifdef __cplusplus
}
#endif

#endif /* GRO_HLTCON_H */
