/*
 * hessi_ctrl.h - HESSI ACS mode control and mode control laws (seed Sec 5, Sec 6.1-6.6,
 * Tables 5-1, 6-1, 7-1, 7-4; digest H Sec 2 E-ACQ, E-PREC-C, E-PREC-F, E-SPINM, E-NORM-P, E-NORM-S,
 * E-IDLE, E-TRANS).
 *
 * Requirements: HESSI-5-R1..R8, HESSI-5.1-R1..R2, HESSI-5.2-R1, HESSI-5.3-R1, HESSI-5.4-R1,
 * HESSI-5.5-R1, HESSI-6.1-R1..R3 (through hessi_acq), HESSI-6.2-R1, HESSI-6.2.1-R1,
 * HESSI-6.2.2-R1..R4, HESSI-6.3-R1, HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1,
 * HESSI-6.6-R1..R10, HESSI-7.2-R2, HESSI-7.3-R1, HESSI-4.4-R6.
 * Proposals adopted: P-01 (mode numbers), P-12 (saturation), P-15 (POINT_PREC2IDLE), P-16 (filter
 * initialisation), P-17 (numeric guards), P-18 (SPIN_CTRL_ECLIPSE_ONLY), P-19 (cycle order steps
 * 4-6), P-20 (ground-command semantics); OCR-02, -03, -04, -15, -16, -21, -23, -25, -29, -31, -32, -37.
 *
 * One 8 Hz cycle (P-19): the node does steps 1-3 (inputs, sensor processing -> hessi_sense_t,
 * ground commands -> hessi_ctrl_ground_mode / hessi_ctrl_mode_command), then calls
 * hessi_ctrl_step, which does
 *   4. the autonomous Table 6-1 transitions of the current mode (suppressed while ground_mode != 0),
 *   5. on a mode change: the new mode's timers and filters reset (P-16), point_check = POINT_CHECK,
 *      spin_check = SPIN_CHECK,
 *   6. the control law of the (new) mode, then I = SF_TQR * M clipped per rod to +-TQR_I_MAX.
 *
 * Units: SI throughout - T, T/s, rad, rad/s, s, A*m^2 (dipole), N*m (torque), A (current).
 * All state is in hessi_ctrl_state_t (caller owned); no statics, no heap, no I/O, no recursion.
 */
#ifndef HESSI_CTRL_H
#define HESSI_CTRL_H

#include <stdint.h>

#include "hessi_acq.h"
#include "hessi_filt.h"
#include "hessi_params.h"
#include "hessi_sense.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Mode numbers, P-01 / D-010 (same values as hessi_mode_t in hessi_acs.h). */
#define HESSI_CTRL_MODE_NONE 0u
#define HESSI_CTRL_MODE_ACQ 1u    /* Acquisition (seed Sec 5.1, 6.1) */
#define HESSI_CTRL_MODE_PREC 2u   /* Precession  (seed Sec 5.2, 6.2) */
#define HESSI_CTRL_MODE_SPIN 3u   /* Spin        (seed Sec 5.3, 6.3) */
#define HESSI_CTRL_MODE_NORMAL 4u /* Normal      (seed Sec 5.4, 6.4) */
#define HESSI_CTRL_MODE_IDLE 5u   /* Idle        (seed Sec 5.5, 6.5) */

/* hessi_ctrl_ground_mode return codes (same values as HESSI_ACK_ACCEPTED / HESSI_ACK_NOT_ALLOWED). */
#define HESSI_CTRL_ACCEPTED 0
#define HESSI_CTRL_NOT_ALLOWED 7

/* fine_source values: the Sun sensor that drives the law this cycle. */
#define HESSI_CTRL_SRC_NONE 0u
#define HESSI_CTRL_SRC_FSS 1u
#define HESSI_CTRL_SRC_SAS 2u
#define HESSI_CTRL_SRC_CSS 3u /* coarse law (Precession only) */

