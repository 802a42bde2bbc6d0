/*
 * hessi_mode.h - HESSI ACS mode numbers (seed Sec 5, Table 5-1; proposal P-01, decision D-010).
 *
 * Shared by mode control (hessi_ctrl, seed Sec 5 / 6.6) and the mode laws (hessi_law, seed
 * Sec 6.1-6.5); the node's hessi_mode_t (hessi_acs.h) has the same values (checked by a unit test).
 * Requirement: HESSI-5-R1.
 */
#ifndef HESSI_MODE_H
#define HESSI_MODE_H

#define HESSI_CTRL_MODE_NONE 0u
#define HESSI_CTRL_MODE_ACQ 1u    /* Acquisition (seed Sec 5.1, 6.1) */
#define HESSI_CTRL_MODE_PREC 2u   /* Precession  (seed Sec 5.2, 6.2) */
#define HESSI_CTRL_MODE_SPIN 3u   /* Spin        (seed Sec 5.3, 6.3) */
#define HESSI_CTRL_MODE_NORMAL 4u /* Normal      (seed Sec 5.4, 6.4) */
#define HESSI_CTRL_MODE_IDLE 5u   /* Idle        (seed Sec 5.5, 6.5) */

#endif /* HESSI_MODE_H */
