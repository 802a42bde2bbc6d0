/*
 * gro_attmeas.c - GRO OBC ATTEST measurement processing (seed Sec 5.2.3.4; see gro_attmeas.h).
 */
#include "gro_attmeas.h"

#include <math.h>
#include <string.h>

#include "gro_appc.h"
#include "fsw_counts.h"
#include "fsw_vec.h"

#define ABS_MAG_BOUND 3000.0 /* |IS| bound [0.01 mag] (+-30 mag) */

static int flag_ok(uint8_t f)
{
    return f <= 1u;
}

static int v3_bounded(const double v[3], double bound)
{
    return fsw_v3_finite(v) && fabs(v[0]) <= bound && fabs(v[1]) <= bound && fabs(v[2]) <= bound;
}

static void v3_set(double out[3], double x, double y, double z)
{
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* Right-handed orthonormal triad within GRO_ATTMEAS_AXIS_TOL. */
static int triad_ok(const double x[3], const double y[3], const double z[3])
{
    double c[3];
    if (!fsw_v3_finite(x) || !fsw_v3_finite(y) || !fsw_v3_finite(z)) {
        return 0;
    }
    if (fabs(fsw_v3_norm(x) - 1.0) > GRO_ATTMEAS_AXIS_TOL || fabs(fsw_v3_norm(y) - 1.0) > GRO_ATTMEAS_AXIS_TOL ||
        fabs(fsw_v3_norm(z) - 1.0) > GRO_ATTMEAS_AXIS_TOL) {
        return 0;
    }
    if (fabs(fsw_v3_dot(x, y)) > GRO_ATTMEAS_AXIS_TOL || fabs(fsw_v3_dot(y, z)) > GRO_ATTMEAS_AXIS_TOL ||
        fabs(fsw_v3_dot(x, z)) > GRO_ATTMEAS_AXIS_TOL) {
        return 0;
    }
    fsw_v3_cross(x, y, c);
    return fsw_v3_dot(c, z) > 0.0;
}

static void meas_clear(gro_attmeas_meas_t *out)
{
    memset(out, 0, sizeof(*out));
    out->sensor = (uint8_t)GRO_ATTMEAS_NONE;
    out->r[0] = 1.0;
    out->r[1] = 1.0;
    out->reason[0] = (uint8_t)GRO_ATTMEAS_R_NOT_TRIED;
    out->reason[1] = (uint8_t)GRO_ATTMEAS_R_NOT_TRIED;
}

/* Clears the per-measurement outputs of a rejected measurement (keeps obs, the corrected values, and the
 * selection bookkeeping fields). */
static void meas_zero_values(gro_attmeas_meas_t *out)
{
    int k, j;
    out->vsd = 0u;
    for (k = 0; k < 2; ++k) {
        out->pred[k] = 0.0;
        out->z[k] = 0.0;
        out->r[k] = 1.0;
        for (j = 0; j < GRO_ATTMEAS_NSTATE; ++j) {
            out->h[k][j] = 0.0;
        }
    }
}

/* Saved-input validation shared by every path. SEPA unit within tolerance, vectors finite and bounded. */
static int input_ok(const gro_attmeas_input_t *in)
{
    double qn;
    if (!isfinite(in->sepa[0]) || !isfinite(in->sepa[1]) || !isfinite(in->sepa[2]) || !isfinite(in->sepa[3])) {
        return 0;
    }
    qn = sqrt(in->sepa[0] * in->sepa[0] + in->sepa[1] * in->sepa[1] + in->sepa[2] * in->sepa[2] +
              in->sepa[3] * in->sepa[3]);
    if (fabs(qn - 1.0) > GRO_ATTMEAS_QNORM_TOL) {
        return 0;
    }
    if (!v3_bounded(in->vxs, GRO_ATTMEAS_MAX_SPEED) || !v3_bounded(in->vexs, GRO_ATTMEAS_MAX_SPEED) ||
        !v3_bounded(in->wu, GRO_ATTMEAS_MAX_RATE) || !v3_bounded(in->rxs, 1.0e6) || !v3_bounded(in->sixs, 2.0)) {
        return 0;
    }
    if (!flag_ok(in->staru[0]) || !flag_ok(in->staru[1]) || !flag_ok(in->ocstats[0]) ||
        !flag_ok(in->ocstats[1]) || !flag_ok(in->sunps) || !flag_ok(in->cmdbkt)) {
        return 0;
    }
    return 1;
}

/* ECI -> body matrix A(SEPA) (XFORM J = -1 is A v, J = +1 is A^T v; digest D sec 2.4.3). */
static void sepa_matrix(const double q[4], double a[3][3])
{
    (void)gro_eulerc(q, 1, a); /* validated unit (input_ok); normalising removes the residual */
}

/* ---------------------------------------------------------------------------------------- config */

void gro_attmeas_cfg_default(gro_attmeas_cfg_t *cfg)
{
    int i, j;
    const double c60 = 0.5;
    const double s60 = 0.86602540378443864676;
    const double c2 = 0.99939082701909573001; /* cos 2 deg */
    const double s2 = 0.03489949670250097165; /* sin 2 deg */
    static const int16_t off[GRO_ATTMEAS_NFOV][2] = {{0, 0}, {1029, 1029}, {-1029, 1029}, {-1029, -1029},
                                                     {1029, -1029}};
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof(*cfg));
    cfg->ci = 1.0 / 299792.458;
    cfg->tmd = 0.384;
    cfg->rl = 2.35e-9;
    cfg->ru = 5.29e-9;
    cfg->rlm = 1.22e-3;
    cfg->ks = 1.5e-4;
    cfg->vlow = 1.5e-4;
    cfg->vhigh = 5.0e-3;
    cfg->scp11i = -31;
    cfg->cat = gro_star_table;
    cfg->ncamax = GRO_STAR_TABLE_N;
    cfg->nfalim = 3u;
    for (i = 0; i < GRO_ATTMEAS_NFHST; ++i) {
        cfg->maxfov[i] = (uint8_t)GRO_ATTMEAS_NFOV;
        cfg->nfovo[i] = 1u;
        for (j = 0; j < GRO_ATTMEAS_NFOV; ++j) {
            cfg->hrfov[i][j] = off[j][0];
            cfg->vrfov[i][j] = off[j][1];
        }
    }
    cfg->rf = 1.10e-7;
    cfg->rsn = 1.0 / 1.495978707e8;
    /* App. A.9 (sim/devices/gro_fss mounting): rows of body_to_head. */
    v3_set(cfg->xf[0], 0.0, 1.0, 0.0);
    v3_set(cfg->yf[0], -s60, 0.0, c60);
    v3_set(cfg->zf[0], c60, 0.0, s60);
    v3_set(cfg->xf[1], 0.0, 1.0, 0.0);
    v3_set(cfg->yf[1], s2, 0.0, c2);
    v3_set(cfg->zf[1], c2, 0.0, -s2);
    cfg->xpc_lo = -0.6249;
    cfg->xpc_hi = 0.6249;
    cfg->ypc_lo = -0.6249;
    cfg->ypc_hi = 0.6249;
    cfg->st[0] = 1u;
}

