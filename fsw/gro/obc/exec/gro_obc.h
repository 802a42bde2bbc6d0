/*
 * gro_obc.h - the GRO onboard-computer (OBC) flight node on the GRO bus (issue 5).
 *
 * Seed 000 Sec 5.1 (OBC model requirements), 5.2.1 (sensor processing), 5.2.2 (observatory
 * support), App. C, App. D; digests C and F. Bus: fsw/icd/gro.dbc (D-048, D-059).
 *
 * One state struct (gro_obc_t) holds the whole node: the App. D command variables, every
 * function's state, the latest sensor frames, the executive and the transmit queue. No heap, no
 * clock: time is the STEP tick count and the SCLK frame.
 *
 * Executive (D-059):
 *  - The minor frame is the 128 ms bus tick. On STEP(k) the node runs, in Table 5-5 row order, every
 *    function due in frame k for the current ACAD mode (gro_sched.h), each followed by the telemetry
 *    rows the telemetry schedule puts in its slot (gro_sched.h: period and offset per frame group),
 *    then DONE_OBC(k).
 *  - Sensor frames received before STEP(k) are the tick-k samples. IRU_A + IRU_B form one
 *    sample set per tick (GYROD sees 2 sets per 256 ms cycle plus the last of the previous one).
 *  - Mode control (issue 14, gro_modecon, D-120..D-127): MODECON runs first in every 256 ms cycle. The
 *    node enters Standby (mode 1) at its first cycle. A ground mode command (STAND .. VELCON, MODE) is a
 *    request ACADMDG checked against Table 5-7 when it arrives: a refused one is acknowledged
 *    NOT_ALLOWED (value in effect = the request still pending, or 0) and counted by MODECON; an accepted
 *    one takes effect in the next MODECON cycle. On every mode entry the Table 5-6 flags reach the
 *    functions that exist (GYRINIT, FLTINIT, MOMINIT, ISTCNT/STRAVG, TFSCAN, WHEINIT, MAGINIT, CMDWHE,
 *    CMDMAG); the others (ANTINIT, LLTINIT, HLTINIT, SCMINIT, CMDANT, LLF, the selected constants) wait
 *    in obc->mc.f for their control laws. The Table 5-8 commands go on the bus as actuator/PE frames
 *    (OBC_ACT, OBC_OAT, OBC_RW, OBC_MTA), OBC_HW_CMD (C.GHR, C.RWON_i) and OBC_ACE_MODE (C.FWRWS/
 *    C.FWTHR as ILATCH, the SRPM/SHM hand-over with IGF, FAILW, TRWD); OBC_TLM_MODE reports MODECON.
 *    In SRPM and SHM the OBC commands no actuator (gro_obc_commands_actuators).
 *  - Attitude determination (issue 6, D-069): KININT propagates EPA from the attitude the ground
 *    loads with Q1..Q4 (DINIT) with the compensated gyro increments. Every 32.768 s ATTEST
 *    (gro_attest: save, propagation, the two-pass update) runs with gro_attmeas, which owns the
 *    sensor selection, calls STARDAT, corrects the FHST data, identifies the star against the
 *    onboard catalogue (or compensates the FSS) and hands the two scalar measurements to the
 *    filter. The next KININT applies SE1..3 to EPA and SE4..6 to THETB, which GYROCOMP uses from
 *    then on. ATTERR computes E against the commanded attitude D (DCMD1..4) with QOA every 512 ms.
 *  - Wheel and magnetic control (issue 14, gro_obc_wheels.c, D-143): WHECON and MAGCON every 512 ms with
 *    ATTERR's E, the gyro rates, TACPRO's HW, MAGPROC's BE and FAILW; OBC_RW / OBC_MTA when CMDWHE / CMDMAG
 *    and the OBC owns the actuators; the NPM / NMM WHECON tables on entry; control-law DBC patches (D-146).
 *  - Not implemented yet (later issues): the thruster laws, SAFECON, ANTCON.
 */
