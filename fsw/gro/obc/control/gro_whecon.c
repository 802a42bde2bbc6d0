/*
 * gro_whecon.c - GRO OBC WHECON. Seed 000 Sec 5.2.4.5; digest E sec 2.5; D-101, D-102.
 * Requirements: GRO-5.2.4.5-R1..R19. See gro_whecon.h.
 */
#include "gro_whecon.h"

#include <math.h>
#include <stddef.h>

#include "gro_icd_scales.h"

#define KWC_MAX 1.0e5
#define KD_MAX 0.1
#define TRWINT_MIN 0.512
#define TRWINT_MAX 3600.0

/* D-102: every value derived there (Table P-1 inertia, omega_n = 0.1 rad/s, zeta = 0.7071, integrator
 * pole 0.05 rad/s; Tustin Butterworth at 1 rad/s; ACE Table 6-3 limits where the seed has none). */
#define DW_A 0.51566633490682840 /* 1 / (4 cos beta)           */
#define DW_B 0.40423670734522440 /* cos alpha / (2 sin beta)   */
#define DW_C 1.03133266981365700 /* 1 / (2 cos beta)           */
#define DW_D 0.80847341469044880 /* 1 / (2 cos alpha sin beta) */
#define FB0 0.0476199571
#define FB1 0.0952399142
#define FA1 (-1.2949330485)
#define FA2 0.4854128769
#define VEL0 1.2e-3
#define TEX0 0.0528
/* KWC: counts per ft lbf of the bus command (gro.dbc OBC_RW: 4.2256e-4 N m per count; ACE CONV 3208.556) */
#define FTLBF_NM 1.3558179483314004
#define KWC0 (FTLBF_NM / GRO_ICD_OBC_RW_RW1_CMD_SCALE)

const gro_whecon_cfg_t GRO_WHECON_CFG_DEFAULT = {
    { 688.6759, 1037.9999, 1271.5750 },   /* WKP = I (wn^2 + 2 zeta wn a)   */
    { 20.17085, 30.40231, 37.24357 },     /* WKI = I wn^2 a                 */
    { 7722.263, 11639.304, 14258.429 },   /* WKR = I (2 zeta wn + a)        */
    { VEL0, VEL0, VEL0 },                 /* ELO = ETHRESH: no clamp below the threshold */
    VEL0,                                 /* ETHRESH                        */
    { VEL0, VEL0, VEL0 },                 /* VEL (equal: eigen-axis direction kept) */
    { 0.00436, 0.00436, 0.00436 },        /* WL (ACE WLIM, 0.25 deg/s)      */
    { 7.44e-3, 4.93e-3, 4.03e-3 },        /* IEL: WKI IEL = 0.15 ft lbf      */
    { 0.3646, 0.3646, 0.3646 },           /* TL (ACE TLIM)                  */
    { FB0, FB0, FB0 },                    /* WCA                            */
    { FB1, FB1, FB1 },                    /* WCA1                           */
    { FB0, FB0, FB0 },                    /* WCA2                           */
    { FA1, FA1, FA1 },                    /* WCB1                           */
    { FA2, FA2, FA2 },                    /* WCB2                           */
    {   /* DW_0..DW_4 = -pinv(A), -(A without wheel k)^-1 (gro_wheel_dist_matrix; ACE Table 6-2) */
        { { -DW_A, DW_B, -DW_B }, { -DW_A, -DW_B, -DW_B }, { -DW_A, DW_B, DW_B }, { -DW_A, -DW_B, DW_B } },
        { { 0.0, 0.0, 0.0 }, { -DW_C, 0.0, -DW_D }, { -DW_C, DW_D, 0.0 }, { 0.0, -DW_D, DW_D } },
        { { -DW_C, 0.0, -DW_D }, { 0.0, 0.0, 0.0 }, { 0.0, DW_D, DW_D }, { -DW_C, -DW_D, 0.0 } },
        { { -DW_C, DW_D, 0.0 }, { 0.0, -DW_D, -DW_D }, { 0.0, 0.0, 0.0 }, { -DW_C, 0.0, DW_D } },
        { { 0.0, DW_D, -DW_D }, { -DW_C, -DW_D, 0.0 }, { -DW_C, 0.0, DW_D }, { 0.0, 0.0, 0.0 } },
    },
    50.0,                                 /* HBIAS [ft lbf s]: no wheel crosses zero (D-102) */
    8.3333e-4,                            /* KD = 1/1200 s (ACE 4 CTAU)     */
    { 0.5, 0.5, 0.5, 0.5 },               /* WTL (ACE TRWLIM)               */
    { TEX0, TEX0, TEX0, TEX0 },           /* TEX (ACE TEX)                  */
    { KWC0, KWC0, KWC0, KWC0 },           /* KWC = 3208.58 counts/ft lbf (the bus LSB)  */
    1.5,                                  /* HWET [ft lbf s]                */
    32.768,                               /* TRWINT [s] (64 cycles)         */
    450.0,                                /* hw_max [ft lbf s]              */
    GRO_WHECON_CNT_REG                    /* cnt_max                        */
};

