/*
 * gro_modecon.c - GRO OBC mode control (MODECON), seed 000 Sec 5.2.4.6. See gro_modecon.h.
 */
#include "gro_modecon.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* D-123: the seed gives no DBC value. The counts are MODECON cycles (0.256 s, digest F TBD-19). The
 * SAFECON, ANTCON and LLTCON constants are placeholders (0) until those functions exist: MODECON only
 * selects them (Table 5-6) and hands them on. */
const gro_modecon_cfg_t GRO_MODECON_CFG_DEFAULT = {
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0u, 0u, 0u, 0u, 0u, 0u},
    {0u, 0u, 0u, 0u, 0u, 0u},
    {0u, 0u, 0u, 0u, 0u, 0u},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
    128u,    /* AQTAL: 32.768 s = one FSSPROC period: the Sun seen on two FSS updates in a row */
    7032u,   /* AQTBL: 30 min (1800 s / 0.256 s, rounded up) for the CPE's Sun acquisition */
    337500u, /* SBTIMEL: 24 h: a backstop for a ground that never commands a mode after a restart */
    2.048,   /* SYNCTM: four ACE 512-ms cycles after the B-side switch */
};

void gro_modecon_cfg_default(gro_modecon_cfg_t *cfg)
{
    if (cfg != NULL) {
        *cfg = GRO_MODECON_CFG_DEFAULT;
    }
}

static int fin_nonneg(double x)
{
    return isfinite(x) && x >= 0.0;
}

int gro_modecon_cfg_check(const gro_modecon_cfg_t *cfg)
{
    unsigned i, j;
    if (cfg == NULL) {
        return GRO_MODECON_EINVAL;
    }
    for (j = 0u; j < GRO_MC_NSEL; ++j) {
        if (!fin_nonneg(cfg->aect[j]) || !fin_nonneg(cfg->arct[j]) || !fin_nonneg(cfg->gcct[j]) ||
            !fin_nonneg(cfg->limkey[j]) || cfg->sgcl[j] > GRO_MC_COUNT_MAX || cfg->tgcl[j] > GRO_MC_COUNT_MAX ||
            cfg->thgcl[j] > GRO_MC_COUNT_MAX) {
            return GRO_MODECON_EINVAL;
        }
    }
    for (i = 0u; i < GRO_MC_AXES; ++i) {
        for (j = 0u; j < GRO_MC_NLLT; ++j) {
            if (!isfinite(cfg->lca[i][j]) || !isfinite(cfg->lcb[i][j]) || !isfinite(cfg->lcc[i][j]) ||
                !fin_nonneg(cfg->lkp[i][j]) || !fin_nonneg(cfg->lkr[i][j]) || !fin_nonneg(cfg->lpl[i][j]) ||
                !fin_nonneg(cfg->lhy[i][j])) {
                return GRO_MODECON_EINVAL;
            }
        }
    }
    if (cfg->aqtal > GRO_MC_COUNT_MAX || cfg->aqtbl > GRO_MC_COUNT_MAX || cfg->sbtimel > GRO_MC_COUNT_MAX ||
        !fin_nonneg(cfg->synctm_s) || cfg->synctm_s > 60.0) {
        return GRO_MODECON_EINVAL;
    }
    return GRO_MODECON_OK;
}

/* ---------------------------------------------------------------- Table 5-7 */

/* R8..R11 as the seed's code states them (seed lines 6200-6260), plus D-120: the standby timer's own
 * request SM -> SRPM (R31), which the printed MODECON test omits. */
int gro_modecon_valid(gro_mc_src_t src, int32_t to, uint8_t from)
{
    const int32_t d = (int32_t)from;
    switch (src) {
    case GRO_MC_SRC_G: /* R8 */
        return ((to >= 1 && to <= 6 && d >= 1 && d <= 6 && to != d) ||
                ((to == 1 || to == 5 || to == 6) && d == 7) || (to == 7 && d == 6))
                   ? 1
                   : 0;
    case GRO_MC_SRC_A: /* R9 + D-120 */
        return ((to == 1 && d == 0) || (to == 5 && d == 4) || (to == 4 && d == 1)) ? 1 : 0;
    case GRO_MC_SRC_S: /* R10 */
        return ((to == 4 && (d == 2 || d == 3)) || (to == 5 && (d == 2 || d == 3 || d == 6 || d == 7))) ? 1 : 0;
    case GRO_MC_SRC_T: /* R11 */
        return (to == 6 && d == 7) ? 1 : 0;
    case GRO_MC_NSRC:
    default:
        return 0;
    }
}

