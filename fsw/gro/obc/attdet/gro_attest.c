/*
 * gro_attest.c - GRO OBC attitude estimation ATTEST, filter core (seed Sec 5.2.3.4).
 * Requirements: GRO-5.2.3.4-R1..R11, R13, R35..R41, R43, R44 (the selection R12..R14 and the
 * measurement models are gro_attmeas). See gro_attest.h for the algorithm, the storage form, the
 * measurement-model interface and the decisions.
 */
#include "gro_attest.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"

/* ------------------------------------------------------------------ columnwise 3x3 helpers */

/* out = a * b, all columnwise (element (r, c) at r + 3c). out must alias neither a nor b. */
static void m3c_mul(const double a[9], const double b[9], double out[9])
{
    int r, c;
    for (c = 0; c < 3; ++c) {
        for (r = 0; r < 3; ++r) {
            out[r + 3 * c] = a[r] * b[3 * c] + a[r + 3] * b[1 + 3 * c] + a[r + 6] * b[2 + 3 * c];
        }
    }
}

/* XPOSE: out = a^T. out must not alias a. */
static void m3c_xpose(const double a[9], double out[9])
{
    int r, c;
    for (c = 0; c < 3; ++c) {
        for (r = 0; r < 3; ++r) {
            out[r + 3 * c] = a[c + 3 * r];
        }
    }
}

/* 1 if a[0..n-1] are all finite (n = 1, 6, 9 here; fsw_v3_finite covers only n = 3, so it stays local). */
static int finite_n(const double *a, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(a[i])) {
            return 0;
        }
    }
    return 1;
}

/* --------------------------------------------------------------------------------- config */

void gro_attest_cfg_default(gro_attest_cfg_t *cfg)
{
    int i;

    if (cfg == NULL) {
        return;
    }
    cfg->pa0 = GRO_ATTEST_PA0_DEFAULT;
    cfg->pg0 = GRO_ATTEST_PG0_DEFAULT;
    for (i = 0; i < 3; ++i) {
        cfg->vg[i] = GRO_ATTEST_VG_DEFAULT;
        cfg->vr[i] = GRO_ATTEST_VR_DEFAULT;
    }
    cfg->tpsnom = GRO_ATTEST_TPSNOM_DEFAULT;
    cfg->tpd = GRO_ATTEST_TPD_DEFAULT;
    cfg->tpmax = GRO_ATTEST_TPMAX_DEFAULT;
    cfg->tfmod = GRO_ATTEST_TFMOD_DEFAULT;
    cfg->aeoff = 0u;
    cfg->st[0] = 1u; /* two FHSTs (digest D sec 2.4.14) */
    cfg->st[1] = 0u;
    cfg->st[2] = 0u;
    cfg->st[3] = 0u;
}

static int var_ok(double v, double lo_excl, double hi)
{
    return isfinite(v) && (v > lo_excl) && (v <= hi);
}

gro_attest_cfg_status_t gro_attest_cfg_check(const gro_attest_cfg_t *cfg)
{
    int i;

    if (cfg == NULL) {
        return GRO_ATTEST_CFG_NULL;
    }
    if (!var_ok(cfg->pa0, 0.0, GRO_ATTEST_P_MAX)) {
        return GRO_ATTEST_CFG_PA0;
    }
    if (!var_ok(cfg->pg0, 0.0, GRO_ATTEST_P_MAX)) {
        return GRO_ATTEST_CFG_PG0;
    }
    for (i = 0; i < 3; ++i) {
        if (!isfinite(cfg->vg[i]) || (cfg->vg[i] < 0.0) || (cfg->vg[i] > GRO_ATTEST_VG_MAX)) {
            return GRO_ATTEST_CFG_VG;
        }
        if (!isfinite(cfg->vr[i]) || (cfg->vr[i] < 0.0) || (cfg->vr[i] > GRO_ATTEST_VR_MAX)) {
            return GRO_ATTEST_CFG_VR;
        }
    }
    if (!isfinite(cfg->tpmax) || (cfg->tpmax > GRO_ATTEST_TPMAX_MAX)) {
        return GRO_ATTEST_CFG_TPMAX;
    }
    if (!var_ok(cfg->tpsnom, 0.0, cfg->tpmax)) {
        return GRO_ATTEST_CFG_TPSNOM;
    }
    if (!isfinite(cfg->tpd) || (cfg->tpd < 0.0) || (cfg->tpd >= cfg->tpsnom)) {
        return GRO_ATTEST_CFG_TPD;
    }
    if (!isfinite(cfg->tfmod) || (cfg->tfmod < 0.0) || ((cfg->tfmod > 0.0) && (cfg->tfmod <= cfg->tpmax))) {
        return GRO_ATTEST_CFG_TFMOD;
    }
    if (cfg->aeoff > 1u) {
        return GRO_ATTEST_CFG_FLAG;
    }
    for (i = 0; i < 4; ++i) {
        if (cfg->st[i] > 1u) {
            return GRO_ATTEST_CFG_FLAG;
        }
    }
    return GRO_ATTEST_CFG_OK;
}

