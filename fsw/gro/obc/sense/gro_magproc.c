/*
 * gro_magproc.c - GRO OBC MAGPROC. Seed 000 Sec 5.2.1.5, Table 5-2; digest C sec 2.6; D-048 (K11,
 * K13). Requirements: GRO-5.2.1.5-R1..R6. See gro_magproc.h.
 */
#include "gro_magproc.h"

#include <math.h>
#include <stddef.h>

#include "gro_icd_scales.h"

/* Table 5-2 nominal values; KMS and the bus LSBs per K11 / gro.dbc. */
const gro_magproc_cfg_t GRO_MAGPROC_CFG_DEFAULT = {
    -3.315e-4,
    1.0e4,
    GRO_ICD_TAM1_TAM1_X_SCALE, /* -3.315e-8 T per count, every TAMn_X/Y/Z of gro.dbc */
    0,
    { { -5.662e-5, -4.426e-6, -3.901e-6 }, { 0.0, 1.923e-5, -1.835e-5 }, { 1.656e-5, 2.184e-5, 2.083e-5 } },
    { 1.02228, 1.02228, 1.02228 },
    /* 1/1.02228: the torque drive A/D count is the dipole times XTDE (sim gro_mta). Not GRO_ICD_MTA_DPM_DPM_X_SCALE:
     * gro.dbc states the rounded 0.97821 (4.5e-6 relative away), and the flight value stays the exact one. */
    0.9782055796846264,
    0,
    { 0.0, 0.0, 0.0 },
    GRO_SELMAG_TAM1,
    GRO_MAGFIG_A
};

/* Copy GRO_MAGPROC_CFG_DEFAULT (module shape, issue 12). */
void gro_magproc_cfg_default(gro_magproc_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_MAGPROC_CFG_DEFAULT;
    }
}

static int gro_mag_fin_abs_le(double x, double hi)
{
    return isfinite(x) && (fabs(x) <= hi);
}

int gro_magproc_cfg_check(const gro_magproc_cfg_t *cfg)
{
    int i;
    int j;

    if (cfg == NULL) {
        return GRO_MAGPROC_EINVAL;
    }
    if (!isfinite(cfg->kms) || !(fabs(cfg->kms) > 0.0) || !isfinite(cfg->ttog) || !(cfg->ttog > 0.0) ||
        !isfinite(cfg->tam_lsb_t) || !(fabs(cfg->tam_lsb_t) > 0.0)) {
        return GRO_MAGPROC_EINVAL;
    }
    if (!(fabs(cfg->kms - cfg->ttog * cfg->tam_lsb_t) <= GRO_MAG_KMS_TOL * fabs(cfg->kms))) {
        return GRO_MAGPROC_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (!gro_mag_fin_abs_le(cfg->kb[i][j], GRO_MAG_KB_MAX)) {
                return GRO_MAGPROC_EINVAL;
            }
        }
        if (!isfinite(cfg->xtde[i]) || !(cfg->xtde[i] > 0.0) || !gro_mag_fin_abs_le(cfg->bb[i], GRO_MAG_BB_MAX)) {
            return GRO_MAGPROC_EINVAL;
        }
    }
    if (!isfinite(cfg->dpm_lsb_am2) || !(cfg->dpm_lsb_am2 > 0.0)) {
        return GRO_MAGPROC_EINVAL;
    }
    if ((cfg->b0 > GRO_TAM_MAX_COUNT) || (cfg->b0 < -GRO_TAM_MAX_COUNT) || (cfg->m0 > GRO_DPM_MAX_COUNT) ||
        (cfg->m0 < -GRO_DPM_MAX_COUNT)) {
        return GRO_MAGPROC_EINVAL;
    }
    if (((cfg->selmag != GRO_SELMAG_TAM1) && (cfg->selmag != GRO_SELMAG_TAM2)) || (cfg->magfig > GRO_MAGFIG_B)) {
        return GRO_MAGPROC_EINVAL;
    }
    return GRO_MAGPROC_OK;
}

void gro_magproc_init(gro_magproc_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_MAGPROC_CFG_DEFAULT;
    for (i = 0; i < 3; i++) {
        s->dpm_am2[0][i] = 0.0;
        s->dpm_am2[1][i] = 0.0;
        s->b[i] = 0.0;
        s->md[i] = 0.0;
        s->be[i] = 0.0;
    }
    s->dpm_have[0] = 0u;
    s->dpm_have[1] = 0u;
    s->be_valid = 0u;
    s->md_fresh = 0u;
    s->n_cycles = 0u;
    s->n_tam_stale = 0u;
    s->n_tam_off = 0u;
    s->n_tam_sat = 0u;
    s->n_bad_flags = 0u;
    s->n_dpm_stale = 0u;
    s->n_dpm_bad = 0u;
    s->n_rejected_loads = 0u;
}