/* ---------------------------------------------------------------- Table 5-6 */

/* One column of Table 5-6 (seed lines 6095-6150): the flags, ACSINT and the j indices (0 = blank). */
typedef struct {
    uint8_t gyrinit, fltinit, maginit, wheinit, antinit, lltinit, hltinit, scminit, mominit;
    uint8_t cmdant, cmdwhe, cmdmag, cmdbkt;
    uint16_t acsint_ms;
    uint8_t llf;    /* 1: LLF_i = 1 (blank otherwise) */
    uint8_t istcnt; /* 1: ISTCNT_j = 0 */
    uint8_t stravg; /* 1: STRAVG_j = 0 */
    uint8_t tfscan; /* 1: TFSCAN_j = 1 */
    uint8_t sel_j, gc_j, limkey_j, llt_j;
} mc_t56_t;

static const mc_t56_t T56[GRO_MC_NMODES] = {
    /*      GYR FLT MAG WHE ANT LLT HLT SCM MOM  ANT WHE MAG BKT  ACSINT LLF IST STR TFS  sel gc  key llt */
    /* SM */ {1u, 1u, 1u, 1u, 1u, 0u, 0u, 1u, 1u, 0u, 0u, 0u, 0u, 512u, 0u, 1u, 1u, 0u, 0u, 0u, 1u, 0u},
    /* NPM */ {0u, 1u, 1u, 1u, 1u, 0u, 0u, 0u, 0u, 1u, 1u, 1u, 1u, 512u, 0u, 1u, 1u, 0u, 1u, 1u, 2u, 0u},
    /* NMM */ {0u, 0u, 0u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 1u, 0u, 0u, 512u, 0u, 0u, 0u, 0u, 2u, 2u, 3u, 0u},
    /* SRPM */ {0u, 1u, 1u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 512u, 0u, 1u, 1u, 1u, 0u, 3u, 4u, 0u},
    /* SHM */ {0u, 1u, 1u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 512u, 0u, 1u, 1u, 1u, 0u, 4u, 5u, 0u},
    /* TMM */ {0u, 0u, 0u, 0u, 0u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 256u, 1u, 0u, 0u, 0u, 3u, 5u, 6u, 1u},
    /* VCM */ {0u, 0u, 0u, 0u, 0u, 1u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 256u, 1u, 0u, 0u, 0u, 4u, 6u, 0u, 2u},
};

/* Table 5-8 (seed lines 6312-6324), per mode 1..7. */
static const uint32_t T58[GRO_MC_NMODES] = {
    GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_GHR | GRO_MC_C_FWRWS, /* SM */
    GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_FWRWS,                                               /* NPM */
    GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_MGTZ | GRO_MC_C_FWRWS,                               /* NMM */
    GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_FWRWS,               /* SRPM */
    GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_FWTHR,               /* SHM */
    GRO_MC_C_LLTE | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_GHR | GRO_MC_C_FWTHR, /* TMM */
    GRO_MC_C_LLTE | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_GHR | GRO_MC_C_FWTHR,                 /* VCM */
};