gro_attest_cfg_status_t gro_attest_load(gro_attest_state_t *s, const gro_attest_cfg_t *cand)
{
    gro_attest_cfg_status_t st;

    if (s == NULL) {
        return GRO_ATTEST_CFG_NULL;
    }
    st = gro_attest_cfg_check(cand);
    if (st != GRO_ATTEST_CFG_OK) {
        s->n_load_rejected++;
        return st;
    }
    s->cfg = *cand;
    s->n_load_ok++;
    return GRO_ATTEST_CFG_OK;
}

/* ------------------------------------------------------------------------ initialisation */

/* P = diag(PA0, PA0, PA0, PG0, PG0, PG0) (A-1 covariance part). */
static void cov_reset(gro_attest_state_t *s)
{
    int i;
    for (i = 0; i < 9; ++i) {
        s->pm11[i] = 0.0;
        s->pm12[i] = 0.0;
        s->pm22[i] = 0.0;
    }
    s->pm11[0] = s->pm11[4] = s->pm11[8] = s->cfg.pa0;
    s->pm22[0] = s->pm22[4] = s->pm22[8] = s->cfg.pg0;
}

/* A-1 (R6), the filter's part; NFAIL, LSTID, NFOV and FSS are reset by the caller in gro_attmeas
 * (init_done). */
static void filter_init(gro_attest_state_t *s, double tu)
{
    cov_reset(s);
    s->tps = 0.0;
    s->fltinit = 0u;
    s->tus = tu - s->cfg.tpsnom;
    s->n_init++;
}

void gro_attest_init(gro_attest_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    gro_attest_cfg_default(&s->cfg);
    {
        const gro_attest_saved_t z = {0};
        s->saved = z;
    }
    s->saved.sepa[3] = 1.0;
    cov_reset(s);
    for (i = 0; i < 9; ++i) {
        s->fm11[i] = 0.0;
        s->fm12[i] = 0.0;
        s->w12[i] = 0.0;
    }
    s->fm11[0] = s->fm11[4] = s->fm11[8] = 1.0;
    for (i = 0; i < 6; ++i) {
        s->w11[i] = 0.0;
        s->se[i] = 0.0;
        s->k[i] = 0.0;
    }
    for (i = 0; i < 3; ++i) {
        s->w22[i] = 0.0;
        s->x1[i] = 0.0;
        s->x2[i] = 0.0;
    }
    s->u = 0.0;
    s->tps = 0.0;
    s->tus = 0.0;
    s->tp = 0.0;
    s->fltinit = 1u;
    s->ienupd = 0u;
    s->pass = 0u;
    s->update = 0u;
    s->vsd = 0u;
    s->running = 0u;
    s->init_done = 0u;
    s->n_cycles = 0u;
    s->n_init = 0u;
    s->n_stm = 0u;
    s->n_updates = 0u;
    s->n_inhibited = 0u;
    s->n_nomeas = 0u;
    s->n_bad_input = 0u;
    s->n_bad_tp = 0u;
    s->n_bad_meas = 0u;
    s->n_not_pd = 0u;
    s->n_reinit = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
    s->n_override = 0u;
    s->n_bias_reset = 0u;
}