/* D-102 NMM table: the default with WKP = 0.015 WKR (sigma = WKP/WKR = 0.015 1/s), WKI = 0 and
 * VEL = ETHRESH = ELO = 0.0333 rad: coast at sigma VEL = 5.0e-4 rad/s, braking at TL inside VEL. */
#define NMM_VEL 0.0333
static gro_whecon_cfg_t nmm_table(void)
{
    gro_whecon_cfg_t c = GRO_WHECON_CFG_DEFAULT;
    int i;
    for (i = 0; i < 3; i++) {
        c.wkp[i] = 0.015 * c.wkr[i];
        c.wki[i] = 0.0;
        c.elo[i] = NMM_VEL;
        c.vel[i] = NMM_VEL;
    }
    c.ethresh = NMM_VEL;
    return c;
}

void gro_whecon_cfg_nmm(gro_whecon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = nmm_table();
    }
}

void gro_whecon_cfg_default(gro_whecon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_WHECON_CFG_DEFAULT;
    }
}

static int in_range(double v, double lo, double hi)
{
    return isfinite(v) && (v >= lo) && (v <= hi);
}

static int pos_le(double v, double hi)
{
    return isfinite(v) && (v > 0.0) && (v <= hi);
}

int gro_whecon_cfg_check(const gro_whecon_cfg_t *c)
{
    int i, j, k;

    if (c == NULL) {
        return GRO_WHECON_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        double den;
        if (!pos_le(c->wkp[i], GRO_WHECON_GAIN_MAX) || !pos_le(c->wkr[i], GRO_WHECON_GAIN_MAX) ||
            !in_range(c->wki[i], 0.0, GRO_WHECON_GAIN_MAX) || !pos_le(c->elo[i], GRO_WHECON_ANGLE_MAX) ||
            !pos_le(c->vel[i], GRO_WHECON_ANGLE_MAX) || !pos_le(c->wl[i], GRO_WHECON_RATE_MAX) ||
            !in_range(c->iel[i], 0.0, 1.0e3) || !pos_le(c->tl[i], GRO_WHECON_TORQUE_MAX)) {
            return GRO_WHECON_EINVAL;
        }
        if (!in_range(c->wca[i], -GRO_WHECON_FILT_MAX, GRO_WHECON_FILT_MAX) ||
            !in_range(c->wca1[i], -GRO_WHECON_FILT_MAX, GRO_WHECON_FILT_MAX) ||
            !in_range(c->wca2[i], -GRO_WHECON_FILT_MAX, GRO_WHECON_FILT_MAX) ||
            !in_range(c->wcb1[i], -GRO_WHECON_FILT_MAX, GRO_WHECON_FILT_MAX) ||
            !in_range(c->wcb2[i], -GRO_WHECON_FILT_MAX, GRO_WHECON_FILT_MAX)) {
            return GRO_WHECON_EINVAL;
        }
        /* a stable second-order denominator 1 + b1 z^-1 + b2 z^-2 (Jury: |b2| < 1, |b1| < 1 + b2) */
        if (!(fabs(c->wcb2[i]) < 1.0) || !(fabs(c->wcb1[i]) < 1.0 + c->wcb2[i])) {
            return GRO_WHECON_EINVAL;
        }
        den = 1.0 + c->wcb1[i] + c->wcb2[i];
        if (!(den > 1.0e-6)) {
            return GRO_WHECON_EINVAL;
        }
    }
    if (!pos_le(c->ethresh, GRO_WHECON_ANGLE_MAX)) {
        return GRO_WHECON_EINVAL;
    }
    for (k = 0; k < GRO_WHECON_DISTS; k++) {
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            for (i = 0; i < 3; i++) {
                const double v = c->dw[k][j][i];
                if (!in_range(v, -GRO_WHECON_DW_MAX, GRO_WHECON_DW_MAX)) {
                    return GRO_WHECON_EINVAL;
                }
                if ((k >= 1) && (j == k - 1) && ((v < 0.0) || (v > 0.0))) {
                    return GRO_WHECON_EINVAL; /* the failed wheel gets no share of TF */
                }
            }
        }
    }
    if (!in_range(c->hbias, -GRO_WHECON_HW_MAX, GRO_WHECON_HW_MAX) || !in_range(c->kd, 0.0, KD_MAX) ||
        !pos_le(c->hwet, GRO_WHECON_HW_MAX) || !in_range(c->trwint, TRWINT_MIN, TRWINT_MAX) ||
        !pos_le(c->hw_max, GRO_WHECON_HW_MAX) || !(c->cnt_max > 0) || !(c->cnt_max <= GRO_WHECON_CNT_REG)) {
        return GRO_WHECON_EINVAL;
    }
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        if (!pos_le(c->wtl[j], GRO_WHECON_TORQUE_MAX) || !in_range(c->tex[j], 0.0, GRO_WHECON_TORQUE_MAX) ||
            !pos_le(c->kwc[j], KWC_MAX)) {
            return GRO_WHECON_EINVAL;
        }
    }
    return GRO_WHECON_OK;
}