static void apply_t56(gro_modecon_state_t *s, uint8_t mode)
{
    const mc_t56_t *t = &T56[mode - 1u];
    gro_modecon_flags_t *f = &s->f;
    const gro_modecon_cfg_t *c = &s->cfg;
    unsigned i;
    f->gyrinit = t->gyrinit;
    f->fltinit = t->fltinit;
    f->maginit = t->maginit;
    f->wheinit = t->wheinit;
    f->antinit = t->antinit;
    f->lltinit = t->lltinit;
    f->hltinit = t->hltinit;
    f->scminit = t->scminit;
    f->mominit = t->mominit;
    f->cmdant = t->cmdant;
    f->cmdwhe = t->cmdwhe;
    f->cmdmag = t->cmdmag;
    f->cmdbkt = t->cmdbkt;
    f->acsint_ms = t->acsint_ms;
    if (t->llf) {
        for (i = 0u; i < GRO_MC_AXES; ++i) {
            f->llf[i] = 1u;
        }
    }
    f->istcnt_zero = t->istcnt;
    f->stravg_zero = t->stravg;
    f->tfscan_set = t->tfscan;
    if (t->sel_j != 0u) { /* AECT, ARCT */
        f->sel_j = t->sel_j;
        f->aect = c->aect[t->sel_j - 1u];
        f->arct = c->arct[t->sel_j - 1u];
    }
    if (t->gc_j != 0u) { /* GCCT, SGCL, TGCL, THGCL */
        f->gc_j = t->gc_j;
        f->gcct = c->gcct[t->gc_j - 1u];
        f->sgcl = c->sgcl[t->gc_j - 1u];
        f->tgcl = c->tgcl[t->gc_j - 1u];
        f->thgcl = c->thgcl[t->gc_j - 1u];
    }
    if (t->limkey_j != 0u) { /* VCM blank: the previous LIMKEY stays (D-124) */
        f->limkey_j = t->limkey_j;
        f->limkey = c->limkey[t->limkey_j - 1u];
    }
    if (t->llt_j != 0u) {
        const unsigned j = t->llt_j - 1u;
        f->llt_j = t->llt_j;
        for (i = 0u; i < GRO_MC_AXES; ++i) {
            f->lca[i] = c->lca[i][j];
            f->lcb[i] = c->lcb[i][j];
            f->lcc[i] = c->lcc[i][j];
            f->lkp[i] = c->lkp[i][j];
            f->lkr[i] = c->lkr[i][j];
            f->lpl[i] = c->lpl[i][j];
            f->lhy[i] = c->lhy[i][j];
        }
    }
}

/* ---------------------------------------------------------------- requests and reports */

static void report(gro_modecon_state_t *s, gro_mc_src_t src, int32_t req, gro_mc_reason_t why)
{
    s->n_reason[why]++;
    if (why == GRO_MC_RSN_CANCELLED || why == GRO_MC_RSN_SUPERSEDED) {
        s->n_cancelled++;
    } else {
        s->n_rejected++;
    }
    s->n_events++;
    s->last.src = (uint8_t)src;
    s->last.req = req;
    s->last.from = s->acadmd;
    s->last.reason = (uint8_t)why;
}

static void reset_control(gro_modecon_state_t *s)
{
    const gro_modecon_cfg_t cfg = s->cfg;
    memset(s, 0, sizeof(*s));
    s->cfg = cfg;
    s->req[GRO_MC_SRC_A] = 1; /* R4: ACADMDA = 1, the first cycle enters SM */
}

void gro_modecon_init(gro_modecon_state_t *s)
{
    if (s == NULL) {
        return;
    }
    s->cfg = GRO_MODECON_CFG_DEFAULT;
    reset_control(s);
}

void gro_modecon_request_init(gro_modecon_state_t *s)
{
    if (s != NULL) {
        reset_control(s);
    }
}

int gro_modecon_load(gro_modecon_state_t *s, const gro_modecon_cfg_t *cfg)
{
    if (s == NULL) {
        return GRO_MODECON_EINVAL;
    }
    if (gro_modecon_cfg_check(cfg) != GRO_MODECON_OK) {
        s->n_rejected_loads++;
        return GRO_MODECON_EINVAL;
    }
    s->cfg = *cfg;
    return GRO_MODECON_OK;
}