#ifndef GRO_OBC_H
#define GRO_OBC_H

#include <stdbool.h>
#include <stdint.h>

#include "fsw_can.h"
#include "gro_attest.h"
#include "gro_atterr.h"
#include "gro_attmeas.h"
#include "gro_cmd.h"
#include "gro_ephem.h"
#include "gro_fssproc.h"
#include "gro_gyro.h"
#include "gro_kinint.h"
#include "gro_lltcon.h"
#include "gro_magcon.h"
#include "gro_magproc.h"
#include "gro_modecon.h"
#include "gro_occult.h"
#include "gro_orient.h"
#include "gro_staravg.h"
#include "gro_stardat.h"
#include "gro_tacpro.h"
#include "gro_thrustr.h"
#include "gro_whecon.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_OBC_TXQ_LEN 64u
#define GRO_OBC_ATT_RL 5.876107630e-10 /* (5 arcsec)^2 [rad^2], FHST average near the FOV centre (D-069) */
#define GRO_OBC_ATT_RU 5.876107630e-10 /* (5 arcsec)^2 [rad^2], outer zone = RL: 10" 1 sigma over the whole FOV (D-087) */

/* Generic DBC patch item ids (DBCSEL) owned by ATTEST (D-070); DBCPATCH carries the value in the item's unit. */
#define GRO_OBC_PATCH_CI 601      /* CI = 1/c [s/km] */
#define GRO_OBC_PATCH_RSN 602     /* RSN = 1 / mean Earth-Sun distance [1/km] */
#define GRO_OBC_PATCH_XPC_LO 603  /* FSS tan alpha limits [-] */
#define GRO_OBC_PATCH_XPC_HI 604
#define GRO_OBC_PATCH_YPC_LO 605  /* FSS tan beta limits [-] */
#define GRO_OBC_PATCH_YPC_HI 606
#define GRO_OBC_PATCH_NCAMAX 607  /* catalogue entries used, 1..GRO_STAR_TABLE_N */
#define GRO_OBC_PATCH_TFMOD 608   /* OBC clock modulus [s], 0 = no wrap */
#define GRO_OBC_PATCH_MAXFOV 611  /* 611, 612: MAXFOV_1,2 (1..5) */
#define GRO_OBC_PATCH_NFOVO 613   /* 613, 614: NFOVO_1,2 (1..MAXFOV) */
#define GRO_OBC_PATCH_OVRFOV 615  /* 615, 616: OVRFOV_1,2 (0/1) */
#define GRO_OBC_PATCH_TFSCAN 617  /* 617, 618: TFSCAN_1,2 (0/1) */
#define GRO_OBC_PATCH_HRFOV 621   /* 621..630: HRFOV(i, j), id = 621 + 5 (i - 1) + (j - 1), KST counts */
#define GRO_OBC_PATCH_VRFOV 631   /* 631..640: VRFOV(i, j) */
/* Control-law DBC patch items (D-146), applied when the DBCPATCH command arrives through the validated load of
 * the owning table; a value that makes the table invalid is refused (CMD_ACK OUT_OF_RANGE, the value in effect),
 * counted in n_ctl_patch_rejected, nothing changed. WHECON items id = base + k, k: 0..2 WKP_X..Z [ft lbf/rad],
 * 3..5 WKR [ft lbf/(rad/s)], 6..8 WKI [ft lbf/(rad s)], 9..11 TL [ft lbf], 12..15 WTL_1..4 [ft lbf]. */
#define GRO_OBC_PATCH_WHE_NPM 701 /* 701..716: the NPM WHECON table (active in NPM and the other modes) */
#define GRO_OBC_PATCH_WHE_NMM 751 /* 751..766: the NMM WHECON table */
#define GRO_OBC_PATCH_WHE_N 16
#define GRO_OBC_PATCH_MAG_KM 781  /* 781..783: MAGCON KM_1..3 [1/(s G T)] */
#define GRO_OBC_PATCH_MAG_KMD 784 /* MAGCON KMD [counts], an integer 1..2047 */
#define GRO_STEP_FLAG_STOP 0x01u

