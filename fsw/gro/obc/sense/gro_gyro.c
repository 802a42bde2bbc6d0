/*
 * gro_gyro.c - GRO OBC GYROD + GYROCOMP. Seed 000 Sec 5.2.1.1 (lines 2560-2782); digest C sec 2.1,
 * 2.2, 5 (T-GYROD-*, T-GYROCOMP-*), 6 item 1, 7; digest I K1, K2, K3, K5; decision D-048.
 * Requirements: GRO-5.2.1.1-R1..R3, GRO-5.2.1.1.1-R1..R11, GRO-5.2.1.1.2-R1..R8.
 * See gro_gyro.h for the interface and the algorithm summary.
 */
#include "gro_gyro.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"

/* Table 5-1: gyro k (0-based) of axis i, channel j. */
static const int8_t GRO_GYRO_OF[GRO_GYRO_AXES][GRO_GYRO_CHANNELS] = { { 0, 2 }, { 1, 2 }, { 0, 1 } };

/* 0.8" and 0.05" per count in rad (Sec 1.2.1.2): 0.8*pi/648000, 0.05*pi/648000. */
#define GRO_GSFH_NOM 3.8785094488762875e-06
#define GRO_GSFL_NOM 2.4240684055476797e-07

/* Tustin 0.1 Hz per stage at T = 0.256 s: x = pi*0.1*0.256; GPA = (1-x)/(1+x), GPB = x/(1+x). */
const gro_gyro_cfg_t GRO_GYRO_CFG_DEFAULT = {
    { { GRO_GSFH_NOM, GRO_GSFH_NOM }, { GRO_GSFH_NOM, GRO_GSFH_NOM }, { GRO_GSFH_NOM, GRO_GSFH_NOM } },
    { { GRO_GSFL_NOM, GRO_GSFL_NOM }, { GRO_GSFL_NOM, GRO_GSFL_NOM }, { GRO_GSFL_NOM, GRO_GSFL_NOM } },
    { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } },
    { 0.0, 0.0, 0.0 },
    0.8511237912694434,
    0.07443810436527833,
    0.005541031381496068,
    GRO_IRU_COUNTER_MODULUS,
    32768,
    4608,
    { GRO_IGY_A, GRO_IGY_A, GRO_IGY_A },
    1u
};

/* Copy GRO_GYRO_CFG_DEFAULT (module shape, issue 12). */
void gro_gyro_cfg_default(gro_gyro_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_GYRO_CFG_DEFAULT;
    }
}

/* Table 5-1. */
int gro_gyro_channel_gyro(int axis, int channel)
{
    if ((axis < 0) || (axis >= GRO_GYRO_AXES) || (channel < 0) || (channel >= GRO_GYRO_CHANNELS)) {
        return -1;
    }
    return (int)GRO_GYRO_OF[axis][channel];
}

static int gro_gyro_finite_pos_le(double x, double hi)
{
    return isfinite(x) && (x > 0.0) && (x <= hi);
}

static int gro_thetb_ok(const double t[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        if (!isfinite(t[i]) || (fabs(t[i]) > GRO_GYRO_THETB_MAX)) {
            return 0;
        }
    }
    return 1;
}