gro_mc_reason_t gro_modecon_check(const gro_modecon_state_t *s, gro_mc_src_t src, int32_t req)
{
    if (s == NULL || (unsigned)src >= (unsigned)GRO_MC_NSRC || req < 1 || req > (int32_t)GRO_MC_NMODES) {
        return GRO_MC_RSN_RANGE;
    }
    if (s->modex != 0u) {
        return GRO_MC_RSN_BUSY; /* R6 */
    }
    if (req == (int32_t)s->acadmd) {
        return GRO_MC_RSN_SAME; /* R12 */
    }
    return gro_modecon_valid(src, req, s->acadmd) ? GRO_MC_RSN_OK : GRO_MC_RSN_INVALID;
}

gro_mc_reason_t gro_modecon_request(gro_modecon_state_t *s, gro_mc_src_t src, int32_t req)
{
    gro_mc_reason_t why;
    if (s == NULL) {
        return GRO_MC_RSN_RANGE;
    }
    if ((unsigned)src >= (unsigned)GRO_MC_NSRC) {
        src = GRO_MC_SRC_G; /* reported against the ground: an unknown source is an interface fault */
        report(s, src, req, GRO_MC_RSN_RANGE);
        return GRO_MC_RSN_RANGE;
    }
    why = gro_modecon_check(s, src, req);
    if (why != GRO_MC_RSN_OK) {
        report(s, src, req, why);
        return why;
    }
    if (s->req[src] != 0) {
        report(s, src, s->req[src], GRO_MC_RSN_SUPERSEDED); /* D-122 */
    }
    s->req[src] = req;
    return GRO_MC_RSN_OK;
}

void gro_modecon_set_recreq(gro_modecon_state_t *s)
{
    if (s != NULL) {
        s->recreq = 1u;
    }
}

/* ---------------------------------------------------------------- the cycle */

/* 1. arbitration (R6, R7, R13..R15) */
static void arbitrate(gro_modecon_state_t *s)
{
    int src;
    s->modexin = 0u;
    for (src = 0; src < (int)GRO_MC_NSRC; ++src) {
        const int32_t r = s->req[src];
        if (r == 0) {
            continue;
        }
        if (s->modexin) {
            report(s, (gro_mc_src_t)src, r, GRO_MC_RSN_CANCELLED); /* a higher priority won this cycle */
        } else if (s->modex != 0u) {
            report(s, (gro_mc_src_t)src, r, GRO_MC_RSN_BUSY);
        } else {
            /* a request made by the caller was checked then; ACADMDA is MODECON's own and checked here */
            const gro_mc_reason_t why = gro_modecon_check(s, (gro_mc_src_t)src, r);
            if (why == GRO_MC_RSN_OK) {
                s->modex = (uint8_t)r;
                s->modexin = 1u;
                s->prevmode = s->acadmd;
            } else {
                report(s, (gro_mc_src_t)src, r, why); /* the next valid request may still win (TBD-7) */
            }
        }
        s->req[src] = 0; /* R14 */
    }
}

/* 2. mode initiation (R16..R23) */
static void initiate(gro_modecon_state_t *s, const gro_modecon_input_t *in)
{
    const uint8_t m = s->modex;
    apply_t56(s, m);
    s->out.cmds |= T58[m - 1u];
    s->out.entered = m;
    s->n_entries[m]++;
    if (m == GRO_MODE_VCM) { /* R18: the two bank checks are independent */
        if (in->b2on) {
            s->out.cmds |= GRO_MC_C_LLTDR;
            s->f.llf[0] = 0u;
        }
        if (in->b1on) {
            s->out.cmds |= GRO_MC_C_LLTDP;
            s->f.llf[1] = 0u;
        }
    }
    if (m == GRO_MODE_SM) {
        s->sbtimek = 0u; /* R19 */
    }
    if (m == GRO_MODE_SRPM || m == GRO_MODE_SHM) {
        if (s->recreq) { /* R21 */
            s->out.cmds |= GRO_MC_C_BSIDE;
            if (m == GRO_MODE_SHM) {
                s->out.cmds |= GRO_MC_C_LLTB;
            }
            s->synck = (int32_t)ceil(s->cfg.synctm_s / GRO_MC_CYCLE_S - 1e-9); /* TBD-19: rounded up (D-125) */
            s->recreq = 0u;
        } else {
            s->synck = 0;
        }
        if (m == GRO_MODE_SRPM) {
            s->aqtak = 0u; /* R22 */
            s->aqtbk = 0u;
        }
        s->acadmd = m; /* R23: the OBC runs as mode 4/5 while the hand-over is pending */
    } else {
        s->acadmd = m; /* R20 */
        s->modex = 0u;
    }
    s->modexin = 0u;
}

