/* gro_sched.c - seed Table 5-5 and the OBC telemetry schedule as const tables (see gro_sched.h). */
#include "gro_sched.h"

#include <stddef.h>

/* Periods in 128 ms frames, columns = modes 1 SM, 2 NPM, 3 NMM, 4 SRPM, 5 SHM, 6 TMM, 7 VCM.
 * Values: Table 5-5 seconds / 0.128 (0.256 -> 2, 0.512 -> 4, 2.048 -> 16, 32.768 -> 256,
 * 65.536 -> 512, 0.128 -> 1). */
static const uint16_t k_period[GRO_F_COUNT][GRO_MODE_MAX] = {
    /* MODECON */ {2, 2, 2, 2, 2, 2, 2},
    /* GYRODAT */ {2, 2, 2, 2, 2, 2, 2},
    /* FSSPROC */ {256, 256, 0, 256, 256, 0, 0},
    /* MAGPROC */ {4, 4, 0, 4, 4, 0, 0},
    /* MOMCOMP */ {2, 2, 2, 2, 2, 2, 2},
    /* STARAVG */ {2, 2, 0, 2, 2, 0, 0},
    /* KININT  */ {4, 4, 4, 4, 4, 2, 2},
    /* EPHEM   */ {16, 16, 16, 16, 16, 16, 16},
    /* ORIENT  */ {16, 16, 16, 16, 16, 16, 16},
    /* OCCULT  */ {16, 16, 16, 16, 16, 16, 16},
    /* ATTEST  */ {256, 256, 0, 256, 256, 0, 0},
    /* STARDAT */ {256, 256, 0, 256, 256, 0, 0},
    /* THRUSTR */ {0, 0, 0, 0, 0, 2, 2},
    /* ATTERR  */ {4, 4, 4, 4, 4, 2, 2},
    /* HLTCON  */ {0, 0, 0, 0, 0, 0, 2},
    /* LLTCON  */ {0, 0, 0, 0, 0, 2, 2},
    /* MAGCON  */ {4, 4, 0, 4, 4, 0, 0},
    /* ANTCON  */ {1, 1, 1, 1, 1, 1, 1},
    /* WHECON  */ {4, 4, 4, 4, 4, 0, 0},
    /* SAFECON */ {0, 4, 4, 512, 512, 2, 2},
};

static const char *const k_name[GRO_F_COUNT] = {
    "MODECON", "GYRODAT", "FSSPROC", "MAGPROC", "MOMCOMP", "STARAVG", "KININT",
    "EPHEM",   "ORIENT",  "OCCULT",  "ATTEST",  "STARDAT", "THRUSTR", "ATTERR",
    "HLTCON",  "LLTCON",  "MAGCON",  "ANTCON",  "WHECON",  "SAFECON",
};

uint16_t gro_sched_period(enum gro_func f, uint8_t mode)
{
    const int fi = (int)f;
    if (fi < 0 || fi >= (int)GRO_F_COUNT) {
        return 0u;
    }
    if (mode == 0u) {
        return (f == GRO_F_MODECON) ? 2u : 0u;
    }
    if (mode > GRO_MODE_MAX) {
        return 0u;
    }
    return k_period[fi][mode - 1u];
}

int gro_sched_due(enum gro_func f, uint8_t mode, uint32_t frame)
{
    const uint16_t p = gro_sched_period(f, mode);
    return (p != 0u) && ((frame % (uint32_t)p) == 0u);
}

const char *gro_sched_name(enum gro_func f)
{
    const int fi = (int)f;
    if (fi < 0 || fi >= (int)GRO_F_COUNT) {
        return "?";
    }
    return k_name[fi];
}

/* The telemetry schedule (D-059, D-069): periods in ms per ACAD mode 0 (pre-init) .. 7 (SM, NPM, NMM,
 * SRPM, SHM, TMM, VCM); 0 = not sent. A frame that reports one function is sent each time that function
 * runs (its Table 5-5 periods); AERR every 2.048 s at phase 12 frames (1.536 s) once ATTERR runs,
 * housekeeping every 2.048 s at phase 8 frames (1.024 s) in every mode, mode 0 included (D-059). Row order
 * = queue order inside a slot. */
