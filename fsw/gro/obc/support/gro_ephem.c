/*
 * gro_ephem.c - GRO OBC EPHEM: uplinked mean elements propagated by FASTOX (seed Sec 5.2.2.1,
 * App. C.2.1; digest C sec 2.8). Requirements: GRO-5.2.2-R1, GRO-5.2.2.1-R1, GRO-5.2.2.1-R3,
 * GRO-5.1.1-R9. See gro_ephem.h for the decisions (elements instead of Truth-Model pass-through).
 */
#include "gro_ephem.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"

/* Meeus eq. 12.4 (IAU 1982), degrees. */
double gro_gmst_rad(double jd_ut)
{
    double t, deg;
    if (!isfinite(jd_ut)) {
        return 0.0;
    }
    t = (jd_ut - GRO_JD_J2000) / 36525.0;
    deg = 280.46061837 + 360.98564736629 * (jd_ut - GRO_JD_J2000) + t * t * (0.000387933 - t / 38710000.0);
    deg = fmod(deg, 360.0);
    if (deg < 0.0) {
        deg += 360.0;
    }
    return deg * (GRO_PI / 180.0);
}

static void v3_zero(double v[3])
{
    v[0] = v[1] = v[2] = 0.0;
}

static void v3_copy(const double a[3], double b[3])
{
    b[0] = a[0];
    b[1] = a[1];
    b[2] = a[2];
}

static void geo_default(gro_ephem_set_t *set, double lon_deg, double epoch_s, double gmst)
{
    double m0 = gmst + lon_deg * (GRO_PI / 180.0);
    m0 = fmod(m0, GRO_TWO_PI);
    if (m0 < 0.0) {
        m0 += GRO_TWO_PI;
    }
    set->el.a_km = GRO_GEO_A_KM;
    set->el.e = 0.0;
    set->el.i_rad = 0.0;
    set->el.raan_rad = 0.0;
    set->el.argp_rad = 0.0;
    set->el.m0_rad = m0;
    set->el.epoch_s = epoch_s;
    set->opts = 0u;
}

void gro_ephem_cfg_default(gro_ephem_cfg_t *cfg)
{
    const double epoch_s = (GRO_EPHEM_DEFAULT_EPOCH_JD - GRO_TCON_EPOCH_JD) * 86400.0;
    const double gmst = gro_gmst_rad(GRO_EPHEM_DEFAULT_EPOCH_JD);

    if (cfg == NULL) {
        return;
    }
    cfg->set[GRO_EPHEM_GRO].el.a_km = GRO_RE_EARTH_KM + 450.0;
    cfg->set[GRO_EPHEM_GRO].el.e = 0.0;
    cfg->set[GRO_EPHEM_GRO].el.i_rad = 28.5 * (GRO_PI / 180.0);
    cfg->set[GRO_EPHEM_GRO].el.raan_rad = 0.0;
    cfg->set[GRO_EPHEM_GRO].el.argp_rad = 0.0;
    cfg->set[GRO_EPHEM_GRO].el.m0_rad = 0.0;
    cfg->set[GRO_EPHEM_GRO].el.epoch_s = epoch_s;
    cfg->set[GRO_EPHEM_GRO].opts = GRO_FASTOX_OPT_J2;
    geo_default(&cfg->set[GRO_EPHEM_TDRE], GRO_TDRS_E_LON_DEG, epoch_s, gmst);
    geo_default(&cfg->set[GRO_EPHEM_TDRW], GRO_TDRS_W_LON_DEG, epoch_s, gmst);
}

void gro_ephem_init(gro_ephem_state_t *s)
{
    unsigned b;

    if (s == NULL) {
        return;
    }
    gro_ephem_cfg_default(&s->cfg);
    v3_zero(s->grop);
    v3_zero(s->grov);
    v3_zero(s->tdrep);
    v3_zero(s->tdrwp);
    v3_zero(s->si);
    v3_zero(s->ve);
    s->t_last_s = 0.0;
    s->valid = 0u;
    s->n_step = 0u;
    s->n_bad_time = 0u;
    s->n_load_rejected = 0u;
    s->n_smpos_fail = 0u;
    for (b = 0u; b < GRO_EPHEM_BODIES; ++b) {
        s->stale[b] = 0u;
        s->n_load_ok[b] = 0u;
        s->n_fastox_fail[b] = 0u;
        s->n_kepler_noconv[b] = 0u;
    }
}

static int angle_ok(double x)
{
    return isfinite(x) && (fabs(x) <= GRO_EPHEM_MAX_ANGLE_RAD);
}