/* Seed Sec 5.2.1.1.1/5.2.1.1.2 inputs; digest C sec 2.1 [DER] coefficient relations. */
int gro_gyro_cfg_check(const gro_gyro_cfg_t *cfg)
{
    int i;
    int j;
    double det;
    double gpb_dc;

    if (cfg == NULL) {
        return GRO_GYRO_EINVAL;
    }
    for (i = 0; i < GRO_GYRO_AXES; i++) {
        for (j = 0; j < GRO_GYRO_CHANNELS; j++) {
            if (!gro_gyro_finite_pos_le(cfg->gsfh[i][j], GRO_GYRO_GSF_MAX) ||
                !gro_gyro_finite_pos_le(cfg->gsfl[i][j], GRO_GYRO_GSF_MAX)) {
                return GRO_GYRO_EINVAL;
            }
        }
        if ((cfg->igy[i] != GRO_IGY_A) && (cfg->igy[i] != GRO_IGY_B) && (cfg->igy[i] != GRO_IGY_BAD)) {
            return GRO_GYRO_EINVAL;
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (!isfinite(cfg->gc[i][j]) || (fabs(cfg->gc[i][j]) > GRO_GYRO_GC_ELEM_MAX)) {
                return GRO_GYRO_EINVAL;
            }
        }
    }
    det = fsw_m3_det(cfg->gc);
    if (!(fabs(det) >= GRO_GYRO_GC_DET_MIN)) {
        return GRO_GYRO_EINVAL;
    }
    if (!gro_thetb_ok(cfg->thetb)) {
        return GRO_GYRO_EINVAL;
    }
    if (!isfinite(cfg->gpa) || !(cfg->gpa > 0.0) || !(cfg->gpa < 1.0) || !isfinite(cfg->gpb) ||
        !(cfg->gpb > 0.0) || !isfinite(cfg->gpbs) || !(cfg->gpbs > 0.0)) {
        return GRO_GYRO_EINVAL;
    }
    gpb_dc = 0.5 * (1.0 - cfg->gpa);
    if (!(fabs(cfg->gpb - gpb_dc) <= GRO_GYRO_DC_TOL * gpb_dc) ||
        !(fabs(cfg->gpbs - cfg->gpb * cfg->gpb) <= GRO_GYRO_DC_TOL * cfg->gpb * cfg->gpb)) {
        return GRO_GYRO_EINVAL;
    }
    if (cfg->ngs != GRO_IRU_COUNTER_MODULUS) {
        return GRO_GYRO_EINVAL;
    }
    if (!(cfg->dng_max > 0) || !(cfg->dng_max < cfg->nglc) || !(cfg->nglc <= cfg->ngs - cfg->dng_max)) {
        return GRO_GYRO_EINVAL;
    }
    if (cfg->fltron > 1u) {
        return GRO_GYRO_EINVAL;
    }
    return GRO_GYRO_OK;
}

/* GRO-5.2.1.1.1-R3 (power-on behaves as GYRINIT = 1). */
void gro_gyro_init(gro_gyro_state_t *s)
{
    int i;
    int j;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_GYRO_CFG_DEFAULT;
    s->nbuf = 0u;
    for (i = 0; i < GRO_GYRO_MAX_SAMPLES; i++) {
        for (j = 0; j < GRO_GYRO_AXES; j++) {
            s->buf[i].ng[j][0] = 0u;
            s->buf[i].ng[j][1] = 0u;
            s->buf[i].low_range[j] = GRO_SENSTA_HIGH;
            s->buf[i].power[j] = 0u;
        }
        s->buf[i].valid = 0u;
    }
    for (i = 0; i < GRO_GYRO_AXES; i++) {
        s->sensta[i] = GRO_SENSTA_HIGH;
        s->precond[i] = 0u;
        s->igy[i] = s->cfg.igy[i];
        for (j = 0; j < GRO_GYRO_CHANNELS; j++) {
            s->png[i][j] = 0;
            s->png_valid[i][j] = 0u;
            s->tng[i][j] = 0;
        }
        s->ngi[i] = 0.0;
        s->ngl[i] = 0.0;
        s->ngf[i] = 0.0;
        s->pngf[i] = 0.0;
        s->cnf[i] = 0.0;
        s->thetc[i] = 0.0;
        s->axis_bad[i] = (s->igy[i] == GRO_IGY_BAD) ? 1u : 0u;
        s->axis_fresh[i] = 0u;
        s->thetb[i] = s->cfg.thetb[i];
        s->wg[i] = 0.0;
        s->theta[i] = 0.0;
        s->w[i] = 0.0;
    }
    s->gyrinit = 1u;
    s->fltinit = 0u;
    s->rates_valid = 0u;
    s->n_samples = 0u;
    s->n_sample_overrun = 0u;
    s->n_iru_invalid = 0u;
    s->n_bad_flags = 0u;
    s->n_chan_unpowered = 0u;
    s->n_wraps = 0u;
    s->n_dng_implausible = 0u;
    s->n_range_change = 0u;
    s->n_gyrod = 0u;
    s->n_gyrod_empty = 0u;
    s->n_prime_stale = 0u;
    s->n_gyrocomp = 0u;
    s->n_bad_acsint = 0u;
    s->n_bad_output = 0u;
    s->n_rejected_loads = 0u;
}

