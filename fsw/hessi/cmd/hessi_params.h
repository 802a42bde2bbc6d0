/*
 * hessi_params.h - HESSI ACS command parameter table (seed Sec 7.1, Table 7-1).
 *
 * Seed: 001_53192927e4a636f9.txt Sec 7.1 "ACS Command Parameters" (Table 7-1), Sec 6.6 (the
 * Table 6-1 numbers "will actually be variables which can be modified and uploaded at any time").
 * Requirements: HESSI-7.1-R1 (all parameters uplinkable, whole table or one at a time, launch defaults
 * and ranges), HESSI-7.1-R2 (row n is HESSI-7.1-P<nn>; out-of-range uplinks rejected), HESSI-6.6-R10.
 *
 * Parameter id = Table 7-1 row number (1..42). Ids 43..55 are the project additions proposed in
 * digest H Sec 3 (P-02, P-03, P-04, P-06, P-09, P-14, P-15, P-18, P-22, Table 7-3 current limit).
 * The table is a const default table (ROM) plus a RAM copy (hessi_params_t) that is only changed
 * through the validated set/load functions below (DESIGN.md Sec 7).
 *
 * Units: SI throughout (A, T, s, V/A, A*m^2, rad, rad/s, N*m*s). POINT_* are in rad although
 * Table 7-1 prints no unit (digest Sec 0).
 */
#ifndef HESSI_PARAMS_H
#define HESSI_PARAMS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_PARAM_COUNT 59 /* ids 1..58; index 0 unused */

/* One enumerator per parameter; value = Table 7-1 row number (1..42) or project addition (43..55). */
enum hessi_param_id {
    HESSI_P_MODE_COMMAND = 1,            /* int, initial mode (P-01: 1 Acq .. 5 Idle)       [-]      */
    HESSI_P_CSS_THRESH = 2,              /* CSS current threshold                           [A]      */
    HESSI_P_FSS_BIAS_X = 3,              /* FSS bias along x                                [-]      */
    HESSI_P_FSS_BIAS_Y = 4,              /* FSS bias along y                                [-]      */
    HESSI_P_MAG_BIAS_X = 5,              /* MAG bias along x, tesla (OCR-07)                [T]      */
    HESSI_P_MAG_BIAS_Y = 6,              /* MAG bias along y                                [T]      */
    HESSI_P_SAS_DELAY = 7,               /* SAS data delay                                  [s]      */
    HESSI_P_TQR_COMP11 = 8,              /* C_TQR(i,j), row i = MAG axis, column j = rod    [V/A]    */
    HESSI_P_TQR_COMP12 = 9,
    HESSI_P_TQR_COMP13 = 10,
    HESSI_P_TQR_COMP21 = 11,
    HESSI_P_TQR_COMP22 = 12,
    HESSI_P_TQR_COMP23 = 13,
    HESSI_P_TQR_COMP31 = 14,
    HESSI_P_TQR_COMP32 = 15,
    HESSI_P_TQR_COMP33 = 16,
    HESSI_P_TQR_SAT_HIGH = 17,           /* M_high                                          [A*m^2]  */
    HESSI_P_TQR_SAT_POINT_LOW = 18,      /* M_low_P (Normal Mz, OCR-04)                     [A*m^2]  */
    HESSI_P_TQR_SAT_SPIN_LOW = 19,       /* M_low_S (Normal Mx, My)                         [A*m^2]  */
    HESSI_P_ACQ_SPIN_COM = 20,           /* Omega_A                                         [rad/s]  */
    HESSI_P_NORM_SPIN_COM = 21,          /* Omega_S                                         [rad/s]  */
    HESSI_P_ACQ_GAIN = 22,               /* k_A (OCR-05)                                    [A*m^2*s/T] */
    HESSI_P_COARSE_PREC_GAIN = 23,       /* k_P_CSS                                         [A*m^2]  */
    HESSI_P_FINE_PREC_GAIN = 24,         /* k_P_FSS                                         [N*m*s]  */
    HESSI_P_FINE_NUT_GAIN = 25,          /* k_N_FSS                                         [N*m*s]  */
    HESSI_P_SPIN_GAIN = 26,              /* k_S (OCR-05: A*m^2*T*s = N*m*s)                 [N*m*s]  */
    HESSI_P_POINT_HIGH = 27,             /* gamma_high                                      [rad]    */
    HESSI_P_POINT_LOW = 28,              /* gamma_low                                       [rad]    */
    HESSI_P_POINT_CHECK = 29,            /* int 0/1, initial point_check                    [-]      */
    HESSI_P_DELTA_SPIN_HIGH = 30,        /* dOmega_high                                     [rad/s]  */
    HESSI_P_DELTA_SPIN_LOW = 31,         /* dOmega_low                                      [rad/s]  */
    HESSI_P_SPIN_CHECK = 32,             /* int 0/1, initial spin_check                     [-]      */
    HESSI_P_POINT_ACQ2NORM = 33,         /* [rad]   */
    HESSI_P_POINT_PREC2NORM = 34,        /* [rad]   */
    HESSI_P_POINT_NORM2IDLE = 35,        /* [rad]   */
    HESSI_P_POINT_SPIN2NORM = 36,        /* [rad]   */
    HESSI_P_RATE_ACQ2NORM = 37,          /* [rad/s] (OCR-16) */
    HESSI_P_DRATE_PREC2NORM = 38,        /* [rad/s] */
    HESSI_P_DRATE_NORM2IDLE = 39,        /* [rad/s] */
    HESSI_P_DRATE_SPIN2NORM = 40,        /* [rad/s] */
    HESSI_P_TIME_ACQ2NORM = 41,          /* [s]     */
    HESSI_P_TIME_ACQ2PREC = 42,          /* [s]     */
    /* project additions (digest H Sec 3, "proposed additional uplinkable parameters") */
    HESSI_P_A_LP_MAG = 43,               /* a_LP_MAG (P-02)                                 [rad/s]  */
    HESSI_P_A_F_LOW = 44,                /* a_f_low (P-03)                                  [rad/s]  */
    HESSI_P_A_F_HIGH = 45,               /* a_f_high (P-03)                                 [rad/s]  */
    HESSI_P_SF_CSS = 46,                 /* sf_CSS full-Sun current (P-04)                  [A]      */
    HESSI_P_SF_TQR = 47,                 /* sf_TQR (P-06)                                   [A/(A*m^2)] */
    HESSI_P_MAG_BIAS_Z = 48,             /* MAG bias along z (P-22)                         [T]      */
    HESSI_P_POINT_PREC2IDLE = 49,        /* Prec->Idle beta bound (P-15, OCR-15)            [rad]    */
    HESSI_P_SPIN_EST_HYST = 50,          /* B_HYS Schmitt hysteresis (P-14)                 [T]      */
    HESSI_P_SPIN_EST_BPERP_MIN = 51,     /* B_PERP_MIN field gate (P-14)                    [T]      */
    HESSI_P_FSS_ALPHA0 = 52,             /* FSS alpha offset (P-09)                         [rad]    */
    HESSI_P_FSS_BETA0 = 53,              /* FSS beta offset (P-09)                          [rad]    */
    HESSI_P_SPIN_CTRL_ECLIPSE_ONLY = 54, /* int 0/1 (P-18)                                  [-]      */
    HESSI_P_TQR_I_MAX = 55,              /* per-rod current clip (Table 7-3)                [A]      */
    HESSI_P_ACQ_REBOOT_RATE = 56,        /* DEVIATION D-041: in Acquisition, no dipole while a valid
                                            Omega_hat exceeds this (a reboot at science spin);
                                            0 = the spec (law always on)                  [rad/s]  */
    HESSI_P_SPIN_SUN_GATE_BETA = 57,     /* DEVIATION D-042: Spin-mode Sun-hold gate on (Mx, My), the
                                            sunlit beta above which the spin dipole may not push
                                            the axis away from the Sun; 0 = the spec (E-SPINM,
                                            no gate at all)                               [rad]    */
    HESSI_P_TIME_BETA_PERSIST = 58       /* DEVIATION D-140: Prec->Normal and the two Spin exits
                                            (Normal, Idle flag 5) need their beta condition held
                                            continuously this long; 0 = the spec (one cycle) [s]   */
};

