/*
 * hessi_acq.h - HESSI Acquisition mode control law, modified B-dot (seed Sec 6.1, E-ACQ).
 *
 *   d[k]   = BDF2(B_f)                                   [T/s]   (HESSI-6.1-R2)
 *   Bdot_f = LP_{a_f_low}(d), unity DC gain (OCR-02)     [T/s]   (HESSI-6.1-R2, A_F_LOW id 44, P-03)
 *   M      = -k_A * (Bdot_xf - Omega_A*B_yf, Bdot_yf + Omega_A*B_xf, Bdot_zf)   [A*m^2] (HESSI-6.1-R1/R3)
 *   |M| <= M_high by scaling the vector (direction preserving, P-12 / OCR-25)
 *   I_M    = sf_TQR * M, each rod clipped to +-TQR_I_MAX                         [A]  (P-06, Table 7-3)
 * k_A = ACQ_GAIN (22), Omega_A = ACQ_SPIN_COM (20), M_high = TQR_SAT_HIGH (17), sf_TQR = SF_TQR (47),
 * TQR_I_MAX (55). B_xf, B_yf in the feed-forward terms are the MAG-filtered field as printed in the seed.
 *
 * Mode entry (and first use) resets the derivative and filter (P-16): the first derivative is 0.
 * Module shape (issue 12): every number the law uses is a Table 7-1 parameter (hessi_params_t, the
 * one validated table, passed to every step), so there is no hessi_acq_cfg_t; caller-owned
 * hessi_acq_state_t, hessi_acq_init (power-on) / hessi_acq_reset (mode entry), one hessi_acq_step
 * per 8 Hz cycle.
 * All state is in hessi_acq_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef HESSI_ACQ_H
#define HESSI_ACQ_H

#include <stdint.h>

#include "hessi_filt.h"
#include "hessi_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    hessi_d3_state_t deriv;     /* BDF2 taps on B_f */
    hessi_lp3_state_t lp;       /* a_f_low low-pass on the derivative */
    double bdot_raw[3];   /* d[k], BDF2 output [T/s] */
    double bdot_f[3];     /* filtered field rate Bdot_f [T/s] */
    double m_unsat[3];    /* -k_A * (...) before the limit [A*m^2] */
    double m_cmd[3];      /* commanded dipole after the |M| limit [A*m^2] */
    double i_cmd[3];      /* commanded rod currents after the clip [A] */
    uint8_t saturated;    /* 1 if the |M| limit was active this cycle */
    uint8_t clipped;      /* 1 if any rod current was clipped this cycle */
    uint32_t n_cycles;    /* telemetry: law evaluations */
    uint32_t n_sat;       /* telemetry: cycles with |M| limited */
    uint32_t n_clip;      /* telemetry: cycles with a current clipped */
    uint32_t n_bad_input; /* telemetry: cycles with non-finite B_f or h <= 0 (outputs 0) */
} hessi_acq_state_t;

/* Power-on: as hessi_acq_reset (the law keeps no configuration of its own). Seed Sec 5.1, 6.1;
 * HESSI-5.1-R1, HESSI-6.1-R2. */
void hessi_acq_init(hessi_acq_state_t *s);

/* Mode entry / first use: derivative and filter uninitialised (P-16), outputs and flags zero,
 * counters zero. Seed Sec 6.1, 6.6; HESSI-6.1-R2. */
void hessi_acq_reset(hessi_acq_state_t *s);

/* One Acquisition cycle. bf = B_f from hessi_mag [T], h [s]. Outputs m_out [A*m^2] and
 * i_out [A] (3 each, may be NULL). Non-finite bf or h <= 0: outputs 0, filter state held.
 * Seed Sec 6.1; HESSI-6.1-R1, HESSI-6.1-R2, HESSI-6.1-R3; OCR-02, OCR-25, P-06, P-12, P-16. */
void hessi_acq_step(hessi_acq_state_t *s, const hessi_params_t *p, const double bf[3], double h,
                    double m_out[3], double i_out[3]);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_ACQ_H */