static void zero_outputs(gro_whecon_state_t *s)
{
    int i;
    for (i = 0; i < 3; i++) {
        s->ee[i] = 0.0;
        s->ie[i] = 0.0;
        s->te[i] = 0.0;
        s->tf[i] = 0.0;
    }
    for (i = 0; i < GRO_RW_WHEELS; i++) {
        s->tw[i] = 0.0;
        s->tcom[i] = 0.0;
        s->cnt[i] = 0;
        s->wct[i] = 0.0;
    }
    s->hdis = 0.0;
    s->send = 0u;
    s->cmd_valid = 0u;
}

void gro_whecon_init(gro_whecon_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_WHECON_CFG_DEFAULT;
    s->wheinit = 1u;
    s->failw = 0u;
    for (i = 0; i < 3; i++) {
        s->pee[i] = 0.0;
        s->pie[i] = 0.0;
        s->te1[i] = 0.0;
        s->te2[i] = 0.0;
        s->tf1[i] = 0.0;
        s->tf2[i] = 0.0;
    }
    for (i = 0; i < GRO_RW_WHEELS; i++) {
        s->phws[i] = 0.0;
        s->ptw[i] = 0.0;
        s->hws[i] = 0.0;
        s->wok[i] = 1u;
    }
    s->icnt = 0;
    zero_outputs(s);
    s->n_step = 0u;
    s->n_bad_input = 0u;
    s->n_bad_acsint = 0u;
    s->n_bad_failw = 0u;
    s->n_cnt_clamped = 0u;
    s->n_wok_drop = 0u;
    s->n_rejected_loads = 0u;
}