/* WHECON tables the OBC keeps (D-102, D-143): NPM (hold, the module default) and NMM (slew). */
#define GRO_OBC_WHE_TAB_NPM 0u
#define GRO_OBC_WHE_TAB_NMM 1u
#define GRO_OBC_WHE_TABS 2u

/* Bus and executive error counters (telemetry OBC_TLM_ERR1). */
typedef struct {
    uint32_t unknown_id;   /* frame id not in gro.dbc or not for the OBC */
    uint32_t bad_dlc;      /* known id, wrong length */
    uint32_t step_repeat;  /* STEP(k) with k <= the last one */
    uint32_t step_skip;    /* ticks missing between two STEPs */
    uint32_t iru_partial;  /* tick with only one of IRU_A / IRU_B */
    uint32_t bad_flags;    /* sensor frame with a flag outside 0/1 */
    uint32_t sclk_invalid; /* SCLK frames with SCLK_VALID = 0 */
    uint32_t eph_load_rejected; /* element sets refused by gro_ephem_load */
    uint32_t att_load_rejected; /* ATTEST DBC loads refused (ATTLOAD, VG/VR, AEOFF, ST, DBC patches) */
    uint32_t dbc_patch_unknown; /* DBCPATCH for an item id no module owns */
    uint32_t tlm_rows_bad;      /* telemetry schedule rows refused by the init check (never sent) */
} gro_obc_err_t;

