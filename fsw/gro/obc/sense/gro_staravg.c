/*
 * gro_staravg.c - GRO OBC star data averaging, STARAVG (seed Sec 5.2.1.6).
 * Requirements: GRO-5.2.1.6-R1..R9. See gro_staravg.h for the algorithm and the decisions.
 */
#include "gro_staravg.h"

#include <math.h>
#include <stddef.h>

void gro_staravg_cfg_default(gro_staravg_cfg_t *cfg)
{
    if (cfg == NULL) {
        return;
    }
    cfg->stlim = GRO_STARAVG_STLIM_DEFAULT;
    cfg->ibktk = GRO_STARAVG_IBKTK_DEFAULT;
}

gro_staravg_cfg_status_t gro_staravg_cfg_check(const gro_staravg_cfg_t *cfg)
{
    if (cfg == NULL) {
        return GRO_STARAVG_CFG_NULL;
    }
    if (!isfinite(cfg->stlim) || (cfg->stlim < 0.0) || (cfg->stlim > 2.0 * GRO_STARAVG_MAX_COUNT)) {
        return GRO_STARAVG_CFG_STLIM;
    }
    if ((cfg->ibktk < 1u) || (cfg->ibktk > GRO_STARAVG_IBKTK_MAX)) {
        return GRO_STARAVG_CFG_IBKTK;
    }
    return GRO_STARAVG_CFG_OK;
}

static void gro_staravg_unit_init(gro_staravg_unit_t *u)
{
    unsigned j;

    for (j = 0u; j < GRO_STARAVG_HIST; j++) {
        u->tsh[j] = 0;
        u->tsv[j] = 0;
        u->tsprs[j] = 0u;
    }
    u->stravg = 0u;
    u->tfscan = 0u;
    u->ivasd = 0u;
    u->cbt = 0u;
    u->istcnt = 0u;
    u->fhha = 0.0;
    u->fhva = 0.0;
    u->fhm = 0;
    u->fht = 0;
    u->have_cycle = 0u;
    u->last_cycle = 0u;
    u->n_cycles = 0u;
    u->n_valid = 0u;
    u->n_stlim = 0u;
    u->n_bad_input = 0u;
    u->n_gaps = 0u;
    u->n_break_track = 0u;
}

void gro_staravg_init(gro_staravg_state_t *s)
{
    unsigned i;

    if (s == NULL) {
        return;
    }
    gro_staravg_cfg_default(&s->cfg);
    for (i = 0u; i < GRO_STARAVG_UNITS; i++) {
        gro_staravg_unit_init(&s->u[i]);
    }
    s->n_bad_input = 0u;
    s->n_load_ok = 0u;
    s->n_load_rejected = 0u;
}

gro_staravg_cfg_status_t gro_staravg_load(gro_staravg_state_t *s, const gro_staravg_cfg_t *cand)
{
    gro_staravg_cfg_status_t st;

    if (s == NULL) {
        return GRO_STARAVG_CFG_NULL;
    }
    st = gro_staravg_cfg_check(cand);
    if (st != GRO_STARAVG_CFG_OK) {
        s->n_load_rejected++;
        return st;
    }
    s->cfg = *cand;
    s->n_load_ok++;
    return GRO_STARAVG_CFG_OK;
}

int gro_staravg_set_tfscan(gro_staravg_state_t *s, unsigned i, unsigned value)
{
    if (s == NULL) {
        return -1;
    }
    if ((i >= GRO_STARAVG_UNITS) || (value > 1u)) {
        s->n_bad_input++;
        return -1;
    }
    s->u[i].tfscan = (uint8_t)value;
    return 0;
}

/* App. D Table 5-6 mode-entry flags (digest C sec 0). */
void gro_staravg_mode_entry(gro_staravg_state_t *s)
{
    unsigned i;

    if (s == NULL) {
        return;
    }
    for (i = 0u; i < GRO_STARAVG_UNITS; i++) {
        s->u[i].istcnt = 0u;
        s->u[i].stravg = 0u;
    }
}

/* |a - b| > lim for a history sample b. */
static int gro_staravg_exceeds(double avg, int16_t sample, double lim)
{
    return fabs(avg - (double)sample) > lim;
}

