/*
 * gro_lltcon.c - GRO OBC LLTCON (seed Sec 5.2.4.2; digest E sec 2.2; D-112, D-113, D-114).
 * Requirements: GRO-5.2.4.2-R1..R15, GRO-1.2.2-R2. See gro_lltcon.h.
 */
#include "gro_lltcon.h"

#include <math.h>
#include <stddef.h>

/* D-114 defaults. Minimum rate change of one 256-ms pair pulse dw_i = T_pair,i * 0.256 s / I_ii with the
 * Table 4-1 pair torques (60.147, 74.787, 33.340) N m and Table P-1 inertias (54696, 82440, 100991) kg m^2:
 * dw = (2.8151e-4, 2.3223e-4, 8.4513e-5) rad/s.
 *   LKR_i = 1 / (2 dw_i)            rate dead band two pulses (a pulse is seen ~2 cycles late)
 *   LKP   = 1 / 0.5 deg              position dead band 0.5 deg (half the 1 deg thruster misalignment)
 *   LPL_i = 1 + 0.1 deg/s * LKR_i    capture rate 0.1 deg/s outside the position dead band
 *   LHY   = 0.25                     one pulse (0.5 in S) releases the relay
 *   filter: bilinear 2nd-order Butterworth at fs/4 (0.977 Hz): LCC = 1/(2 + sqrt 2), LCA = 0,
 *           LCB = (2 - sqrt 2)/(2 + sqrt 2); unity DC gain. */
#define LKR_X 1776.1210107637987
#define LKR_Y 2152.999925339122
#define LKR_Z 5916.265933785654
#define LKP_D 114.59155902616465
#define LPL_X 4.099915955167793
#define LPL_Y 4.757693749235978
#define LPL_Z 11.32583199681365
#define LHY_D 0.25
#define LCC_D 0.2928932188134525
#define LCA_D 0.0
#define LCB_D 0.17157287525380988

#define LLT_SET_DEFAULT                                                                            \
    {                                                                                              \
        { LCA_D, LCA_D, LCA_D }, { LCB_D, LCB_D, LCB_D }, { LCC_D, LCC_D, LCC_D },                 \
            { LKP_D, LKP_D, LKP_D }, { LKR_X, LKR_Y, LKR_Z }, { LPL_X, LPL_Y, LPL_Z },             \
            { LHY_D, LHY_D, LHY_D }                                                                \
    }

const gro_lltcon_cfg_t GRO_LLTCON_CFG_DEFAULT = {
    { LLT_SET_DEFAULT, LLT_SET_DEFAULT }, /* j = 1 TMM, j = 2 VCM (D-114: same law) */
    { 0u, 0u, 0u },                       /* CSL (App. D CSLX/Y/Z default 0)      */
    {
        /* +X 1+2, -X 3+4, +Y 2+3, -Y 1+4, +Z 2+4, -Z 1+3 (Table 4-1, D-113) */
        { 0x03u, 0x0Cu, 0x06u, 0x09u, 0x0Au, 0x05u },
        { 0x30u, 0xC0u, 0x60u, 0x90u, 0xA0u, 0x50u },
    },
    256u, /* one control cycle (digest I K21) */
};

/* Copy GRO_LLTCON_CFG_DEFAULT (module shape, issue 12). */
void gro_lltcon_cfg_default(gro_lltcon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_LLTCON_CFG_DEFAULT;
    }
}

static int gain_ok(double g)
{
    return (isfinite(g) && (g >= 0.0) && (g <= GRO_LLT_GAIN_MAX)) ? 1 : 0;
}

