/*
 * hessi_params.c - HESSI ACS command parameter table (seed Sec 7.1, Table 7-1).
 * Requirements: HESSI-7.1-R1, HESSI-7.1-R2 (HESSI-7.1-P01..P42), HESSI-6.6-R10.
 * Defaults and ranges: seed Table 7-1 rows 1..42 (verified against the seed text), and the digest H
 * Sec 3 proposed additions for ids 43..55. "+-x" in the Range column means [-x, x].
 */
#include "hessi_params.h"

#include <math.h>
#include <stddef.h>

/* Row builder: keeps array index, id and name in step (index == id). */
#define HESSI_PDEF(n, d, lo, hi, isint, u) \
    [HESSI_P_##n] = { (uint16_t)HESSI_P_##n, #n, (d), (lo), (hi), (isint), (u) }

/* Seed Table 7-1 (ids 1..42) + digest H Sec 3 additions (ids 43..55). HESSI-7.1-R1, HESSI-7.1-R2. */
const hessi_param_def_t HESSI_PARAM_DEFS[HESSI_PARAM_COUNT] = {
    [0] = { 0u, NULL, 0.0, 0.0, 0.0, 0u, NULL },
    /*          name                     default      min        max       int  unit */
    HESSI_PDEF(MODE_COMMAND,             1.0,         1.0,       5.0,      1u, "-"),
    HESSI_PDEF(CSS_THRESH,               0.0005,      0.0,       0.001,    0u, "A"),
    HESSI_PDEF(FSS_BIAS_X,               0.0,         -1.0,      1.0,      0u, "-"),
    HESSI_PDEF(FSS_BIAS_Y,               0.0,         -1.0,      1.0,      0u, "-"),
    HESSI_PDEF(MAG_BIAS_X,               0.0,         -0.0001,   0.0001,   0u, "T"),
    HESSI_PDEF(MAG_BIAS_Y,               0.0,         -0.0001,   0.0001,   0u, "T"),
    HESSI_PDEF(SAS_DELAY,                2.5,         0.0,       5.0,      0u, "s"),
    HESSI_PDEF(TQR_COMP11,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP12,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP13,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP21,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP22,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP23,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP31,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP32,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_COMP33,               0.0,         -20.0,     20.0,     0u, "V/A"),
    HESSI_PDEF(TQR_SAT_HIGH,             60.0,        0.0,       100.0,    0u, "A*m^2"),
    HESSI_PDEF(TQR_SAT_POINT_LOW,        30.0,        0.0,       100.0,    0u, "A*m^2"),
    HESSI_PDEF(TQR_SAT_SPIN_LOW,         10.0,        0.0,       100.0,    0u, "A*m^2"),
    HESSI_PDEF(ACQ_SPIN_COM,             0.035,       0.0,       0.1,      0u, "rad/s"),
    HESSI_PDEF(NORM_SPIN_COM,            1.57,        0.0,       2.0,      0u, "rad/s"),
    HESSI_PDEF(ACQ_GAIN,                 1.0e11,      0.0,       1.0e11,   0u, "A*m^2*s/T"),
    HESSI_PDEF(COARSE_PREC_GAIN,         1.0e4,       0.0,       1.0e6,    0u, "A*m^2"),
    HESSI_PDEF(FINE_PREC_GAIN,           1.5,         0.0,       5.0,      0u, "N*m*s"),
    HESSI_PDEF(FINE_NUT_GAIN,            4.5,         0.0,       20.0,     0u, "N*m*s"),
    HESSI_PDEF(SPIN_GAIN,                1.0,         0.0,       10.0,     0u, "N*m*s"),
    HESSI_PDEF(POINT_HIGH,               0.001745,    0.0,       0.004,    0u, "rad"),
    HESSI_PDEF(POINT_LOW,                0.0008725,   0.0,       0.002,    0u, "rad"),
    HESSI_PDEF(POINT_CHECK,              1.0,         0.0,       1.0,      1u, "-"),
    HESSI_PDEF(DELTA_SPIN_HIGH,          0.1,         0.0,       0.4,      0u, "rad/s"),
    HESSI_PDEF(DELTA_SPIN_LOW,           0.05,        0.0,       0.2,      0u, "rad/s"),
    HESSI_PDEF(SPIN_CHECK,               1.0,         0.0,       1.0,      1u, "-"),
    HESSI_PDEF(POINT_ACQ2NORM,           0.0873,      0.0,       0.2,      0u, "rad"),
    HESSI_PDEF(POINT_PREC2NORM,          0.0035,      0.0,       0.01,     0u, "rad"),
    HESSI_PDEF(POINT_NORM2IDLE,          0.0088,      0.0,       0.01,     0u, "rad"),
    HESSI_PDEF(POINT_SPIN2NORM,          0.0035,      0.0,       0.01,     0u, "rad"),
    HESSI_PDEF(RATE_ACQ2NORM,            0.0126,      0.0,       0.1,      0u, "rad/s"),
    HESSI_PDEF(DRATE_PREC2NORM,          0.05,        0.0,       0.5,      0u, "rad/s"),
    HESSI_PDEF(DRATE_NORM2IDLE,          0.15,        0.0,       0.5,      0u, "rad/s"),
    HESSI_PDEF(DRATE_SPIN2NORM,          0.05,        0.0,       0.5,      0u, "rad/s"),
    HESSI_PDEF(TIME_ACQ2NORM,            600.0,       0.0,       1800.0,   0u, "s"),
    HESSI_PDEF(TIME_ACQ2PREC,            9000.0,      0.0,       11000.0,  0u, "s"),
    /* project additions, digest H Sec 3 */
    HESSI_PDEF(A_LP_MAG,                 15.708,      0.0,       25.0,     0u, "rad/s"),
    HESSI_PDEF(A_F_LOW,                  1.0,         0.0,       10.0,     0u, "rad/s"),
    HESSI_PDEF(A_F_HIGH,                 10.0,        0.0,       50.0,     0u, "rad/s"),
    HESSI_PDEF(SF_CSS,                   1.3e-3,      0.5e-3,    2.0e-3,   0u, "A"),
    /* P-06: 0.25 A at the 60 A*m^2 linear capability (digest prints the rounded 4.16667e-3) */
    HESSI_PDEF(SF_TQR,                   0.25 / 60.0, 0.0,       0.01,     0u, "A/(A*m^2)"),
    HESSI_PDEF(MAG_BIAS_Z,               0.0,         -1.0e-4,   1.0e-4,   0u, "T"),
    HESSI_PDEF(POINT_PREC2IDLE,          0.0873,      0.0,       0.2,      0u, "rad"),
    HESSI_PDEF(SPIN_EST_HYST,            6.7e-7,      0.0,       5.0e-6,   0u, "T"),
    HESSI_PDEF(SPIN_EST_BPERP_MIN,       5.0e-6,      0.0,       2.0e-5,   0u, "T"),
    HESSI_PDEF(FSS_ALPHA0,               0.0,         -0.01,     0.01,     0u, "rad"),
    HESSI_PDEF(FSS_BETA0,                0.0,         -0.01,     0.01,     0u, "rad"),
    HESSI_PDEF(SPIN_CTRL_ECLIPSE_ONLY,   0.0,         0.0,       1.0,      1u, "-"),
    HESSI_PDEF(TQR_I_MAX,                0.25,        0.0,       0.25,     0u, "A"),
    HESSI_PDEF(ACQ_REBOOT_RATE,          0.5,         0.0,       2.0,      0u, "rad/s"),
    /* D-042: 1.0 deg, the gate's value before it became a parameter; 0 = the spec's law; range to 10 deg */
    HESSI_PDEF(SPIN_SUN_GATE_BETA,       0.0175,      0.0,       0.1745,   0u, "rad"),
    /* D-140: one revolution at NORM_SPIN_COM (15 rpm = 4 s); 0 = the spec's one-cycle test; to 60 s */
    HESSI_PDEF(TIME_BETA_PERSIST,        4.0,         0.0,       60.0,     0u, "s"),
};

/* Range bounds of row `id` as uploaded: the value travels as float32 (hessi.dbc PARAM_SET PARAM_VALUE),
 * and the ground encodes a decimal limit such as 0.1 as the nearest float32, which lies above the
 * double 0.1 for eight Table 7-1 maxima (CSS_THRESH, ACQ_SPIN_COM, POINT_HIGH, POINT_LOW,
 * DELTA_SPIN_HIGH, DELTA_SPIN_LOW, POINT_ACQ2NORM, RATE_ACQ2NORM). Each end is therefore widened to the
 * limit rounded to float32 where that lies outside the decimal limit: every value whose float32
 * rounding is the limit is accepted, the next float32 beyond it is not (D-090). Seed Sec 7.1, Table 7-1;
 * HESSI-7.1-R2. */
static void hessi_param_bounds(const hessi_param_def_t *d, double *lo, double *hi)
{
    const double lo32 = (double)(float)d->min; /* every Table 7-1 limit is inside the float32 range */
    const double hi32 = (double)(float)d->max;

    *lo = (lo32 < d->min) ? lo32 : d->min;
    *hi = (hi32 > d->max) ? hi32 : d->max;
}

/* Single-value check against row `id` of Table 7-1: finite, then inclusive range (the float32-widened
 * bounds above), then integrality. Seed Sec 7.1; HESSI-7.1-R2. `id` must be 1..HESSI_PARAM_COUNT-1
 * (checked by the callers). */
static hessi_param_status_t hessi_param_check_value(uint16_t id, double value)
{
    const hessi_param_def_t *d = &HESSI_PARAM_DEFS[id];
    hessi_param_status_t st = HESSI_PARAM_OK;
    double lo;
    double hi;

    hessi_param_bounds(d, &lo, &hi);
    if (!isfinite(value)) {
        st = HESSI_PARAM_NOT_FINITE;
    } else if ((value < lo) || (value > hi)) {
        st = HESSI_PARAM_OUT_OF_RANGE;
    } else if ((d->is_int != 0u) && ((value < floor(value)) || (value > floor(value)))) {
        st = HESSI_PARAM_NOT_INTEGER;
    } else {
        st = HESSI_PARAM_OK;
    }
    return st;
}

/* Cross-parameter consistency of a table whose single values are already valid.
 * Seed Sec 6.4.1/6.4.2 hysteresis pairs: gamma_low <= gamma_high, dOmega_low <= dOmega_high.
 * HESSI-6.4.1-R3, HESSI-6.4.2-R1, HESSI-7.1-R1. */
static hessi_param_status_t hessi_params_check_consistency(const hessi_params_t *p)
{
    hessi_param_status_t st = HESSI_PARAM_OK;

    if (p->v[HESSI_P_POINT_LOW] > p->v[HESSI_P_POINT_HIGH]) {
        st = HESSI_PARAM_INCONSISTENT;
    } else if (p->v[HESSI_P_DELTA_SPIN_LOW] > p->v[HESSI_P_DELTA_SPIN_HIGH]) {
        st = HESSI_PARAM_INCONSISTENT;
    } else {
        st = HESSI_PARAM_OK;
    }
    return st;
}

/* Seed Sec 7.1 (launch defaults), Sec 5.1 (reboot re-initialises); HESSI-7.1-R1. */
void hessi_params_init(hessi_params_t *p)
{
    uint16_t i;

    if (p == NULL) {
        return;
    }
    p->v[0] = 0.0;
    for (i = 1u; i < (uint16_t)HESSI_PARAM_COUNT; i++) {
        p->v[i] = HESSI_PARAM_DEFS[i].def;
    }
}

/* Seed Sec 7.1; HESSI-7.1-R1, HESSI-7.1-R2. A NULL table reports HESSI_PARAM_UNKNOWN_ID. */
hessi_param_status_t hessi_params_check(const hessi_params_t *p)
{
    hessi_param_status_t st = HESSI_PARAM_OK;
    uint16_t i;

    if (p == NULL) {
        return HESSI_PARAM_UNKNOWN_ID;
    }
    for (i = 1u; (i < (uint16_t)HESSI_PARAM_COUNT) && (st == HESSI_PARAM_OK); i++) {
        st = hessi_param_check_value(i, p->v[i]);
    }
    if (st == HESSI_PARAM_OK) {
        st = hessi_params_check_consistency(p);
    }
    return st;
}

/* Seed Sec 7.1 ("adjustable by ground command"), Sec 6.6; HESSI-7.1-R1, HESSI-7.1-R2, HESSI-6.6-R10.
 * The candidate table (current table with the one new value) must pass the consistency check;
 * on any error the RAM table is not touched. */
hessi_param_status_t hessi_params_set(hessi_params_t *p, uint16_t id, double value)
{
    hessi_params_t cand;
    hessi_param_status_t st;

    if (p == NULL) {
        return HESSI_PARAM_UNKNOWN_ID;
    }
    if ((id == 0u) || (id >= (uint16_t)HESSI_PARAM_COUNT)) {
        return HESSI_PARAM_UNKNOWN_ID;
    }
    st = hessi_param_check_value(id, value);
    if (st == HESSI_PARAM_OK) {
        cand = *p;
        cand.v[id] = value;
        st = hessi_params_check_consistency(&cand);
        if (st == HESSI_PARAM_OK) {
            p->v[id] = value;
        }
    }
    return st;
}

/* Seed Sec 7.1 (whole-table uplink); HESSI-7.1-R1; DESIGN.md Sec 7 "reject whole load on any error". */
hessi_param_status_t hessi_params_load(hessi_params_t *p, const hessi_params_t *candidate)
{
    hessi_param_status_t st;
    uint16_t i;

    if ((p == NULL) || (candidate == NULL)) {
        return HESSI_PARAM_UNKNOWN_ID;
    }
    st = hessi_params_check(candidate);
    if (st == HESSI_PARAM_OK) {
        p->v[0] = 0.0;
        for (i = 1u; i < (uint16_t)HESSI_PARAM_COUNT; i++) {
            p->v[i] = candidate->v[i];
        }
    }
    return st;
}
