/*
 * gro_fssproc.c - GRO OBC fine Sun sensor processing, FSSPROC (seed Sec 5.2.1.2).
 * Requirements: GRO-5.2.1.2-R1..R6. See gro_fssproc.h for the algorithm and the fault handling.
 */
#include "gro_fssproc.h"

#include <math.h>
#include <stddef.h>

#include "gro_icd_scales.h"

/* AF11 = AF21: tan at count 0 and AF12 = AF22: tan per count, the nominal bus encoding (ACE Table 6-3, D-048 K16)
 * as gro.dbc states it for every head and axis (FSS_H1_ALPHA .. FSS_H2_BETA: same scale and offset). */
#define GRO_FSS_TAN_OFFSET GRO_ICD_FSS_FSS_H1_ALPHA_OFFSET
#define GRO_FSS_TAN_LSB GRO_ICD_FSS_FSS_H1_ALPHA_SCALE

/* Seed Sec 5.2.1.2; digest C sec 6 item 2 (default coefficients: the bus's tan-linear counts). */
void gro_fss_cfg_default(gro_fss_cfg_t *cfg)
{
    unsigned k;
    unsigned i;
    unsigned j;

    if (cfg == NULL) {
        return;
    }
    for (k = 0u; k < GRO_FSS_HEADS; k++) {
        for (i = 0u; i < 2u; i++) {
            for (j = 0u; j < GRO_FSS_NCOEF; j++) {
                cfg->af[k][i][j] = 0.0;
            }
            cfg->af[k][i][0] = GRO_FSS_TAN_OFFSET;
            cfg->af[k][i][1] = GRO_FSS_TAN_LSB;
        }
    }
    cfg->b_conv = 0.0;
    cfg->a_conv = GRO_FSS_TAN_LSB;
}

/* GRO-5.2.1.2-R4, -R5: every DBC finite; AF19/AF29 bounded; A_CONV usable as a divisor. */
gro_fss_cfg_status_t gro_fss_cfg_check(const gro_fss_cfg_t *cfg)
{
    unsigned k;
    unsigned i;
    unsigned j;

    if (cfg == NULL) {
        return GRO_FSS_CFG_NULL;
    }
    for (k = 0u; k < GRO_FSS_HEADS; k++) {
        for (i = 0u; i < 2u; i++) {
            for (j = 0u; j < GRO_FSS_NCOEF; j++) {
                if (!isfinite(cfg->af[k][i][j])) {
                    return GRO_FSS_CFG_NONFINITE;
                }
            }
        }
    }
    if (!isfinite(cfg->b_conv) || !isfinite(cfg->a_conv)) {
        return GRO_FSS_CFG_NONFINITE;
    }
    for (k = 0u; k < GRO_FSS_HEADS; k++) {
        for (i = 0u; i < 2u; i++) {
            if (fabs(cfg->af[k][i][8]) > GRO_FSS_MAX_AF9) {
                return GRO_FSS_CFG_AF9_RANGE;
            }
        }
    }
    if (!(fabs(cfg->a_conv) > 0.0)) {
        return GRO_FSS_CFG_A_CONV;
    }
    return GRO_FSS_CFG_OK;
}

/* Power-on. App. D D050: HN2 (head 2) is the default head. */
void gro_fss_init(gro_fss_state_t *s)
{
    if (s == NULL) {
        return;
    }
    gro_fss_cfg_default(&s->cfg);
    s->hn = 1u;
    s->sunprs = 0u;
    s->valid = 0u;
    s->ta = 0.0;
    s->tb = 0.0;
    s->x = 0.0;
    s->y = 0.0;
    s->n_cycles = 0u;
    s->n_computed = 0u;
    s->n_no_sun = 0u;
    s->n_bad_input = 0u;
    s->n_singular = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
}