int gro_whecon_load(gro_whecon_state_t *s, const gro_whecon_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_WHECON_EINVAL;
    }
    if (gro_whecon_cfg_check(cfg) != GRO_WHECON_OK) {
        s->n_rejected_loads++;
        return GRO_WHECON_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_WHECON_OK;
}

void gro_whecon_request_init(gro_whecon_state_t *s)
{
    if (s != NULL) {
        s->wheinit = 1u;
    }
}

/* sign(a) = 1 for a >= 0, -1 for a < 0 (seed Sec 5.2.4.5). */
static double sgn(double a)
{
    return (a >= 0.0) ? 1.0 : -1.0;
}

/* |x| > l -> l sign(x) (l >= 0). */
static double clampv(double x, double l)
{
    return (fabs(x) > l) ? l * sgn(x) : x;
}

int32_t gro_whecon_rnd(double a)
{
    const double r = floor(fabs(a) + 0.5);
    if (!(r < 2147483647.0)) {
        return (a >= 0.0) ? INT32_MAX : -INT32_MAX;
    }
    return (a >= 0.0) ? (int32_t)r : -(int32_t)r;
}

static int inputs_ok(const gro_whecon_state_t *s, const gro_whecon_input_t *in)
{
    int i;
    for (i = 0; i < 3; i++) {
        if (!isfinite(in->e[i]) || !isfinite(in->w[i])) {
            return 0;
        }
    }
    for (i = 0; i < GRO_RW_WHEELS; i++) {
        if (!isfinite(in->hw[i]) || !(fabs(in->hw[i]) <= s->cfg.hw_max)) {
            return 0;
        }
    }
    return 1;
}

/* ICNT = TRWINT / ACSINT as a whole number of cycles, at least 1. */
static int32_t icnt_of(double trwint, double acsint)
{
    const double n = floor(trwint / acsint + 0.5);
    return (n < 1.0) ? 1 : (int32_t)n;
}