/* Design guide sec 7: validated whole-table load. */
int gro_gyro_load(gro_gyro_state_t *s, const gro_gyro_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_GYRO_EINVAL;
    }
    if (gro_gyro_cfg_check(cfg) != GRO_GYRO_OK) {
        s->n_rejected_loads++;
        return GRO_GYRO_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_GYRO_OK;
}

/* GRO-5.2.1.1.1-R3. */
void gro_gyro_request_init(gro_gyro_state_t *s)
{
    if (s != NULL) {
        s->gyrinit = 1u;
    }
}

/* GRO-5.2.1.1.1-R10 (FLTINIT, Table 5-6). */
void gro_gyro_request_fltinit(gro_gyro_state_t *s)
{
    if (s != NULL) {
        s->fltinit = 1u;
    }
}

/* GRO-5.2.1.1.1-R9, -R10. */
int gro_gyro_set_prefilter(gro_gyro_state_t *s, uint8_t fltron)
{
    if (s == NULL) {
        return GRO_GYRO_EINVAL;
    }
    if (fltron > 1u) {
        s->n_rejected_loads++;
        return GRO_GYRO_EINVAL;
    }
    s->cfg.fltron = fltron;
    return GRO_GYRO_OK;
}

/* GRO-5.2.1.1.1-R8, -R9; GRO-5.2.1.1.2-R2. */
int gro_gyro_set_channel(gro_gyro_state_t *s, int axis, int igy)
{
    int old;

    if (s == NULL) {
        return GRO_GYRO_EINVAL;
    }
    if ((axis < 0) || (axis >= GRO_GYRO_AXES) ||
        ((igy != GRO_IGY_A) && (igy != GRO_IGY_B) && (igy != GRO_IGY_BAD))) {
        s->n_rejected_loads++;
        return GRO_GYRO_EINVAL;
    }
    old = (int)s->igy[axis];
    if (old == igy) {
        return GRO_GYRO_OK;
    }
    if ((old != GRO_IGY_BAD) && (igy != GRO_IGY_BAD)) {
        /* DC re-reference: the exact steady state of the linear filter for the constant offset d. */
        const double d = (double)(s->tng[axis][igy] - s->tng[axis][old]); /* [counts] */
        s->ngi[axis] += d / (2.0 * s->cfg.gpb);
        s->ngl[axis] += d / (2.0 * s->cfg.gpbs);
        s->ngf[axis] += d;
        s->pngf[axis] += d;
    } else if (igy != GRO_IGY_BAD) {
        /* bad -> good: the filter state is stale; precondition at the next GYROD. */
        s->precond[axis] = 1u;
        s->pngf[axis] = (double)s->tng[axis][igy];
    } else {
        /* good -> bad: GYROD skips the axis, GYROCOMP reports it bad. */
    }
    s->igy[axis] = (int8_t)igy;
    return GRO_GYRO_OK;
}

/* GRO-5.2.1.1.2-R6. */
int gro_gyro_set_bias(gro_gyro_state_t *s, const double thetb[3])
{
    int i;

    if (s == NULL) {
        return GRO_GYRO_EINVAL;
    }
    if ((thetb == NULL) || !gro_thetb_ok(thetb)) {
        s->n_rejected_loads++;
        return GRO_GYRO_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        s->thetb[i] = thetb[i];
    }
    return GRO_GYRO_OK;
}