gro_attmeas_cfg_status_t gro_attmeas_cfg_check(const gro_attmeas_cfg_t *c)
{
    int i, j;
    uint32_t n;
    if (c == NULL) {
        return GRO_ATTMEAS_CFG_NULL;
    }
    if (!isfinite(c->ci) || !isfinite(c->tmd) || !isfinite(c->rl) || !isfinite(c->ru) || !isfinite(c->rlm) ||
        !isfinite(c->ks) || !isfinite(c->vlow) || !isfinite(c->vhigh) || !isfinite(c->rf) || !isfinite(c->rsn) ||
        !isfinite(c->xpc_lo) || !isfinite(c->xpc_hi) || !isfinite(c->ypc_lo) || !isfinite(c->ypc_hi)) {
        return GRO_ATTMEAS_CFG_NONFINITE;
    }
    if (!(c->ci > 0.0 && c->ci <= GRO_ATTMEAS_MAX_CI) || !(c->tmd >= 0.0 && c->tmd <= GRO_ATTMEAS_MAX_TMD) ||
        !(c->rl > 0.0 && c->rl < 1.0) || !(c->ru > 0.0 && c->ru < 1.0) || !(c->rlm > 0.0 && c->rlm < 1.0) ||
        !(c->ks > 0.0 && c->ks < 1.0) || !(c->vlow > 0.0) || !(c->vhigh >= c->vlow && c->vhigh < 1.0) ||
        c->scp11i < -1000 || c->scp11i > 1000 || !(c->rf > 0.0 && c->rf < 1.0) ||
        !(c->rsn >= 0.0 && c->rsn < 1.0e-6) || !(c->xpc_lo < c->xpc_hi) || !(c->ypc_lo < c->ypc_hi) ||
        fabs(c->xpc_lo) > 10.0 || fabs(c->xpc_hi) > 10.0 || fabs(c->ypc_lo) > 10.0 || fabs(c->ypc_hi) > 10.0) {
        return GRO_ATTMEAS_CFG_RANGE;
    }
    for (i = 0; i < 4; ++i) {
        if (!flag_ok(c->st[i])) {
            return GRO_ATTMEAS_CFG_FLAG;
        }
    }
    for (i = 0; i < GRO_ATTMEAS_NFHST; ++i) {
        if (!flag_ok(c->ovrfov[i]) || !flag_ok(c->tfscan[i])) {
            return GRO_ATTMEAS_CFG_FLAG;
        }
        if (c->maxfov[i] < 1u || c->maxfov[i] > GRO_ATTMEAS_NFOV || c->nfovo[i] < 1u || c->nfovo[i] > c->maxfov[i]) {
            return GRO_ATTMEAS_CFG_FOV;
        }
        for (j = 0; j < GRO_ATTMEAS_NFOV; ++j) {
            if (c->hrfov[i][j] > GRO_ATTMEAS_MAX_RFOV || c->hrfov[i][j] < -GRO_ATTMEAS_MAX_RFOV ||
                c->vrfov[i][j] > GRO_ATTMEAS_MAX_RFOV || c->vrfov[i][j] < -GRO_ATTMEAS_MAX_RFOV) {
                return GRO_ATTMEAS_CFG_FOV;
            }
        }
    }
    if (c->cat == NULL || c->ncamax < 1u || c->ncamax > GRO_ATTMEAS_MAX_CAT) {
        return GRO_ATTMEAS_CFG_CATALOG;
    }
    for (n = 0u; n < c->ncamax; ++n) {
        const gro_star_t *e = &c->cat[n];
        if (!fsw_v3_finite(e->lsi) || fabs(fsw_v3_norm(e->lsi) - 1.0) > GRO_ATTMEAS_CAT_TOL || e->isl > e->isu) {
            return GRO_ATTMEAS_CFG_CATALOG;
        }
    }
    for (i = 0; i < 2; ++i) {
        if (!triad_ok(c->xf[i], c->yf[i], c->zf[i])) {
            return GRO_ATTMEAS_CFG_AXES;
        }
    }
    return GRO_ATTMEAS_CFG_OK;
}