int gro_attest_mode_runs(int32_t acadm)
{
    return (acadm == 1) || (acadm == 2) || (acadm == 4) || (acadm == 5);
}

void gro_attest_request_init(gro_attest_state_t *s)
{
    if (s != NULL) {
        s->fltinit = 1u;
    }
}

int gro_attest_set_pm11_diag(gro_attest_state_t *s, unsigned axis, double value)
{
    unsigned j;

    if (s == NULL) {
        return -1;
    }
    if ((axis > 2u) || !var_ok(value, 0.0, GRO_ATTEST_P_MAX)) {
        s->n_bad_input++;
        return -1;
    }
    for (j = 0u; j < 3u; ++j) {
        s->pm11[axis + 3u * j] = 0.0; /* row axis */
        s->pm11[j + 3u * axis] = 0.0; /* column axis */
        s->pm12[axis + 3u * j] = 0.0; /* row axis of PM12 (= column axis of PM21) */
    }
    s->pm11[axis * 4u] = value;
    s->n_override++;
    return 0;
}

int gro_attest_reset_bias_axis(gro_attest_state_t *s, unsigned axis)
{
    unsigned j;

    if (s == NULL) {
        return -1;
    }
    if (axis > 2u) {
        s->n_bad_input++;
        return -1;
    }
    for (j = 0u; j < 3u; ++j) {
        s->pm22[axis + 3u * j] = 0.0; /* row axis of PM22 */
        s->pm22[j + 3u * axis] = 0.0; /* column axis */
        s->pm12[j + 3u * axis] = 0.0; /* column axis of PM12 (= row axis of PM21) */
    }
    s->pm22[axis * 4u] = s->cfg.pg0;
    s->n_bias_reset++;
    return 0;
}

void gro_attest_end_nomeas(gro_attest_state_t *s)
{
    if ((s == NULL) || !s->running) {
        return;
    }
    s->n_nomeas++;
    s->vsd = 0u;
    s->running = 0u;
}

/* ------------------------------------------------------------------------- diagnostics */

void gro_attest_cov6(const gro_attest_state_t *s, double p[36])
{
    int r, c;

    if ((s == NULL) || (p == NULL)) {
        return;
    }
    for (r = 0; r < 6; ++r) {
        for (c = 0; c < 6; ++c) {
            double v;
            if ((r < 3) && (c < 3)) {
                v = s->pm11[r + 3 * c];
            } else if (r < 3) {
                v = s->pm12[r + 3 * (c - 3)];
            } else if (c < 3) {
                v = s->pm12[c + 3 * (r - 3)];
            } else {
                v = s->pm22[(r - 3) + 3 * (c - 3)];
            }
            p[r * 6 + c] = v;
        }
    }
}

int gro_attest_cov_pd(const gro_attest_state_t *s)
{
    double p[36];
    double l[36];
    int i, j, k;

    if (s == NULL) {
        return 0;
    }
    if (!finite_n(s->pm11, 9) || !finite_n(s->pm12, 9) || !finite_n(s->pm22, 9)) {
        return 0;
    }
    gro_attest_cov6(s, p);
    for (i = 0; i < 6; ++i) {
        for (j = 0; j < i; ++j) {
            if ((p[i * 6 + j] < p[j * 6 + i]) || (p[i * 6 + j] > p[j * 6 + i])) {
                return 0;
            }
        }
    }
    for (i = 0; i < 36; ++i) {
        l[i] = 0.0;
    }
    for (j = 0; j < 6; ++j) {
        double d = p[j * 6 + j];
        for (k = 0; k < j; ++k) {
            d -= l[j * 6 + k] * l[j * 6 + k];
        }
        /* pivot relative to the diagonal element: guards against rounding-level "PD" */
        if (!(d > 1.0e-12 * p[j * 6 + j]) || !(d > 0.0)) {
            return 0;
        }
        l[j * 6 + j] = sqrt(d);
        for (i = j + 1; i < 6; ++i) {
            double v = p[i * 6 + j];
            for (k = 0; k < j; ++k) {
                v -= l[i * 6 + k] * l[j * 6 + k];
            }
            l[i * 6 + j] = v / l[j * 6 + j];
        }
    }
    return 1;
}