/* GRO-5.2.1.1-R3, GRO-5.2.1.1.1-R2. */
void gro_gyro_sample(gro_gyro_state_t *s, const gro_iru_sample_t *smp)
{
    int k;
    uint8_t slot;

    if (s == NULL) {
        return;
    }
    if (smp == NULL) {
        s->n_bad_flags++;
        return;
    }
    for (k = 0; k < GRO_GYRO_GYROS; k++) {
        if ((smp->low_range[k] > 1u) || (smp->power[k] > 1u)) {
            s->n_bad_flags++;
            return;
        }
    }
    if (smp->valid > 1u) {
        s->n_bad_flags++;
        return;
    }
    if (smp->valid == 0u) {
        s->n_iru_invalid++;
    }
    for (k = 0; k < GRO_GYRO_GYROS; k++) {
        const uint8_t st = (smp->low_range[k] != 0u) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
        if (st != s->sensta[k]) {
            s->n_range_change++;
        }
        s->sensta[k] = st;
    }
    if (s->nbuf < GRO_GYRO_MAX_SAMPLES) {
        slot = s->nbuf;
        s->nbuf++;
    } else {
        slot = (uint8_t)(GRO_GYRO_MAX_SAMPLES - 1);
        s->n_sample_overrun++;
    }
    s->buf[slot] = *smp;
    s->n_samples++;
}

/* GRO-5.2.1.1.1-R5, -R6, -R7 for one channel sample. Returns 1 if the channel was differenced. */
static int gro_gyrod_channel(gro_gyro_state_t *s, int i, int j, const gro_iru_sample_t *b)
{
    const int k = (int)GRO_GYRO_OF[i][j];
    const int32_t ng = (int32_t)b->ng[i][j];
    int32_t dng;

    if (b->power[k] == 0u) {
        s->png_valid[i][j] = 0u; /* the counter restarts from 0 at power-on (sim gro_iru) */
        s->n_chan_unpowered++;
        return 0;
    }
    if (s->png_valid[i][j] == 0u) {
        s->png[i][j] = ng; /* seed: DNG = 0 on this sample (R3) */
        s->png_valid[i][j] = 1u;
        return 1;
    }
    dng = ng - s->png[i][j]; /* R5 */
    s->png[i][j] = ng;
    if ((dng > s->cfg.nglc) || (dng < -s->cfg.nglc)) { /* R6, strict > */
        dng = (dng > 0) ? (dng - s->cfg.ngs) : (dng + s->cfg.ngs);
        s->n_wraps++;
    }
    if ((dng > s->cfg.dng_max) || (dng < -s->cfg.dng_max)) {
        s->n_dng_implausible++;
        return 1;
    }
    s->tng[i][j] += (int64_t)dng; /* R7 */
    return 1;
}

