/*
 * gro_thrustr.c - GRO OBC THRUSTR (seed Sec 5.2.4.3; digest E sec 2.3; D-110, D-111).
 * Requirements: GRO-5.2.4.3-R1..R9. See gro_thrustr.h.
 */
#include "gro_thrustr.h"

#include <math.h>
#include <stddef.h>

const gro_thrustr_cfg_t GRO_THRUSTR_CFG_DEFAULT = {
    0.256, /* tsth [s]          */
    0.1,   /* wci_max [rad/s]   */
    1e-6,  /* qnorm_tol [-]     */
};

/* Copy GRO_THRUSTR_CFG_DEFAULT (module shape, issue 12). */
void gro_thrustr_cfg_default(gro_thrustr_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_THRUSTR_CFG_DEFAULT;
    }
}

int gro_thrustr_cfg_check(const gro_thrustr_cfg_t *cfg)
{
    if (cfg == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    if (!isfinite(cfg->tsth) || !(cfg->tsth > 0.0) || !(cfg->tsth <= GRO_THRUSTR_TSTH_MAX)) {
        return GRO_THRUSTR_EINVAL;
    }
    if (!isfinite(cfg->wci_max) || !(cfg->wci_max >= 0.0) || !(cfg->wci_max <= GRO_THRUSTR_WCI_LIMIT)) {
        return GRO_THRUSTR_EINVAL;
    }
    /* the series of R5 stays accurate (TH-4) for the largest half-angle WCI can give */
    if (!(0.5 * cfg->tsth * sqrt(3.0) * cfg->wci_max <= GRO_THRUSTR_B_MAX)) {
        return GRO_THRUSTR_EINVAL;
    }
    if (!isfinite(cfg->qnorm_tol) || !(cfg->qnorm_tol > 0.0) ||
        !(cfg->qnorm_tol <= GRO_THRUSTR_QNORM_TOL_LIMIT)) {
        return GRO_THRUSTR_EINVAL;
    }
    return GRO_THRUSTR_OK;
}

static void set_identity(double q[4])
{
    q[0] = q[1] = q[2] = 0.0;
    q[3] = 1.0;
}

void gro_thrustr_init(gro_thrustr_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_THRUSTR_CFG_DEFAULT;
    set_identity(s->dinit); /* App. D Q1..Q4 defaults */
    set_identity(s->dtcp);
    for (i = 0; i < 3; ++i) {
        s->wci[i] = 0.0;
        s->wcs[i] = 0.0;
        s->wc[i] = 0.0;
    }
    s->tturn = 0.0;
    s->tturns = 0.0;
    s->tcpinit = 1u; /* App. D TCPON default T */
    s->iturn = 0u;
    s->valid = 0u;
    s->n_step = 0u;
    s->n_turn = 0u;
    s->n_bad_tf = 0u;
    s->n_rejected_dinit = 0u;
    s->n_rejected_wci = 0u;
    s->n_rejected_tturn = 0u;
    s->n_rejected_loads = 0u;
}

int gro_thrustr_load(gro_thrustr_state_t *s, const gro_thrustr_cfg_t *cfg)
{
    int i;

    if (s == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    if (gro_thrustr_cfg_check(cfg) != GRO_THRUSTR_OK) {
        ++s->n_rejected_loads;
        return GRO_THRUSTR_EINVAL;
    }
    for (i = 0; i < 3; ++i) {
        if (!(fabs(s->wci[i]) <= cfg->wci_max) || !(fabs(s->wcs[i]) <= cfg->wci_max)) {
            ++s->n_rejected_loads;
            return GRO_THRUSTR_EINVAL;
        }
    }
    s->cfg = *cfg;
    return GRO_THRUSTR_OK;
}

void gro_thrustr_request_init(gro_thrustr_state_t *s)
{
    if (s != NULL) {
        s->tcpinit = 1u;
    }
}

int gro_thrustr_set_tcpinit(gro_thrustr_state_t *s, uint8_t flag)
{
    if ((s == NULL) || (flag > 1u)) {
        return GRO_THRUSTR_EINVAL;
    }
    s->tcpinit = flag;
    return GRO_THRUSTR_OK;
}

int gro_thrustr_quat_is_unit(const double q[4], double tol)
{
    double n;

    if ((q == NULL) || !isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]) || !isfinite(q[3])) {
        return 0;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return (isfinite(n) && (fabs(n - 1.0) <= tol)) ? 1 : 0;
}

int gro_thrustr_set_dinit(gro_thrustr_state_t *s, const double q[4])
{
    double n;
    int i;

    if (s == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    if (!gro_thrustr_quat_is_unit(q, s->cfg.qnorm_tol)) {
        ++s->n_rejected_dinit;
        return GRO_THRUSTR_EINVAL;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (i = 0; i < 4; ++i) {
        s->dinit[i] = q[i] / n;
    }
    return GRO_THRUSTR_OK;
}

int gro_thrustr_set_wci(gro_thrustr_state_t *s, const double w[3])
{
    int i;

    if (s == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    if (w == NULL) {
        ++s->n_rejected_wci;
        return GRO_THRUSTR_EINVAL;
    }
    for (i = 0; i < 3; ++i) {
        if (!isfinite(w[i]) || !(fabs(w[i]) <= s->cfg.wci_max)) {
            ++s->n_rejected_wci;
            return GRO_THRUSTR_EINVAL;
        }
    }
    for (i = 0; i < 3; ++i) {
        s->wci[i] = w[i];
    }
    return GRO_THRUSTR_OK;
}

int gro_thrustr_set_tturn(gro_thrustr_state_t *s, double t)
{
    if (s == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    if (!isfinite(t) || !(t >= 0.0)) {
        ++s->n_rejected_tturn;
        return GRO_THRUSTR_EINVAL;
    }
    s->tturn = t;
    return GRO_THRUSTR_OK;
}

/* GRO-5.2.4.3-R5..R7 with the D-111 sign of DD_3. */
void gro_thrustr_propagate(double q[4], const double wcs[3], double tsth)
{
    double b, b2, sh, cb, c1, c2, c3, dd[4], e;
    int i;

    b = 0.5 * tsth * sqrt(wcs[0] * wcs[0] + wcs[1] * wcs[1] + wcs[2] * wcs[2]);
    b2 = b * b;
    sh = 0.5 * (1.0 - b2 / 6.0 + b2 * b2 / 120.0);
    cb = 1.0 - b2 / 2.0 + b2 * b2 / 24.0;
    c1 = sh * wcs[0] * tsth;
    c2 = sh * wcs[1] * tsth;
    c3 = sh * wcs[2] * tsth;
    dd[0] = c3 * q[1] - c2 * q[2] + c1 * q[3];
    dd[1] = -c3 * q[0] + c1 * q[2] + c2 * q[3];
    dd[2] = c2 * q[0] - c1 * q[1] + c3 * q[3]; /* D-111: + C3 DTCP4 (printed "-") */
    dd[3] = -c1 * q[0] - c2 * q[1] - c3 * q[2];
    for (i = 0; i < 4; ++i) {
        q[i] = cb * q[i] + dd[i];
    }
    if (q[3] < 0.0) { /* R6 */
        for (i = 0; i < 4; ++i) {
            q[i] = -q[i];
        }
    }
    e = 0.5 * (3.0 - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])); /* R7 */
    for (i = 0; i < 4; ++i) {
        q[i] = e * q[i];
    }
}

/* GRO-5.2.4.3-R1..R9. */
int gro_thrustr_step(gro_thrustr_state_t *s, double tf)
{
    int i;

    if (s == NULL) {
        return GRO_THRUSTR_EINVAL;
    }
    ++s->n_step;
    if (!isfinite(tf)) {
        ++s->n_bad_tf;
        return GRO_THRUSTR_EINVAL;
    }
    if (s->tcpinit != 0u) { /* R2 */
        for (i = 0; i < 4; ++i) {
            s->dtcp[i] = s->dinit[i];
        }
        for (i = 0; i < 3; ++i) {
            s->wcs[i] = s->wci[i];
        }
        s->tturns = s->tturn;
        s->iturn = 0u;
        s->tcpinit = 0u;
        s->valid = 1u;
    }
    s->iturn = (tf > s->tturns) ? 1u : 0u; /* R3, D-110 */
    if (s->iturn == 0u) {                  /* R4, D-110: no turn, no rate */
        for (i = 0; i < 3; ++i) {
            s->wc[i] = 0.0;
        }
        return GRO_THRUSTR_OK;
    }
    gro_thrustr_propagate(s->dtcp, s->wcs, s->cfg.tsth); /* R5..R7 */
    ++s->n_turn;
    for (i = 0; i < 3; ++i) { /* R8 */
        s->wc[i] = s->wcs[i];
    }
    return GRO_THRUSTR_OK;
}
