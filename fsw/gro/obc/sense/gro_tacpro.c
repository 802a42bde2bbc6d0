/*
 * gro_tacpro.c - GRO OBC TACPRO. Seed 000 Sec 5.2.1.4; digest C sec 2.5; D-048, D-057.
 * Requirements: GRO-5.2.1.4-R1..R8. See gro_tacpro.h.
 */
#include "gro_tacpro.h"

#include <math.h>
#include <stddef.h>

/* KWS = I_rw (2 pi / 60) / 0.256 s with I_rw = 0.848035 kg m^2 (D-049, D-057), in ft lbf s:
 * 0.34689850598789324 N m s / 1.3558179483314004. */
#define GRO_KWS_NOM 0.25585920765750286

const gro_tacpro_cfg_t GRO_TACPRO_CFG_DEFAULT = {
    { GRO_KWS_NOM, GRO_KWS_NOM, GRO_KWS_NOM, GRO_KWS_NOM },
    1600
};

/* Copy GRO_TACPRO_CFG_DEFAULT (module shape, issue 12). */
void gro_tacpro_cfg_default(gro_tacpro_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_TACPRO_CFG_DEFAULT;
    }
}

int gro_tacpro_cfg_check(const gro_tacpro_cfg_t *cfg)
{
    int i;

    if (cfg == NULL) {
        return GRO_TACPRO_EINVAL;
    }
    for (i = 0; i < GRO_TACH_WHEELS; i++) {
        if (!isfinite(cfg->kws[i]) || !(cfg->kws[i] > 0.0) || !(cfg->kws[i] <= GRO_KWS_MAX)) {
            return GRO_TACPRO_EINVAL;
        }
    }
    if (!(cfg->nw_max > 0) || !(cfg->nw_max <= GRO_TACH_NW_LIMIT)) {
        return GRO_TACPRO_EINVAL;
    }
    return GRO_TACPRO_OK;
}

/* GRO-5.2.1.4-R2 (power-on = MINIT). */
void gro_tacpro_init(gro_tacpro_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_TACPRO_CFG_DEFAULT;
    s->minit = 1u;
    for (i = 0; i < GRO_TACH_WHEELS; i++) {
        s->owhl[i] = 0u;
        s->owhl_valid[i] = 0u;
        s->nw[i] = 0;
        s->hw[i] = 0.0;
        s->hw_nms[i] = 0.0;
        s->hw_valid[i] = 0u;
    }
    s->n_cycles = 0u;
    s->n_stale = 0u;
    s->n_bad_count = 0u;
    s->n_rollover = 0u;
    s->n_implausible = 0u;
    s->n_wheel_off = 0u;
    s->n_rejected_loads = 0u;
}

int gro_tacpro_load(gro_tacpro_state_t *s, const gro_tacpro_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_TACPRO_EINVAL;
    }
    if (gro_tacpro_cfg_check(cfg) != GRO_TACPRO_OK) {
        s->n_rejected_loads++;
        return GRO_TACPRO_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_TACPRO_OK;
}

void gro_tacpro_request_init(gro_tacpro_state_t *s)
{
    if (s != NULL) {
        s->minit = 1u;
    }
}

/* R4 + R5 with sign(NW) (decision: digest C sec 2.5, sec 7). */
int32_t gro_tach_nw(int32_t whl, int32_t owhl)
{
    int64_t nw = (int64_t)whl - (int64_t)owhl;
    if ((nw > GRO_TACH_NW_LIMIT) || (nw < -GRO_TACH_NW_LIMIT)) {
        nw = (nw > 0) ? (nw - GRO_TACH_MODULUS) : (nw + GRO_TACH_MODULUS);
    }
    if (nw > INT32_MAX) {
        nw = INT32_MAX;
    } else if (nw < INT32_MIN) {
        nw = INT32_MIN;
    } else {
        /* in range */
    }
    return (int32_t)nw;
}

/* GRO-5.2.1.4-R1, R2, R4..R8. */
void gro_tacpro_step(gro_tacpro_state_t *s, const gro_tach_input_t *in)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->n_cycles++;
    for (i = 0; i < GRO_TACH_WHEELS; i++) {
        s->hw_valid[i] = 0u;
    }
    if ((in == NULL) || (in->fresh != 1u)) {
        /* HW held; a gap longer than 256 ms can alias beyond +-2047 counts: re-seed. */
        s->n_stale++;
        for (i = 0; i < GRO_TACH_WHEELS; i++) {
            s->owhl_valid[i] = 0u;
        }
        return;
    }
    for (i = 0; i < GRO_TACH_WHEELS; i++) {
        const uint16_t whl = in->count[i];
        int32_t nw;
        if (in->rw_on[i] != 1u) {
            s->n_wheel_off++;
        }
        if (whl >= GRO_TACH_MODULUS) {
            s->n_bad_count++;
            s->owhl_valid[i] = 0u;
            continue;
        }
        if ((s->minit != 0u) || (s->owhl_valid[i] == 0u)) { /* R2 (and re-seed after bad input) */
            s->owhl[i] = whl;
            s->owhl_valid[i] = 1u;
        }
        nw = gro_tach_nw((int32_t)whl, (int32_t)s->owhl[i]);
        if (((int32_t)whl - (int32_t)s->owhl[i] > GRO_TACH_NW_LIMIT) ||
            ((int32_t)whl - (int32_t)s->owhl[i] < -GRO_TACH_NW_LIMIT)) {
            s->n_rollover++;
        }
        s->owhl[i] = whl; /* R7 */
        if ((nw > s->cfg.nw_max) || (nw < -s->cfg.nw_max)) {
            s->n_implausible++;
            continue; /* HW held */
        }
        s->nw[i] = nw;
        s->hw[i] = s->cfg.kws[i] * (double)nw;                      /* R6 [ft lbf s] */
        s->hw_nms[i] = s->cfg.kws[i] * GRO_FTLBFS_TO_NMS * (double)nw; /* [N m s] */
        s->hw_valid[i] = 1u;
    }
    s->minit = 0u; /* R2, R8 */
}
