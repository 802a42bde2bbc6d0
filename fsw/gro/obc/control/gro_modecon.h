/*
 * gro_modecon.h - GRO OBC mode control (MODECON). Seed 000 Sec 5.2.4.6 (lines 6015-6530), Tables 5-6,
 * 5-7, 5-8; digest F sec 1.1 (GRO-5.2.4.6-R1..R34), 2.3-2.7, 6.1, 7; decisions D-120..D-126.
 *
 * MODECON runs every 0.256 s in every mode, first in the frame (R3). Four sources request a mode
 * (R5): the ground (ACADMDG), MODECON itself (ACADMDA: the boot request, the SRPM Sun-acquisition
 * timeout, the standby timer), SAFECON (ACADMDS) and HLTCON (ACADMDT). One cycle:
 *   1. arbitration, only while MODEX = 0 (R6): the first valid request in the order G > A > S > T wins
 *      (R7, digest F TBD-7); MODEX = it, MODEXIN = 1, PREVMODE = ACADMD (R13); every other pending
 *      request is reported CANCELLED, every request while MODEX != 0 BUSY (R15); all four cleared (R14).
 *   2. mode initiation (MODEXIN = 1): the Table 5-6 flags and mode-selected constants (R16, R32), the
 *      Table 5-8 commands (R17), the VCM bank checks (R18), SBTIMEK = 0 on SM entry (R19); modes 1, 2, 3,
 *      6, 7 complete at once (R20); modes 4, 5 start the B-side reconfiguration count SYNCK (R21, R22,
 *      R23).
 *   3. the CPE hand-over while MODEX = 4/5 (R24..R28): after SYNCK, C.FWGYR with IGF from IGY, C.FWRWX
 *      with TRWD = DW[FAILW] and C.RWON_i (SRPM with a failed wheel), C.FWSRP / C.FWSH; MODEX = 0.
 *   4. the SRPM Sun-acquisition test (R29, R30) and the standby timer (R31).
 * The validity rules (R8..R11, Table 5-7) are gro_modecon_valid(); a request outside 1..7 (including the
 * App. D modes 8 THRCOM and 9 ORBCON, which the ACE mechanises, digest F TBD-14) is refused (D-121).
 * Requests are checked when they are made (gro_modecon_request): MODECON's state only changes in its own
 * cycle, so a request valid when made is valid at the next arbitration; the caller (the executive's
 * ground-command path) gets the reason at once for its acknowledgement. Every refused, cancelled or busy
 * request is counted by reason and the last one is kept for telemetry (R15).
 *
 * Outputs (gro_modecon_state_t): ACADMD, MODEX, the Table 5-6 flags and the selected constants (kept
 * until the consumer takes them: the *INIT flags are set to the table's value on every entry, a consumer
 * clears a flag it has acted on), and per cycle `out`: the commands issued in this cycle (a bit set,
 * GRO_MC_C_*), C.RWON_i, IGF, FAILW and TRWD for the ACE. MODECON owns no actuator: the caller turns the
 * command bits into bus frames.
 *
 * Module shape (issue 12): gro_modecon_cfg_t (GRO_MODECON_CFG_DEFAULT, gro_modecon_cfg_default,
 * gro_modecon_cfg_check, validated gro_modecon_load), caller-owned gro_modecon_state_t, gro_modecon_init
 * (OFS initialisation, R4), gro_modecon_request_init (the same: a restart of mode control), one
 * gro_modecon_step per 256 ms. Modes are the seed's numbers 1..7 (0 = before the first cycle); wheel and
 * axis indices in arrays are 0-based (wheel 1 = [0]). No statics, heap or I/O.
 */
#ifndef GRO_MODECON_H
#define GRO_MODECON_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_MODECON_OK 0
#define GRO_MODECON_EINVAL (-1)

/* ACAD modes (R1) */
#define GRO_MODE_SM 1u
#define GRO_MODE_NPM 2u
#define GRO_MODE_NMM 3u
#define GRO_MODE_SRPM 4u
#define GRO_MODE_SHM 5u
#define GRO_MODE_TMM 6u
#define GRO_MODE_VCM 7u
#define GRO_MC_NMODES 7u

#define GRO_MC_CYCLE_S 0.256 /* MODECON period [s] (R3) */
#define GRO_MC_NSEL 6u       /* AECT_j .. LIMKEY_j, j = 1..6 */
#define GRO_MC_NLLT 2u       /* LCA_ij .. LHY_ij, j = 1 (TMM), 2 (VCM) */
#define GRO_MC_WHEELS 4u
#define GRO_MC_AXES 3u
#define GRO_MC_COUNT_MAX 100000000u /* limit on the cycle-count DBCs (about 296 days) */