/* Numeric guards (P-17) and input plausibility bounds. */
#define HESSI_CTRL_B2_MIN 1.0e-14  /* T^2: B_xf^2 + B_yf^2 below this -> no Mz, no (Mx, My) (P-17) */
#define HESSI_CTRL_S2_MIN 1.0e-18  /* -: S_xf^2 + S_yf^2 below this -> theta = pi/2, w = 1 (P-17) */
#define HESSI_CTRL_B_MAX 1.0e-3    /* T: |B_f component| above this is not a field (sensor +-6e-5 T) */
#define HESSI_CTRL_S_MAX 1.001     /* -: |S component| above this is not a unit vector */
#define HESSI_CTRL_OMEGA_MAX 10.0  /* rad/s: |Omega_hat| above this is not a spin estimate (est. <= 2) */

/* Spin-mode Sun-hold gate (D-042, deviation from E-SPINM; see hessi_ctrl_spin_gate). */
#define HESSI_CTRL_SPIN_GATE_BETA 0.0175    /* rad (1.0 deg): beta above which (Mx, My) may not push away */
#define HESSI_CTRL_SPIN_GATE_OMEGA_ECL 0.3  /* rad/s: below this Omega_hat no spin torque in eclipse */

/* Fine precession / nutation chain of seed Sec 6.2.2 / 6.4.1 (E-PREC-F, E-NORM-P): filter states
 * and this cycle's intermediate values (telemetry). Re-initialised (P-16) on mode entry, on SPI 0->1
 * and on an FSS<->SAS switch, at the steady state of a pure spin at Omega_hat through the first
 * sample (equal to the literal P-16 start when Omega_hat = 0). */
typedef struct {
    hessi_lp_state_t lp_s[2];   /* a_f_high low-pass on S_x, S_y (HESSI-6.2.2-R1) */
    hessi_d_state_t d_s[2];     /* BDF2 on S_xf, S_yf (HESSI-6.2.2-R1) */
    hessi_lp_state_t lp_w[2];   /* a_f_low low-pass on omega_x, omega_y (HESSI-6.2.2-R2) */
    hessi_lp_state_t lp_gamma;  /* a_f_low low-pass on gamma, Normal only (HESSI-6.4.1-R2) */
    double s_in[2];       /* S_x, S_y fed to the chain this cycle (bias removed in Normal) [-] */
    double s_f[2];        /* S_xf, S_yf [-] */
    double s_dot[2];      /* dS_xf/dt, dS_yf/dt [1/s] */
    double w_raw[2];      /* omega_x, omega_y before the a_f_low filter [rad/s] */
    double theta;         /* angle between (B_xf, B_yf) and (S_xf, S_yf), 0..pi [rad] */
    double deweight;      /* w(theta), 0..1 [-] */
    double mz_unsat;      /* w * (B_xf tau_y - B_yf tau_x)/(B_xf^2 + B_yf^2) before the limit [A*m^2] */
    uint8_t src;          /* sensor that fed the chain last: 0 = none (next run re-initialises), 1 FSS, 2 SAS */
    uint8_t stepped;      /* 1 if the chain has run in the current cycle */
    uint32_t n_resets;    /* telemetry: chain re-initialisations (mode entry, SPI 0->1, FSS<->SAS), P-16 */
} hessi_fine_state_t;

/* Coarse precession B-dot_z filter of seed Sec 6.2.1 (E-PREC-C): BDF2 then a_f_low low-pass. */
typedef struct {
    hessi_d_state_t d_bz;       /* BDF2 on B_zf */
    hessi_lp_state_t lp_bz;     /* a_f_low low-pass (unity DC gain, OCR-02) */
    double bdot_zf;       /* filtered dB_z/dt [T/s] */
} hessi_coarse_state_t;

