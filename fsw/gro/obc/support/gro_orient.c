/*
 * gro_orient.c - GRO OBC ORIENT (seed Sec 5.2.2.2; digest C sec 2.9). Requirements:
 * GRO-5.2.2.2-R1 .. R6. See gro_orient.h (Q = EULERC(EPO) GROP instead of the printed transpose).
 */
#include "gro_orient.h"

#include <math.h>
#include <stddef.h>

#include "gro_appc.h"
#include "fsw_counts.h"
#include "fsw_vec.h"

const gro_orient_cfg_t GRO_ORIENT_CFG_DEFAULT = {
    GRO_ORIENT_QNORM_TOL, /* qnorm_tol [-]  */
    GRO_ORIENT_MIN_R_KM   /* min_r_km [km]  */
};

void gro_orient_cfg_default(gro_orient_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_ORIENT_CFG_DEFAULT;
    }
}

int gro_orient_cfg_check(const gro_orient_cfg_t *cfg)
{
    if ((cfg == NULL) || !isfinite(cfg->qnorm_tol) || !(cfg->qnorm_tol > 0.0) ||
        !(cfg->qnorm_tol <= GRO_ORIENT_QNORM_TOL_LIMIT) || !isfinite(cfg->min_r_km) || !(cfg->min_r_km > 0.0) ||
        !(cfg->min_r_km <= GRO_ORIENT_MIN_R_KM_LIMIT)) {
        return GRO_APPC_EBADIN;
    }
    return GRO_APPC_OK;
}

int gro_orient_load(gro_orient_state_t *s, const gro_orient_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    if (gro_orient_cfg_check(cfg) != GRO_APPC_OK) {
        ++s->n_load_rejected;
        return GRO_APPC_EBADIN;
    }
    s->cfg = *cfg;
    ++s->n_load_ok;
    return GRO_APPC_OK;
}

void gro_orient_init(gro_orient_state_t *s)
{
    if (s == NULL) {
        return;
    }
    s->cfg = GRO_ORIENT_CFG_DEFAULT;
    s->epo[0] = s->epo[1] = s->epo[2] = 0.0;
    s->epo[3] = 1.0;
    s->q_body_km[0] = s->q_body_km[1] = s->q_body_km[2] = 0.0;
    s->geoaz_rad = 0.0;
    s->geoel_rad = 0.0;
    s->geoaz_cnt = 0u;
    s->geoel_cnt = 0u;
    s->ra_x_rad = s->dec_x_rad = s->ra_z_rad = s->dec_z_rad = 0.0;
    s->valid = 0u;
    s->n_step = 0u;
    s->n_bad_input = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
}

/* 1 if q is finite and | |q| - 1 | <= tol (local: fsw/lib has no quaternion helpers). */
static int quat_ok(const double q[4], double tol)
{
    double n;
    if (q == NULL || !isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]) || !isfinite(q[3])) {
        return 0;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return (fabs(n - 1.0) <= tol) ? 1 : 0;
}

static double wrap_2pi(double x)
{
    double y = fmod(x, GRO_TWO_PI);
    if (y < 0.0) {
        y += GRO_TWO_PI;
    }
    return (y >= GRO_TWO_PI) ? 0.0 : y;
}

int gro_orient_step(gro_orient_state_t *s, const double epa[4], const double qoa[4], const double grop_km[3])
{
    double epo[4], c[3][3], q[3], n, az, el, az_cnt, el_cnt;
    int k;

    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    ++s->n_step;
    if (!quat_ok(epa, s->cfg.qnorm_tol) || !quat_ok(qoa, s->cfg.qnorm_tol) || (grop_km == NULL) ||
        !fsw_v3_finite(grop_km) || !(fsw_v3_norm(grop_km) >= s->cfg.min_r_km)) {
        ++s->n_bad_input;
        return GRO_APPC_EBADIN;
    }
    gro_quat_mul(qoa, epa, epo); /* R3 */
    n = sqrt(epo[0] * epo[0] + epo[1] * epo[1] + epo[2] * epo[2] + epo[3] * epo[3]);
    for (k = 0; k < 4; ++k) {
        epo[k] /= n;
    }
    if (gro_eulerc(epo, 1, c) != GRO_APPC_OK) {
        ++s->n_bad_input;
        return GRO_APPC_EBADIN;
    }
    fsw_m3_mul_v((const double(*)[3])c, grop_km, q); /* R4 */
    n = fsw_v3_norm(q);
    az = wrap_2pi(atan2(-q[1], -q[0]));  /* R5 */
    el = acos(fsw_clamp(-q[2] / n, -1.0, 1.0));
    az_cnt = floor(az / GRO_ORIENT_LSB_RAD + 0.5); /* R6 */
    if (az_cnt >= 62832.0) {
        az_cnt = 0.0;
    }
    el_cnt = floor(el / GRO_ORIENT_LSB_RAD + 0.5);
    if (el_cnt > 31416.0) {
        el_cnt = 31416.0;
    }
    for (k = 0; k < 4; ++k) {
        s->epo[k] = epo[k];
    }
    for (k = 0; k < 3; ++k) {
        s->q_body_km[k] = q[k];
    }
    s->geoaz_cnt = (uint16_t)az_cnt;
    s->geoel_cnt = (uint16_t)el_cnt;
    s->geoaz_rad = az_cnt * GRO_ORIENT_LSB_RAD;
    s->geoel_rad = el_cnt * GRO_ORIENT_LSB_RAD;
    /* R2: body +X in ECI = row 1 of C, +Z = row 3. */
    s->ra_x_rad = wrap_2pi(atan2(c[0][1], c[0][0]));
    s->dec_x_rad = asin(fsw_clamp(c[0][2], -1.0, 1.0));
    s->ra_z_rad = wrap_2pi(atan2(c[2][1], c[2][0]));
    s->dec_z_rad = asin(fsw_clamp(c[2][2], -1.0, 1.0));
    s->valid = 1u;
    return GRO_APPC_OK;
}