int gro_magproc_load(gro_magproc_state_t *s, const gro_magproc_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_MAGPROC_EINVAL;
    }
    if (gro_magproc_cfg_check(cfg) != GRO_MAGPROC_OK) {
        s->n_rejected_loads++;
        return GRO_MAGPROC_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_MAGPROC_OK;
}

int gro_magproc_select(gro_magproc_state_t *s, uint8_t selmag, uint8_t magfig)
{
    if (s == NULL) {
        return GRO_MAGPROC_EINVAL;
    }
    if (((selmag != GRO_SELMAG_TAM1) && (selmag != GRO_SELMAG_TAM2)) || (magfig > GRO_MAGFIG_B)) {
        s->n_rejected_loads++;
        return GRO_MAGPROC_EINVAL;
    }
    s->cfg.selmag = selmag;
    s->cfg.magfig = magfig;
    return GRO_MAGPROC_OK;
}

/* Latch a fresh MTA_DPM frame into the side it reports. Returns 1 if stored. */
static int gro_mag_take_dpm(gro_magproc_state_t *s, const gro_mag_input_t *in)
{
    int i;

    if (in->dpm_fresh != 1u) {
        if (in->dpm_fresh != 0u) {
            s->n_bad_flags++;
        }
        return 0;
    }
    if (in->dpm_side > GRO_MAGFIG_B) {
        s->n_dpm_bad++;
        return 0;
    }
    for (i = 0; i < 3; i++) {
        if ((in->dpm[i] > GRO_DPM_MAX_COUNT) || (in->dpm[i] < -GRO_DPM_MAX_COUNT)) {
            s->n_dpm_bad++;
            return 0;
        }
    }
    for (i = 0; i < 3; i++) {
        s->dpm_am2[in->dpm_side][i] = s->cfg.dpm_lsb_am2 * (double)in->dpm[i]; /* A m^2 */
    }
    s->dpm_have[in->dpm_side] = 1u;
    return 1;
}

/* GRO-5.2.1.5-R1..R6. */
void gro_magproc_step(gro_magproc_state_t *s, const gro_mag_input_t *in)
{
    int i;
    int t;
    uint8_t side;
    double md[3];
    double b[3];
    double be[3];
    double b0_g;

    if (s == NULL) {
        return;
    }
    s->n_cycles++;
    s->be_valid = 0u;
    s->md_fresh = 0u;
    if (in == NULL) {
        s->n_tam_stale++;
        s->n_dpm_stale++;
        return;
    }

    /* R4: MD = XTDE*DPM(MAGFIG, i) - M0 [counts] */
    side = s->cfg.magfig;
    if ((gro_mag_take_dpm(s, in) != 0) && (in->dpm_side == side)) {
        s->md_fresh = 1u;
    } else {
        s->n_dpm_stale++;
    }
    for (i = 0; i < 3; i++) {
        md[i] = s->cfg.xtde[i] * s->dpm_am2[side][i] - (double)s->cfg.m0;
        s->md[i] = md[i];
    }

    /* R2: SELMAG */
    t = (s->cfg.selmag == GRO_SELMAG_TAM2) ? 1 : 0;
    if ((in->tam_fresh[t] > 1u) || (in->tam_on[t] > 1u) || (in->tam_sat[t][0] > 1u) ||
        (in->tam_sat[t][1] > 1u) || (in->tam_sat[t][2] > 1u)) {
        s->n_bad_flags++;
        return;
    }
    if (in->tam_fresh[t] == 0u) {
        s->n_tam_stale++;
        return;
    }
    if (in->tam_on[t] == 0u) {
        s->n_tam_off++;
        return;
    }
    for (i = 0; i < 3; i++) {
        if ((in->tam_sat[t][i] != 0u) || (in->tam[t][i] > GRO_TAM_MAX_COUNT) ||
            (in->tam[t][i] < -GRO_TAM_MAX_COUNT)) {
            s->n_tam_sat++;
            return;
        }
    }

    /* R3: B0 converted into a local (the DBC B0 stays in counts: digest C sec 7). */
    b0_g = (double)s->cfg.b0 * s->cfg.kms;
    for (i = 0; i < 3; i++) {
        const double tam_t = s->cfg.tam_lsb_t * (double)in->tam[t][i]; /* [T] */
        b[i] = s->cfg.ttog * tam_t - b0_g;                             /* [G] */
    }
    /* R5: BE = B + KB*MD + BB */
    for (i = 0; i < 3; i++) {
        be[i] = b[i] + (s->cfg.kb[i][0] * md[0] + s->cfg.kb[i][1] * md[1] + s->cfg.kb[i][2] * md[2]) +
                s->cfg.bb[i];
    }
    for (i = 0; i < 3; i++) {
        s->b[i] = b[i];
        s->be[i] = be[i];
    }
    s->be_valid = 1u; /* R6 */
}