static const gro_tlm_row_t k_tlm[GRO_TLM_COUNT] = {
    /* name                                   slot           offset  mode 0    1      2      3      4      5      6      7 */
    {"SUN",                                   GRO_F_FSSPROC, 0u,    {0u, 32768u, 32768u, 0u, 32768u, 32768u, 0u, 0u}},
    {"STAR1, STAR2",                          GRO_F_STARAVG, 0u,    {0u, 256u, 256u, 0u, 256u, 256u, 0u, 0u}},
    {"RATE",                                  GRO_F_KININT,  0u,    {0u, 512u, 512u, 512u, 512u, 512u, 256u, 256u}},
    {"ATT",                                   GRO_F_KININT,  0u,    {0u, 512u, 512u, 512u, 512u, 512u, 256u, 256u}},
    {"POS, TDRE, TDRW, ORIENT, OCCULT",       GRO_F_OCCULT,  0u,    {0u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u}},
    {"AEST, ASIG, BSIG, THETB, ARES",         GRO_F_ATTEST,  0u,    {0u, 32768u, 32768u, 0u, 32768u, 32768u, 0u, 0u}},
    {"LOS",                                   GRO_F_STARDAT, 0u,    {0u, 32768u, 32768u, 0u, 32768u, 32768u, 0u, 0u}},
    {"AERR",                                  GRO_F_ATTERR,  1536u, {0u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u}},
    {"FIELD",                                 GRO_F_MAGCON,  0u,    {0u, 512u, 512u, 0u, 512u, 512u, 0u, 0u}},
    {"WHEEL",                                 GRO_F_MAGCON,  0u,    {0u, 512u, 512u, 0u, 512u, 512u, 0u, 0u}},
    {"EXEC, GYRO, ERR1, ERR2, CMD_COUNT",     GRO_F_COUNT,   1024u, {2048u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u, 2048u}},
    {"MODE",                                  GRO_F_MODECON, 0u,    {256u, 256u, 256u, 256u, 256u, 256u, 256u, 256u}},
};

const gro_tlm_row_t *gro_tlm_row(enum gro_tlm t)
{
    const int ti = (int)t;
    if (ti < 0 || ti >= (int)GRO_TLM_COUNT) {
        return NULL;
    }
    return &k_tlm[ti];
}

gro_tlm_row_status_t gro_tlm_row_check(const gro_tlm_row_t *row)
{
    uint32_t offset;
    int sent = 0;
    unsigned m;
    if (row == NULL) {
        return GRO_TLM_ROW_NULL;
    }
    if ((int)row->slot < 0 || (int)row->slot > (int)GRO_F_COUNT) {
        return GRO_TLM_ROW_SLOT;
    }
    if ((row->offset_ms % GRO_SCHED_FRAME_MS) != 0u) {
        return GRO_TLM_ROW_FRAMES;
    }
    offset = row->offset_ms / GRO_SCHED_FRAME_MS;
    for (m = 0u; m <= (unsigned)GRO_MODE_MAX; ++m) {
        const uint32_t pms = row->period_ms[m];
        uint32_t p;
        if (pms == 0u) {
            continue;
        }
        sent = 1;
        if ((pms % GRO_SCHED_FRAME_MS) != 0u) {
            return GRO_TLM_ROW_FRAMES;
        }
        p = pms / GRO_SCHED_FRAME_MS;
        if (offset >= p) {
            return GRO_TLM_ROW_OFFSET;
        }
        if (row->slot != GRO_F_COUNT) {
            /* the reporting frame never goes out in a frame its function did not run in */
            const uint32_t fp = gro_sched_period(row->slot, (uint8_t)m);
            if (fp == 0u || (p % fp) != 0u || (offset % fp) != 0u) {
                return GRO_TLM_ROW_PRODUCER;
            }
        }
    }
    return sent ? GRO_TLM_ROW_OK : GRO_TLM_ROW_NEVER;
}

uint32_t gro_tlm_period(const gro_tlm_row_t *row, uint8_t mode)
{
    if (row == NULL || mode > GRO_MODE_MAX) {
        return 0u;
    }
    return row->period_ms[mode] / GRO_SCHED_FRAME_MS;
}

int gro_tlm_due(const gro_tlm_row_t *row, uint8_t mode, uint32_t frame)
{
    const uint32_t p = gro_tlm_period(row, mode);
    return (p != 0u) && ((frame % p) == row->offset_ms / GRO_SCHED_FRAME_MS);
}