void gro_attmeas_reset(gro_attmeas_state_t *s)
{
    int i;
    if (s == NULL) {
        return;
    }
    for (i = 0; i < GRO_ATTMEAS_NFHST; ++i) {
        s->nfail[i] = 0u;
        s->lstid[i] = 0;
        s->nfov[i] = s->cfg.nfovo[i];
    }
    s->fss = 0u;
}

void gro_attmeas_init(gro_attmeas_state_t *s)
{
    if (s == NULL) {
        return;
    }
    memset(s, 0, sizeof(*s));
    gro_attmeas_cfg_default(&s->cfg);
    s->fhst = 0u;
    gro_attmeas_reset(s);
}

gro_attmeas_cfg_status_t gro_attmeas_load(gro_attmeas_state_t *s, const gro_attmeas_cfg_t *cand)
{
    gro_attmeas_cfg_status_t st;
    int i;
    if (s == NULL) {
        return GRO_ATTMEAS_CFG_NULL;
    }
    st = gro_attmeas_cfg_check(cand);
    if (st != GRO_ATTMEAS_CFG_OK) {
        s->n_load_rejected = fsw_inc_sat_u32(s->n_load_rejected);
        return st;
    }
    s->cfg = *cand;
    for (i = 0; i < GRO_ATTMEAS_NFHST; ++i) {
        if (s->nfov[i] < 1u || s->nfov[i] > s->cfg.maxfov[i]) {
            s->nfov[i] = s->cfg.nfovo[i];
        }
        if (s->lstid[i] > (int32_t)s->cfg.ncamax) {
            s->lstid[i] = 0;
        }
    }
    s->n_load_ok = fsw_inc_sat_u32(s->n_load_ok);
    return GRO_ATTMEAS_CFG_OK;
}