/* Request sources in priority order (R5, R7). */
typedef enum {
    GRO_MC_SRC_G = 0, /* ground, ACADMDG */
    GRO_MC_SRC_A = 1, /* MODECON, ACADMDA */
    GRO_MC_SRC_S = 2, /* SAFECON, ACADMDS */
    GRO_MC_SRC_T = 3, /* HLTCON, ACADMDT */
    GRO_MC_NSRC = 4
} gro_mc_src_t;

/* Why a request was not honoured (R15; OBC_TLM_MODE.MODE_REJ_REASON). */
typedef enum {
    GRO_MC_RSN_OK = 0,         /* accepted (pending until the next arbitration) */
    GRO_MC_RSN_RANGE = 1,      /* requested mode outside 1..7 (App. D 8, 9 included, D-121) */
    GRO_MC_RSN_SAME = 2,       /* the current mode (R12) */
    GRO_MC_RSN_INVALID = 3,    /* Table 5-7 does not allow this source from the current mode (R8..R11) */
    GRO_MC_RSN_BUSY = 4,       /* a transition is in progress (MODEX != 0, R6) */
    GRO_MC_RSN_CANCELLED = 5,  /* a higher-priority request won the arbitration (R7) */
    GRO_MC_RSN_SUPERSEDED = 6, /* a newer request of the same source replaced it before the cycle (D-122) */
    GRO_MC_RSN_COUNT = 7
} gro_mc_reason_t;

/* Commands issued in a cycle (R17, R18, R21, R25): bits of gro_modecon_out_t.cmds. */
#define GRO_MC_C_LLTD (1u << 0)   /* disable all low-level thrusters (PE) */
#define GRO_MC_C_LLTE (1u << 1)   /* enable all low-level thrusters (PE) */
#define GRO_MC_C_HLTD (1u << 2)   /* disable all high-level thrusters (PE) */
#define GRO_MC_C_RWTZ (1u << 3)   /* zero reaction wheel torque commands (RWEA) */
#define GRO_MC_C_MGTZ (1u << 4)   /* zero magnetic torquer commands (TDE) */
#define GRO_MC_C_GHR (1u << 5)    /* gyros to high rate (IRU) */
#define GRO_MC_C_FWRWS (1u << 6)  /* firmware: the wheels are the actuators in use (ACE) */
#define GRO_MC_C_FWTHR (1u << 7)  /* firmware: the thrusters are the actuators in use (ACE) */
#define GRO_MC_C_LLTDR (1u << 8)  /* disable low-level roll thruster firing (VCM, B2ON) */
#define GRO_MC_C_LLTDP (1u << 9)  /* disable low-level pitch thruster firing (VCM, B1ON) */
#define GRO_MC_C_BSIDE (1u << 10) /* "use B-side electronics" (RECREQ on SRPM/SHM entry; unnamed in the seed) */
#define GRO_MC_C_LLTB (1u << 11)  /* "use B-side low-level thrusters" (RECREQ on SHM entry) */
#define GRO_MC_C_FWGYR (1u << 12) /* IGF valid: reset the firmware gyro flags */
#define GRO_MC_C_FWRWX (1u << 13) /* TRWD valid: reset the firmware wheel matrix */
#define GRO_MC_C_FWSRP (1u << 14) /* firmware: initiate SRPM */
#define GRO_MC_C_FWSH (1u << 15)  /* firmware: initiate SHM */
#define GRO_MC_C_RWON (1u << 16)  /* C.RWON_i for the wheels in out.rwon */

/* The mode-indexed DBCs (R16, Table 5-6 constants) and MODECON's own limits. The seed gives no value for
 * any of them (digest F sec 7 item 2); see D-123 for the defaults. */
