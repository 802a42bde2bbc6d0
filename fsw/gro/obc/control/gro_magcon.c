/*
 * gro_magcon.c - GRO OBC MAGCON. Seed 000 Sec 5.2.4.4; digest E sec 2.4; D-101, D-104, D-105.
 * Requirements: GRO-5.2.4.4-R1..R13. See gro_magcon.h.
 */
#include "gro_magcon.h"

#include <math.h>
#include <stddef.h>

#define XTDE_MAX 100.0
#define DCYLMT_MAX 1000000
#define TSML_MAX 10.0

/* D-105. KBT: rows = torquer axes in body from App. A.6 (2-1-3: theta = 48.1842 deg about +Y, phi = 45
 * deg about +X, psi = 0), the simulator's sim/devices/gro_mta axes; = ACE AMB to 5 digits. */
#define KBT_CT 0.66673801887260600
#define KBT_ST 0.74529216699884380
#define KBT_SS 0.52700114525009920 /* sin(phi) sin(theta) */
#define KBT_CF 0.70710678118654752
#define KBT_SC 0.47145497441970400 /* sin(phi) cos(theta) */

const gro_magcon_cfg_t GRO_MAGCON_CFG_DEFAULT = {
    { 0.70710678118654752, 0.70710678118654752, 0.48480962024633706, 0.87461970713939582 },
    { 250.0, 250.0, 250.0 },                    /* KM (ACE CM)                                */
    { { KBT_CT, 0.0, -KBT_ST }, { KBT_SS, KBT_CF, KBT_SC }, { KBT_SS, -KBT_CF, KBT_SC } },
    { 1.02228, 1.02228, 1.02228 },              /* XTDE (Table 5-2)                           */
    GRO_MAGCON_KMD_REG,                         /* KMD (ACE CMD)                              */
    1u,                                         /* CENFLAG                                    */
    3.0303e-5,                                  /* CENT = 1 / (2 x 16 500 s)                  */
    100,                                        /* DCYLMT: a decay every 101 x 0.512 = 51.712 s */
    0.999060224,                                /* EADT1 = exp(-51.712 / 55 000 s)            */
    0.990641880,                                /* EADT2 = exp(-51.712 / 5 500 s)             */
    10.0,                                       /* XLIM [ft lbf s]                            */
    0.512,                                      /* TSML [s]                                   */
    450.0                                       /* hw_max [ft lbf s]                          */
};

void gro_magcon_cfg_default(gro_magcon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_MAGCON_CFG_DEFAULT;
    }
}

static int in_range(double v, double lo, double hi)
{
    return isfinite(v) && (v >= lo) && (v <= hi);
}

int gro_magcon_cfg_check(const gro_magcon_cfg_t *c)
{
    int i, j, k;

    if (c == NULL) {
        return GRO_MAGCON_EINVAL;
    }
    if (gro_wheel_geom_check(&c->geom) != GRO_WHEEL_GEOM_OK) {
        return GRO_MAGCON_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        if (!in_range(c->km[i], 0.0, GRO_MAGCON_KM_MAX) || !(c->km[i] > 0.0) ||
            !in_range(c->xtde[i], 0.0, XTDE_MAX) || !(c->xtde[i] > 0.0)) {
            return GRO_MAGCON_EINVAL;
        }
        for (j = 0; j < 3; j++) {
            double d = 0.0;
            if (!in_range(c->kbt[i][j], -1.0 - GRO_MAGCON_KBT_TOL, 1.0 + GRO_MAGCON_KBT_TOL)) {
                return GRO_MAGCON_EINVAL;
            }
            for (k = 0; k < 3; k++) {
                d += c->kbt[i][k] * c->kbt[j][k];
            }
            if (!(fabs(d - ((i == j) ? 1.0 : 0.0)) <= GRO_MAGCON_KBT_TOL)) {
                return GRO_MAGCON_EINVAL;
            }
        }
    }
    if (!(c->kmd > 0) || !(c->kmd <= GRO_MAGCON_KMD_REG) || (c->cenflag > 1u) ||
        !in_range(c->cent, 0.0, 1.0) || !(c->dcylmt >= 1) || !(c->dcylmt <= DCYLMT_MAX) ||
        !in_range(c->eadt1, 0.0, 1.0) || !(c->eadt1 > 0.0) || !in_range(c->eadt2, 0.0, 1.0) ||
        !(c->eadt2 > 0.0) || !in_range(c->xlim, 0.0, 600.0) || !in_range(c->tsml, 0.0, TSML_MAX) ||
        !(c->tsml > 0.0) || !in_range(c->hw_max, 0.0, 600.0) || !(c->hw_max > 0.0)) {
        return GRO_MAGCON_EINVAL;
    }
    return GRO_MAGCON_OK;
}

static void zero_outputs(gro_magcon_state_t *s)
{
    int i;
    for (i = 0; i < 3; i++) {
        s->m[i] = 0.0;
        s->mtorq[i] = 0.0;
        s->cnt[i] = 0;
        s->ml[i] = 0.0;
    }
    s->send = 0u;
    s->cmd_valid = 0u;
}

static void reset_law(gro_magcon_state_t *s)
{
    int i;
    for (i = 0; i < 3; i++) {
        s->peakp[i] = 0.0;
        s->peakn[i] = 0.0;
        s->hcent[i] = 0.0;
        s->counter[i] = 0;
    }
}