/* ---------------------------------------------------------------------------------- star window */

int gro_attmeas_scp11(const double pm11[3][3])
{
    int r, c, e, have = 0, emax = 0;
    if (pm11 == NULL) {
        return GRO_ATTMEAS_SCP11_NONE;
    }
    for (c = 0; c < 3; ++c) {
        for (r = 0; r < 3; ++r) {
            const double x = fabs(pm11[r][c]);
            if ((x > 0.0) && isfinite(x)) {
                (void)frexp(x, &e);
                if (!have || e > emax) {
                    emax = e;
                    have = 1;
                }
            }
        }
    }
    return have ? emax + 1 : GRO_ATTMEAS_SCP11_NONE;
}

double gro_attmeas_window(const gro_attmeas_cfg_t *cfg, const double pm11[3][3])
{
    int r, c, scp11;
    double vs;
    if (cfg == NULL) {
        return 0.0;
    }
    if (pm11 == NULL) {
        return cfg->vhigh;
    }
    for (c = 0; c < 3; ++c) {
        for (r = 0; r < 3; ++r) {
            if (!isfinite(pm11[r][c])) {
                return cfg->vhigh;
            }
        }
    }
    scp11 = gro_attmeas_scp11(pm11);
    if (scp11 == GRO_ATTMEAS_SCP11_NONE) {
        return cfg->vlow;
    }
    /* VS1 = KS 2^((SCP11 - SCP11I)/2), real halving (decision). */
    vs = cfg->ks * pow(2.0, 0.5 * (double)(scp11 - cfg->scp11i));
    if (!(vs >= cfg->vlow)) { /* also catches an underflow to 0 */
        vs = cfg->vlow;
    }
    if (vs > cfg->vhigh) {
        vs = cfg->vhigh;
    }
    return vs;
}

/* -------------------------------------------------------------------------------- offset pointing */

void gro_attmeas_offset(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, unsigned m)
{
    uint8_t j;
    if (s == NULL || in == NULL || m >= GRO_ATTMEAS_NFHST) {
        if (s != NULL) {
            s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        }
        return;
    }
    /* O-1 (seed Step 1, "<= NFALIM"; digest D sec 2.4.10b). */
    if (in->ocstats[m] != 0u || s->cfg.ovrfov[m] != 0u || s->cfg.tfscan[m] != 0u ||
        (in->staru[m] != 0u && s->nfail[m] <= s->cfg.nfalim)) {
        return;
    }
    /* O-2 */
    j = (uint8_t)(s->nfov[m] + 1u);
    if (j > s->cfg.maxfov[m] || j < 1u) {
        j = 1u;
    }
    s->nfov[m] = j;
    /* O-3 */
    if (in->cmdbkt != 0u) {
        s->cbt[m].pending = 1u;
        s->cbt[m].nfov = j;
        s->cbt[m].h = s->cfg.hrfov[m][j - 1u];
        s->cbt[m].v = s->cfg.vrfov[m][j - 1u];
        s->cbt[m].n_sent = fsw_inc_sat_u32(s->cbt[m].n_sent);
    }
}

void gro_attmeas_cbt_ack(gro_attmeas_state_t *s, unsigned m)
{
    if (s != NULL && m < GRO_ATTMEAS_NFHST) {
        s->cbt[m].pending = 0u;
    }
}

/* ------------------------------------------------------------------------------------------- FHST */

