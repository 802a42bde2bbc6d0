/*
 * gro_hltcon.c - GRO OBC HLTCON (seed Sec 5.2.4.1; digest E sec 2.1; D-112, D-115, D-116).
 * Requirements: GRO-5.2.4.1-R1..R17, GRO-1.2.2-R2. See gro_hltcon.h.
 */
#include "gro_hltcon.h"

#include <math.h>
#include <stddef.h>

/* D-116 defaults. One OAT: 444.822 N x 0.381 m = 169.477 N m; one 256-ms off-pulse changes the rate by
 * DW_i = 169.477 * 0.256 / I_ii, I = (54696, 82440) kg m^2 (Table P-1): (7.9322e-4, 5.2628e-4) rad/s.
 *   HKP = 1, HKR = 1 s        ERR = -E + 1 s (RS - WC): switching line of 1 s
 *   D1 = 0.1 deg              dead band
 *   D3 = 0.75 D1              one off-pulse (HKR DW >= 5.26e-4 rad > D1 - D3 = 4.36e-4 rad) releases
 *   KRE = 0.5, KIRE = 0.2     estimator poles 0.7 +- 0.1j (|z| = 0.71)
 *   RL1 = DW, RL2 = 0.3 DW    RS2 covers a disturbance up to 0.3 x 169.5 = 51 N m
 *   DELVK1 = 0.256 s          thrust enabled for DELVTG rounded up to whole cycles
 *   DELVK2 = 1.024 s          backup timer 3 cycles after the OBC's nominal end */
#define DW_X 7.932236103554191e-4
#define DW_Y 5.262755772925765e-4
#define D1_D 1.7453292519943296e-3
#define D3_D 1.3089969389957472e-3

const gro_hltcon_cfg_t GRO_HLTCON_CFG_DEFAULT = {
    { 1.0, 1.0 },                      /* hkp [-]      */
    { 1.0, 1.0 },                      /* hkr [s]      */
    { D1_D, D1_D },                    /* d1 [rad]     */
    { D3_D, D3_D },                    /* d3 [rad]     */
    { DW_X, DW_Y },                    /* dw [rad/s]   */
    { 0.5, 0.5 },                      /* kre [-]      */
    { 0.2, 0.2 },                      /* kire [-]     */
    { DW_X, DW_Y },                    /* rl1 [rad/s]  */
    { 0.3 * DW_X, 0.3 * DW_Y },        /* rl2 [rad/s]  */
    0.256,                             /* delvk1 [s]   */
    1.024,                             /* delvk2 [s]   */
    256u,                              /* acsint [ms]  */
};

#define DELVK_MAX_S 60.0

/* Copy GRO_HLTCON_CFG_DEFAULT (module shape, issue 12). */
void gro_hltcon_cfg_default(gro_hltcon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_HLTCON_CFG_DEFAULT;
    }
}

static int in_range(double x, double lo, double hi)
{
    return (isfinite(x) && (x >= lo) && (x <= hi)) ? 1 : 0;
}

int gro_hltcon_cfg_check(const gro_hltcon_cfg_t *cfg)
{
    int i;

    if (cfg == NULL) {
        return GRO_HLTCON_EINVAL;
    }
    for (i = 0; i < GRO_HLT_AXES; ++i) {
        if (!in_range(cfg->hkp[i], 0.0, GRO_HLT_GAIN_MAX) || !in_range(cfg->hkr[i], 0.0, GRO_HLT_GAIN_MAX) ||
            !in_range(cfg->d1[i], 0.0, GRO_HLT_GAIN_MAX) || !in_range(cfg->d3[i], 0.0, cfg->d1[i])) {
            return GRO_HLTCON_EINVAL;
        }
        if (!in_range(cfg->dw[i], 0.0, GRO_HLT_RATE_MAX) || !in_range(cfg->rl1[i], 0.0, GRO_HLT_RATE_MAX) ||
            !in_range(cfg->rl2[i], 0.0, GRO_HLT_RATE_MAX)) {
            return GRO_HLTCON_EINVAL;
        }
        if (!in_range(cfg->kre[i], 0.0, 1.0) || !(cfg->kre[i] > 0.0) || !in_range(cfg->kire[i], 0.0, 1.0)) {
            return GRO_HLTCON_EINVAL;
        }
    }
    if (!in_range(cfg->delvk1, 0.0, DELVK_MAX_S) || !in_range(cfg->delvk2, 0.0, DELVK_MAX_S)) {
        return GRO_HLTCON_EINVAL;
    }
    if ((cfg->acsint_ms == 0u) || (cfg->acsint_ms > 2048u)) {
        return GRO_HLTCON_EINVAL;
    }
    return GRO_HLTCON_OK;
}

