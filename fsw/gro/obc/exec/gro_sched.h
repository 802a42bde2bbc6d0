/*
 * gro_sched.h - GRO OBC executive schedule: seed Table 5-5 (digest F sec 2.2).
 *
 * Table 5-5 gives, per ACAD mode 1..7, the period of every OBC function (blank = not executed).
 * The executive's minor frame is the 128 ms bus tick (ANTCON's rate, Table 5-5 note 2); every
 * period is a whole number of minor frames: 0.256 s = 2, 0.512 s = 4, 2.048 s = 16, 32.768 s = 256,
 * 65.536 s = 512. Row order is execution order inside a frame (Table 5-5 note 4).
 *
 * Phase: a function with period P frames runs on the frames k with k mod P == 0 (k counts from the
 * node's first STEP), so every function that runs in a frame runs in table order after the faster
 * ones it depends on (D-058).
 *
 * Mode 0 (before the first MODECON cycle) runs MODECON only.
 */
#ifndef GRO_SCHED_H
#define GRO_SCHED_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum gro_func {
    GRO_F_MODECON = 0,
    GRO_F_GYRODAT,
    GRO_F_FSSPROC,
    GRO_F_MAGPROC,
    GRO_F_MOMCOMP, /* TACPRO (digest C sec 0: Table 5-5 lists wheel-tach processing as MOMCOMP) */
    GRO_F_STARAVG,
    GRO_F_KININT,
    GRO_F_EPHEM,
    GRO_F_ORIENT,
    GRO_F_OCCULT,
    GRO_F_ATTEST,
    GRO_F_STARDAT,
    GRO_F_THRUSTR,
    GRO_F_ATTERR,
    GRO_F_HLTCON,
    GRO_F_LLTCON,
    GRO_F_MAGCON,
    GRO_F_ANTCON,
    GRO_F_WHECON,
    GRO_F_SAFECON,
    GRO_F_COUNT
};

#define GRO_MODE_MAX 7 /* ACAD modes 1..7 (mode 0 = pre-init) */

/* Period in 128 ms minor frames of function f in ACAD mode `mode` (0 = not executed there, or
 * mode/function out of range). */
uint16_t gro_sched_period(enum gro_func f, uint8_t mode);

/* 1 if function f runs in minor frame `frame` in mode `mode`. */
int gro_sched_due(enum gro_func f, uint8_t mode, uint32_t frame);

/* Short upper-case name as in the seed ("GYRODAT"), "?" for out of range. */
const char *gro_sched_name(enum gro_func f);

#ifdef __cplusplus
}
#endif

#endif /* GRO_SCHED_H */