void gro_magcon_init(gro_magcon_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_MAGCON_CFG_DEFAULT;
    s->maginit = 1u;
    s->failw = 0u;
    reset_law(s);
    for (i = 0; i < 3; i++) {
        s->h[i] = 0.0;
        s->hd[i] = 0.0;
    }
    zero_outputs(s);
    s->n_step = 0u;
    s->n_bad_field = 0u;
    s->n_bad_hw = 0u;
    s->n_bad_failw = 0u;
    s->n_clamped = 0u;
    s->n_rejected_loads = 0u;
}

int gro_magcon_load(gro_magcon_state_t *s, const gro_magcon_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_MAGCON_EINVAL;
    }
    if (gro_magcon_cfg_check(cfg) != GRO_MAGCON_OK) {
        s->n_rejected_loads++;
        return GRO_MAGCON_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_MAGCON_OK;
}

void gro_magcon_request_init(gro_magcon_state_t *s)
{
    if (s != NULL) {
        s->maginit = 1u;
    }
}

/* RND(A) = sign(A) floor(|A| + 0.5) (R12), saturated far outside any KMD. */
static int32_t rnd(double a)
{
    const double r = floor(fabs(a) + 0.5);
    const double rr = (r > 1.0e9) ? 1.0e9 : r;
    return (a >= 0.0) ? (int32_t)rr : -(int32_t)rr;
}

/* GRO-5.2.4.4-R2..R13. */
int gro_magcon_step(gro_magcon_state_t *s, const gro_magcon_input_t *in)
{
    const gro_magcon_cfg_t *c;
    double hd[3], m[3];
    int i, j;

    if (s == NULL) {
        return GRO_MAGCON_EINVAL;
    }
    s->n_step++;
    if (in == NULL) {
        s->n_bad_field++;
        zero_outputs(s);
        return GRO_MAGCON_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        if ((in->be_valid != 1u) || !isfinite(in->be[i]) || !(fabs(in->be[i]) <= GRO_MAGCON_BE_MAX)) {
            s->n_bad_field++;
            zero_outputs(s);
            return GRO_MAGCON_EINVAL;
        }
    }
    c = &s->cfg;
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        if (!isfinite(in->hw[j]) || !(fabs(in->hw[j]) <= c->hw_max)) {
            s->n_bad_hw++;
            zero_outputs(s);
            return GRO_MAGCON_EINVAL;
        }
    }
    if (in->failw <= GRO_RW_FAILW_MAX) {
        s->failw = in->failw;
    } else {
        s->n_bad_failw++;
    }
    if (s->maginit != 0u) { /* R2 */
        reset_law(s);
        s->maginit = 0u;
    }
    gro_wheel_body_momentum_failw(&c->geom, in->hw, s->failw, s->h); /* R3, R4 */

    for (i = 0; i < 3; i++) {
        s->counter[i]++; /* R5 (D-104: every cycle, not only on a new positive peak) */
        if (s->h[i] > s->peakp[i]) {
            s->peakp[i] = s->h[i];
        }
        if (s->h[i] < s->peakn[i]) {
            s->peakn[i] = s->h[i];
        }
        if (s->counter[i] > c->dcylmt) { /* R6, R7 (D-104: the HCENT step once per decay) */
            s->peakp[i] *= c->eadt2;
            s->peakn[i] *= c->eadt2;
            s->hcent[i] *= c->eadt1;
            s->counter[i] = 0;
            s->hcent[i] += c->tsml * c->cent * (s->peakp[i] + s->peakn[i]) * (double)c->dcylmt;
        }
        if (fabs(s->hcent[i]) > c->xlim) { /* R8 */
            s->hcent[i] = (s->hcent[i] >= 0.0) ? c->xlim : -c->xlim;
        }
        hd[i] = ((c->cenflag == 1u) ? (s->h[i] + s->hcent[i]) : s->h[i]) * GRO_MAGCON_FTLBFS_TO_NMS; /* R9 */
        s->hd[i] = hd[i];
    }
    /* R10: M = B x HD, then M_i = -KM_i M_i */
    m[0] = in->be[1] * hd[2] - in->be[2] * hd[1];
    m[1] = in->be[2] * hd[0] - in->be[0] * hd[2];
    m[2] = in->be[0] * hd[1] - in->be[1] * hd[0];
    for (i = 0; i < 3; i++) {
        s->m[i] = -c->km[i] * m[i];
    }
    for (i = 0; i < 3; i++) {
        int32_t n;
        s->mtorq[i] = c->kbt[i][0] * s->m[0] + c->kbt[i][1] * s->m[1] + c->kbt[i][2] * s->m[2]; /* R11 */
        n = rnd(s->mtorq[i] * c->xtde[i]);                                                        /* R12 */
        if (n > c->kmd) {
            n = c->kmd;
            s->n_clamped++;
        } else if (n < -c->kmd) {
            n = -c->kmd;
            s->n_clamped++;
        } else {
            /* in range */
        }
        s->cnt[i] = n;
        s->ml[i] = (double)n / c->xtde[i]; /* R13 */
    }
    s->cmd_valid = 1u;
    s->send = (in->cmdmag == 1u) ? 1u : 0u; /* R13 */
    return GRO_MAGCON_OK;
}
