/*
 * gro_kinint.c - GRO OBC kinematic integration KININT (seed Sec 5.2.3.2; digest D sec 2.2).
 * Requirements: GRO-5.2.3.2-R1 .. R13. See gro_kinint.h for the conventions and the decisions.
 */
#include "gro_kinint.h"

#include <math.h>
#include <stddef.h>

#include "gro_appc.h"

const gro_kinint_cfg_t GRO_KININT_CFG_DEFAULT = {
    0.1,    /* rate_max_rad_s    */
    0.1,    /* se_att_max_rad    */
    1.0e-4, /* se_bias_max_rad_s */
    1.0e-3, /* thetb_max_rad_s   */
    0.01,   /* qnorm_tol         */
};

/* Copy GRO_KININT_CFG_DEFAULT (module shape, issue 12). */
void gro_kinint_cfg_default(gro_kinint_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_KININT_CFG_DEFAULT;
    }
}

static int in_range(double x, double hi)
{
    return isfinite(x) && (x > 0.0) && (x <= hi);
}

int gro_kinint_cfg_check(const gro_kinint_cfg_t *cfg)
{
    if (cfg == NULL) {
        return GRO_KININT_EINVAL;
    }
    if (!in_range(cfg->rate_max_rad_s, GRO_KININT_RATE_MAX_LIMIT) ||
        !in_range(cfg->se_att_max_rad, GRO_KININT_SE_ATT_MAX_LIMIT) ||
        !in_range(cfg->se_bias_max_rad_s, GRO_KININT_SE_BIAS_MAX_LIMIT) ||
        !in_range(cfg->thetb_max_rad_s, GRO_KININT_THETB_MAX_LIMIT) ||
        !in_range(cfg->qnorm_tol, GRO_KININT_QNORM_TOL_LIMIT)) {
        return GRO_KININT_EINVAL;
    }
    return GRO_KININT_OK;
}

static void set_identity(double q[4])
{
    q[0] = q[1] = q[2] = 0.0;
    q[3] = 1.0;
}

void gro_kinint_init(gro_kinint_state_t *s)
{
    int i;
    if (s == NULL) {
        return;
    }
    s->cfg = GRO_KININT_CFG_DEFAULT;
    set_identity(s->epa);
    set_identity(s->epa_good);
    for (i = 0; i < 3; ++i) {
        s->thetb[i] = 0.0;
    }
    for (i = 0; i < 6; ++i) {
        s->se[i] = 0.0;
    }
    s->update = 0u;
    s->thetb_changed = 0u;
    s->valid = 0u;
    s->n_step = 0u;
    s->n_update = 0u;
    s->n_bad_period = 0u;
    s->n_bad_theta = 0u;
    s->n_bad_estimate = 0u;
    s->n_bad_attitude = 0u;
    s->n_bad_bias = 0u;
    s->n_state_restored = 0u;
    s->n_rejected_loads = 0u;
}

int gro_kinint_load(gro_kinint_state_t *s, const gro_kinint_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    if (gro_kinint_cfg_check(cfg) != GRO_KININT_OK) {
        ++s->n_rejected_loads;
        return GRO_KININT_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_KININT_OK;
}

/* 1 if q is finite and | |q| - 1 | <= tol. (fsw/lib has no quaternion helpers; ORIENT and ATTERR keep their own
 * checks because their tolerance and their output differ.) */
static int quat_ok(const double q[4], double tol)
{
    double n;
    if (!isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]) || !isfinite(q[3])) {
        return 0;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return (isfinite(n) && (fabs(n - 1.0) <= tol)) ? 1 : 0;
}

static void copy4(const double a[4], double b[4])
{
    b[0] = a[0];
    b[1] = a[1];
    b[2] = a[2];
    b[3] = a[3];
}