static int delvtg_fits(double t, const gro_hltcon_cfg_t *cfg)
{
    const double k = (cfg->delvk1 > cfg->delvk2) ? cfg->delvk1 : cfg->delvk2;
    return (isfinite(t) && (t >= 0.0) && (t + k <= GRO_HLT_DELVT_MAX_S)) ? 1 : 0;
}

void gro_hltcon_init(gro_hltcon_state_t *s)
{
    int i;

    if (s == NULL) {
        return;
    }
    s->cfg = GRO_HLTCON_CFG_DEFAULT;
    s->delvtg = 0.0;
    s->hltinit = 1u;
    for (i = 0; i < GRO_HLT_AXES; ++i) {
        s->rs[i] = 0.0;
        s->rs2[i] = 0.0;
        s->ih[i] = 0;
        s->err[i] = 0.0;
    }
    s->delvt_ms = 0;
    s->delvt = 0.0;
    s->delvtb = 0.0;
    s->timer_load = 0u;
    s->timer_load_new = 0u;
    for (i = 0; i < GRO_HLT_OATS; ++i) {
        s->icntl[i] = 0u;
        s->law_icntl[i] = 0u;
        s->hlcnt[i] = 0u;
        s->n_offpulse[i] = 0u;
    }
    s->acadmdt = 0u;
    s->n_step = 0u;
    s->n_burn_cycles = 0u;
    s->n_bad_input = 0u;
    s->n_bad_flags = 0u;
    s->n_no_bank = 0u;
    s->n_rejected_loads = 0u;
}

int gro_hltcon_load(gro_hltcon_state_t *s, const gro_hltcon_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_HLTCON_EINVAL;
    }
    if ((gro_hltcon_cfg_check(cfg) != GRO_HLTCON_OK) || !delvtg_fits(s->delvtg, cfg)) {
        ++s->n_rejected_loads;
        return GRO_HLTCON_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_HLTCON_OK;
}

void gro_hltcon_request_init(gro_hltcon_state_t *s)
{
    if (s != NULL) {
        s->hltinit = 1u;
    }
}

int gro_hltcon_set_delvtg(gro_hltcon_state_t *s, double t)
{
    if (s == NULL) {
        return GRO_HLTCON_EINVAL;
    }
    if (!delvtg_fits(t, &s->cfg) || !(t > 0.0)) {
        ++s->n_rejected_loads;
        return GRO_HLTCON_EINVAL;
    }
    s->delvtg = t;
    return GRO_HLTCON_OK;
}

int gro_hltcon_burn_allowed(uint8_t b1on, uint8_t b2on)
{
    return ((b1on == 1u) || (b2on == 1u)) ? 1 : 0;
}

uint16_t gro_hltcon_timer_counts(double t)
{
    double n;

    if (!isfinite(t) || !(t > 0.0)) {
        return 0u;
    }
    n = ceil(t / GRO_HLT_TIMER_LSB_S - 1e-9); /* 1e-9: 0.256 / 0.128 is 2, not 2.0000000000000004 */
    if (n > (double)GRO_HLT_TIMER_MAX_COUNTS) {
        return (uint16_t)GRO_HLT_TIMER_MAX_COUNTS;
    }
    return (uint16_t)n;
}

static double clampd(double x, double lim)
{
    if (fabs(x) > lim) {
        return (x > 0.0) ? lim : -lim;
    }
    return x;
}

