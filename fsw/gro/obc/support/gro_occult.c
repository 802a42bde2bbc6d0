/*
 * gro_occult.c - GRO OBC OCCULT (seed Sec 5.2.2.3; digest C sec 2.10). Requirements:
 * GRO-5.2.2.3-R1 .. R4. See gro_occult.h for the decisions.
 */
#include "gro_occult.h"

#include <math.h>
#include <stddef.h>

#include "gro_appc.h"
#include "fsw_vec.h"

void gro_occult_cfg_default(gro_occult_cfg_t *p)
{
    const double ifov = 4.0 * sqrt(2.0) * (GRO_PI / 180.0);
    if (p == NULL) {
        return;
    }
    p->georad_km = GRO_OCCULT_GEORAD_KM;
    p->ifov_rad[0] = ifov;
    p->ifov_rad[1] = ifov;
    p->insel_rad[0] = 0.5 * GRO_PI;
    p->insel_rad[1] = 0.5 * GRO_PI;
    p->insaz_rad[0] = 0.75 * GRO_PI;
    p->insaz_rad[1] = 1.25 * GRO_PI;
}

static void fail_safe(gro_occult_state_t *s)
{
    s->ocstat[0] = 1u;
    s->ocstat[1] = 1u;
}

void gro_occult_init(gro_occult_state_t *s)
{
    if (s == NULL) {
        return;
    }
    gro_occult_cfg_default(&s->cfg);
    s->orbrad_km = 0.0;
    s->eang_rad = 0.5 * GRO_PI;
    s->ang_rad[0] = s->ang_rad[1] = 0.0;
    fail_safe(s);
    s->n_step = 0u;
    s->n_bad_input = 0u;
    s->n_below_georad = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
}

int gro_occult_cfg_check(const gro_occult_cfg_t *p)
{
    int i;
    if (p == NULL || !isfinite(p->georad_km) || !(p->georad_km > 0.0) || (p->georad_km > 1.0e5)) {
        return GRO_APPC_EBADIN;
    }
    for (i = 0; i < GRO_OCCULT_FHST; ++i) {
        if (!isfinite(p->ifov_rad[i]) || !(p->ifov_rad[i] > 0.0) || !(p->ifov_rad[i] < 0.5 * GRO_PI)) {
            return GRO_APPC_EBADIN;
        }
        if (!isfinite(p->insel_rad[i]) || (p->insel_rad[i] < 0.0) || (p->insel_rad[i] > GRO_PI)) {
            return GRO_APPC_EBADIN;
        }
        if (!isfinite(p->insaz_rad[i]) || (fabs(p->insaz_rad[i]) > 2.0 * GRO_TWO_PI)) {
            return GRO_APPC_EBADIN;
        }
    }
    return GRO_APPC_OK;
}

int gro_occult_load(gro_occult_state_t *s, const gro_occult_cfg_t *p)
{
    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    if (gro_occult_cfg_check(p) != GRO_APPC_OK) {
        ++s->n_load_rejected;
        return GRO_APPC_EBADIN;
    }
    s->cfg = *p;
    ++s->n_load_ok;
    return GRO_APPC_OK;
}

int gro_occult_step(gro_occult_state_t *s, double geoaz_rad, double geoel_rad, const double grop_km[3])
{
    double orbrad, eang;
    int i;

    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    ++s->n_step;
    if (!isfinite(geoaz_rad) || !isfinite(geoel_rad) || (geoel_rad < 0.0) || (geoel_rad > GRO_PI) ||
        (grop_km == NULL) || !fsw_v3_finite(grop_km)) {
        ++s->n_bad_input;
        fail_safe(s);
        return GRO_APPC_EBADIN;
    }
    orbrad = fsw_v3_norm(grop_km); /* ORBRAD */
    if (!isfinite(orbrad)) {
        ++s->n_bad_input;
        fail_safe(s);
        return GRO_APPC_EBADIN;
    }
    if (orbrad <= s->cfg.georad_km) {
        eang = 0.5 * GRO_PI; /* inside the GEORAD sphere: everything below the horizon plane */
        ++s->n_below_georad;
    } else {
        eang = asin(s->cfg.georad_km / orbrad); /* R2 */
    }
    s->orbrad_km = orbrad;
    s->eang_rad = eang;
    for (i = 0; i < GRO_OCCULT_FHST; ++i) {
        double ca = cos(s->cfg.insel_rad[i]) * cos(geoel_rad) +
                    sin(s->cfg.insel_rad[i]) * sin(geoel_rad) * cos(s->cfg.insaz_rad[i] - geoaz_rad); /* R3 */
        ca = (ca > 1.0) ? 1.0 : ((ca < -1.0) ? -1.0 : ca);
        s->ang_rad[i] = acos(ca);
        s->ocstat[i] = (s->ang_rad[i] < eang + s->cfg.ifov_rad[i]) ? 1u : 0u; /* R4 */
    }
    return GRO_APPC_OK;
}