gro_fss_cfg_status_t gro_fss_load(gro_fss_state_t *s, const gro_fss_cfg_t *cand)
{
    gro_fss_cfg_status_t st;

    if (s == NULL) {
        return GRO_FSS_CFG_NULL;
    }
    st = gro_fss_cfg_check(cand);
    if (st != GRO_FSS_CFG_OK) {
        s->n_load_rejected++;
        return st;
    }
    s->cfg = *cand;
    s->n_load_ok++;
    return GRO_FSS_CFG_OK;
}

/* GRO-5.2.1.2-R3: C = (angle - B_CONV)/A_CONV. */
double gro_fss_rad_to_counts(const gro_fss_cfg_t *cfg, double angle_rad)
{
    double c;

    if ((cfg == NULL) || !isfinite(angle_rad) || !isfinite(cfg->b_conv) || !isfinite(cfg->a_conv) ||
        !(fabs(cfg->a_conv) > 0.0)) {
        return 0.0;
    }
    c = (angle_rad - cfg->b_conv) / cfg->a_conv;
    return isfinite(c) ? c : 0.0;
}

/* GRO-5.2.1.2-R4: X = AF1 + AF2 C + AF3 sin(AF4 C + AF5) + AF6 sin(AF7 C + AF8). */
double gro_fss_calibrate(const gro_fss_cfg_t *cfg, unsigned head, unsigned axis, double c)
{
    const double *af;

    if ((cfg == NULL) || (head >= GRO_FSS_HEADS) || (axis >= 2u) || !isfinite(c)) {
        return 0.0;
    }
    af = cfg->af[head][axis];
    return af[0] + af[1] * c + af[2] * sin(af[3] * c + af[4]) + af[5] * sin(af[6] * c + af[7]);
}

/* TA = (AF9 + X)/(1 - AF9 X). Returns 0 and leaves *out alone if the denominator is too small or the
 * result is not finite. GRO-5.2.1.2-R5; digest C sec 2.3 [REC] guard. */
static int gro_fss_rotate(double af9, double x, double *out)
{
    const double den = 1.0 - af9 * x;
    double t;

    if (!(fabs(den) >= GRO_FSS_MIN_DEN)) {
        return 0;
    }
    t = (af9 + x) / den;
    if (!isfinite(t)) {
        return 0;
    }
    *out = t;
    return 1;
}

/* GRO-5.2.1.2-R2 (SUNPRS gate), -R4 (head k = HN + 1), -R5 (TA, TB), -R6 (outputs). */
void gro_fss_step(gro_fss_state_t *s, const gro_fss_input_t *in, unsigned hn)
{
    double ca;
    double cb;
    double x;
    double y;
    double ta = 0.0;
    double tb = 0.0;

    if ((s == NULL) || (in == NULL)) {
        return;
    }
    s->n_cycles++;
    s->sunprs = 0u;
    if (hn >= GRO_FSS_HEADS) {
        s->n_bad_input++;
        return;
    }
    s->hn = (uint8_t)hn;
    if (in->prs[hn] == 0u) {
        s->n_no_sun++; /* R2: no further processing */
        return;
    }
    if ((in->alpha[hn] > GRO_FSS_MAX_COUNT) || (in->beta[hn] > GRO_FSS_MAX_COUNT)) {
        s->n_bad_input++;
        return;
    }
    ca = (double)in->alpha[hn];
    cb = (double)in->beta[hn];
    x = gro_fss_calibrate(&s->cfg, hn, 0u, ca);
    y = gro_fss_calibrate(&s->cfg, hn, 1u, cb);
    if (!isfinite(x) || !isfinite(y) || (gro_fss_rotate(s->cfg.af[hn][0][8], x, &ta) == 0) ||
        (gro_fss_rotate(s->cfg.af[hn][1][8], y, &tb) == 0)) {
        s->n_singular++;
        return;
    }
    s->x = x;
    s->y = y;
    s->ta = ta;
    s->tb = tb;
    s->valid = 1u;
    s->sunprs = 1u;
    s->n_computed++;
}