/* GRO-5.2.4.1-R1..R17, GRO-1.2.2-R2. */
int gro_hltcon_step(gro_hltcon_state_t *s, const gro_hltcon_input_t *in)
{
    uint8_t ictl[GRO_HLT_OATS];
    uint8_t offp[GRO_HLT_OATS] = { 0u, 0u, 0u, 0u };
    int i;

    if (s == NULL) {
        return GRO_HLTCON_EINVAL;
    }
    ++s->n_step;
    s->timer_load_new = 0u;
    if ((in == NULL) || (in->b1on > 1u) || (in->b2on > 1u) || (in->inhibit > 1u)) {
        ++s->n_bad_flags;
        for (i = 0; i < GRO_HLT_OATS; ++i) {
            s->icntl[i] = 0u;
            s->law_icntl[i] = 0u;
        }
        return GRO_HLTCON_EINVAL;
    }
    if (s->hltinit != 0u) { /* R2 */
        for (i = 0; i < GRO_HLT_AXES; ++i) {
            s->rs[i] = isfinite(in->w[i]) ? in->w[i] : 0.0;
            s->ih[i] = 0;
            s->rs2[i] = 0.0;
        }
        s->hltinit = 0u;
        s->delvt_ms = (int64_t)llround((s->delvtg + s->cfg.delvk1) * 1000.0); /* D-115: exact ms */
        s->delvtb = s->delvtg + s->cfg.delvk2;
        s->timer_load = gro_hltcon_timer_counts(s->delvtb); /* R17 */
        s->timer_load_new = 1u;
        s->acadmdt = 0u;
    }
    for (i = 0; i < GRO_HLT_OATS; ++i) { /* R3 */
        ictl[i] = 1u;
    }
    if (in->b1on == 0u) { /* R4 */
        ictl[0] = ictl[1] = 0u;
    }
    if (in->b2on == 0u) {
        ictl[2] = ictl[3] = 0u;
    }
    if ((in->b1on == 0u) && (in->b2on == 0u)) {
        ++s->n_no_bank;
    }
    for (i = 0; i < GRO_HLT_AXES; ++i) {
        /* OAT (0-based) to disable for +torque / -torque: roll 4 / 3, pitch 1 / 2 */
        const int pos = (i == 0) ? 3 : 0;
        const int neg = (i == 0) ? 2 : 1;
        double rs1, err;
        if (!(((i == 0) && (in->b2on == 1u)) || ((i == 1) && (in->b1on == 1u)))) { /* R5 */
            continue;
        }
        if (!isfinite(in->e[i]) || !isfinite(in->w[i]) || !isfinite(in->wc[i])) {
            ++s->n_bad_input; /* D-115: no off-pulse, state held, IH = 0 */
            s->ih[i] = 0;
            continue;
        }
        s->rs[i] += s->cfg.dw[i] * (double)s->ih[i];                        /* R6 */
        rs1 = clampd(s->cfg.kre[i] * (in->w[i] - s->rs[i]), s->cfg.rl1[i]);  /* R7 */
        s->rs2[i] = clampd(s->rs2[i] + s->cfg.kire[i] * rs1, s->cfg.rl2[i]); /* R8 */
        s->rs[i] = s->rs[i] + rs1 + s->rs2[i];                              /* R9 */
        err = s->cfg.hkp[i] * (-in->e[i]) - s->cfg.hkr[i] * (in->wc[i] - s->rs[i]); /* R10, D-112 */
        s->err[i] = err;
        if (s->ih[i] == 1) { /* R11 */
            if (err > -s->cfg.d3[i]) {
                s->ih[i] = 0;
            } else {
                ictl[pos] = 0u;
            }
        } else if (s->ih[i] == -1) { /* R12 */
            if (err < s->cfg.d3[i]) {
                s->ih[i] = 0;
            } else {
                ictl[neg] = 0u;
            }
        } else if (fabs(err) >= s->cfg.d1[i]) { /* R13 */
            if (err < 0.0) {
                s->ih[i] = 1;
                ictl[pos] = 0u;
            } else {
                s->ih[i] = -1;
                ictl[neg] = 0u;
            }
        } else {
            /* inside the dead band: no torque */
        }
        if (s->ih[i] != 0) {
            offp[(s->ih[i] > 0) ? pos : neg] = 1u;
        }
    }
    s->delvt_ms -= (int64_t)s->cfg.acsint_ms; /* R14 */
    s->delvt = (double)s->delvt_ms / 1000.0;
    if (s->delvt_ms <= 0) {
        for (i = 0; i < GRO_HLT_OATS; ++i) {
            ictl[i] = 0u;
        }
        s->acadmdt = (uint8_t)GRO_HLT_ACADMDT_TMM;
    } else {
        if (s->n_burn_cycles < UINT32_MAX) {
            ++s->n_burn_cycles;
        }
        for (i = 0; i < GRO_HLT_OATS; ++i) {
            if ((offp[i] != 0u) && (s->n_offpulse[i] < UINT32_MAX)) {
                ++s->n_offpulse[i];
            }
        }
    }
    for (i = 0; i < GRO_HLT_OATS; ++i) { /* R15, R16, GRO-1.2.2-R2 */
        s->law_icntl[i] = ictl[i];
        s->icntl[i] = (in->inhibit != 0u) ? 0u : ictl[i];
        if ((s->icntl[i] != 0u) && (s->hlcnt[i] < UINT32_MAX)) {
            ++s->hlcnt[i];
        }
    }
    return GRO_HLTCON_OK;
}