int gro_ephem_set_ok(const gro_ephem_set_t *set)
{
    const gro_kep_t *el;
    if (set == NULL) {
        return 0;
    }
    el = &set->el;
    if (!isfinite(el->a_km) || !isfinite(el->e) || !isfinite(el->epoch_s)) {
        return 0;
    }
    if (!(el->e >= 0.0) || !(el->e < 1.0)) {
        return 0;
    }
    if (!(el->a_km > 0.0) || (el->a_km > GRO_EPHEM_MAX_A_KM) || (el->a_km * (1.0 - el->e) < GRO_RE_EARTH_KM)) {
        return 0;
    }
    if (!isfinite(el->i_rad) || (el->i_rad < 0.0) || (el->i_rad > GRO_PI)) {
        return 0;
    }
    if (!angle_ok(el->raan_rad) || !angle_ok(el->argp_rad) || !angle_ok(el->m0_rad)) {
        return 0;
    }
    if ((el->epoch_s < 0.0) || (el->epoch_s > GRO_TCON_MAX_S)) {
        return 0;
    }
    if ((set->opts & ~GRO_FASTOX_OPT_J2) != 0u) {
        return 0;
    }
    return 1;
}

int gro_ephem_load(gro_ephem_state_t *s, unsigned body, const gro_ephem_set_t *set)
{
    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    if ((body >= (unsigned)GRO_EPHEM_BODIES) || (gro_ephem_set_ok(set) == 0)) {
        ++s->n_load_rejected;
        return GRO_APPC_EBADIN;
    }
    s->cfg.set[body] = *set;
    ++s->n_load_ok[body];
    return GRO_APPC_OK;
}

int gro_ephem_cfg_check(const gro_ephem_cfg_t *cfg)
{
    unsigned b;
    if (cfg == NULL) {
        return GRO_APPC_EBADIN;
    }
    for (b = 0u; b < GRO_EPHEM_BODIES; ++b) {
        if (gro_ephem_set_ok(&cfg->set[b]) == 0) {
            return GRO_APPC_EBADIN;
        }
    }
    return GRO_APPC_OK;
}

int gro_ephem_cfg_load(gro_ephem_state_t *s, const gro_ephem_cfg_t *cfg)
{
    unsigned b;
    if (s == NULL) {
        return GRO_APPC_EBADIN;
    }
    if (gro_ephem_cfg_check(cfg) != GRO_APPC_OK) {
        ++s->n_load_rejected;
        return GRO_APPC_EBADIN;
    }
    s->cfg = *cfg;
    for (b = 0u; b < GRO_EPHEM_BODIES; ++b) {
        ++s->n_load_ok[b];
    }
    return GRO_APPC_OK;
}

void gro_ephem_step(gro_ephem_state_t *s, double t_s)
{
    unsigned b;
    int any_bad = 0;
    gro_smpos_t sm;

    if (s == NULL) {
        return;
    }
    ++s->n_step;
    if (!isfinite(t_s) || (t_s < 0.0) || (t_s > GRO_TCON_MAX_S)) {
        ++s->n_bad_time;
        return;
    }
    for (b = 0u; b < GRO_EPHEM_BODIES; ++b) {
        double r[3], v[3];
        const unsigned opts = s->cfg.set[b].opts | ((b == GRO_EPHEM_GRO) ? GRO_FASTOX_OPT_VEL : 0u);
        const int rc = gro_fastox(&s->cfg.set[b].el, t_s, GRO_MU_EARTH_KM3S2, opts, r, v, NULL);
        if ((rc != GRO_APPC_OK) && (rc != GRO_APPC_ENOCONV)) {
            ++s->n_fastox_fail[b];
            any_bad = 1;
            continue;
        }
        if (rc == GRO_APPC_ENOCONV) {
            ++s->n_kepler_noconv[b];
        }
        s->stale[b] = (fabs(t_s - s->cfg.set[b].el.epoch_s) > GRO_EPHEM_STALE_S) ? 1u : 0u;
        if (b == GRO_EPHEM_GRO) {
            v3_copy(r, s->grop);
            v3_copy(v, s->grov);
        } else if (b == GRO_EPHEM_TDRE) {
            v3_copy(r, s->tdrep);
        } else {
            v3_copy(r, s->tdrwp);
        }
    }
    if (gro_smpos(GRO_TCON_EPOCH_JD + t_s / 86400.0, &sm) == GRO_APPC_OK) {
        double u[3];
        if (fsw_v3_unit(sm.sun_eci_km, u) > 0.0) {
            v3_copy(u, s->si);
        } else {
            ++s->n_smpos_fail;
        }
    } else {
        ++s->n_smpos_fail;
    }
    {
        /* VE: the Earth moves opposite to the geocentric Sun (central difference of SMPOS) */
        gro_smpos_t ahead, behind;
        const double h = GRO_EPHEM_VE_HALF_S;
        if ((gro_smpos(GRO_TCON_EPOCH_JD + (t_s + h) / 86400.0, &ahead) == GRO_APPC_OK) &&
            (gro_smpos(GRO_TCON_EPOCH_JD + (t_s - h) / 86400.0, &behind) == GRO_APPC_OK)) {
            unsigned i;
            for (i = 0u; i < 3u; ++i) {
                s->ve[i] = -(ahead.sun_eci_km[i] - behind.sun_eci_km[i]) / (2.0 * h);
            }
        } else {
            ++s->n_smpos_fail;
        }
    }
    if (any_bad == 0) {
        s->valid = 1u;
        s->t_last_s = t_s;
    }
}