int gro_lltcon_cfg_check(const gro_lltcon_cfg_t *cfg)
{
    int j, i, k;

    if (cfg == NULL) {
        return GRO_LLTCON_EINVAL;
    }
    for (j = 0; j < GRO_LLT_SETS; ++j) {
        const gro_lltcon_set_t *p = &cfg->set[j];
        for (i = 0; i < GRO_LLT_AXES; ++i) {
            if (!gain_ok(p->lkp[i]) || !gain_ok(p->lkr[i]) || !gain_ok(p->lpl[i])) {
                return GRO_LLTCON_EINVAL;
            }
            if (!isfinite(p->lhy[i]) || !(p->lhy[i] >= 0.0) || !(p->lhy[i] < 1.0)) {
                return GRO_LLTCON_EINVAL;
            }
            if (!isfinite(p->lca[i]) || !isfinite(p->lcb[i]) || !isfinite(p->lcc[i]) || !(p->lcc[i] > 0.0)) {
                return GRO_LLTCON_EINVAL;
            }
            /* poles of 1 + A z^-1 + B z^-2 inside the unit circle (Jury) */
            if (!(fabs(p->lcb[i]) < 1.0) || !(fabs(p->lca[i]) < 1.0 + p->lcb[i])) {
                return GRO_LLTCON_EINVAL;
            }
            if (!(fabs(4.0 * p->lcc[i] - (1.0 + p->lca[i] + p->lcb[i])) <= 1e-6)) {
                return GRO_LLTCON_EINVAL;
            }
        }
    }
    for (k = 0; k < GRO_LLT_NCMD; ++k) {
        if ((cfg->pair_mask[0][k] == 0u) || ((cfg->pair_mask[0][k] & 0xF0u) != 0u) ||
            (cfg->pair_mask[1][k] == 0u) || ((cfg->pair_mask[1][k] & 0x0Fu) != 0u)) {
            return GRO_LLTCON_EINVAL;
        }
    }
    if ((cfg->on_time_ms == 0u) || (cfg->on_time_ms > GRO_LLT_ON_TIME_MAX_MS)) {
        return GRO_LLTCON_EINVAL;
    }
    return GRO_LLTCON_OK;
}

static void clear_output(gro_lltcon_output_t *o)
{
    o->cmd = (uint8_t)GRO_LLT_CMD_NONE;
    o->law_cmd = (uint8_t)GRO_LLT_CMD_NONE;
    o->valve_mask = 0u;
    o->on_time_ms = 0u;
}

void gro_lltcon_init(gro_lltcon_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_LLTCON_CFG_DEFAULT;
    s->lltinit = 1u;
    for (i = 0; i < GRO_LLT_AXES; ++i) {
        s->lh[i] = 0u;
        s->pre1[i] = s->pre2[i] = s->pwf1[i] = s->pwf2[i] = 0.0;
        s->s[i] = 0.0;
        s->cp[i] = s->cn[i] = 0u;
        s->ss[i] = 0u;
    }
    s->ss[3] = 1u;
    s->u = 0u;
    s->v = 0u;
    s->c = 0u;
    for (i = 0; i < GRO_LLT_NCMD; ++i) {
        s->llcnt[i] = 1u;
    }
    clear_output(&s->out);
    s->n_step = 0u;
    s->n_fired = 0u;
    s->n_inhibited = 0u;
    s->n_bad_input = 0u;
    s->n_bad_mode = 0u;
    s->n_rejected_loads = 0u;
}

int gro_lltcon_load(gro_lltcon_state_t *s, const gro_lltcon_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_LLTCON_EINVAL;
    }
    if (gro_lltcon_cfg_check(cfg) != GRO_LLTCON_OK) {
        ++s->n_rejected_loads;
        return GRO_LLTCON_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_LLTCON_OK;
}

void gro_lltcon_request_init(gro_lltcon_state_t *s)
{
    if (s != NULL) {
        s->lltinit = 1u;
    }
}

int gro_lltcon_set_csl(gro_lltcon_state_t *s, int axis, int32_t value)
{
    if (s == NULL) {
        return GRO_LLTCON_EINVAL;
    }
    if ((axis < 0) || (axis >= GRO_LLT_AXES) || (value < 0) || (value > GRO_LLT_CSL_MAX)) {
        ++s->n_rejected_loads;
        return GRO_LLTCON_EINVAL;
    }
    s->cfg.csl[axis] = (uint16_t)value;
    return GRO_LLTCON_OK;
}

