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
 *
 * Telemetry schedule (D-059, D-069 rates), next to Table 5-5 and in the same units: every periodic OBC
 * telemetry frame, or group of frames packed together, is a row with a period per ACAD mode (0 = not sent
 * in that mode) and an offset, F' RateGroupDriver style: row r is sent in frame k when its period P > 0
 * and k mod P == offset. Each row names the Table 5-5 row whose slot it is queued in (right after that
 * function, so a frame reports the function's result of the same minor frame; GRO_F_COUNT = after the
 * last row); rows with the same slot are queued in table order. The table is checked once at node init
 * (gro_tlm_row_check): every period and the offset a whole number of minor frames, offset < period, and
 * the slot's function due in every frame the row is (its Table 5-5 period divides the row's period and
 * offset in every mode the row is sent in). A row that fails is never sent and is counted.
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

#define GRO_SCHED_FRAME_MS 128u /* the minor frame [ms] */

/* Periodic telemetry rows, in queue order within a slot (gro.dbc OBC_TLM_*). */
enum gro_tlm {
    GRO_TLM_SUN = 0,  /* OBC_TLM_SUN, after FSSPROC */
    GRO_TLM_STAR,     /* OBC_TLM_STAR1, STAR2, after STARAVG (and its break-track commands) */
    GRO_TLM_RATE,     /* OBC_TLM_RATE, after GYROCOMP + KININT */
    GRO_TLM_ATT,      /* OBC_TLM_ATT, after KININT */
    GRO_TLM_SUPPORT,  /* OBC_TLM_POS, TDRE, TDRW, ORIENT, OCCULT, after OCCULT */
    GRO_TLM_ATTEST,   /* OBC_TLM_AEST, ASIG, BSIG, THETB, ARES, after ATTEST */
    GRO_TLM_LOS,      /* OBC_TLM_LOS, after STARDAT */
    GRO_TLM_AERR,     /* OBC_TLM_AERR, after ATTERR */
    GRO_TLM_FIELD,    /* OBC_TLM_FIELD, in MAGCON's slot (the MAGPROC result MAGCON would use) */
    GRO_TLM_WHEEL,    /* OBC_TLM_WHEEL, in MAGCON's slot (the TACPRO result WHECON would use) */
    GRO_TLM_HK,       /* OBC_TLM_EXEC, GYRO, ERR1, ERR2, OBC_CMD_COUNT, at the end of the frame */
    GRO_TLM_MODE,     /* OBC_TLM_MODE, after MODECON (every MODECON cycle: a mode held 256 ms is seen) */
    GRO_TLM_COUNT
};

typedef struct {
    const char *name;        /* the frames, as gro.dbc names them */
    enum gro_func slot;      /* queued right after this Table 5-5 row; GRO_F_COUNT = after the last row */
    uint32_t offset_ms;      /* phase [ms]: sent in frame k when k mod period == offset */
    uint32_t period_ms[GRO_MODE_MAX + 1]; /* per ACAD mode 0 (pre-init) .. 7 [ms]; 0 = not sent there */
} gro_tlm_row_t;

typedef enum {
    GRO_TLM_ROW_OK = 0,
    GRO_TLM_ROW_NULL = 1,
    GRO_TLM_ROW_SLOT = 2,     /* slot not a Table 5-5 row nor GRO_F_COUNT */
    GRO_TLM_ROW_FRAMES = 3,   /* a period or the offset not a whole number of minor frames */
    GRO_TLM_ROW_OFFSET = 4,   /* offset >= period in a mode the row is sent in */
    GRO_TLM_ROW_PRODUCER = 5, /* the slot's function is not due in every frame the row is */
    GRO_TLM_ROW_NEVER = 6     /* period 0 in every mode */
} gro_tlm_row_status_t;

/* Row t of the shipped telemetry schedule, NULL for out of range. */
const gro_tlm_row_t *gro_tlm_row(enum gro_tlm t);

/* The init-time check of one row (see above). */
gro_tlm_row_status_t gro_tlm_row_check(const gro_tlm_row_t *row);

/* Period of the row in minor frames in ACAD mode `mode` (0 = not sent, or mode out of range). */
uint32_t gro_tlm_period(const gro_tlm_row_t *row, uint8_t mode);

/* 1 if the row is sent in minor frame `frame` in mode `mode`. */
int gro_tlm_due(const gro_tlm_row_t *row, uint8_t mode, uint32_t frame);

#ifdef __cplusplus
}
#endif

#endif /* GRO_SCHED_H */