/* GRO-5.2.1.1.1-R1..R3, R5..R11; GRO-5.2.1.1-R1, -R2. */
void gro_gyrod(gro_gyro_state_t *s)
{
    int n;
    int i;
    int j;
    uint8_t prime_counted[GRO_GYRO_AXES] = { 0u, 0u, 0u };

    if (s == NULL) {
        return;
    }
    if (s->gyrinit != 0u) { /* R3 */
        for (i = 0; i < GRO_GYRO_AXES; i++) {
            for (j = 0; j < GRO_GYRO_CHANNELS; j++) {
                s->png_valid[i][j] = 0u; /* PNG = NG of the first set processed below */
                s->tng[i][j] = 0;
            }
            s->ngi[i] = 0.0;
            s->ngl[i] = 0.0;
            s->pngf[i] = 0.0;
            s->ngf[i] = 0.0;
            s->precond[i] = 0u;
        }
        s->gyrinit = 0u;
    }
    if (s->nbuf == 0u) {
        s->n_gyrod_empty++;
    }
    for (n = 0; (n < (int)s->nbuf) && (n < GRO_GYRO_MAX_SAMPLES); n++) {
        for (i = 0; i < GRO_GYRO_AXES; i++) {
            for (j = 0; j < GRO_GYRO_CHANNELS; j++) {
                const int counted = gro_gyrod_channel(s, i, j, &s->buf[n]);
                if ((counted != 0) && (s->igy[i] != GRO_IGY_BAD) && ((int)s->igy[i] == j)) {
                    prime_counted[i] = 1u;
                }
            }
        }
    }
    s->nbuf = 0u;

    for (i = 0; i < GRO_GYRO_AXES; i++) {
        double tng;
        if (s->igy[i] == GRO_IGY_BAD) { /* R8 */
            s->axis_fresh[i] = 0u;
            continue;
        }
        s->axis_fresh[i] = prime_counted[i];
        if (prime_counted[i] == 0u) {
            s->n_prime_stale++;
        }
        tng = (double)s->tng[i][(int)s->igy[i]]; /* R9: j = IGY_i + 1 (1-based) */
        if ((s->cfg.fltron != 0u) && (s->fltinit == 0u) && (s->precond[i] == 0u)) {
            const double ngt1 = tng + s->cfg.gpa * s->ngi[i];
            const double ngt2 = ngt1 + s->ngi[i] + s->cfg.gpa * s->ngl[i];
            s->ngi[i] = ngt1;
            s->ngf[i] = s->cfg.gpbs * (ngt2 + s->ngl[i]);
            s->ngl[i] = ngt2;
        } else { /* R10: bypass / transient-free preconditioning */
            s->ngf[i] = tng;
            s->ngi[i] = tng / (2.0 * s->cfg.gpb);
            s->ngl[i] = tng / (2.0 * s->cfg.gpbs);
            s->precond[i] = 0u;
        }
    }
    s->fltinit = 0u;
    s->n_gyrod++;
}

/* GRO-5.2.1.1.2-R1..R8; GRO-5.2.1.1-R1. */
void gro_gyrocomp(gro_gyro_state_t *s, uint32_t acsint_ms)
{
    double dt;
    double cnf[GRO_GYRO_AXES];
    double thetc[GRO_GYRO_AXES];
    double wg[3];
    double theta[3];
    double w[3];
    int i;

    if (s == NULL) {
        return;
    }
    if ((acsint_ms != 256u) && (acsint_ms != 512u)) {
        s->n_bad_acsint++;
        return;
    }
    dt = (double)acsint_ms * 1.0e-3; /* Table 5-6: ACSINT in ms -> s */
    for (i = 0; i < GRO_GYRO_AXES; i++) {
        if (s->igy[i] == GRO_IGY_BAD) {
            cnf[i] = 0.0;
            thetc[i] = 0.0;
        } else {
            const int j = (int)s->igy[i];
            const int k = (int)GRO_GYRO_OF[i][j];
            const double gsf = (s->sensta[k] == GRO_SENSTA_HIGH) ? s->cfg.gsfh[i][j] : s->cfg.gsfl[i][j];
            cnf[i] = s->ngf[i] - s->pngf[i]; /* R2 */
            thetc[i] = gsf * cnf[i];         /* R3, R4 */
        }
    }
    fsw_m3_mul_v((const double(*)[3])s->cfg.gc, thetc, wg); /* R5 */
    for (i = 0; i < 3; i++) {
        theta[i] = wg[i] - s->thetb[i] * dt; /* R6 */
        w[i] = theta[i] / dt;                /* R7 */
    }
    if (!fsw_v3_finite(wg) || !fsw_v3_finite(theta) || !fsw_v3_finite(w)) {
        s->n_bad_output++;
        s->rates_valid = 0u;
        return;
    }
    for (i = 0; i < GRO_GYRO_AXES; i++) {
        if (s->igy[i] == GRO_IGY_BAD) {
            s->axis_bad[i] = 1u; /* PNGF held */
        } else {
            s->axis_bad[i] = 0u;
            s->pngf[i] = s->ngf[i]; /* R2 */
        }
        s->cnf[i] = cnf[i];
        s->thetc[i] = thetc[i];
        s->wg[i] = wg[i];
        s->theta[i] = theta[i];
        s->w[i] = w[i];
    }
    s->rates_valid = 1u;
    s->n_gyrocomp++;
}