typedef struct {
    double aect[GRO_MC_NSEL];  /* AECT_j attitude error thresholds [rad] (SAFECON)                    */
    double arct[GRO_MC_NSEL];  /* ARCT_j attitude rate thresholds [rad/s] (SAFECON)                   */
    double gcct[GRO_MC_NSEL];  /* GCCT_j gyro channel comparison thresholds [rad] (SAFECON)           */
    uint32_t sgcl[GRO_MC_NSEL];  /* SGCL_j single-axis miscompare limits [SAFECON runs]            */
    uint32_t tgcl[GRO_MC_NSEL];  /* TGCL_j two-axis miscompare limits [SAFECON runs]               */
    uint32_t thgcl[GRO_MC_NSEL]; /* THGCL_j three-axis miscompare limits [SAFECON runs]            */
    double limkey[GRO_MC_NSEL];  /* LIMKEY_j ANTCON keyhole half-width [rad]                       */
    double lca[GRO_MC_AXES][GRO_MC_NLLT]; /* LCA_ij LLTCON rate filter constant A [-]              */
    double lcb[GRO_MC_AXES][GRO_MC_NLLT]; /* LCB_ij LLTCON rate filter constant B [-]              */
    double lcc[GRO_MC_AXES][GRO_MC_NLLT]; /* LCC_ij LLTCON rate filter constant C [-]              */
    double lkp[GRO_MC_AXES][GRO_MC_NLLT]; /* LKP_ij LLTCON position gain [s] (rate-equivalent)     */
    double lkr[GRO_MC_AXES][GRO_MC_NLLT]; /* LKR_ij LLTCON rate gain [-]                           */
    double lpl[GRO_MC_AXES][GRO_MC_NLLT]; /* LPL_ij LLTCON position error limit [rad]              */
    double lhy[GRO_MC_AXES][GRO_MC_NLLT]; /* LHY_ij LLTCON hysteresis [rad/s]                      */
    uint32_t aqtal;   /* AQTAL Sun-present cycles that end an absence count [0.256 s cycles]       */
    uint32_t aqtbl;   /* AQTBL Sun-absent cycles before SRPM gives up for SHM [0.256 s cycles]     */
    uint32_t sbtimel; /* SBTIMEL standby cycles before SM asks for SRPM [0.256 s cycles]           */
    double synctm_s;  /* SYNCTM ACAD electronics resynchronisation time after a B-side switch [s]  */
} gro_modecon_cfg_t;

extern const gro_modecon_cfg_t GRO_MODECON_CFG_DEFAULT;

/* Copy GRO_MODECON_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_modecon_cfg_default(gro_modecon_cfg_t *cfg);

/* Every double finite and >= 0 except the LLTCON filter constants LCA/LCB/LCC (finite, any sign);
 * the cycle counts <= GRO_MC_COUNT_MAX; 0 <= synctm_s <= 60 s. Returns GRO_MODECON_OK / _EINVAL. */
int gro_modecon_cfg_check(const gro_modecon_cfg_t *cfg);

/* Table 5-6 on entry: flags for the functions (1 = initialise / enable; the consumer clears an *INIT flag
 * it has acted on) and the constants selected for the mode. */
typedef struct {
    uint8_t gyrinit, fltinit, maginit, wheinit, antinit, lltinit, hltinit, scminit, mominit;
    uint8_t cmdant, cmdwhe, cmdmag, cmdbkt;
    uint16_t acsint_ms;      /* ACS sample period [ms] (R32) */
    uint8_t llf[GRO_MC_AXES]; /* LLF_i low-level thruster axis controlled (R18 may clear roll/pitch) */
    uint8_t istcnt_zero;     /* 1: ISTCNT_j = 0 on this entry (STARDAT break-track counters)  */
    uint8_t stravg_zero;     /* 1: STRAVG_j = 0 on this entry (STARAVG)                        */
    uint8_t tfscan_set;      /* 1: TFSCAN_j = 1 on this entry (FHST TFOV scan)                 */
    /* selected constants and the index j they came from (0 = left unchanged since boot) */
    uint8_t sel_j;           /* j of AECT/ARCT (modes 2, 3, 6, 7)                               */
    uint8_t gc_j;            /* j of GCCT/SGCL/TGCL/THGCL (modes 2..7)                          */
    uint8_t limkey_j;        /* j of LIMKEY (modes 1..6; VCM keeps the previous one, D-124)     */
    uint8_t llt_j;           /* j of the LLTCON constants (6 TMM: 1, 7 VCM: 2)                  */
    double aect, arct, gcct, limkey;
    uint32_t sgcl, tgcl, thgcl;
    double lca[GRO_MC_AXES], lcb[GRO_MC_AXES], lcc[GRO_MC_AXES];
    double lkp[GRO_MC_AXES], lkr[GRO_MC_AXES], lpl[GRO_MC_AXES], lhy[GRO_MC_AXES];
} gro_modecon_flags_t;

/* One rejected / cancelled / busy request (R15). */
typedef struct {
    uint8_t src;    /* gro_mc_src_t */
    int32_t req;    /* requested mode as received */
    uint8_t from;   /* ACADMD when it was refused */
    uint8_t reason; /* gro_mc_reason_t */
} gro_modecon_event_t;

/* What one cycle issued (valid until the next gro_modecon_step). */
typedef struct {
    uint32_t cmds;            /* GRO_MC_C_* issued in this cycle                              */
    uint8_t entered;          /* mode initiated in this cycle (0 = none)                       */
    uint8_t rwon;             /* bit i: C.RWON_{i+1} (with GRO_MC_C_RWON)                      */
    uint8_t igf[6];           /* IGF(1..6) for the ACE (with GRO_MC_C_FWGYR, R26)               */
    uint8_t failw;            /* FAILW passed to the ACE (with GRO_MC_C_FWGYR, R25)             */
    uint8_t trwd_valid;       /* 1: trwd holds DW[FAILW] (with GRO_MC_C_FWRWX, R27)             */
    double trwd[GRO_MC_WHEELS][GRO_MC_AXES]; /* TRWD(j, k): wheel j, axis k                      */
} gro_modecon_out_t;

