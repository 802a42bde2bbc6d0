/* gro_sched.c - seed Table 5-5 as a const table (see gro_sched.h). */
#include "gro_sched.h"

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