/* --------------------------------------------------------------------------- Table 5-3 save */

static uint8_t flag01(uint8_t v, uint32_t *bad, uint8_t bad_value)
{
    if (v > 1u) {
        (*bad)++;
        return bad_value;
    }
    return v;
}

static void save_vec(double *dst, const double *src, int n, int *ok, uint32_t *bad)
{
    int i;
    if (finite_n(src, n)) {
        for (i = 0; i < n; ++i) {
            dst[i] = src[i];
        }
    } else {
        for (i = 0; i < n; ++i) {
            dst[i] = 0.0;
        }
        *ok = 0;
        (*bad)++;
    }
}

/* R4: copy the Table 5-3 inputs into s->saved, validating each item (decisions in gro_attest.h). */
static void save_inputs(gro_attest_state_t *s, const gro_attest_input_t *in)
{
    gro_attest_saved_t *sv = &s->saved;
    int eph_ok = 1, rate_ok = 1, mag_ok = 1, fss_ok = 1;
    int i;

    /* attitude */
    sv->sepa_ok = 0u;
    if (finite_n(in->epa, 4)) {
        const double n2 = in->epa[0] * in->epa[0] + in->epa[1] * in->epa[1] + in->epa[2] * in->epa[2] +
                          in->epa[3] * in->epa[3];
        if ((n2 >= 0.81) && (n2 <= 1.21)) {
            const double n = sqrt(n2);
            for (i = 0; i < 4; ++i) {
                sv->sepa[i] = in->epa[i] / n;
            }
            sv->sepa_ok = 1u;
        }
    }
    if (!sv->sepa_ok) {
        sv->sepa[0] = sv->sepa[1] = sv->sepa[2] = 0.0;
        sv->sepa[3] = 1.0;
        s->n_bad_input++;
    }
    /* ephemeris, rates, magnetics */
    save_vec(sv->rxs, in->grop, 3, &eph_ok, &s->n_bad_input);
    save_vec(sv->vxs, in->grov, 3, &eph_ok, &s->n_bad_input);
    save_vec(sv->sixs, in->si, 3, &eph_ok, &s->n_bad_input);
    save_vec(sv->vexs, in->ve, 3, &eph_ok, &s->n_bad_input);
    save_vec(sv->wu, in->w, 3, &rate_ok, &s->n_bad_input);
    save_vec(sv->bes, in->be, 3, &mag_ok, &s->n_bad_input);
    save_vec(sv->mds, in->md, 3, &mag_ok, &s->n_bad_input);
    if (eph_ok && !(fsw_v3_dot(sv->sixs, sv->sixs) > 0.0)) {
        eph_ok = 0; /* a zero Sun vector cannot be an ephemeris output */
        s->n_bad_input++;
    }
    /* FHSTs */
    for (i = 0; i < GRO_ATTEST_NFHST; ++i) {
        int fh_ok = 1;
        save_vec(&sv->fhhas[i], &in->fhha[i], 1, &fh_ok, &s->n_bad_input);
        save_vec(&sv->fhvas[i], &in->fhva[i], 1, &fh_ok, &s->n_bad_input);
        sv->fhms[i] = in->fhm[i];
        sv->fhts[i] = in->fht[i];
        sv->staru[i] = flag01(in->ivasd[i], &s->n_bad_input, 0u);
        /* a bad occultation flag is read as occulted (as OCCULT does on bad input) */
        sv->ocstats[i] = flag01(in->ocstat[i], &s->n_bad_input, 1u);
        if (!fh_ok || !eph_ok || !rate_ok || !mag_ok || !sv->sepa_ok) {
            sv->staru[i] = 0u;
        }
    }
    /* FSS */
    sv->head = flag01(in->hn, &s->n_bad_input, 0u);
    if (in->hn > 1u) {
        fss_ok = 0;
    }
    sv->sunps = flag01(in->sunprs, &s->n_bad_input, 0u);
    save_vec(&sv->xpc, &in->ta, 1, &fss_ok, &s->n_bad_input);
    save_vec(&sv->ypc, &in->tb, 1, &fss_ok, &s->n_bad_input);
    if (!fss_ok || !eph_ok || !sv->sepa_ok) {
        sv->sunps = 0u;
    }
    sv->tu = in->tu;
}