/* R2..R6: the averaging branch (TFSCAN_i = 0). */
static void gro_staravg_average(gro_staravg_unit_t *u, const gro_staravg_input_t *in, double stlim)
{
    int16_t h = in->h;
    int16_t v = in->v;
    uint8_t prs = (in->star != 0u) ? 1u : 0u;
    unsigned j;

    /* R2: capture (an out-of-range H or V is stored as not present, never averaged) */
    if ((h > GRO_STARAVG_MAX_COUNT) || (h < -GRO_STARAVG_MAX_COUNT) || (v > GRO_STARAVG_MAX_COUNT) ||
        (v < -GRO_STARAVG_MAX_COUNT)) {
        u->n_bad_input++;
        h = 0;
        v = 0;
        prs = 0u;
    }
    u->fht = in->temp;
    u->fhm = in->mag;
    /* R3: seed the history */
    if (u->stravg == 0u) {
        for (j = 0u; j < GRO_STARAVG_HIST; j++) {
            u->tsprs[j] = prs;
            u->tsh[j] = h;
            u->tsv[j] = v;
        }
        u->stravg = 1u;
    }
    /* R4: 4-sample averages (FHVA with TSV_i3, digest C sec 7) */
    if ((prs == 1u) && (u->tsprs[0] == 1u) && (u->tsprs[1] == 1u) && (u->tsprs[2] == 1u)) {
        u->fhha = ((double)h + (double)u->tsh[0] + (double)u->tsh[1] + (double)u->tsh[2]) / 4.0;
        u->fhva = ((double)v + (double)u->tsv[0] + (double)u->tsv[1] + (double)u->tsv[2]) / 4.0;
        u->ivasd = 1u;
    } else {
        u->ivasd = 0u;
    }
    /* R5: consistency against STLIM (strict >) */
    if (u->ivasd == 1u) {
        int bad = gro_staravg_exceeds(u->fhha, h, stlim) || gro_staravg_exceeds(u->fhva, v, stlim);
        for (j = 0u; j < GRO_STARAVG_HIST; j++) {
            bad = bad || gro_staravg_exceeds(u->fhha, u->tsh[j], stlim) ||
                  gro_staravg_exceeds(u->fhva, u->tsv[j], stlim);
        }
        if (bad) {
            u->ivasd = 0u;
            u->n_stlim++;
        }
    }
    if (u->ivasd == 1u) {
        u->n_valid++;
    }
    /* R6: shift, j = 3 oldest */
    for (j = GRO_STARAVG_HIST - 1u; j > 0u; j--) {
        u->tsprs[j] = u->tsprs[j - 1u];
        u->tsh[j] = u->tsh[j - 1u];
        u->tsv[j] = u->tsv[j - 1u];
    }
    u->tsprs[0] = prs;
    u->tsh[0] = h;
    u->tsv[0] = v;
}

/* R7, R8: TFOV scan with periodic break track (TFSCAN_i = 1). */
static void gro_staravg_scan(gro_staravg_unit_t *u, uint32_t ibktk)
{
    u->istcnt++;
    if (u->istcnt >= ibktk) {
        u->cbt = 1u;
        u->istcnt = 0u;
        u->n_break_track++;
    }
    u->ivasd = 0u;
    u->stravg = 0u;
}

void gro_staravg_step(gro_staravg_state_t *s, const gro_staravg_input_t in[GRO_STARAVG_UNITS], uint32_t cycle)
{
    unsigned i;

    if (s == NULL) {
        return;
    }
    if (in == NULL) {
        s->n_bad_input++;
        for (i = 0u; i < GRO_STARAVG_UNITS; i++) {
            s->u[i].cbt = 0u;
            s->u[i].ivasd = 0u;
            s->u[i].stravg = 0u; /* the history has a hole: re-seed on the next sample */
        }
        return;
    }
    for (i = 0u; i < GRO_STARAVG_UNITS; i++) {
        gro_staravg_unit_t *u = &s->u[i];
        u->n_cycles++;
        u->cbt = 0u; /* one-cycle pulse */
        if ((u->have_cycle != 0u) && ((uint32_t)(cycle - u->last_cycle) != 1u) && (u->stravg != 0u)) {
            u->stravg = 0u; /* gap (or repeat): the history is not the last 3 samples */
            u->n_gaps++;
        }
        u->have_cycle = 1u;
        u->last_cycle = cycle;
        if (u->tfscan == 0u) {
            gro_staravg_average(u, &in[i], s->cfg.stlim);
        } else {
            gro_staravg_scan(u, s->cfg.ibktk);
        }
    }
}