/* Correction + identification for FHST m, without the offset pointing. Returns the reason code. */
static gro_attmeas_reason_t fhst_core(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, unsigned m,
                                      const gro_attmeas_star_t *st, gro_attmeas_meas_t *out)
{
    double a[3][3], va[3], vav[3], ls[3], lr[3], h1[3], h2[3], xti[3], yti[3], zti[3];
    double xs, ys, zs2, zs, rtp, r, vs1, z1 = 0.0, z2 = 0.0, p1 = 0.0, p2 = 0.0;
    int32_t isc = 0, istr = 0;
    uint32_t n;
    int k;
    const gro_attmeas_cfg_t *c = &s->cfg;

    if (!isfinite(st->xsc) || !isfinite(st->ysc) || !isfinite(st->is) || fabs(st->is) > ABS_MAG_BOUND ||
        !triad_ok(st->xt, st->yt, st->zt)) {
        s->n_fhst_range = fsw_inc_sat_u32(s->n_fhst_range);
        return GRO_ATTMEAS_R_RANGE;
    }
    sepa_matrix(in->sepa, a);
    /* M-1 .. M-4 aberration */
    va[0] = in->vxs[0] + in->vexs[0];
    va[1] = in->vxs[1] + in->vexs[1];
    va[2] = in->vxs[2] + in->vexs[2];
    fsw_m3_mul_v((const double(*)[3])a, va, vav);
    out->xsa = c->ci * fsw_v3_dot(st->xt, vav);
    out->ysa = c->ci * fsw_v3_dot(st->yt, vav);
    xs = st->xsc - out->xsa;
    ys = st->ysc - out->ysa;
    /* M-5, M-6 */
    zs2 = 1.0 - xs * xs - ys * ys;
    if (!(zs2 > 0.0)) {
        s->n_fhst_range = fsw_inc_sat_u32(s->n_fhst_range);
        return GRO_ATTMEAS_R_RANGE;
    }
    zs = sqrt(zs2);
    for (k = 0; k < 3; ++k) {
        ls[k] = xs * st->xt[k] + ys * st->yt[k] + zs * st->zt[k];
    }
    /* M-7 sensitivities (before the time-delay correction, R17) */
    fsw_v3_cross(st->xt, ls, h1);
    fsw_v3_cross(st->yt, ls, h2);
    /* M-8 .. M-10 time delay */
    fsw_v3_cross(ls, in->wu, lr);
    out->xsd = c->tmd * fsw_v3_dot(st->xt, lr);
    out->ysd = c->tmd * fsw_v3_dot(st->yt, lr);
    xs += out->xsd;
    ys += out->ysd;
    /* S-0 noise */
    rtp = xs * xs + ys * ys;
    r = (rtp > c->rlm) ? c->ru : c->rl;
    /* S-1 window, S-2 axes in ECI */
    vs1 = gro_attmeas_window(c, in->pm11);
    out->vs1 = vs1;
    fsw_m3t_mul_v((const double(*)[3])a, st->xt, xti);
    fsw_m3t_mul_v((const double(*)[3])a, st->yt, yti);
    fsw_m3t_mul_v((const double(*)[3])a, st->zt, zti);
    /* Steps 1-5: catalogue search */
    for (n = 0u; n < c->ncamax; ++n) {
        const gro_star_t *e = &c->cat[n];
        double sx, sy;
        if (!(st->is >= (double)e->isl && st->is <= (double)e->isu)) {
            continue;
        }
        sx = fsw_v3_dot(xti, e->lsi);
        sy = fsw_v3_dot(yti, e->lsi);
        if (fabs(xs - sx) < vs1 && fabs(ys - sy) < vs1 && fsw_v3_dot(zti, e->lsi) > 0.0) {
            isc += 1;
            istr = (int32_t)(n + 1u);
            z1 = xs - sx;
            z2 = ys - sy;
            p1 = sx;
            p2 = sy;
        }
    }
    /* Step 6 */
    out->obs[0] = xs;
    out->obs[1] = ys;
    if (isc != 1) {
        if (s->nfail[m] < UINT8_MAX) {
            s->nfail[m] = (uint8_t)(s->nfail[m] + 1u);
        }
        s->lstid[m] = -1;
        out->isc = isc;
        out->istr = (isc > 1) ? istr : 0;
        out->hr = 0u;
        if (isc == 0) {
            s->n_id_fail = fsw_inc_sat_u32(s->n_id_fail);
            return GRO_ATTMEAS_R_NO_MATCH;
        }
        s->n_id_ambig = fsw_inc_sat_u32(s->n_id_ambig);
        return GRO_ATTMEAS_R_AMBIGUOUS;
    }
    s->nfail[m] = 0u;
    out->istr = istr;
    out->hr = c->cat[istr - 1].hr;
    if (istr != s->lstid[m]) {
        s->lstid[m] = istr;
        out->isc = -1;
        s->n_new_star = fsw_inc_sat_u32(s->n_new_star);
        return GRO_ATTMEAS_R_NEW_STAR;
    }
    out->isc = 1;
    out->pred[0] = p1;
    out->pred[1] = p2;
    out->z[0] = z1;
    out->z[1] = z2;
    for (k = 0; k < 3; ++k) {
        out->h[0][k] = h1[k];
        out->h[1][k] = h2[k];
    }
    out->r[0] = r;
    out->r[1] = r;
    out->vsd = 1u;
    return GRO_ATTMEAS_R_OK;
}