/* ------------------------------------------------------------------- propagation */

/* A-2 STM and state noise for TP (R9, R10). */
static void stm_noise(gro_attest_state_t *s, double tp)
{
    const double t2 = tp * tp / 2.0;
    const double t3 = tp * tp * tp / 3.0;
    int i;

    s->tps = tp;
    for (i = 0; i < 9; ++i) {
        s->fm11[i] = 0.0;
        s->fm12[i] = 0.0;
        s->w12[i] = 0.0;
    }
    s->fm11[0] = s->fm11[4] = s->fm11[8] = 1.0;    /* F11 = F22 = F33 = 1 */
    s->fm12[0] = s->fm12[4] = s->fm12[8] = -tp;    /* F14 = F25 = F36 = -TP */
    s->w11[0] = s->cfg.vg[0] * tp + s->cfg.vr[0] * t3; /* W111 */
    s->w11[1] = 0.0;                                   /* W112 */
    s->w11[2] = 0.0;                                   /* W113 */
    s->w11[3] = s->cfg.vg[1] * tp + s->cfg.vr[1] * t3; /* W114 */
    s->w11[4] = 0.0;                                   /* W115 */
    s->w11[5] = s->cfg.vg[2] * tp + s->cfg.vr[2] * t3; /* W116 */
    s->w12[0] = -s->cfg.vr[0] * t2;                    /* W121 */
    s->w12[4] = -s->cfg.vr[1] * t2;                    /* W125 */
    s->w12[8] = -s->cfg.vr[2] * t2;                    /* W129 */
    s->w22[0] = s->cfg.vr[0] * tp;                     /* W221 */
    s->w22[1] = s->cfg.vr[1] * tp;                     /* W222 */
    s->w22[2] = s->cfg.vr[2] * tp;                     /* W223 */
    s->n_stm++;
}

/* A-3 element algorithm (R11), literally as the seed (general FM11, FM12). */
static void propagate(gro_attest_state_t *s)
{
    double x1[9], x2[9], x3[9], x4[9];
    int i;

    m3c_mul(s->fm11, s->pm11, x1); /* [X1] = [FM11][PM11] */
    m3c_xpose(s->fm11, x2);        /* [X2] = XPOSE[FM11] */
    m3c_mul(x1, x2, s->pm11);      /* [PM11] = [X1][X2] */

    m3c_mul(s->fm11, s->pm12, x1); /* [X1] = [FM11][PM12] (old PM12) */
    m3c_mul(s->fm12, s->pm22, x2); /* [X2] = [FM12][PM22] (old PM22) */
    for (i = 0; i < 9; ++i) {
        s->pm12[i] = x1[i] + x2[i] + s->w12[i];
    }
    m3c_xpose(s->fm12, x3);   /* [X3] = XPOSE[FM12] */
    m3c_mul(x1, x3, x4);      /* [X4] = [X1][X3] = FM11 PM12 FM12^T */
    m3c_mul(x2, x3, x1);      /* [X1] = [X2][X3] = FM12 PM22 FM12^T */

    s->pm11[0] = s->pm11[0] + 2.0 * x4[0] + x1[0] + s->w11[0]; /* PM111 */
    s->pm11[4] = s->pm11[4] + 2.0 * x4[4] + x1[4] + s->w11[3]; /* PM115 */
    s->pm11[8] = s->pm11[8] + 2.0 * x4[8] + x1[8] + s->w11[5]; /* PM119 */
    s->pm11[1] = s->pm11[1] + x4[1] + x4[3] + x1[1] + s->w11[1]; /* PM112 */
    s->pm11[2] = s->pm11[2] + x4[2] + x4[6] + x1[2] + s->w11[2]; /* PM113 */
    s->pm11[5] = s->pm11[5] + x4[5] + x4[7] + x1[5] + s->w11[4]; /* PM116 */
    s->pm11[3] = s->pm11[1]; /* PM114 = PM112 */
    s->pm11[6] = s->pm11[2]; /* PM117 = PM113 */
    s->pm11[7] = s->pm11[5]; /* PM118 = PM116 */

    s->pm22[0] += s->w22[0]; /* PM221 */
    s->pm22[4] += s->w22[1]; /* PM225 */
    s->pm22[8] += s->w22[2]; /* PM229 */
    s->pm22[3] = s->pm22[1]; /* PM224 = PM222 */
    s->pm22[6] = s->pm22[2]; /* PM227 = PM223 */
    s->pm22[7] = s->pm22[5]; /* PM228 = PM226 */
}

