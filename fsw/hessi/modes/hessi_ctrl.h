/*
 * hessi_ctrl.h - HESSI ACS mode control (seed Sec 5, Sec 6.6, Tables 5-1, 6-1, 7-1, 7-2, 7-4; digest H
 * Sec 2 E-TRANS): which mode runs, the Table 6-1 transitions, the ground commands ground_mode and
 * MODE_COMMAND, and the per-cycle wiring of the mode laws (hessi_law, seed Sec 6.1-6.5).
 *
 * Requirements: HESSI-5-R1..R8, HESSI-5.1-R1..R2, HESSI-5.2-R1, HESSI-5.3-R1, HESSI-5.4-R1,
 * HESSI-5.5-R1, HESSI-6.5-R1, HESSI-6.6-R1..R10, HESSI-7.2-R2, HESSI-7.3-R1, HESSI-4.4-R6 (and the
 * law requirements through hessi_law).
 * Proposals adopted: P-01 (mode numbers), P-06 (I = SF_TQR * M, +-TQR_I_MAX), P-15 (POINT_PREC2IDLE),
 * P-17 (input plausibility), P-19 (cycle order steps 4-6), P-20 (ground-command semantics); OCR-15,
 * -16, -17, -23, -24, -32, -37.
 *
 * One 8 Hz cycle (P-19): the node does steps 1-3 (inputs, sensor processing -> hessi_sense_t,
 * ground commands -> hessi_ctrl_ground_mode / hessi_ctrl_mode_command), then calls
 * hessi_ctrl_step, which does
 *   4. the autonomous Table 6-1 transitions of the current mode (suppressed while ground_mode != 0),
 *   5. on a mode change: the new mode's timers reset and hessi_law_reset (filters P-16,
 *      point_check = POINT_CHECK, spin_check = SPIN_CHECK),
 *   6. the control law of the (new) mode (hessi_law_step), then I = SF_TQR * M clipped per rod to
 *      +-TQR_I_MAX (Idle exactly 0).
 *
 * Module shape (issue 12): every number mode control uses is a Table 7-1 parameter (hessi_params_t,
 * the one validated table, passed to every call), so there is no hessi_ctrl_cfg_t; the input
 * plausibility bounds below are constants. Caller-owned hessi_ctrl_state_t (holding the laws'
 * hessi_law_state_t), hessi_ctrl_init (power-on; a reboot is a power-on), one hessi_ctrl_step per
 * cycle; the two ground commands are their own entries.
 * Units: SI throughout - T, T/s, rad, rad/s, s, A*m^2 (dipole), N*m (torque), A (current).
 * All state is in hessi_ctrl_state_t (caller owned); no statics, no heap, no I/O, no recursion.
 */
#ifndef HESSI_CTRL_H
#define HESSI_CTRL_H

#include <stdint.h>

#include "hessi_law.h"
#include "hessi_mode.h"
#include "hessi_params.h"
#include "hessi_sense.h"