int gro_attmeas_fhst(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, unsigned m,
                     const gro_attmeas_star_t *st, gro_attmeas_meas_t *out)
{
    gro_attmeas_reason_t why;
    if (s == NULL) {
        return GRO_ATTMEAS_EBADIN;
    }
    if (out == NULL || in == NULL || st == NULL || m >= GRO_ATTMEAS_NFHST || !input_ok(in)) {
        s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        if (out != NULL) {
            meas_clear(out);
            out->reason[0] = (uint8_t)GRO_ATTMEAS_R_BAD_INPUT;
        }
        return GRO_ATTMEAS_EBADIN;
    }
    meas_clear(out);
    out->sensor = (uint8_t)m;
    out->tries = 1u;
    out->tried[0] = (uint8_t)m;
    out->ienupd = (s->cfg.st[1u + m] != 0u) ? (uint8_t)0u : (uint8_t)1u;
    why = fhst_core(s, in, m, st, out);
    if (why != GRO_ATTMEAS_R_OK) {
        meas_zero_values(out);
    }
    out->reason[0] = (uint8_t)why;
    gro_attmeas_offset(s, in, m);
    return GRO_ATTMEAS_OK;
}

/* -------------------------------------------------------------------------------------------- FSS */

static gro_attmeas_reason_t fss_core(gro_attmeas_state_t *s, const gro_attmeas_input_t *in,
                                     gro_attmeas_meas_t *out)
{
    const gro_attmeas_cfg_t *c = &s->cfg;
    double a[3][3], va[3], vav[3], sa[3], sv[3], fm1[3], fm2[3], h1[3], h2[3];
    const double *xf, *yf, *zf;
    double efx, efy, efz, szn, xp, yp, spx, spy, spz, xpe, ype;
    int k;

    if (in->sunps == 0u) {
        return GRO_ATTMEAS_R_NO_DATA;
    }
    if (in->head > 1u || !isfinite(in->xpc) || !isfinite(in->ypc)) {
        s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        return GRO_ATTMEAS_R_BAD_INPUT;
    }
    if (in->xpc < c->xpc_lo || in->xpc > c->xpc_hi || in->ypc < c->ypc_lo || in->ypc > c->ypc_hi) {
        return GRO_ATTMEAS_R_FOV_LIMIT;
    }
    sepa_matrix(in->sepa, a);
    /* F-1, F-2 (VE = saved VEXS, decision) */
    va[0] = in->vexs[0] + in->vxs[0];
    va[1] = in->vexs[1] + in->vxs[1];
    va[2] = in->vexs[2] + in->vxs[2];
    fsw_m3_mul_v((const double(*)[3])a, va, vav);
    /* F-3 */
    xf = c->xf[in->head];
    yf = c->yf[in->head];
    zf = c->zf[in->head];
    /* F-4, F-5 */
    efx = fsw_v3_dot(xf, vav) * c->ci;
    efy = fsw_v3_dot(yf, vav) * c->ci;
    efz = fsw_v3_dot(zf, vav) * c->ci;
    szn = sqrt(1.0 + in->xpc * in->xpc + in->ypc * in->ypc);
    xp = in->xpc - szn * (efx - in->xpc * efz);
    yp = in->ypc - szn * (efy - in->ypc * efz);
    /* F-6, F-7 */
    for (k = 0; k < 3; ++k) {
        sa[k] = in->sixs[k] - in->rxs[k] * c->rsn;
    }
    fsw_m3_mul_v((const double(*)[3])a, sa, sv);
    /* F-8 */
    spx = fsw_v3_dot(xf, sv);
    spy = fsw_v3_dot(yf, sv);
    spz = fsw_v3_dot(zf, sv);
    if (!(spz > GRO_ATTMEAS_MIN_SPZ)) {
        s->n_fss_range = fsw_inc_sat_u32(s->n_fss_range);
        return GRO_ATTMEAS_R_RANGE;
    }
    xpe = spx / spz;
    ype = spy / spz;
    /* F-10 */
    for (k = 0; k < 3; ++k) {
        fm1[k] = (xf[k] - zf[k] * xpe) / (spz * 2.0);
        fm2[k] = (yf[k] - zf[k] * ype) / (spz * 2.0);
    }
    fsw_v3_cross(fm1, sv, h1);
    fsw_v3_cross(fm2, sv, h2);
    if (!isfinite(xp) || !isfinite(yp) || !isfinite(xpe) || !isfinite(ype) || !fsw_v3_finite(h1) ||
        !fsw_v3_finite(h2)) {
        s->n_fss_range = fsw_inc_sat_u32(s->n_fss_range);
        return GRO_ATTMEAS_R_RANGE;
    }
    /* F-9, F-11 */
    out->obs[0] = xp;
    out->obs[1] = yp;
    out->pred[0] = xpe;
    out->pred[1] = ype;
    out->z[0] = (xp - xpe) / 2.0;
    out->z[1] = (yp - ype) / 2.0;
    for (k = 0; k < 3; ++k) {
        out->h[0][k] = h1[k];
        out->h[1][k] = h2[k];
    }
    out->r[0] = (1.0 + xpe * xpe) * (1.0 + xpe * xpe) * c->rf / 4.0;
    out->r[1] = (1.0 + ype * ype) * (1.0 + ype * ype) * c->rf / 4.0;
    out->vsd = 1u;
    return GRO_ATTMEAS_R_OK;
}

