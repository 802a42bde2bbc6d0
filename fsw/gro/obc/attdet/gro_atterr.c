/*
 * gro_atterr.c - GRO OBC attitude error computation ATTERR (seed Sec 5.2.3.3; digest D sec 2.3).
 * Requirements: GRO-5.2.3.3-R1 .. R9. See gro_atterr.h for the conventions and decisions.
 */
#include "gro_atterr.h"

#include <math.h>
#include <stddef.h>

#include "gro_appc.h"

const gro_atterr_cfg_t GRO_ATTERR_CFG_DEFAULT = {
    0.01, /* qnorm_tol */
};

/* Copy GRO_ATTERR_CFG_DEFAULT (module shape, issue 12). */
void gro_atterr_cfg_default(gro_atterr_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_ATTERR_CFG_DEFAULT;
    }
}

int gro_atterr_cfg_check(const gro_atterr_cfg_t *cfg)
{
    if ((cfg == NULL) || !isfinite(cfg->qnorm_tol) || !(cfg->qnorm_tol > 0.0) ||
        !(cfg->qnorm_tol <= GRO_ATTERR_QNORM_TOL_LIMIT)) {
        return GRO_ATTERR_EINVAL;
    }
    return GRO_ATTERR_OK;
}

static void set_identity(double q[4])
{
    q[0] = q[1] = q[2] = 0.0;
    q[3] = 1.0;
}

void gro_atterr_init(gro_atterr_state_t *s)
{
    if (s == NULL) {
        return;
    }
    s->cfg = GRO_ATTERR_CFG_DEFAULT;
    set_identity(s->cmdtmp);
    set_identity(s->taratt);
    set_identity(s->c);
    s->e[0] = s->e[1] = s->e[2] = 0.0;
    s->cmd_src = 0u;
    s->valid = 0u;
    s->n_step = 0u;
    s->n_bad_mode = 0u;
    s->n_bad_cmd = 0u;
    s->n_bad_qoa = 0u;
    s->n_bad_epa = 0u;
    s->n_rejected_loads = 0u;
}

int gro_atterr_load(gro_atterr_state_t *s, const gro_atterr_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_ATTERR_EINVAL;
    }
    if (gro_atterr_cfg_check(cfg) != GRO_ATTERR_OK) {
        ++s->n_rejected_loads;
        return GRO_ATTERR_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_ATTERR_OK;
}

/* out = q / |q| if q is finite and | |q| - 1 | <= tol; returns 1 then, else 0 (out untouched). Local: fsw/lib has
 * no quaternion helpers, and this check also normalises. */
static int quat_unit(const double q[4], double tol, double out[4])
{
    double n;
    int i;
    if ((q == NULL) || !isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]) || !isfinite(q[3])) {
        return 0;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!isfinite(n) || !(fabs(n - 1.0) <= tol)) {
        return 0;
    }
    for (i = 0; i < 4; ++i) {
        out[i] = q[i] / n;
    }
    return 1;
}

static void sign_fix(double q[4])
{
    int i;
    if (q[3] < 0.0) {
        for (i = 0; i < 4; ++i) {
            q[i] = -q[i];
        }
    }
}

int gro_atterr_step(gro_atterr_state_t *s, uint8_t acadm, const double d[4], const double dtcp[4],
                    const double qoa[4], const double epa[4])
{
    double cmd[4], qa[4], ep[4], qc[4], t[4], be[4], c[4];
    const double *src;
    uint8_t use_dtcp;
    int i;

    if (s == NULL) {
        return GRO_ATTERR_EINVAL;
    }
    ++s->n_step;
    /* E-0 (R3) */
    if ((acadm >= 1u) && (acadm <= 5u)) {
        src = d;
        use_dtcp = 0u;
    } else if ((acadm == 6u) || (acadm == 7u)) {
        src = dtcp;
        use_dtcp = 1u;
    } else {
        ++s->n_bad_mode;
        return GRO_ATTERR_EINVAL;
    }
    if (!quat_unit(src, s->cfg.qnorm_tol, cmd)) {
        ++s->n_bad_cmd;
        return GRO_ATTERR_EINVAL;
    }
    if (!quat_unit(qoa, s->cfg.qnorm_tol, qa)) {
        ++s->n_bad_qoa;
        return GRO_ATTERR_EINVAL;
    }
    if (!quat_unit(epa, s->cfg.qnorm_tol, ep)) {
        ++s->n_bad_epa;
        return GRO_ATTERR_EINVAL;
    }

    /* E-1 (R4): the printed matrix rows are -(conj(QOA) (x) CMDTMP). */
    qc[0] = -qa[0];
    qc[1] = -qa[1];
    qc[2] = -qa[2];
    qc[3] = qa[3];
    gro_quat_mul(qc, cmd, t);
    for (i = 0; i < 4; ++i) {
        t[i] = -t[i];
    }
    sign_fix(t); /* R5 */

    /* E-2 (R6): M_TAR (EPA1, EPA2, EPA3, -EPA4) = TARATT (x) (EPA1, EPA2, EPA3, -EPA4). */
    be[0] = ep[0];
    be[1] = ep[1];
    be[2] = ep[2];
    be[3] = -ep[3];
    gro_quat_mul(t, be, c);
    sign_fix(c); /* R7 */

    for (i = 0; i < 4; ++i) {
        s->cmdtmp[i] = cmd[i];
        s->taratt[i] = t[i];
        s->c[i] = c[i];
    }
    /* E-3 (R8) */
    s->e[0] = 2.0 * c[0];
    s->e[1] = 2.0 * c[1];
    s->e[2] = 2.0 * c[2];
    s->cmd_src = use_dtcp;
    s->valid = 1u;
    return GRO_ATTERR_OK;
}