typedef struct hessi_ctrl_state_s {
    uint8_t mode;            /* current mode, P-01 (Table 7-3 "mode") */
    uint8_t to_idle_flag;    /* Table 7-4: 0, 2..5 (never 1) */
    uint8_t ground_mode;     /* Table 7-2: 0 = no hold, else the held mode (P-20) */
    double t_in_mode;        /* time since the mode's first cycle: 0 during that cycle, k*h k cycles later [s] */
    double acq2norm_timer;   /* s the whole Acq->Normal condition has held continuously (OCR-37) [s] */
    uint8_t point_check;     /* Normal pointing hysteresis state (HESSI-6.4.1-R3) */
    uint8_t spin_check;      /* Normal spin hysteresis state (HESSI-6.4.2-R1) */
    double w_f[2];           /* transverse-rate estimate omega_xf, omega_yf = Table 7-3 wx, wy (OCR-29);
                                0 when the fine chain did not run this cycle [rad/s] */
    double gamma;            /* gamma = acos(S_z) of the fine chain input (biased in Normal) [rad] */
    double gamma_f;          /* filtered gamma, Normal only (HESSI-6.4.1-R2) [rad] */
    double beta_pt;          /* pointing error acos(S_z) of the active fine sensor, raw (OCR-17) [rad];
                                0 when beta_valid = 0 */
    uint8_t beta_valid;      /* 1 if the active fine sensor's SPI = 1 this cycle */
    double beta_css;         /* acos(S_CSS,z) [rad], used only for the Prec 5-deg test under the coarse law */
    double tau[2];           /* desired transverse torque tau_x, tau_y (OCR-03) [N*m] */
    double m_cmd[3];         /* commanded dipole after the limits [A*m^2] */
    double i_cmd[3];         /* commanded rod currents after the clip [A] */
    uint8_t fine_source;     /* 0 none, 1 FSS, 2 SAS, 3 CSS coarse */
    uint8_t point_on;        /* 1 if the Normal pointing control is on this cycle */
    uint8_t spin_on;         /* 1 if the Spin/Normal spin control commanded (Mx, My) this cycle */
    uint8_t reboot_hold;     /* 1 if Acquisition held the dipole at 0 this cycle (D-041) */
    uint32_t n_ground_rejected; /* telemetry: ground_mode commands rejected (P-20) */
    uint32_t n_transitions;     /* telemetry: mode changes (autonomous, ground, MODE_COMMAND) */
    uint32_t n_autonomous;      /* telemetry: autonomous (Table 6-1) mode changes */
    uint32_t n_mode_cmd_ignored;/* telemetry: MODE_COMMAND ignored (ground hold active, or not 1..5) */
    uint32_t n_bad_input;       /* telemetry: non-finite / implausible inputs counted (one per input per cycle) */
    uint32_t n_clip;            /* telemetry: cycles with a rod current clipped to +-TQR_I_MAX */
    hessi_acq_state_t acq;      /* Acquisition law state (seed Sec 6.1) */
    hessi_fine_state_t fine;    /* fine precession / nutation chain (seed Sec 6.2.2, 6.4.1) */
    hessi_coarse_state_t coarse;/* coarse precession B-dot_z (seed Sec 6.2.1) */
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
 * (HESSI-7.2-R2), with the mode-entry resets when the mode changes. Ignored (counted) while a
 * ground hold is active ("ground_mode holds the mode until it is reset to zero") or if not 1-5.
 * Seed Sec 7.1, 7.2; HESSI-7.2-R2, HESSI-7.3-R1. */
void hessi_ctrl_mode_command(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode);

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

/* ---- pure helpers (exposed for unit tests; used by hessi_ctrl_step) ---- */

/* Dipole de-weighting of seed Sec 6.2.2: w = 2*theta/pi for 0 <= theta <= pi/2, else 2 - 2*theta/pi.
 * theta [rad] is clamped to [0, pi]; non-finite -> 0. HESSI-6.2.2-R4. */
double hessi_ctrl_deweight(double theta);

/* Fine-law Mz of seed Sec 6.2.2 step 4: theta from (bxf, byf) and (sxf, syf), w = deweight(theta),
 * Mz = w*(bxf*tau_y - byf*tau_x)/(bxf^2 + byf^2) limited to +-m_lim. Guards P-17: b2 < B2_MIN -> 0;
 * s2 < S2_MIN -> theta = pi/2. theta_out, w_out, mz_unsat_out may be NULL. Units: B [T], S [-],
 * tau [N*m], m_lim [A*m^2], Mz [A*m^2]. HESSI-6.2.2-R4, HESSI-6.4.1-R4, P-12, P-17. */
double hessi_ctrl_fine_mz(const double bf[3], const double s_f[2], const double tau[2], double m_lim,
                          double *theta_out, double *w_out, double *mz_unsat_out);

/* Coarse-law Mz of seed Sec 6.2.1: Mz = -k_A*bdot_zf + k_P_CSS*sign(B_xf*S_y - B_yf*S_x), limited to
 * +-TQR_SAT_HIGH; sign(0) = 0. bdot_zf [T/s], bf [T], s = S_CSS [-], Mz [A*m^2]. HESSI-6.2.1-R1. */
double hessi_ctrl_coarse_mz(const hessi_params_t *p, double bdot_zf, const double bf[3], const double s[3]);

/* Spin law of seed Sec 6.3 (minimum-norm T_z): Mx = k_S*dOmega*B_yf/b2, My = -k_S*dOmega*B_xf/b2,
 * (Mx, My) scaled jointly to |(Mx, My)| <= m_lim (P-12). b2 < B2_MIN -> (0, 0) (P-17).
 * d_omega = Omega_S - Omega_hat [rad/s], k_S [N*m*s], m_lim [A*m^2]. HESSI-6.3-R1, HESSI-6.4.2-R1. */
void hessi_ctrl_spin_mxy(double k_s, double d_omega, const double bf[3], double m_lim, double mxy[2]);

/* Spin-mode Sun-hold gate (D-042, a deviation from E-SPINM): returns 1 if the (Mx, My) spin dipole is
 * withheld this cycle. Any dipole gives T.B = 0, so the spin torque T_z comes with the transverse torque
 * -T_z*B_zf*B_perp/b2 (the digest's "side effect"), which the Z rod (torque along z x B_perp) cannot
 * oppose. Withheld when (a) the Sun is measured (sun_valid), beta >= the gate and that torque has a
 * component away from the Sun, d_omega*B_zf*(B_perp . S_perp) > 0; the gate is
 * HESSI_CTRL_SPIN_GATE_BETA, or POINT_SPIN2NORM/2 within 2*DRATE_SPIN2NORM of Omega_S (the band is
 * entered with beta < POINT_SPIN2NORM); (b) the Sun is not measured and Omega_hat <
 * HESSI_CTRL_SPIN_GATE_OMEGA_ECL or |d_omega| < 2*DRATE_SPIN2NORM. d_omega = Omega_S - Omega_hat
 * [rad/s], omega_hat [rad/s], B [T], S [-], beta [rad]. HESSI-5.3-R1, HESSI-6.3-R1. */
uint8_t hessi_ctrl_spin_gate(const hessi_params_t *p, double d_omega, double omega_hat, const double bf[3],
                             uint8_t sun_valid, const double s[3], double beta);

/* Pointing hysteresis of seed Sec 6.4.1: on if gamma_f >= POINT_HIGH or (gamma_f >= POINT_LOW and
 * *point_check = 1); sets *point_check = on. gamma_f [rad]. Returns on (0/1). HESSI-6.4.1-R3. */
uint8_t hessi_ctrl_point_hysteresis(const hessi_params_t *p, double gamma_f, uint8_t *point_check);

/* Spin hysteresis of seed Sec 6.4.2: on if |dOmega| >= DELTA_SPIN_HIGH or (|dOmega| >= DELTA_SPIN_LOW
 * and *spin_check = 1); sets *spin_check = on. d_omega [rad/s]. Returns on (0/1). HESSI-6.4.2-R1. */
uint8_t hessi_ctrl_spin_hysteresis(const hessi_params_t *p, double d_omega, uint8_t *spin_check);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_CTRL_H */