static int cov_runaway(const gro_attest_state_t *s)
{
    int i;
    for (i = 0; i < 3; ++i) {
        if (!(s->pm11[4 * i] <= GRO_ATTEST_P_RUNAWAY) || !(s->pm22[4 * i] <= GRO_ATTEST_P_RUNAWAY)) {
            return 1;
        }
    }
    return 0;
}

gro_attest_begin_t gro_attest_begin(gro_attest_state_t *s, const gro_attest_input_t *in)
{
    double tp;

    if (s == NULL) {
        return GRO_ATTEST_SKIP;
    }
    s->n_cycles++;
    s->running = 0u;
    s->vsd = 0u;
    s->pass = 0u;
    s->ienupd = 0u;
    s->init_done = 0u;
    if ((in == NULL) || !isfinite(in->tu)) {
        s->n_bad_input++;
        return GRO_ATTEST_SKIP;
    }
    save_inputs(s, in); /* R4 */

    if (s->cfg.aeoff == 1u) { /* A-0, R5 */
        s->fltinit = 1u;
        return GRO_ATTEST_OFF;
    }
    if (s->fltinit == 1u) { /* A-1, R6 */
        filter_init(s, s->saved.tu);
        s->init_done = 1u;
    }

    /* A-2 (R7, R8) */
    tp = s->saved.tu - s->tus;
    if ((tp < 0.0) && (s->cfg.tfmod > 0.0)) {
        tp += s->cfg.tfmod; /* clock wrap [INF] */
    }
    if (!isfinite(tp) || !(tp > 0.0)) {
        /* time did not advance (or went back without a wrap): no propagation, rebase TUS */
        s->n_bad_tp++;
        s->tp = 0.0;
        s->tus = s->saved.tu;
    } else {
        if (tp > s->cfg.tpmax) {
            s->n_bad_tp++;
            tp = s->cfg.tpmax;
        }
        s->tp = tp;
        if (!(fabs(tp - s->tps) <= s->cfg.tpd)) {
            stm_noise(s, tp); /* R9, R10 */
        }
        propagate(s); /* A-3, R11 */
        s->tus = s->saved.tu; /* [INF] TUS = TU after propagation */
        if (cov_runaway(s) || !gro_attest_cov_pd(s)) {
            s->n_reinit++;
            cov_reset(s);
        }
    }
    if (!s->saved.sepa_ok) {
        s->n_nomeas++;
        return GRO_ATTEST_NOMEAS;
    }
    s->running = 1u;
    return GRO_ATTEST_RUN;
}

/* ------------------------------------------------------------------ gain, correction, update */