#ifdef __cplusplus
extern "C" {
#endif

/* hessi_ctrl_ground_mode return codes (same values as HESSI_ACK_ACCEPTED / HESSI_ACK_NOT_ALLOWED). */
#define HESSI_CTRL_ACCEPTED 0
#define HESSI_CTRL_NOT_ALLOWED 7

/* Input plausibility bounds (P-17). */
#define HESSI_CTRL_B_MAX 1.0e-3    /* T: |B_f component| above this is not a field (sensor +-6e-5 T) */
#define HESSI_CTRL_S_MAX 1.001     /* -: |S component| above this is not a unit vector */
#define HESSI_CTRL_OMEGA_MAX 10.0  /* rad/s: |Omega_hat| above this is not a spin estimate (est. <= 2) */

typedef struct hessi_ctrl_state_s {
    uint8_t mode;            /* current mode, P-01 (Table 7-3 "mode") */
    uint8_t to_idle_flag;    /* Table 7-4: 0, 2..5 (never 1) */
    uint8_t ground_mode;     /* Table 7-2: 0 = no hold, else the held mode (P-20) */
    double t_in_mode;        /* time since the mode's first cycle: 0 during that cycle, k*h k cycles later [s] */
    double acq2norm_timer;   /* s the whole Acq->Normal condition has held continuously (OCR-37) [s] */
    double beta_below_timer; /* Prec/Spin: s the ->Normal beta condition has held continuously (D-140) [s] */
    double beta_above_timer; /* Spin: s the ->Idle (flag 5) beta condition has held continuously (D-140) [s] */
    double beta_pt;          /* pointing error acos(S_z) of the active fine sensor, raw (OCR-17) [rad];
                                0 when beta_valid = 0 */
    uint8_t beta_valid;      /* 1 if the active fine sensor's SPI = 1 this cycle */
    double beta_css;         /* acos(S_CSS,z) [rad], used only for the Prec 5-deg test under the coarse law */
    double m_cmd[3];         /* commanded dipole after the limits [A*m^2] */
    double i_cmd[3];         /* commanded rod currents after the clip [A] */
    uint32_t n_ground_rejected; /* telemetry: ground_mode commands rejected (P-20) */
    uint32_t n_transitions;     /* telemetry: mode changes (autonomous, ground, MODE_COMMAND) */
    uint32_t n_autonomous;      /* telemetry: autonomous (Table 6-1) mode changes */
    uint32_t n_mode_cmd_ignored;/* telemetry: MODE_COMMAND ignored (ground hold active, or not 1..5) */
    uint32_t n_bad_input;       /* telemetry: non-finite / implausible inputs counted (one per input per cycle) */
    uint32_t n_clip;            /* telemetry: cycles with a rod current clipped to +-TQR_I_MAX */
    hessi_law_state_t law;      /* the mode laws (seed Sec 6.1-6.5): filters, hysteresis, this cycle's values */
} hessi_ctrl_state_t;

/* Power-on (T-09): mode = MODE_COMMAND (default 1 = Acquisition, HESSI-5.1-R1), point_check =
 * POINT_CHECK, spin_check = SPIN_CHECK, to_idle_flag = 0, no ground hold, every filter reset (P-16),
 * counters zero. Seed Sec 5.1, Sec 7.1-7.2; HESSI-5.1-R1, HESSI-7.2-R2. */
void hessi_ctrl_init(hessi_ctrl_state_t *c, const hessi_params_t *p);

/* Ground command ground_mode (Table 7-2, 0-5). P-20: 0 releases the hold (mode unchanged); 1-5 is
 * accepted only on a Table 6-1 ground path - any mode -> Idle, Idle -> any mode, or the current mode
 * itself (a hold without a mode change) - and then holds that mode until released. Returns
 * HESSI_CTRL_ACCEPTED (0) or HESSI_CTRL_NOT_ALLOWED (7: nothing changed, n_ground_rejected counted).
 * A ground-commanded Idle entry sets to_idle_flag = 0; any exit from Idle sets it to 0.
 * Seed Sec 5.5, 6.6 (Table 6-1), 7.2; HESSI-5.5-R1, HESSI-6.6-R4, -R5, -R7, -R8, HESSI-7.2-R2, HESSI-7.3-R1. */
int hessi_ctrl_ground_mode(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t ground_mode);

/* MODE_COMMAND uplink (Table 7-1 row 1, already range-checked 1-5): sets the mode once
 * (HESSI-7.2-R2), with the mode-entry resets when the mode changes, on the same Table 6-1 ground
 * paths as hessi_ctrl_ground_mode (any mode -> Idle, Idle -> any mode, the current mode; sec 5.3:
 * Spin only from Idle). Not allowed while a ground hold is active ("ground_mode holds the mode until
 * it is reset to zero"), off the Table 6-1 paths, or if not 1-5: returns HESSI_CTRL_NOT_ALLOWED,
 * nothing changed, n_mode_cmd_ignored counted; else HESSI_CTRL_ACCEPTED. D-091.
 * Seed Sec 5.3, 6.6, 7.1, 7.2; HESSI-5.3-R1, HESSI-6.6-R8, HESSI-7.2-R2, HESSI-7.3-R1. */
int hessi_ctrl_mode_command(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode);

/* The check of hessi_ctrl_mode_command without its effect (for a whole-table load that changes
 * MODE_COMMAND, validated before anything is applied). HESSI_CTRL_ACCEPTED or HESSI_CTRL_NOT_ALLOWED. */
int hessi_ctrl_mode_command_allowed(const hessi_ctrl_state_t *c, uint8_t mode);

/* One 8 Hz cycle, P-19 steps 4-6 (see the file comment). s = this cycle's processed sensors,
 * sun_sensor_toggle (Table 7-2: 0 = FSS, 1 = SAS), h = cycle period [s]. Outputs m_out [A*m^2]
 * and i_out [A] (3 each, may be NULL); also in c->m_cmd / c->i_cmd. Outputs are always finite and
 * |i_out| <= TQR_I_MAX; Idle outputs exactly 0. Non-finite or implausible inputs are counted in
 * n_bad_input and treated as absent (h invalid: outputs 0, nothing else changes).
 * Seed Sec 6.1-6.6; HESSI-5-R2..R8, HESSI-6.1-R1..R3, HESSI-6.2-R1, HESSI-6.2.1-R1,
 * HESSI-6.2.2-R1..R4, HESSI-6.3-R1, HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1,
 * HESSI-6.6-R1..R9, HESSI-7.3-R1, HESSI-4.4-R6. */
void hessi_ctrl_step(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_sense_t *s,
                     uint8_t sun_sensor_toggle, double h, double m_out[3], double i_out[3]);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_CTRL_H */