int gro_attmeas_fss(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, gro_attmeas_meas_t *out)
{
    gro_attmeas_reason_t why;
    if (s == NULL) {
        return GRO_ATTMEAS_EBADIN;
    }
    if (out == NULL || in == NULL || !input_ok(in)) {
        s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        if (out != NULL) {
            meas_clear(out);
            out->reason[0] = (uint8_t)GRO_ATTMEAS_R_BAD_INPUT;
        }
        return GRO_ATTMEAS_EBADIN;
    }
    meas_clear(out);
    out->sensor = (uint8_t)GRO_ATTMEAS_FSS;
    out->tries = 1u;
    out->tried[0] = (uint8_t)GRO_ATTMEAS_FSS;
    out->ienupd = (s->cfg.st[3] != 0u) ? (uint8_t)0u : (uint8_t)1u;
    why = fss_core(s, in, out);
    if (why != GRO_ATTMEAS_R_OK) {
        meas_zero_values(out);
    }
    out->reason[0] = (uint8_t)why;
    return GRO_ATTMEAS_OK;
}

/* ------------------------------------------------------------------------------------- selection */

/* This cycle's candidates (GRO-5.2.3.4-R13, R14; digest D 2.4.8 [RECON], decision): ST1 = 1: FHST(ptr), then the
 * other FHST; ST1 = 0: FSS then FHST(ptr) if the FSS flag is set, else FHST(ptr) then FSS. */
static void candidates(const gro_attmeas_state_t *s, unsigned ptr, unsigned cand[2])
{
    if (s->cfg.st[0] != 0u) { /* ST1 = 1: two FHSTs */
        cand[0] = ptr;
        cand[1] = 1u - ptr;
    } else if (s->fss != 0u) {
        cand[0] = GRO_ATTMEAS_FSS;
        cand[1] = ptr;
    } else {
        cand[0] = ptr;
        cand[1] = GRO_ATTMEAS_FSS;
    }
}

int gro_attmeas_set_fhst(gro_attmeas_state_t *s, unsigned fhst)
{
    if (s == NULL) {
        return -1;
    }
    if ((fhst != 1u) && (fhst != 2u)) {
        s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        return -1;
    }
    s->fhst = (uint8_t)(fhst - 1u);
    return 0;
}

int gro_attmeas_stardat_alone_unit(const uint8_t usable[2], unsigned last)
{
    const unsigned first = (last == 0u) ? 1u : 0u;
    unsigned k;
    if (usable == NULL) {
        return -1;
    }
    for (k = 0u; k < 2u; ++k) {
        const unsigned m = (first + k) % 2u;
        if (usable[m] != 0u) {
            return (int)m;
        }
    }
    return -1;
}

