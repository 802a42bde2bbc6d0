/*
 * hessi_law.h - HESSI ACS mode control laws of seed Sec 6.1-6.5 (digest H E-ACQ, E-PREC-C, E-PREC-F,
 * E-SPINM, E-NORM-P, E-NORM-S, E-IDLE): the law of each mode, P-19 step 6.
 *
 * Requirements: HESSI-5-R2..R8, HESSI-6.1-R1..R3 (through hessi_acq), HESSI-6.2-R1, HESSI-6.2.1-R1,
 * HESSI-6.2.2-R1..R4, HESSI-6.3-R1, HESSI-6.4-R1, HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1,
 * HESSI-4.4-R6. Proposals adopted: P-12 (saturation), P-16 (filter initialisation), P-17 (numeric
 * guards), P-18 (SPIN_CTRL_ECLIPSE_ONLY); OCR-02, -03, -04, -21, -23, -25, -29, -31; DEVIATIONS D-041
 * (Acquisition reboot hold), D-042 (Spin-mode Sun-hold gate).
 *
 * The mode logic that picks the mode (Table 6-1, ground commands) is hessi_ctrl (seed Sec 5, 6.6);
 * hessi_ctrl builds this cycle's validated inputs (hessi_law_in_t) and calls, per 8 Hz cycle (P-19):
 *   hessi_law_begin_cycle  - the fine chain has not run yet; in Normal it runs now, so that the
 *                            Table 6-1 test sees this cycle's gamma_f (OCR-23),
 *   hessi_law_reset        - on a mode change (P-19 step 5: filters and hysteresis states reset),
 *   hessi_law_step         - the law of the (new) mode -> dipole M [A*m^2] (P-19 step 6).
 *
 *   Acquisition (6.1)  hessi_acq: modified B-dot, |M| <= M_high; D-041 reboot hold
 *   Precession (6.2)   Mz = fine law (FSS/SAS) or coarse law (CSS), Mx = My = 0, |Mz| <= M_high
 *   Spin (6.3)         Mz = fine law; (Mx, My) = spin law, |(Mx, My)| <= M_high; D-042 gate
 *   Normal (6.4)       Mz = fine law with pointing hysteresis, |Mz| <= M_low_P (OCR-04);
 *                      (Mx, My) = spin law with spin hysteresis, |(Mx, My)| <= M_low_S; P-18
 *   Idle (6.5)         M = 0
 *
 * Module shape (issue 12): every number the laws use is a Table 7-1 parameter (hessi_params_t, the one
 * validated table, passed to every call), so there is no hessi_law_cfg_t; the numeric guards below are
 * constants. Caller-owned hessi_law_state_t (inside hessi_ctrl_state_t), hessi_law_init (power-on) /
 * hessi_law_reset (mode entry), one hessi_law_step per cycle (after hessi_law_begin_cycle).
 * Units: SI throughout - T, T/s, rad, rad/s, s, A*m^2 (dipole), N*m (torque). No statics, no heap,
 * no I/O, no recursion.
 */
#ifndef HESSI_LAW_H
#define HESSI_LAW_H

#include <stdint.h>

#include "hessi_acq.h"
#include "hessi_filt.h"
#include "hessi_mode.h"
#include "hessi_params.h"
#include "hessi_sense.h"