/* 3. CPE hand-over (R24..R28) */
static void handover(gro_modecon_state_t *s, const gro_modecon_input_t *in)
{
    const uint8_t m = s->modex;
    const int32_t failw = (in->failw >= 0 && in->failw <= (int32_t)GRO_MC_WHEELS) ? in->failw : 0;
    unsigned i, j;
    if (s->synck > 0) {
        s->synck--;
    }
    if (s->synck > 0) {
        return;
    }
    s->out.cmds |= GRO_MC_C_FWGYR;
    if (m == GRO_MODE_SRPM) {
        if (failw > 0) {
            s->out.cmds |= GRO_MC_C_FWRWX | GRO_MC_C_RWON;
            for (i = 0u; i < GRO_MC_WHEELS; ++i) {
                if ((int32_t)i + 1 != failw) {
                    s->out.rwon |= (uint8_t)(1u << i);
                }
            }
        }
        s->out.cmds |= GRO_MC_C_FWSRP; /* every SRPM entry, not only with a failed wheel (D-126) */
    } else {
        s->out.cmds |= GRO_MC_C_FWSH;
    }
    for (i = 0u; i < GRO_MC_AXES; ++i) { /* R26 */
        if (in->igy[i] == -1) {
            s->out.igf[i] = 1u;
            s->out.igf[i + 3u] = 0u;
        } else {
            s->out.igf[i] = 0u;
            s->out.igf[i + 3u] = (uint8_t)((in->igy[i] == 1) ? 1u : 0u);
        }
    }
    s->out.failw = (uint8_t)failw;
    if ((s->out.cmds & GRO_MC_C_FWRWX) != 0u) { /* R27 */
        if (in->dw != NULL) {
            for (i = 0u; i < GRO_MC_WHEELS; ++i) {
                for (j = 0u; j < GRO_MC_AXES; ++j) {
                    s->out.trwd[i][j] = in->dw[failw][i][j];
                }
            }
            s->out.trwd_valid = 1u;
        } else {
            s->n_no_dw++;
        }
    }
    s->modex = 0u; /* R28 */
}

void gro_modecon_step(gro_modecon_state_t *s, const gro_modecon_input_t *in)
{
    static const gro_modecon_input_t none = {0u, 0u, 0u, 0, {0, 0, 0}, NULL};
    if (s == NULL) {
        return;
    }
    if (in == NULL) {
        in = &none;
    }
    memset(&s->out, 0, sizeof(s->out));
    s->n_cycles++;
    arbitrate(s);
    if (s->modexin) {
        initiate(s, in);
    }
    if (s->modex == GRO_MODE_SRPM || s->modex == GRO_MODE_SHM) {
        handover(s, in);
    }
    if (s->acadmd == GRO_MODE_SRPM && s->modex == 0u) { /* R29, R30 */
        if (in->sunprs) {
            s->aqtak++;
            if (s->aqtak > s->cfg.aqtal) {
                s->aqtbk = 0u;
            }
        } else {
            s->aqtak = 0u;
            s->aqtbk++;
            if (s->aqtbk > s->cfg.aqtbl) {
                s->req[GRO_MC_SRC_A] = (int32_t)GRO_MODE_SHM;
                s->recreq = 1u;
            }
        }
    }
    if (s->acadmd == GRO_MODE_SM && s->modex == 0u) { /* R31: the limit only while in SM */
        s->sbtimek++;
        if (s->sbtimek > s->cfg.sbtimel) {
            s->req[GRO_MC_SRC_A] = (int32_t)GRO_MODE_SRPM;
        }
    }
}