/* Steps 1-11 of the transition algorithm, as printed (GRO-5.2.4.2-R11). */
void gro_lltcon_transition(uint8_t *u, uint8_t *v, uint8_t r, uint8_t p, uint8_t y)
{
    int up, vp, R, P, Y, nu, nv;

    if ((u == NULL) || (v == NULL)) {
        return;
    }
    up = (*u != 0u);
    vp = (*v != 0u);
    R = (r != 0u);
    P = (p != 0u);
    Y = (y != 0u);
    nu = !((!P && !Y) || (!up && !vp && R) || (up && vp && R) || (up && R && !Y));
    nv = (!P && Y) || (R && !P) || (!up && !vp && R) || (up && R) || (up && !vp && Y);
    *u = (uint8_t)(nu ? 1u : 0u);
    *v = (uint8_t)(nv ? 1u : 0u);
}

static void set_ss(gro_lltcon_state_t *s)
{
    s->ss[0] = (uint8_t)(((s->u == 0u) && (s->v != 0u)) ? 1u : 0u); /* step 8  */
    s->ss[1] = (uint8_t)(((s->u != 0u) && (s->v == 0u)) ? 1u : 0u); /* step 9  */
    s->ss[2] = (uint8_t)(((s->u != 0u) && (s->v != 0u)) ? 1u : 0u); /* step 10 */
    s->ss[3] = (uint8_t)(((s->u == 0u) && (s->v == 0u)) ? 1u : 0u); /* step 11 */
}

static int selected_axis(const gro_lltcon_state_t *s)
{
    int i;
    for (i = 0; i < GRO_LLT_AXES; ++i) {
        if (s->ss[i] != 0u) {
            return i;
        }
    }
    return -1;
}

static double clampd(double x, double lim)
{
    if (fabs(x) > lim) {
        return (x > 0.0) ? lim : -lim;
    }
    return x;
}