int gro_kinint_set_attitude(gro_kinint_state_t *s, const double q[4])
{
    double n, sgn;
    int i;
    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    if ((q == NULL) || !quat_ok(q, s->cfg.qnorm_tol)) {
        ++s->n_bad_attitude;
        return GRO_KININT_EINVAL;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    sgn = (q[3] < 0.0) ? -1.0 : 1.0; /* q4 >= 0, as R7 */
    for (i = 0; i < 4; ++i) {
        s->epa[i] = sgn * q[i] / n;
    }
    copy4(s->epa, s->epa_good);
    s->valid = 1u;
    return GRO_KININT_OK;
}

int gro_kinint_set_attitude_f(gro_kinint_state_t *s, const float q[4])
{
    double d[4];
    int i;
    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    if (q == NULL) {
        ++s->n_bad_attitude;
        return GRO_KININT_EINVAL;
    }
    for (i = 0; i < 4; ++i) {
        d[i] = (double)q[i];
    }
    return gro_kinint_set_attitude(s, d);
}

static int bias_ok(const double b[3], double lim)
{
    int i;
    for (i = 0; i < 3; ++i) {
        if (!isfinite(b[i]) || !(fabs(b[i]) <= lim)) {
            return 0;
        }
    }
    return 1;
}

int gro_kinint_set_bias(gro_kinint_state_t *s, const double thetb[3])
{
    int i;
    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    if ((thetb == NULL) || !bias_ok(thetb, s->cfg.thetb_max_rad_s)) {
        ++s->n_bad_bias;
        return GRO_KININT_EINVAL;
    }
    for (i = 0; i < 3; ++i) {
        s->thetb[i] = thetb[i];
    }
    s->thetb_changed = 1u;
    return GRO_KININT_OK;
}

int gro_kinint_set_estimate(gro_kinint_state_t *s, const double se[6], uint8_t update)
{
    int i;
    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    if ((se == NULL) || (update > 1u) || !bias_ok(&se[0], s->cfg.se_att_max_rad) ||
        !bias_ok(&se[3], s->cfg.se_bias_max_rad_s)) {
        ++s->n_bad_estimate;
        return GRO_KININT_EINVAL;
    }
    for (i = 0; i < 6; ++i) {
        s->se[i] = se[i];
    }
    s->update = update;
    return GRO_KININT_OK;
}

void gro_kinint_propagate(double q[4], const double th[3])
{
    double b2, sh, cb, dq[4], e;
    int i;
    if ((q == NULL) || (th == NULL)) {
        return;
    }
    /* K-1, K-2 (R3, R4): B^2 = 0.25 |TH|^2; the square root of K-1 is not needed by the series. */
    b2 = 0.25 * (th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
    sh = 0.5 * (1.0 - b2 / 6.0 + b2 * b2 / 120.0);
    cb = 1.0 - b2 / 2.0 + b2 * b2 / 24.0;
    /* K-3, K-4 (R5, R6): EPA_i = CB EPA_i + DA_i == (S TH, CB) (x) EPA (ORIENT product form). */
    dq[0] = sh * th[0];
    dq[1] = sh * th[1];
    dq[2] = sh * th[2];
    dq[3] = cb;
    gro_quat_mul(dq, q, q);
    /* K-5 (R7) */
    if (q[3] < 0.0) {
        for (i = 0; i < 4; ++i) {
            q[i] = -q[i];
        }
    }
    /* K-6 (R8) */
    e = 0.5 * (3.0 - q[0] * q[0] - q[1] * q[1] - q[2] * q[2] - q[3] * q[3]);
    for (i = 0; i < 4; ++i) {
        q[i] *= e;
    }
}

static int theta_ok(const double th[3], double lim)
{
    double n;
    if (!isfinite(th[0]) || !isfinite(th[1]) || !isfinite(th[2])) {
        return 0;
    }
    n = sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
    return (isfinite(n) && (n <= lim)) ? 1 : 0;
}

int gro_kinint_step(gro_kinint_state_t *s, const double theta[3], uint32_t acsint_ms)
{
    double q[4], tb[3];
    int rc = GRO_KININT_OK;
    int i;

    if (s == NULL) {
        return GRO_KININT_EINVAL;
    }
    s->thetb_changed = 0u;
    if ((acsint_ms != 256u) && (acsint_ms != 512u)) { /* R1: the mode's cycle */
        ++s->n_bad_period;
        return GRO_KININT_EINVAL;
    }
    ++s->n_step;

    /* A corrupted state never propagates. */
    if (!quat_ok(s->epa, s->cfg.qnorm_tol)) {
        ++s->n_state_restored;
        copy4(s->epa_good, s->epa);
        rc = GRO_KININT_EINVAL;
    }
    copy4(s->epa, q);

    /* Gyro step K-1..K-6 (R3..R8). */
    if ((theta == NULL) ||
        !theta_ok(theta, s->cfg.rate_max_rad_s * ((double)acsint_ms * 1.0e-3))) {
        ++s->n_bad_theta;
        rc = GRO_KININT_EINVAL;
    } else {
        gro_kinint_propagate(q, theta);
    }

    /* R9 .. R12: the ATTEST correction, all-or-nothing. */
    if (s->update == 1u) {
        for (i = 0; i < 3; ++i) {
            tb[i] = s->thetb[i] + s->se[3 + i];
        }
        if (bias_ok(&s->se[0], s->cfg.se_att_max_rad) && bias_ok(tb, s->cfg.thetb_max_rad_s)) {
            gro_kinint_propagate(q, &s->se[0]); /* R10 */
            for (i = 0; i < 3; ++i) {            /* R11 */
                s->thetb[i] = tb[i];
            }
            s->thetb_changed = 1u;
            ++s->n_update;
        } else {
            ++s->n_bad_estimate;
            rc = GRO_KININT_EINVAL;
        }
        s->update = 0u; /* R12 */
    }

    if (quat_ok(q, s->cfg.qnorm_tol)) {
        copy4(q, s->epa);
        copy4(q, s->epa_good);
    } else { /* cannot happen with validated inputs; never store it */
        ++s->n_state_restored;
        copy4(s->epa_good, s->epa);
        rc = GRO_KININT_EINVAL;
    }
    return rc;
}