int gro_attmeas_process(gro_attmeas_state_t *s, const gro_attmeas_input_t *in, gro_stardat_state_t *sd,
                        const gro_stardat_input_t *sdin, gro_attmeas_meas_t *out)
{
    unsigned cand[2], t, i;
    const unsigned ptr = (s != NULL && s->fhst <= 1u) ? s->fhst : 0u;
    if (s == NULL) {
        return GRO_ATTMEAS_EBADIN;
    }
    if (out == NULL || in == NULL || sd == NULL || sdin == NULL || !input_ok(in)) {
        s->n_bad_input = fsw_inc_sat_u32(s->n_bad_input);
        if (out != NULL) {
            meas_clear(out);
            out->reason[0] = (uint8_t)GRO_ATTMEAS_R_BAD_INPUT;
        }
        return GRO_ATTMEAS_EBADIN;
    }
    s->fhst = (uint8_t)ptr;
    s->n_cycles = fsw_inc_sat_u32(s->n_cycles);
    meas_clear(out);
    candidates(s, ptr, cand);
    for (t = 0u; t < 2u; ++t) {
        const unsigned sn = cand[t];
        gro_attmeas_reason_t why;
        gro_attmeas_meas_t m;
        meas_clear(&m);
        out->tries = (uint8_t)(t + 1u);
        out->tried[t] = (uint8_t)sn;
        if (sn == GRO_ATTMEAS_FSS) {
            why = fss_core(s, in, &m);
        } else {
            why = GRO_ATTMEAS_R_NO_DATA;
            if (in->staru[sn] != 0u && in->ocstats[sn] != 0u) {
                why = GRO_ATTMEAS_R_OCCULTED;
            } else if (in->staru[sn] != 0u) {
                const uint32_t before = sd->n_computed;
                gro_stardat_step(sd, sdin, sn);
                if (sd->n_computed != before && sd->valid != 0u && sd->fhst == sn) {
                    gro_attmeas_star_t st;
                    st.xsc = sd->xsc;
                    st.ysc = sd->ysc;
                    st.is = sd->is;
                    for (i = 0u; i < 3u; ++i) {
                        st.xt[i] = sd->xt[i];
                        st.yt[i] = sd->yt[i];
                        st.zt[i] = sd->zt[i];
                    }
                    why = fhst_core(s, in, sn, &st, &m);
                } else {
                    why = GRO_ATTMEAS_R_STARDAT;
                }
            }
            gro_attmeas_offset(s, in, sn);
            out->isc = m.isc;
            out->istr = m.istr;
            out->hr = m.hr;
            out->xsa = m.xsa;
            out->ysa = m.ysa;
            out->xsd = m.xsd;
            out->ysd = m.ysd;
            out->vs1 = m.vs1;
        }
        out->reason[t] = (uint8_t)why;
        if (why == GRO_ATTMEAS_R_OK) {
            for (i = 0u; i < 2u; ++i) {
                out->pred[i] = m.pred[i];
                out->obs[i] = m.obs[i];
                out->z[i] = m.z[i];
                out->r[i] = m.r[i];
            }
            memcpy(out->h, m.h, sizeof(out->h));
            out->vsd = 1u;
            out->sensor = (uint8_t)sn;
            out->ienupd = (s->cfg.st[1u + sn] != 0u) ? (uint8_t)0u : (uint8_t)1u;
            break;
        }
    }
    /* ages and the preferred-sensor toggle ("longest without update", decision) */
    for (i = 0u; i < (unsigned)GRO_ATTMEAS_NSENSOR; ++i) {
        s->age[i] = fsw_inc_sat_u32(s->age[i]);
    }
    if (out->vsd != 0u) {
        s->age[out->sensor] = 0u;
        s->n_valid[out->sensor] = fsw_inc_sat_u32(s->n_valid[out->sensor]);
        if (s->cfg.st[0] != 0u) {
            s->fhst = (uint8_t)(1u - out->sensor);
        } else {
            s->fss = (out->sensor == GRO_ATTMEAS_FSS) ? (uint8_t)0u : (uint8_t)1u;
        }
    } else {
        s->n_no_sensor = fsw_inc_sat_u32(s->n_no_sensor);
    }
    return GRO_ATTMEAS_OK;
}