/* GRO-5.2.4.2-R1..R15, GRO-1.2.2-R2. */
int gro_lltcon_step(gro_lltcon_state_t *s, const gro_lltcon_input_t *in)
{
    const gro_lltcon_set_t *p;
    int i, a;
    uint8_t cmd;

    if (s == NULL) {
        return GRO_LLTCON_EINVAL;
    }
    ++s->n_step;
    if ((in == NULL) || ((in->set != 1u) && (in->set != 2u)) || (in->llf[0] > 1u) || (in->llf[1] > 1u) ||
        (in->llf[2] > 1u) || (in->inhibit > 1u) || (in->b_side > 1u)) {
        ++s->n_bad_mode;
        clear_output(&s->out);
        return GRO_LLTCON_EINVAL;
    }
    p = &s->cfg.set[in->set - 1u]; /* R9 */

    if (s->lltinit != 0u) { /* R2 */
        for (i = 0; i < GRO_LLT_AXES; ++i) {
            const double x = in->wc[i] - in->w[i];
            const double x0 = isfinite(x) ? x : 0.0;
            s->lh[i] = 0u;
            s->pre1[i] = s->pre2[i] = s->pwf1[i] = s->pwf2[i] = x0;
        }
        s->ss[0] = s->ss[1] = s->ss[2] = 0u;
        s->ss[3] = 1u;
        s->u = 0u;
        s->v = 0u;
        s->c = 0u;
        for (i = 0; i < GRO_LLT_NCMD; ++i) {
            s->llcnt[i] = 1u;
        }
        s->lltinit = 0u;
    }

    for (i = 0; i < GRO_LLT_AXES; ++i) { /* R3 */
        s->cp[i] = 0u;
        s->cn[i] = 0u;
    }
    for (i = 0; i < GRO_LLT_AXES; ++i) {
        double sp, x, wf, si;
        if (in->llf[i] != 1u) { /* R4 */
            continue;
        }
        if (!isfinite(in->e[i]) || !isfinite(in->w[i]) || !isfinite(in->wc[i])) {
            ++s->n_bad_input; /* D-113: no request, state held */
            continue;
        }
        x = in->wc[i] - in->w[i];
        if (!isfinite(x)) {
            ++s->n_bad_input;
            continue;
        }
        sp = clampd(p->lkp[i] * (-in->e[i]), p->lpl[i]); /* R5, D-112 */
        wf = p->lcc[i] * (x + 2.0 * s->pre1[i] + s->pre2[i]) - p->lcb[i] * s->pwf2[i] -
             p->lca[i] * s->pwf1[i]; /* R6 */
        s->pre2[i] = s->pre1[i];
        s->pwf2[i] = s->pwf1[i];
        s->pre1[i] = x;
        s->pwf1[i] = wf;
        si = sp - p->lkr[i] * wf; /* R7 */
        s->s[i] = si;
        if (fabs(si) >= 1.0) { /* R8 */
            s->lh[i] = 1u;
        }
        if (fabs(si) < 1.0 - p->lhy[i]) {
            s->lh[i] = 0u;
        }
        s->cn[i] = (uint8_t)(((s->lh[i] == 1u) && (si > 0.0)) ? 1u : 0u);
        s->cp[i] = (uint8_t)(((s->lh[i] == 1u) && (si < 0.0)) ? 1u : 0u);
    }

    /* Multiple firing algorithm (Figure 5-10, D-113). R10..R12. */
    a = (s->ss[3] == 0u) ? selected_axis(s) : -1;
    if ((a < 0) || (s->c <= 1u) || ((s->cp[a] == 0u) && (s->cn[a] == 0u))) {
        gro_lltcon_transition(&s->u, &s->v, (uint8_t)(s->cp[0] | s->cn[0]), (uint8_t)(s->cp[1] | s->cn[1]),
                              (uint8_t)(s->cp[2] | s->cn[2]));
        set_ss(s);
        for (i = 0; i < GRO_LLT_AXES; ++i) {
            if (s->ss[i] == 0u) { /* step 12 */
                s->cp[i] = 0u;
                s->cn[i] = 0u;
            } else { /* step 13 */
                s->c = s->cfg.csl[i];
            }
        }
    } else {
        --s->c;
        for (i = 0; i < GRO_LLT_AXES; ++i) {
            if (i != a) {
                s->cp[i] = 0u;
                s->cn[i] = 0u;
            }
        }
    }

    /* Thruster firing logic (Figure 5-11). R13. */
    cmd = (uint8_t)GRO_LLT_CMD_NONE;
    a = (s->ss[3] == 0u) ? selected_axis(s) : -1;
    if (a >= 0) {
        if (s->cp[a] != 0u) {
            cmd = (uint8_t)(1 + 2 * a);
        } else if (s->cn[a] != 0u) {
            cmd = (uint8_t)(2 + 2 * a);
        } else {
            /* not reachable: the transition selects only a requested axis */
        }
    }
    s->out.law_cmd = cmd;
    if ((cmd != (uint8_t)GRO_LLT_CMD_NONE) && (in->inhibit != 0u)) { /* GRO-1.2.2-R2 */
        ++s->n_inhibited;
        cmd = (uint8_t)GRO_LLT_CMD_NONE;
    }
    s->out.cmd = cmd;
    if (cmd != (uint8_t)GRO_LLT_CMD_NONE) {
        s->out.valve_mask = s->cfg.pair_mask[in->b_side][cmd - 1u];
        s->out.on_time_ms = s->cfg.on_time_ms;
        if (s->llcnt[cmd - 1u] < UINT32_MAX) { /* R15, D-113 */
            ++s->llcnt[cmd - 1u];
        }
        ++s->n_fired;
    } else {
        s->out.valve_mask = 0u;
        s->out.on_time_ms = 0u;
    }
    return GRO_LLTCON_OK;
}