/* GRO-5.2.4.5-R2..R19. */
int gro_whecon_step(gro_whecon_state_t *s, const gro_whecon_input_t *in)
{
    const gro_whecon_cfg_t *c;
    double acsint, emag;
    const double (*dw)[3];
    int i, j;
    uint8_t failw, init;

    if (s == NULL) {
        return GRO_WHECON_EINVAL;
    }
    s->n_step++;
    if (in == NULL) {
        s->n_bad_input++;
        zero_outputs(s);
        return GRO_WHECON_EINVAL;
    }
    if ((in->acsint_ms != 256u) && (in->acsint_ms != 512u)) {
        s->n_bad_acsint++;
        zero_outputs(s);
        return GRO_WHECON_EINVAL;
    }
    if (!inputs_ok(s, in)) {
        s->n_bad_input++;
        zero_outputs(s);
        return GRO_WHECON_EINVAL;
    }
    c = &s->cfg;
    acsint = (double)in->acsint_ms / 1000.0; /* digest E sec 5 item 11: seconds in every product */
    if (in->failw <= GRO_RW_FAILW_MAX) {
        s->failw = in->failw;
    } else {
        s->n_bad_failw++;
    }
    failw = s->failw;
    init = s->wheinit;

    /* R2 initialisation */
    if (init != 0u) {
        for (i = 0; i < 3; i++) {
            s->pie[i] = 0.0;
        }
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            s->wok[j] = 1u;
            s->phws[j] = in->hw[j];
            s->ptw[j] = 0.0;
        }
        s->icnt = icnt_of(c->trwint, acsint);
    }

    /* R3 variable error limits */
    emag = sqrt(in->e[0] * in->e[0] + in->e[1] * in->e[1] + in->e[2] * in->e[2]);
    for (i = 0; i < 3; i++) {
        const double el = (emag > c->ethresh) ? fabs(in->e[i]) * c->vel[i] / emag : c->elo[i];
        double ww, ie, te, tf;
        s->ee[i] = (el < fabs(in->e[i])) ? el * sgn(in->e[i]) : in->e[i]; /* R4 */
        if (init != 0u) {
            s->pee[i] = s->ee[i]; /* R5: no half-step jump of the integral */
        }
        ww = clampv(in->w[i], c->wl[i]);                                     /* R6 */
        ie = clampv(s->pie[i] + acsint * (s->ee[i] + s->pee[i]) / 2.0, c->iel[i]); /* R7 */
        s->pee[i] = s->ee[i];
        s->pie[i] = ie;
        s->ie[i] = ie;
        te = c->wkp[i] * s->ee[i] + c->wki[i] * ie - c->wkr[i] * ww; /* R8 */
        s->te[i] = te;
        if (init != 0u) { /* R9 */
            s->tf2[i] = clampv(te, c->tl[i]);
            s->tf1[i] = s->tf2[i];
            s->te2[i] = te;
            s->te1[i] = te;
        }
        tf = c->wca[i] * te + c->wca1[i] * s->te1[i] + c->wca2[i] * s->te2[i] - c->wcb1[i] * s->tf1[i] -
             c->wcb2[i] * s->tf2[i]; /* R10 */
        tf = clampv(tf, c->tl[i]);
        s->tf2[i] = s->tf1[i];
        s->tf1[i] = tf;
        s->te2[i] = s->te1[i];
        s->te1[i] = te;
        s->tf[i] = tf;
    }
    s->wheinit = 0u;

    /* R11 steering law */
    dw = (const double (*)[3])c->dw[failw];
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        s->tw[j] = dw[j][0] * s->tf[0] + dw[j][1] * s->tf[1] + dw[j][2] * s->tf[2];
    }
    /* R12 momentum distribution along the null vector (1, -1, -1, 1) */
    s->hdis = 0.0;
    if (failw == 0u) {
        s->hdis = (0.25 * (in->hw[0] - in->hw[1] - in->hw[2] + in->hw[3]) - c->hbias) * c->kd;
        s->tw[0] -= s->hdis;
        s->tw[1] += s->hdis;
        s->tw[2] += s->hdis;
        s->tw[3] -= s->hdis;
    }
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        int32_t n;
        s->tw[j] = clampv(s->tw[j], c->wtl[j]);               /* R13 */
        s->tcom[j] = s->tw[j] + c->tex[j] * sgn(in->hw[j]);   /* R14 */
        n = gro_whecon_rnd(s->tcom[j] * c->kwc[j]);           /* R15 */
        if (n > c->cnt_max) {
            n = c->cnt_max;
            s->n_cnt_clamped++;
        } else if (n < -c->cnt_max) {
            n = -c->cnt_max;
            s->n_cnt_clamped++;
        } else {
            /* in range */
        }
        if ((failw >= 1u) && (j == (int)failw - 1)) {
            n = 0;
        }
        s->cnt[j] = n;
        s->wct[j] = (double)n / c->kwc[j];
    }

    /* R16 failure detection: HWS integrates TW (after WTL, before friction) */
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        s->hws[j] = s->phws[j] + acsint * (s->tw[j] + s->ptw[j]) / 2.0;
        s->phws[j] = s->hws[j];
        s->ptw[j] = s->tw[j];
        if ((fabs(in->hw[j] - s->hws[j]) > c->hwet) && (in->cmdwhe == 1u)) {
            if (s->wok[j] != 0u) {
                s->n_wok_drop++;
            }
            s->wok[j] = 0u;
        }
    }
    /* R17 resync of the estimate every TRWINT */
    s->icnt--;
    if (s->icnt <= 0) {
        s->icnt = icnt_of(c->trwint, acsint);
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            s->phws[j] = in->hw[j];
        }
    }
    s->cmd_valid = 1u;
    s->send = (in->cmdwhe == 1u) ? 1u : 0u; /* R19 */
    return GRO_WHECON_OK;
}
