/*
 * hessi_sas.c - HESSI solar aspect system: E-SAS propagation and fusion (seed Sec 4.4).
 * Requirements: HESSI-4.4-R1..R5, HESSI-3.2-R5, HESSI-3.3-R5. Decisions: OCR-27, OCR-28, P-10.
 * See hessi_sas.h for the algorithm summary.
 */
#include "hessi_sas.h"

#include <math.h>
#include <stddef.h>

#include "hessi_icd_scales.h"

#define HESSI_SAS_PI 3.14159265358979323846   /* [rad] */

/* The seed Sec 4.4 packet timing: the defaults of hessi_sas_cfg_t. */
static const hessi_sas_cfg_t HESSI_SAS_CFG_DEFAULT = { HESSI_SAS_H_S, HESSI_SAS_STALE_S };

/* ---------------------------------------------------------------------------------------------
 * E-SAS (seed Sec 4.4)
 * ------------------------------------------------------------------------------------------- */

/* Seed Sec 4.4; HESSI-4.4-R1, HESSI-4.4-R5. */
void hessi_sas_cfg_default(hessi_sas_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = HESSI_SAS_CFG_DEFAULT;
    }
}

/* h_s, stale_s finite and > 0. Seed Sec 4.4; DESIGN.md Sec 7. */
int hessi_sas_cfg_check(const hessi_sas_cfg_t *cfg)
{
    if (cfg == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (!isfinite(cfg->h_s) || !(cfg->h_s > 0.0) || !isfinite(cfg->stale_s) || !(cfg->stale_s > 0.0)) {
        return HESSI_SUN_EINVAL;
    }
    return HESSI_SUN_OK;
}

/* Seed Sec 4.4; DESIGN.md Sec 7 (reject the whole load on any error). */
int hessi_sas_load(hessi_sas_state_t *st, const hessi_sas_cfg_t *cfg)
{
    if (st == NULL) {
        return HESSI_SUN_EINVAL;
    }
    if (hessi_sas_cfg_check(cfg) != HESSI_SUN_OK) {
        st->n_rejected_loads++;
        return HESSI_SUN_EINVAL;
    }
    st->cfg = *cfg;
    return HESSI_SUN_OK;
}

/* Seed Sec 4.4, Sec 5.1 (reboot). */
void hessi_sas_init(hessi_sas_state_t *st)
{
    if (st == NULL) {
        return;
    }
    st->cfg = HESSI_SAS_CFG_DEFAULT;
    st->n_rejected_loads = 0u;
    hessi_sas_reset(st);
}

/* Seed Sec 4.4, Sec 5.1 (reboot); HESSI-4.4-R3 (no packet = no solution). */
void hessi_sas_reset(hessi_sas_state_t *st)
{
    int i;

    if (st == NULL) {
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->x[i] = (int8_t)HESSI_SAS_NONE;
        st->y[i] = (int8_t)HESSI_SAS_NONE;
        st->spi_i[i] = 0u;
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = 0.0;
    }
    st->t_packet = 0.0;
    st->have = 0u;
    st->spi = 0u;
    st->n_valid = 0u;
    st->t_read = 0.0;
    st->latency = 0.0;
    st->age = 0.0;
    st->stale = 0u;
    st->n_packets = 0u;
    st->n_stale = 0u;
    st->n_bad_input = 0u;
    st->n_bad_time = 0u;
    st->n_cycles = 0u;
}

/* Seed Sec 4.4 (packet of 8 pairs, 1 s, delivered 2.5 s after pair 1); HESSI-4.4-R1, -R2, -R5;
 * OCR-27 (t_read recorded so dT_i can include the time since the read), P-10 (SAS_time = pair 1).
 * Units: counts [1/128 deg], t_packet, t_read [s]. */
void hessi_sas_packet(hessi_sas_state_t *st, const int8_t x[8], const int8_t y[8], double t_packet,
                      double t_read)
{
    int i;

    if (st == NULL) {
        return;
    }
    if ((x == NULL) || (y == NULL) || !isfinite(t_packet) || !isfinite(t_read)) {
        st->n_bad_input++;
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->x[i] = x[i];
        st->y[i] = y[i];
    }
    st->t_packet = t_packet;
    st->t_read = t_read;
    st->latency = t_read - t_packet;
    st->have = 1u;
    st->stale = 0u;
    st->n_packets++;
}

/* Seed Sec 4.4 propagation logic; HESSI-4.4-R3 (-128 = no solution), HESSI-4.4-R4 (rotation
 * through omega_hat dT about Z, counts -> rad, S_z), HESSI-4.4-R5 / OCR-27 (per-pair dT_i plus time
 * since read), HESSI-3.2-R5, HESSI-3.3-R5; OCR-28 (X/128 deg in rad as direction cosine, S_z
 * renormalised); P-10 (normalised mean, SPI = any valid).
 * Units: omega_hat [rad/s], t_now [s], SAS_DELAY [s], counts [1/128 deg]. */
void hessi_sas_step(hessi_sas_state_t *st, const hessi_params_t *p, double omega_hat, double t_now)
{
    /* [rad/count]: the SASX1-8 / SASY1-8 count of hessi.dbc (1/128 deg, one scale for every pair, the
     * rotation below mixes X and Y) in rad */
    const double k_rad = HESSI_ICD_SAS_X_SASX1_SCALE * (HESSI_SAS_PI / 180.0);
    double sum[3] = { 0.0, 0.0, 0.0 };
    double fused[3];
    double delay;
    double t_since;
    uint8_t nv = 0u;
    int i;

    if (st == NULL) {
        return;
    }
    st->n_cycles++;
    st->spi = 0u;
    st->n_valid = 0u;
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        st->spi_i[i] = 0u;
    }
    if (p == NULL) {
        st->n_bad_input++;
        return;
    }
    if (st->have == 0u) {
        return; /* no packet yet: SPI_SAS = 0 */
    }
    delay = p->v[HESSI_P_SAS_DELAY];
    if (!isfinite(omega_hat) || !isfinite(t_now) || !isfinite(delay)) {
        st->n_bad_input++;
        return;
    }
    t_since = t_now - st->t_read;
    if (t_since < -0.5 * st->cfg.h_s) {
        /* time ran backwards or a packet from the future: dT unknown, do not propagate */
        st->n_bad_time++;
        return;
    }
    if (t_since < 0.0) {
        t_since = 0.0; /* rounding of a same-cycle read */
    }
    st->age = delay + t_since;
    if (t_since > st->cfg.stale_s) {
        if (st->stale == 0u) {
            st->n_stale++;
        }
        st->stale = 1u;
        return;
    }
    for (i = 0; i < HESSI_SAS_PAIRS; i++) {
        double xi = (double)st->x[i];
        double yi = (double)st->y[i];
        double dt;
        double phi;
        double cp;
        double sp;
        double sx;
        double sy;
        double rad;
        if ((st->x[i] == (int8_t)HESSI_SAS_NONE) || (st->y[i] == (int8_t)HESSI_SAS_NONE)) {
            continue; /* SPI_SAS_i = 0 */
        }
        dt = delay - (double)i * st->cfg.h_s + t_since; /* dT_i [s], i 0-based = pair i+1 */
        phi = omega_hat * dt;                             /* [rad] */
        cp = cos(phi);
        sp = sin(phi);
        sx = (xi * cp + yi * sp) * k_rad;
        sy = (yi * cp - xi * sp) * k_rad;
        rad = 1.0 - sx * sx - sy * sy; /* >= 1 - 2 (128 k_rad)^2 > 0.999 */
        if (!isfinite(rad) || !(rad > 0.0)) {
            continue; /* cannot happen for int8 counts; guard */
        }
        sum[0] += sx;
        sum[1] += sy;
        sum[2] += sqrt(rad);
        st->spi_i[i] = 1u;
        nv++;
    }
    st->n_valid = nv;
    if (nv == 0u) {
        return; /* S held, SPI_SAS = 0 */
    }
    if (hessi_sun_normalise(sum, fused) == 0) {
        st->n_bad_input++;
        st->n_valid = 0u;
        for (i = 0; i < HESSI_SAS_PAIRS; i++) {
            st->spi_i[i] = 0u;
        }
        return;
    }
    for (i = 0; i < 3; i++) {
        st->s[i] = fused[i];
    }
    st->spi = 1u;
}