#ifdef __cplusplus
extern "C" {
#endif

/* fine_source values: the Sun sensor that drives the law this cycle. */
#define HESSI_LAW_SRC_NONE 0u
#define HESSI_LAW_SRC_FSS 1u
#define HESSI_LAW_SRC_SAS 2u
#define HESSI_LAW_SRC_CSS 3u /* coarse law (Precession only) */

/* Numeric guards (P-17). */
#define HESSI_LAW_B2_MIN 1.0e-14  /* T^2: B_xf^2 + B_yf^2 below this -> no Mz, no (Mx, My) (P-17) */
#define HESSI_LAW_S2_MIN 1.0e-18  /* -: S_xf^2 + S_yf^2 below this -> theta = pi/2, w = 1 (P-17) */

/* Spin-mode Sun-hold gate (D-042, deviation from E-SPINM; see hessi_law_spin_gate). The sunlit beta
 * threshold is parameter 57 SPIN_SUN_GATE_BETA (default 0.0175 rad = 1.0 deg; 0 = no gate, the spec). */
#define HESSI_LAW_SPIN_GATE_OMEGA_ECL 0.3  /* rad/s: below this Omega_hat no spin torque in eclipse */

/* One cycle's inputs after validation (seed Sec 4 outputs as used by Sec 6), built by hessi_ctrl. */
typedef struct {
    uint8_t b_ok;       /* B_f finite and plausible */
    uint8_t rate_ok;    /* omega_valid and Omega_hat finite and plausible */
    double omega;       /* Omega_hat used by the laws: the estimate if rate_ok, else 0 [rad/s] */
    uint8_t fine_id;    /* HESSI_LAW_SRC_FSS or HESSI_LAW_SRC_SAS (sun_sensor_toggle) */
    uint8_t fine_spi;   /* SPI of the active fine sensor, and its vector is usable */
    double s_fine[3];   /* active fine sensor Sun vector, before any bias [-] */
    uint8_t css_spi;    /* SPI_CSS and S_CSS usable */
    double s_css[3];    /* S_CSS [-] */
    uint8_t any_sun;    /* SPI_FSS or SPI_CSS or SPI_SAS as delivered (P-18 eclipse test) */
} hessi_law_in_t;

/* Fine precession / nutation chain of seed Sec 6.2.2 / 6.4.1 (E-PREC-F, E-NORM-P): filter states
 * and this cycle's intermediate values (telemetry). Re-initialised (P-16) on mode entry, on SPI 0->1
 * and on an FSS<->SAS switch, at the steady state of a pure spin at Omega_hat through the first
 * sample (equal to the literal P-16 start when Omega_hat = 0). */
typedef struct {
    hessi_lp_state_t lp_s[2];  /* a_f_high low-pass on S_x, S_y (HESSI-6.2.2-R1) */
    hessi_d_state_t d_s[2];    /* BDF2 on S_xf, S_yf (HESSI-6.2.2-R1) */
    hessi_lp_state_t lp_w[2];  /* a_f_low low-pass on omega_x, omega_y (HESSI-6.2.2-R2) */
    hessi_lp_state_t lp_gamma; /* a_f_low low-pass on gamma, Normal only (HESSI-6.4.1-R2) */
    double s_in[2];            /* S_x, S_y fed to the chain this cycle (bias removed in Normal) [-] */
    double s_f[2];             /* S_xf, S_yf [-] */
    double s_dot[2];           /* dS_xf/dt, dS_yf/dt [1/s] */
    double w_raw[2];           /* omega_x, omega_y before the a_f_low filter [rad/s] */
    double theta;              /* angle between (B_xf, B_yf) and (S_xf, S_yf), 0..pi [rad] */
    double deweight;           /* w(theta), 0..1 [-] */
    double mz_unsat;           /* w * (B_xf tau_y - B_yf tau_x)/(B_xf^2 + B_yf^2) before the limit [A*m^2] */
    uint8_t src;               /* sensor that fed the chain last: 0 = none (next run re-initialises), 1 FSS, 2 SAS */
    uint8_t stepped;           /* 1 if the chain has run in the current cycle */
    uint32_t n_resets;         /* telemetry: chain re-initialisations (mode entry, SPI 0->1, FSS<->SAS), P-16 */
} hessi_law_fine_t;

/* Coarse precession B-dot_z filter of seed Sec 6.2.1 (E-PREC-C): BDF2 then a_f_low low-pass. */
typedef struct {
    hessi_d_state_t d_bz;   /* BDF2 on B_zf */
    hessi_lp_state_t lp_bz; /* a_f_low low-pass (unity DC gain, OCR-02) */
    double bdot_zf;         /* filtered dB_z/dt [T/s] */
} hessi_law_coarse_t;

/* The laws' state: filters, hysteresis states and this cycle's law values (Table 7-3 telemetry). */
typedef struct {
    uint8_t point_check;    /* Normal pointing hysteresis state (HESSI-6.4.1-R3) */
    uint8_t spin_check;     /* Normal spin hysteresis state (HESSI-6.4.2-R1) */
    double w_f[2];          /* transverse-rate estimate omega_xf, omega_yf = Table 7-3 wx, wy (OCR-29);
                               0 when the fine chain did not run this cycle [rad/s] */
    double gamma;           /* gamma = acos(S_z) of the fine chain input (biased in Normal) [rad] */
    double gamma_f;         /* filtered gamma, Normal only (HESSI-6.4.1-R2) [rad] */
    double tau[2];          /* desired transverse torque tau_x, tau_y (OCR-03) [N*m] */
    uint8_t fine_source;    /* HESSI_LAW_SRC_*: the sensor that drove the law this cycle */
    uint8_t point_on;       /* 1 if the Normal pointing control is on this cycle */
    uint8_t spin_on;        /* 1 if the Spin/Normal spin control commanded (Mx, My) this cycle */
    uint8_t reboot_hold;    /* 1 if Acquisition held the dipole at 0 this cycle (D-041) */
    hessi_acq_state_t acq;  /* Acquisition law state (seed Sec 6.1) */
    hessi_law_fine_t fine;  /* fine precession / nutation chain (seed Sec 6.2.2, 6.4.1) */
    hessi_law_coarse_t coarse; /* coarse precession B-dot_z (seed Sec 6.2.1) */
} hessi_law_state_t;

/* Power-on: everything zero, every filter reset (P-16), point_check = POINT_CHECK and spin_check =
 * SPIN_CHECK (1 and 1 if p is NULL). Seed Sec 5.1, 7.1; HESSI-5.1-R1, HESSI-6.4.1-R3, HESSI-6.4.2-R1. */
void hessi_law_init(hessi_law_state_t *l, const hessi_params_t *p);

/* Mode entry (P-19 step 5): Acquisition law reset, the fine chain re-initialises at its next run, the
 * coarse B-dot_z filter reset (P-16), point_check = POINT_CHECK, spin_check = SPIN_CHECK.
 * Seed Sec 6.6; HESSI-6.4.1-R3, HESSI-6.4.2-R1; P-16. */
void hessi_law_reset(hessi_law_state_t *l, const hessi_params_t *p);

/* Start of a cycle: the fine chain has not run; in Normal with the fine sensor's SPI = 1 it runs now
 * (hessi_law_step then does not run it again), so the Normal -> Idle test reads this cycle's
 * gamma_f (OCR-23). mode = the current mode (P-01). Seed Sec 6.4.1, 6.6; HESSI-6.4.1-R2, HESSI-6.6-R5. */
void hessi_law_begin_cycle(hessi_law_state_t *l, const hessi_params_t *p, uint8_t mode,
                           const hessi_law_in_t *in, double h);

/* P-19 step 6: the law of `mode` into m[3] [A*m^2] (always written). s = this cycle's sensor picture,
 * in = its validated form, beta_pt = pointing error of the active fine sensor [rad] (D-042 gate),
 * h [s]. At the end, a fine chain that did not run this cycle is marked for re-initialisation and its
 * telemetry values (w_f, tau, gamma, gamma_f) are zeroed. Seed Sec 6.1-6.5; HESSI-5-R2..R8,
 * HESSI-6.1-R1..R3, HESSI-6.2-R1, HESSI-6.2.1-R1, HESSI-6.2.2-R1..R4, HESSI-6.3-R1, HESSI-6.4-R1,
 * HESSI-6.4.1-R1..R6, HESSI-6.4.2-R1, HESSI-6.5-R1; OCR-04, OCR-31; P-12, P-17, P-18; D-041, D-042. */
void hessi_law_step(hessi_law_state_t *l, const hessi_params_t *p, uint8_t mode, const hessi_sense_t *s,
                    const hessi_law_in_t *in, double beta_pt, double h, double m[3]);

/* ---- pure helpers (exposed for unit tests; used by the laws and by hessi_ctrl) ---- */

/* Pointing error acos(S_z) with the argument clamped to [-1, 1] (P-17), [rad]. Seed Sec 6.4.1 gamma,
 * Sec 6.6 beta (OCR-17); HESSI-6.4.1-R2, HESSI-6.6-R2..R7. */
double hessi_law_point_err(double sz);

/* Dipole de-weighting of seed Sec 6.2.2: w = 2*theta/pi for 0 <= theta <= pi/2, else 2 - 2*theta/pi.
 * theta [rad] is clamped to [0, pi]; non-finite -> 0. HESSI-6.2.2-R4. */
double hessi_law_deweight(double theta);

/* Fine-law Mz of seed Sec 6.2.2 step 4: theta from (bxf, byf) and (sxf, syf), w = deweight(theta),
 * Mz = w*(bxf*tau_y - byf*tau_x)/(bxf^2 + byf^2) limited to +-m_lim. Guards P-17: b2 < B2_MIN -> 0;
 * s2 < S2_MIN -> theta = pi/2. theta_out, w_out, mz_unsat_out may be NULL. Units: B [T], S [-],
 * tau [N*m], m_lim [A*m^2], Mz [A*m^2]. HESSI-6.2.2-R4, HESSI-6.4.1-R4, P-12, P-17. */
double hessi_law_fine_mz(const double bf[3], const double s_f[2], const double tau[2], double m_lim,
                         double *theta_out, double *w_out, double *mz_unsat_out);

/* Coarse-law Mz of seed Sec 6.2.1: Mz = -k_A*bdot_zf + k_P_CSS*sign(B_xf*S_y - B_yf*S_x), limited to
 * +-TQR_SAT_HIGH; sign(0) = 0. bdot_zf [T/s], bf [T], s = S_CSS [-], Mz [A*m^2]. HESSI-6.2.1-R1. */
double hessi_law_coarse_mz(const hessi_params_t *p, double bdot_zf, const double bf[3], const double s[3]);

/* Spin law of seed Sec 6.3 (minimum-norm T_z): Mx = k_S*dOmega*B_yf/b2, My = -k_S*dOmega*B_xf/b2,
 * (Mx, My) scaled jointly to |(Mx, My)| <= m_lim (P-12). b2 < B2_MIN -> (0, 0) (P-17).
 * d_omega = Omega_S - Omega_hat [rad/s], k_S [N*m*s], m_lim [A*m^2]. HESSI-6.3-R1, HESSI-6.4.2-R1. */
void hessi_law_spin_mxy(double k_s, double d_omega, const double bf[3], double m_lim, double mxy[2]);

/* Spin-mode Sun-hold gate (D-042, a deviation from E-SPINM): returns 1 if the (Mx, My) spin dipole is
 * withheld this cycle. Any dipole gives T.B = 0, so the spin torque T_z comes with the transverse torque
 * -T_z*B_zf*B_perp/b2 (the digest's "side effect"), which the Z rod (torque along z x B_perp) cannot
 * oppose. Withheld when (a) the Sun is measured (sun_valid), beta >= the gate and that torque has a
 * component away from the Sun, d_omega*B_zf*(B_perp . S_perp) > 0; the gate is
 * SPIN_SUN_GATE_BETA, or POINT_SPIN2NORM/2 within 2*DRATE_SPIN2NORM of Omega_S (the band is
 * entered with beta < POINT_SPIN2NORM); (b) the Sun is not measured and Omega_hat <
 * HESSI_LAW_SPIN_GATE_OMEGA_ECL or |d_omega| < 2*DRATE_SPIN2NORM. SPIN_SUN_GATE_BETA = 0 switches the
 * whole gate off (returns 0 always: the spec's E-SPINM law). d_omega = Omega_S - Omega_hat
 * [rad/s], omega_hat [rad/s], B [T], S [-], beta [rad]. HESSI-5.3-R1, HESSI-6.3-R1. */
uint8_t hessi_law_spin_gate(const hessi_params_t *p, double d_omega, double omega_hat, const double bf[3],
                            uint8_t sun_valid, const double s[3], double beta);

/* Pointing hysteresis of seed Sec 6.4.1: on if gamma_f >= POINT_HIGH or (gamma_f >= POINT_LOW and
 * *point_check = 1); sets *point_check = on. gamma_f [rad]. Returns on (0/1). HESSI-6.4.1-R3. */
uint8_t hessi_law_point_hysteresis(const hessi_params_t *p, double gamma_f, uint8_t *point_check);

/* Spin hysteresis of seed Sec 6.4.2: on if |dOmega| >= DELTA_SPIN_HIGH or (|dOmega| >= DELTA_SPIN_LOW
 * and *spin_check = 1); sets *spin_check = on. d_omega [rad/s]. Returns on (0/1). HESSI-6.4.2-R1. */
uint8_t hessi_law_spin_hysteresis(const hessi_params_t *p, double d_omega, uint8_t *spin_check);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_LAW_H */
