/*
 * gro_stardat.c - GRO OBC FHST data processing, STARDAT (seed Sec 5.2.1.3).
 * Requirements: GRO-5.2.1.3-R1..R11. See gro_stardat.h for the algorithm, frames and fault handling.
 */
#include "gro_stardat.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"
#include "gro_icd_scales.h"

#define GRO_STARDAT_KST_DEFAULT GRO_ICD_FHST1_FHST1_H_SCALE /* 7 arcsec [rad/count]: gro.dbc FHSTn_H/V (all four equal) */
#define GRO_STARDAT_INV_SQRT2 0.70710678118654752440

/* Digest C sec 6 item 3: identity BASD sets, App. A.8 axes (sim/devices/gro_fhst.hpp). */
void gro_stardat_cfg_default(gro_stardat_cfg_t *cfg)
{
    unsigned p;
    unsigned m;
    unsigned n;
    unsigned i;
    unsigned j;
    const double r = GRO_STARDAT_INV_SQRT2;

    if (cfg == NULL) {
        return;
    }
    for (p = 0u; p < GRO_STARDAT_NPOLY; p++) {
        for (m = 0u; m < GRO_FHST_UNITS; m++) {
            for (n = 0u; n < GRO_STARDAT_NCOEF; n++) {
                cfg->basd[p][m][n] = 0.0;
            }
            /* self coefficient: c3* (H sets, even p) or c2* (V sets, odd p) = 1 -> identity */
            cfg->basd[p][m][((p % 2u) == 0u) ? 2u : 1u] = 1.0;
        }
    }
    for (m = 0u; m < GRO_FHST_UNITS; m++) {
        for (i = 0u; i < 3u; i++) {
            for (j = 0u; j < 3u; j++) {
                cfg->kf[m][i][j] = 0.0;
            }
        }
    }
    cfg->kst = GRO_STARDAT_KST_DEFAULT;
    /* FHST 1 (App. A.8.1) */
    cfg->xt[0][0] = -r;
    cfg->xt[0][1] = -r;
    cfg->xt[0][2] = 0.0;
    cfg->yt[0][0] = 0.0;
    cfg->yt[0][1] = 0.0;
    cfg->yt[0][2] = 1.0;
    cfg->zt[0][0] = -r;
    cfg->zt[0][1] = r;
    cfg->zt[0][2] = 0.0;
    /* FHST 2 (App. A.8.2) */
    cfg->xt[1][0] = -r;
    cfg->xt[1][1] = r;
    cfg->xt[1][2] = 0.0;
    cfg->yt[1][0] = 0.0;
    cfg->yt[1][1] = 0.0;
    cfg->yt[1][2] = -1.0;
    cfg->zt[1][0] = -r;
    cfg->zt[1][1] = -r;
    cfg->zt[1][2] = 0.0;
}

gro_stardat_cfg_status_t gro_stardat_cfg_check(const gro_stardat_cfg_t *cfg)
{
    unsigned p;
    unsigned m;
    unsigned n;
    unsigned i;

    if (cfg == NULL) {
        return GRO_STARDAT_CFG_NULL;
    }
    for (p = 0u; p < GRO_STARDAT_NPOLY; p++) {
        for (m = 0u; m < GRO_FHST_UNITS; m++) {
            for (n = 0u; n < GRO_STARDAT_NCOEF; n++) {
                if (!isfinite(cfg->basd[p][m][n])) {
                    return GRO_STARDAT_CFG_NONFINITE;
                }
            }
        }
    }
    for (m = 0u; m < GRO_FHST_UNITS; m++) {
        for (i = 0u; i < 3u; i++) {
            if (!fsw_v3_finite(cfg->kf[m][i])) {
                return GRO_STARDAT_CFG_NONFINITE;
            }
        }
        if (!fsw_v3_finite(cfg->xt[m]) || !fsw_v3_finite(cfg->yt[m]) ||
            !fsw_v3_finite(cfg->zt[m])) {
            return GRO_STARDAT_CFG_NONFINITE;
        }
    }
    if (!isfinite(cfg->kst)) {
        return GRO_STARDAT_CFG_NONFINITE;
    }
    if (!(cfg->kst > 0.0) || (cfg->kst > GRO_STARDAT_MAX_KST)) {
        return GRO_STARDAT_CFG_KST;
    }
    for (m = 0u; m < GRO_FHST_UNITS; m++) {
        double c[3];
        const double tol = GRO_STARDAT_AXIS_TOL;
        if ((fabs(fsw_v3_norm(cfg->xt[m]) - 1.0) > tol) || (fabs(fsw_v3_norm(cfg->yt[m]) - 1.0) > tol) ||
            (fabs(fsw_v3_norm(cfg->zt[m]) - 1.0) > tol) || (fabs(fsw_v3_dot(cfg->xt[m], cfg->yt[m])) > tol) ||
            (fabs(fsw_v3_dot(cfg->yt[m], cfg->zt[m])) > tol) || (fabs(fsw_v3_dot(cfg->zt[m], cfg->xt[m])) > tol)) {
            return GRO_STARDAT_CFG_AXES;
        }
        fsw_v3_cross(cfg->xt[m], cfg->yt[m], c);
        if (!(fsw_v3_dot(c, cfg->zt[m]) > 0.0)) {
            return GRO_STARDAT_CFG_AXES;
        }
    }
    return GRO_STARDAT_CFG_OK;
}