typedef struct {
    /* App. D variables and the command decoder (gro_cmd.h) */
    gro_cmd_vars_t v;
    gro_cmd_t cmd;
    uint32_t cmd_ack_sent; /* cmd.ack_count value last acknowledged on the bus */

    /* functions */
    gro_gyro_state_t gyro;
    gro_kinint_state_t kin;
    gro_tacpro_state_t tach;
    gro_magproc_state_t mag;
    gro_fss_state_t fss;
    gro_stardat_state_t stardat;
    gro_staravg_state_t staravg;
    gro_ephem_state_t ephem;
    gro_orient_state_t orient;
    gro_occult_state_t occult;
    gro_attest_state_t att;     /* ATTEST filter core */
    gro_attmeas_state_t attm;   /* ATTEST measurement processing (owns sensor selection, D-069) */
    gro_attmeas_meas_t attm_out; /* the last cycle's measurement (telemetry) */
    gro_atterr_state_t aerr;
    uint8_t att_ran;            /* 1 = ATTEST ran its measurement processing in this frame */
    uint8_t att_init;           /* 1 = A-1 ran in the last ATTEST cycle */
    uint8_t thetb_updated;      /* an ATTEST update reached THETB since the last THETB frame */

    /* latest bus inputs */
    gro_iru_sample_t iru;
    uint8_t iru_have_a, iru_have_b;
    gro_tach_input_t tach_in;
    gro_mag_input_t mag_in;
    gro_fss_input_t fss_in;
    gro_staravg_input_t fhst_in[GRO_STARAVG_UNITS];
    double sclk_s;      /* SCLK: TCON seconds since 1957-09-01 0h UT */
    uint8_t sclk_valid;

    /* observatory support inputs */
    double epa[4]; /* attitude estimate GCI -> ACAD body, Q1..Q3 vector, Q4 scalar (KININT's EPA) */
    double qoa[4]; /* ACAD -> observatory misalignment quaternion (DBC) */

    /* STARDAT when ATTEST does not call it (AEOFF, no attitude): the FHST longest without a pass */
    uint8_t stardat_last;
    uint8_t los_fresh; /* 1 = STARDAT computed a line of sight in this frame (OBC_TLM_LOS valid) */

    /* command-variable values last pushed into the functions (changes are applied once) */
    gro_cmd_vars_t applied;

    /* mode control (MODECON) and the drive-electronics levels its commands set (Table 5-8) */
    gro_modecon_state_t mc;
    uint8_t pe_llt_en;       /* C.LLTE = 1 / C.LLTD = 0: OBC_ACT LLT_EN */
    uint8_t pe_roll_dis;     /* C.LLTDR: OBC_ACT ROLL_DIS (cleared by C.LLTE / C.LLTD) */
    uint8_t pe_pitch_dis;    /* C.LLTDP: OBC_ACT PITCH_DIS */
    uint8_t pe_b_side;       /* "use B-side low-level thrusters": OBC_ACT B_SIDE_SET */
    uint8_t mta_tde_side;    /* OBC_MTA TDE side in use (0 = A) */
    uint8_t seq_act, seq_oat, seq_mta, seq_hw, seq_ace_mode; /* frame sequence counters */

    /* thruster laws (issue 14, gro_obc_thrust.c, D-150..D-153): THRUSTR's DTCP is ATTERR's command in modes
     * 6 and 7; LLTCON's command goes out as OBC_ACT in the same cycle */
    gro_thrustr_state_t thr;
    gro_lltcon_state_t llt;
    uint32_t n_llt_act_sent; /* OBC_ACT frames carrying an LLTCON command */
    /* wheel and magnetic control (gro_obc_wheels.c; D-143) */
    gro_whecon_state_t whe;
    gro_magcon_state_t magc;
    gro_whecon_cfg_t whe_tab[GRO_OBC_WHE_TABS]; /* stored WHECON tables (NPM, NMM), loaded on entry */
    uint8_t whe_tab_active;  /* GRO_OBC_WHE_TAB_* last loaded into whe */
    uint8_t rw_sending;      /* 1 = the last WHECON cycle sent an OBC_RW frame */
    uint8_t mta_sending;     /* 1 = the last MAGCON cycle sent an OBC_MTA frame */
    uint32_t n_rw_frames, n_mta_frames; /* OBC_RW / OBC_MTA frames sent by the laws */
    uint32_t n_ctl_patch_rejected;      /* control-law DBC patches refused (D-146) */

    /* executive */
    uint8_t acadmd;          /* ACAD mode: 0 pre-init, 1 SM .. 7 VCM (= mc.acadmd after each MODECON cycle) */
    uint32_t frame;          /* minor frame (= STEP tick) being run */
    bool have_tick;
    uint32_t last_tick;
    uint16_t rx_frames_tick; /* frames received since the last DONE */
    uint8_t fhst_cmd_seq[2];
    uint8_t cbt_ground_prev[2]; /* CBT(i) as last seen: a ground C<i>BREAK pulses on the rising edge */
    uint32_t tlm_rows_ok;    /* bit t: telemetry schedule row t passed the init check (gro_sched.h) */

    gro_obc_err_t err;

    /* transmit queue */
    fsw_can_frame_t txq[GRO_OBC_TXQ_LEN];
    uint32_t tx_head, tx_count, tx_dropped;
} gro_obc_t;

/* Power-on initialisation: App. D defaults, every function's default DBCs, mode 0. */
void gro_obc_init(gro_obc_t *obc);

/* 1 while the OBC owns the actuators: not in SRPM or SHM, where the CPE firmware controls the spacecraft
 * (GRO-5.2.4.6-R1, R23); the control laws must not send actuator frames when this is 0. */
int gro_obc_commands_actuators(const gro_obc_t *obc);

/* fsw_node_ops_t entry points (lockstep: STEP -> outputs + telemetry + DONE_OBC). */
void gro_obc_rx(void *node, const fsw_can_frame_t *frame);
int gro_obc_tx_pop(void *node, fsw_can_frame_t *out);

extern const fsw_node_ops_t GRO_OBC_OPS;

#ifdef __cplusplus
}
#endif

#endif /* GRO_OBC_H */