typedef enum {
    HESSI_PARAM_OK = 0,
    HESSI_PARAM_UNKNOWN_ID = 1,
    HESSI_PARAM_OUT_OF_RANGE = 2,
    HESSI_PARAM_NOT_INTEGER = 3,
    HESSI_PARAM_NOT_FINITE = 4,
    HESSI_PARAM_INCONSISTENT = 5
} hessi_param_status_t;

/* One row of the const definition table. Range is inclusive [min, max]. */
typedef struct {
    uint16_t id;      /* = index into HESSI_PARAM_DEFS / hessi_params_t.v */
    const char *name; /* Table 7-1 name without the asterisk; NULL for entry 0 */
    double def;       /* launch default [unit] */
    double min;       /* inclusive lower bound [unit] */
    double max;       /* inclusive upper bound [unit] */
    uint8_t is_int;   /* 1: value must be integral (Table 7-1 type "integer") */
    const char *unit; /* SI unit string, "-" for dimensionless */
} hessi_param_def_t;

/* Const default table, indexed by id; entry 0 is a placeholder with name NULL. */
extern const hessi_param_def_t HESSI_PARAM_DEFS[HESSI_PARAM_COUNT];

/* RAM copy of the parameters, indexed by id (v[0] unused, kept 0). Units as in HESSI_PARAM_DEFS. */
typedef struct {
    double v[HESSI_PARAM_COUNT];
} hessi_params_t;

/* Copy the const launch defaults into the RAM table (reboot, seed Sec 5.1 / HESSI-7.1-R1). */
void hessi_params_init(hessi_params_t *p);

/* Whole-table validation: finiteness, ranges, integrality, then consistency
 * (POINT_LOW <= POINT_HIGH, DELTA_SPIN_LOW <= DELTA_SPIN_HIGH). Returns the first error found,
 * scanning ids 1..55 in order, consistency last. (HESSI-7.1-R1, HESSI-7.1-R2) */
hessi_param_status_t hessi_params_check(const hessi_params_t *p);

/* Single-parameter uplink: the value is validated and the resulting table must stay consistent;
 * on any error nothing changes. (HESSI-7.1-R1, HESSI-7.1-R2) */
hessi_param_status_t hessi_params_set(hessi_params_t *p, uint16_t id, double value);

/* Whole-table uplink: validate the candidate fully, copy only if all OK. (HESSI-7.1-R1) */
hessi_param_status_t hessi_params_load(hessi_params_t *p, const hessi_params_t *candidate);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_PARAMS_H */