/* R10: store BASD values, use c3* - 1 (H sets) / c2* - 1 (V sets). Caller has checked cfg. */
static void gro_stardat_apply(gro_stardat_state_t *s, const gro_stardat_cfg_t *cfg)
{
    unsigned p;
    unsigned m;
    unsigned n;

    s->cfg = *cfg;
    for (p = 0u; p < GRO_STARDAT_NPOLY; p++) {
        for (m = 0u; m < GRO_FHST_UNITS; m++) {
            for (n = 0u; n < GRO_STARDAT_NCOEF; n++) {
                s->coef[p][m][n] = cfg->basd[p][m][n];
            }
            s->coef[p][m][((p % 2u) == 0u) ? 2u : 1u] -= 1.0;
        }
    }
}

void gro_stardat_init(gro_stardat_state_t *s)
{
    gro_stardat_cfg_t def;
    unsigned i;

    if (s == NULL) {
        return;
    }
    gro_stardat_cfg_default(&def);
    gro_stardat_apply(s, &def);
    s->w.hht = s->w.vvt = s->w.hhi = s->w.vvi = 0.0;
    s->w.bhf = s->w.bvf = s->w.bbf = s->w.bht = s->w.bvt = s->w.bbt = 0.0;
    s->w.hhm1 = s->w.vvm1 = s->w.hhm2 = s->w.vvm2 = s->w.hhm3 = s->w.vvm3 = 0.0;
    s->w.phim = s->w.thetam = 0.0;
    s->w.tphi = s->w.ttheta = s->w.x = 0.0;
    s->fhst = 0u;
    s->valid = 0u;
    s->is = 0.0;
    s->xsc = 0.0;
    s->ysc = 0.0;
    s->zsc = 0.0;
    for (i = 0u; i < 3u; i++) {
        s->xt[i] = 0.0;
        s->yt[i] = 0.0;
        s->zt[i] = 0.0;
    }
    s->n_cycles = 0u;
    s->n_computed = 0u;
    s->n_bad_input = 0u;
    s->n_range = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
}

gro_stardat_cfg_status_t gro_stardat_load(gro_stardat_state_t *s, const gro_stardat_cfg_t *cand)
{
    gro_stardat_cfg_status_t st;

    if (s == NULL) {
        return GRO_STARDAT_CFG_NULL;
    }
    st = gro_stardat_cfg_check(cand);
    if (st != GRO_STARDAT_CFG_OK) {
        s->n_load_rejected++;
        return st;
    }
    gro_stardat_apply(s, cand);
    s->n_load_ok++;
    return GRO_STARDAT_CFG_OK;
}

/* GRO-5.2.1.3-R3: the 19-term cubic, terms in the seed's order. */
double gro_stardat_poly(double h, double v, double x, const double c[GRO_STARDAT_NCOEF])
{
    if (c == NULL) {
        return 0.0;
    }
    return c[0] + c[1] * v + c[2] * h + c[3] * x                                 /* 1..4 */
           + c[4] * v * v + c[5] * v * h + c[6] * v * x                          /* 5..7 */
           + c[7] * h * h + c[8] * h * x + c[9] * x * x                          /* 8..10 */
           + c[10] * v * v * v + c[11] * v * v * h + c[12] * v * v * x           /* 11..13 */
           + c[13] * v * h * h + c[14] * v * h * x                               /* 14..15 */
           + c[15] * v * x * x + c[16] * h * h * h + c[17] * h * h * x           /* 16..18 */
           + c[18] * h * x * x;                                                  /* 19 */
}

/* tan(a) ~ a (1 + a^2 (1/3 + a^2 2/15)). GRO-5.2.1.3-R9. */
static double gro_stardat_tan_series(double a)
{
    const double a2 = a * a;
    return a * (1.0 + a2 * ((1.0 / 3.0) + a2 * (2.0 / 15.0)));
}