gro_attest_upd_t gro_attest_scalar_pass(gro_attest_state_t *s, unsigned pass, const double h[6], double z, double r,
                                        unsigned ienupd)
{
    double x1[3], x2[3], k[6], u, hx, se[6];
    int i;

    if ((s == NULL) || (h == NULL)) {
        if (s != NULL) {
            s->n_bad_input++;
        }
        return GRO_ATTEST_UPD_NULL;
    }
    if (((pass != 1u) && (pass != 2u)) || (ienupd > 1u) || !finite_n(h, 6) || !isfinite(z) || !isfinite(r) ||
        !(r > 0.0)) {
        s->n_bad_meas++;
        return GRO_ATTEST_UPD_BADMEAS;
    }
    /* G-1: X1_j = DOT(H, VP_j), VP_j = column j of PM11 (+ PM12 hb for a general h) */
    for (i = 0; i < 3; ++i) {
        x1[i] = fsw_v3_dot(h, &s->pm11[3 * i]) + s->pm12[i] * h[3] + s->pm12[i + 3] * h[4] + s->pm12[i + 6] * h[5];
        /* G-4: X2_j = DOT(H, VP_{j+3}), VP_{j+3} = column j of PM12 (+ PM22 hb) */
        x2[i] = fsw_v3_dot(h, &s->pm12[3 * i]) + fsw_v3_dot(&h[3], &s->pm22[3 * i]);
    }
    hx = fsw_v3_dot(h, x1) + fsw_v3_dot(&h[3], x2);
    u = fabs(hx) + r; /* G-2 */
    if (!isfinite(u) || !(u > 0.0)) {
        s->n_bad_meas++;
        return GRO_ATTEST_UPD_BADMEAS;
    }
    for (i = 0; i < 3; ++i) {
        k[i] = x1[i] / u;     /* G-3 */
        k[i + 3] = x2[i] / u; /* G-5 */
    }
    if (pass == 1u) { /* C-1 */
        for (i = 0; i < 6; ++i) {
            se[i] = k[i] * z;
        }
    } else { /* C-2 */
        const double zz = z - (fsw_v3_dot(h, s->se) + fsw_v3_dot(&h[3], &s->se[3]));
        for (i = 0; i < 6; ++i) {
            se[i] = s->se[i] + k[i] * zz;
        }
    }
    if (!finite_n(se, 6) || !finite_n(k, 6)) {
        s->n_bad_meas++;
        return GRO_ATTEST_UPD_BADMEAS;
    }
    for (i = 0; i < 6; ++i) {
        s->se[i] = se[i];
        s->k[i] = k[i];
    }
    for (i = 0; i < 3; ++i) {
        s->x1[i] = x1[i];
        s->x2[i] = x2[i];
    }
    s->u = u;
    s->pass = (uint8_t)pass;

    if (ienupd == 1u) { /* U-0 (R40) */
        s->pm11[0] -= x1[0] * x1[0] / u; /* PM111 */
        s->pm11[1] -= x1[0] * x1[1] / u; /* PM112 */
        s->pm11[2] -= x1[0] * x1[2] / u; /* PM113 */
        s->pm11[3] = s->pm11[1];         /* PM114 */
        s->pm11[4] -= x1[1] * x1[1] / u; /* PM115 */
        s->pm11[5] -= x1[1] * x1[2] / u; /* PM116 */
        s->pm11[6] = s->pm11[2];         /* PM117 */
        s->pm11[7] = s->pm11[5];         /* PM118 */
        s->pm11[8] -= x1[2] * x1[2] / u; /* PM119 */
        s->pm22[0] -= x2[0] * x2[0] / u; /* PM221 */
        s->pm22[1] -= x2[0] * x2[1] / u; /* PM222 */
        s->pm22[2] -= x2[0] * x2[2] / u; /* PM223 */
        s->pm22[3] = s->pm22[1];         /* PM224 */
        s->pm22[4] -= x2[1] * x2[1] / u; /* PM225 */
        s->pm22[5] -= x2[1] * x2[2] / u; /* PM226 */
        s->pm22[6] = s->pm22[2];         /* PM227 */
        s->pm22[7] = s->pm22[5];         /* PM228 */
        s->pm22[8] -= x2[2] * x2[2] / u; /* PM229 */
        s->pm12[0] -= x1[0] * x2[0] / u; /* PM121 */
        s->pm12[1] -= x1[1] * x2[0] / u; /* PM122 */
        s->pm12[2] -= x1[2] * x2[0] / u; /* PM123 */
        s->pm12[3] -= x1[0] * x2[1] / u; /* PM124 */
        s->pm12[4] -= x1[1] * x2[1] / u; /* PM125 */
        s->pm12[5] -= x1[2] * x2[1] / u; /* PM126 */
        s->pm12[6] -= x1[0] * x2[2] / u; /* PM127 */
        s->pm12[7] -= x1[1] * x2[2] / u; /* PM128 */
        s->pm12[8] -= x1[2] * x2[2] / u; /* PM129 */
    }
    return GRO_ATTEST_UPD_OK;
}