/* The inputs of a cycle that MODECON does not own. */
typedef struct {
    uint8_t sunprs;      /* SUNPRS from FSSPROC (0/1) */
    uint8_t b1on, b2on;  /* OAT bank 1 (pitch), bank 2 (roll) on-flags (App. D) */
    int32_t failw;       /* FAILW 0..4 (ground / SAFECON) */
    int8_t igy[GRO_MC_AXES]; /* IGY_i: 0 channel A, 1 channel B, -1 derived rate */
    /* DW[FAILW][wheel][axis], FAILW 0..4: the wheel distribution matrices (WHECON's DBC); NULL = none
     * loaded: a TRWD hand-over is then sent without the matrix (trwd_valid = 0, counted). */
    const double (*dw)[GRO_MC_WHEELS][GRO_MC_AXES];
} gro_modecon_input_t;

typedef struct {
    gro_modecon_cfg_t cfg;
    /* R4 state */
    uint8_t acadmd;   /* ACADMD current mode, 0 before the first cycle */
    uint8_t modex;    /* MODEX transition in progress (0 none) */
    uint8_t modexin;  /* MODEXIN (only within a cycle) */
    uint8_t prevmode; /* PREVMODE */
    int32_t req[GRO_MC_NSRC]; /* ACADMDG, ACADMDA, ACADMDS, ACADMDT pending (0 none) */
    uint8_t recreq;   /* RECREQ (SAFECON sets it with gro_modecon_set_recreq; MODECON sets and clears it) */
    int32_t synck;    /* SYNCK [cycles] */
    uint32_t aqtak, aqtbk, sbtimek; /* AQTAK, AQTBK, SBTIMEK [cycles] */
    gro_modecon_flags_t f; /* Table 5-6 outputs */
    gro_modecon_out_t out; /* this cycle's commands */
    /* R15 reporting */
    uint32_t n_rejected;   /* RANGE + SAME + INVALID + BUSY */
    uint32_t n_cancelled;  /* CANCELLED + SUPERSEDED */
    uint32_t n_reason[GRO_MC_RSN_COUNT];
    uint32_t n_events;     /* every refused / cancelled request (telemetry event counter) */
    gro_modecon_event_t last; /* the last one */
    uint32_t n_entries[GRO_MC_NMODES + 1u]; /* mode initiations per mode */
    uint32_t n_cycles;
    uint32_t n_no_dw;      /* TRWD hand-overs without a DW matrix */
    uint32_t n_rejected_loads;
} gro_modecon_state_t;

/* Table 5-7 (R8..R11, D-120): 1 if source `src` may request mode `to` from mode `from` (0..7). Pure. */
int gro_modecon_valid(gro_mc_src_t src, int32_t to, uint8_t from);

/* OFS initialisation (R4): default DBCs, ACADMD = 0, MODEX = 0, RECREQ = 0, ACADMDA = 1 (the first cycle
 * enters SM), counters 0. */
void gro_modecon_init(gro_modecon_state_t *s);

/* The same as gro_modecon_init but keeps the loaded DBCs: mode control restarts through SM. */
void gro_modecon_request_init(gro_modecon_state_t *s);

/* Validated whole-table load; refused entirely (counted, state unchanged) on any error. */
int gro_modecon_load(gro_modecon_state_t *s, const gro_modecon_cfg_t *cfg);

/* Why a request of `src` for mode `req` would be refused now (GRO_MC_RSN_OK if it would be taken). Pure. */
gro_mc_reason_t gro_modecon_check(const gro_modecon_state_t *s, gro_mc_src_t src, int32_t req);

/* A mode request (ACADMDG/A/S/T = req). Checked at once (gro_modecon_check): a refused one is counted,
 * reported and not stored; an accepted one is pending until the next cycle and replaces (SUPERSEDED) an
 * earlier pending one of the same source. Returns the reason (GRO_MC_RSN_OK = pending). */
gro_mc_reason_t gro_modecon_request(gro_modecon_state_t *s, gro_mc_src_t src, int32_t req);

/* RECREQ = 1 (SAFECON's B-side reconfiguration request, GRO-5.2.4.7-R5). */
void gro_modecon_set_recreq(gro_modecon_state_t *s);

/* One 0.256-s cycle (R3..R31). in NULL: no Sun, banks off, FAILW 0, IGY 0, no DW. */
void gro_modecon_step(gro_modecon_state_t *s, const gro_modecon_input_t *in);

#ifdef __cplusplus
}
#endif

#endif /* GRO_MODECON_H */