/* GRO-5.2.1.3-R2 (selection), -R4..R8 (steps 1-5), -R9 (step 6), -R11 (outputs). */
void gro_stardat_step(gro_stardat_state_t *s, const gro_stardat_input_t *in, unsigned m)
{
    gro_stardat_work_t w;
    double h;
    double v;
    double ts;
    double is;
    double zsc;
    double xsc;
    double ysc;
    unsigned i;

    if ((s == NULL) || (in == NULL)) {
        return;
    }
    s->n_cycles++;
    s->valid = 0u;
    if (m >= GRO_FHST_UNITS) {
        s->n_bad_input++;
        return;
    }
    /* R2: selection */
    h = in->h[m];
    v = in->v[m];
    ts = in->ts[m];
    is = in->is[m];
    if (!isfinite(h) || !isfinite(v) || !isfinite(ts) || !isfinite(is) || !fsw_v3_finite(in->bes) ||
        !fsw_v3_finite(in->mds)) {
        s->n_bad_input++;
        return;
    }

    /* Step 1 (R4): flat field and temperature */
    w.hht = gro_stardat_poly(h, v, ts, s->coef[GRO_STARDAT_A][m]) + h;
    w.vvt = gro_stardat_poly(h, v, ts, s->coef[GRO_STARDAT_B][m]) + v;
    /* Step 2 (R5): star intensity */
    w.hhi = gro_stardat_poly(w.hht, w.vvt, is, s->coef[GRO_STARDAT_C][m]) + w.hht;
    w.vvi = gro_stardat_poly(w.hht, w.vvt, is, s->coef[GRO_STARDAT_D][m]) + w.vvt;
    /* Step 3 (R6): field along the FHST axes, torquer contribution, ZT compensation */
    w.bhf = fsw_v3_dot(in->bes, s->cfg.xt[m]);
    w.bvf = fsw_v3_dot(in->bes, s->cfg.yt[m]);
    w.bbf = fsw_v3_dot(in->bes, s->cfg.zt[m]);
    w.bht = w.bhf + fsw_v3_dot(s->cfg.kf[m][0], in->mds);
    w.bvt = w.bvf + fsw_v3_dot(s->cfg.kf[m][1], in->mds);
    w.bbt = w.bbf + fsw_v3_dot(s->cfg.kf[m][2], in->mds);
    w.hhm1 = gro_stardat_poly(w.hhi, w.vvi, w.bbt, s->coef[GRO_STARDAT_EB][m]) + w.hhi;
    w.vvm1 = gro_stardat_poly(w.hhi, w.vvi, w.bbt, s->coef[GRO_STARDAT_FB][m]) + w.vvi;
    /* Step 4 (R7): XT compensation */
    w.hhm2 = gro_stardat_poly(w.hhm1, w.vvm1, w.bht, s->coef[GRO_STARDAT_EH][m]) + w.hhm1;
    w.vvm2 = gro_stardat_poly(w.hhm1, w.vvm1, w.bht, s->coef[GRO_STARDAT_FH][m]) + w.vvm1;
    /* Step 5 (R8): YT compensation, counts -> rad */
    w.hhm3 = gro_stardat_poly(w.hhm2, w.vvm2, w.bvt, s->coef[GRO_STARDAT_EV][m]) + w.hhm2;
    w.vvm3 = gro_stardat_poly(w.hhm2, w.vvm2, w.bvt, s->coef[GRO_STARDAT_FV][m]) + w.vvm2;
    w.phim = s->cfg.kst * w.hhm3;
    w.thetam = s->cfg.kst * w.vvm3;
    if (!isfinite(w.phim) || !isfinite(w.thetam) || (fabs(w.phim) > GRO_STARDAT_MAX_ANGLE_RAD) ||
        (fabs(w.thetam) > GRO_STARDAT_MAX_ANGLE_RAD)) {
        s->n_range++;
        return;
    }
    /* Step 6 (R9): position coordinates and LOS */
    w.tphi = gro_stardat_tan_series(w.phim);
    w.ttheta = gro_stardat_tan_series(w.thetam);
    w.x = w.ttheta * w.ttheta + w.tphi * w.tphi;
    zsc = 1.0 - w.x / 2.0 + (3.0 / 8.0) * w.x * w.x - (5.0 / 16.0) * w.x * w.x * w.x;
    xsc = -zsc * w.ttheta;
    ysc = zsc * w.tphi;

    /* R11: outputs */
    s->w = w;
    s->fhst = (uint8_t)m;
    s->is = is;
    s->xsc = xsc;
    s->ysc = ysc;
    s->zsc = zsc;
    for (i = 0u; i < 3u; i++) {
        s->xt[i] = s->cfg.xt[m][i];
        s->yt[i] = s->cfg.yt[m][i];
        s->zt[i] = s->cfg.zt[m][i];
    }
    s->valid = 1u;
    s->n_computed++;
}