gro_attest_upd_t gro_attest_update(gro_attest_state_t *s, gro_attest_sensor_t sensor, const gro_attest_meas_t *m)
{
    double p11[9], p12[9], p22[9];
    gro_attest_upd_t r;
    unsigned ienupd;
    int i;

    if (s == NULL) {
        return GRO_ATTEST_UPD_NULL;
    }
    if (m == NULL) {
        s->n_bad_input++;
        return GRO_ATTEST_UPD_NULL;
    }
    if (!s->running || ((unsigned)sensor >= (unsigned)GRO_ATTEST_NONE)) {
        s->n_bad_input++;
        return GRO_ATTEST_UPD_BADSENSOR;
    }
    if (!finite_n(m->h1, 6) || !finite_n(m->h2, 6) || !isfinite(m->z1) || !isfinite(m->z2) || !isfinite(m->r1) ||
        !isfinite(m->r2) || !(m->r1 > 0.0) || !(m->r2 > 0.0)) {
        s->n_bad_meas++;
        return GRO_ATTEST_UPD_BADMEAS; /* the cycle stays open: the caller may try the other sensor */
    }
    /* R13: IENUPD = 0 if the ST bit of this sensor is set */
    ienupd = (s->cfg.st[1u + (unsigned)sensor] == 1u) ? 0u : 1u;
    s->ienupd = (uint8_t)ienupd;
    s->update = 0u; /* never let KININT see a half-built SE */
    for (i = 0; i < 9; ++i) {
        p11[i] = s->pm11[i];
        p12[i] = s->pm12[i];
        p22[i] = s->pm22[i];
    }
    r = gro_attest_scalar_pass(s, 1u, m->h1, m->z1, m->r1, ienupd); /* PASS 1 (R35, R37, R40) */
    if (r == GRO_ATTEST_UPD_OK) {
        r = gro_attest_scalar_pass(s, 2u, m->h2, m->z2, m->r2, ienupd); /* PASS 2 (R38, R40, R41) */
    }
    if ((r == GRO_ATTEST_UPD_OK) && (ienupd == 1u) && !gro_attest_cov_pd(s)) {
        s->n_not_pd++;
        r = GRO_ATTEST_UPD_NOTPD;
    }
    if (r != GRO_ATTEST_UPD_OK) {
        for (i = 0; i < 9; ++i) {
            s->pm11[i] = p11[i];
            s->pm12[i] = p12[i];
            s->pm22[i] = p22[i];
        }
        for (i = 0; i < 6; ++i) {
            s->se[i] = 0.0;
        }
        if (r == GRO_ATTEST_UPD_BADMEAS) {
            s->pass = 0u;
            return r; /* counted in the pass; cycle stays open */
        }
    } else {
        s->update = (uint8_t)ienupd; /* C-3, R39 */
        if (ienupd == 1u) {
            s->n_updates++;
        } else {
            s->n_inhibited++;
        }
    }
    /* measurement processed (the preference for the next cycle is gro_attmeas's, R14) */
    s->vsd = 1u;
    s->running = 0u;
    return r;
}

int gro_attest_take(gro_attest_state_t *s, double se[6])
{
    int i;
    int upd;

    if ((s == NULL) || (se == NULL)) {
        return 0;
    }
    upd = (s->update == 1u) ? 1 : 0;
    for (i = 0; i < 6; ++i) {
        se[i] = upd ? s->se[i] : 0.0;
    }
    s->update = 0u;
    return upd;
}
