/*
 * gro_tacpro.h - GRO OBC wheel tachometer processing (TACPRO). Seed 000 Sec 5.2.1.4 (lines
 * 3072-3133); digest C sec 2.5, 5 (T-TACH-*), 6 item 4, 7; digest I K10; decisions D-048, D-057.
 * Requirements: GRO-5.2.1.4-R1..R8.
 *
 * Interface (decision): the bus frame TACH (fsw/icd/gro.dbc) carries each wheel's 12-bit up/down
 * counter WHL_i (0..4095, modulo 4096, 60 counts per wheel revolution) every 256 ms. The seed's
 * "radians to counts" step (R3: CONRW = KWS*0.256/I_rw, WHL = WHL/CONRW) is the tach electronics and
 * lives in the simulator (sim/devices/gro_tach.*); the OBC starts from the counts. R3 then survives as
 * a consistency condition on KWS: CONRW = 2*pi/60 rad/count, i.e.
 *   KWS = I_rw * (2*pi/60) / 0.256 s
 *       = 0.848035 kg m^2 * 0.10471976 / 0.256 = 0.34689851 N m s per count (per 256 ms)
 *       = 0.25585921 ft lbf s per count (0.848035 kg m^2 = 0.6254785 slug ft^2, the seed's I_rw).
 *
 * gro_tacpro_step() is called every 256 ms (R1), before WHECON and MAGCON, with the newest TACH frame.
 *   MINIT = 1: OWHL_i = WHL_i, MINIT = 0 (so NW = 0, HW = 0 on that cycle) (R2)
 *   NW_i = WHL_i - OWHL_i (R4)
 *   if |NW_i| > 2047: NW_i = NW_i - 4096*sign(NW_i) (R5; the printed sign(WHL_i) is wrong for the
 *                     unsigned register: 4000 -> 100 would give -7996; digest C sec 2.5, sec 7)
 *   HW_i = KWS_i*NW_i (R6) [ft lbf s]; also hw_nms_i = KWS_SI_i*NW_i [N m s]
 *   OWHL_i = WHL_i (R7)
 * Bad input: a count > 4095, a missing (stale) frame or |NW| > nw_max after the rollover correction
 * hold HW_i, are counted, and re-seed OWHL_i from the next good count (a 512-ms gap could alias).
 *
 * Module shape (issue 12): gro_tacpro_cfg_t (const GRO_TACPRO_CFG_DEFAULT, gro_tacpro_cfg_default,
 * gro_tacpro_cfg_check, validated gro_tacpro_load), caller-owned gro_tacpro_state_t, gro_tacpro_init /
 * gro_tacpro_request_init (MINIT), one gro_tacpro_step per 256-ms cycle.
 * Wheel i = 0..3 (wheel 1..4). All state lives in gro_tacpro_state_t; no statics, heap or I/O.
 */
#ifndef GRO_TACPRO_H
#define GRO_TACPRO_H

#include <stdint.h>

#include "gro_icd_scales.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_TACH_WHEELS 4
#define GRO_TACH_MODULUS (1 << GRO_ICD_TACH_TACH1_COUNT_BITS) /* 4096: "total range of the tachometer register plus 1" */
#define GRO_TACH_NW_LIMIT 2047  /* rollover test limit [counts per 256 ms]          */
#define GRO_FTLBFS_TO_NMS 1.3558179483314004 /* 1 ft lbf s in N m s (0.3048 m * 4.4482216152605 N) */
#define GRO_KWS_MAX 10.0        /* ft lbf s per count, load plausibility bound      */

#define GRO_TACPRO_OK 0
#define GRO_TACPRO_EINVAL (-1)

typedef struct {
    double kws[GRO_TACH_WHEELS]; /* KWS_i [ft lbf s per count per 256 ms], default 0.25585921 */
    int32_t nw_max;              /* largest plausible |NW| [counts per 256 ms], default 1600
                                    (6000 rpm = 1536 counts per 256 ms, Sec 1.2.1.7)             */
} gro_tacpro_cfg_t;

extern const gro_tacpro_cfg_t GRO_TACPRO_CFG_DEFAULT;

/* Copy GRO_TACPRO_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_tacpro_cfg_default(gro_tacpro_cfg_t *cfg);

/* One TACH frame. */
typedef struct {
    uint16_t count[GRO_TACH_WHEELS]; /* TACHn_COUNT, 0..4095 */
    uint8_t rw_on[GRO_TACH_WHEELS];  /* TACHn_RWON (telemetry only: the tach counts while unpowered) */
    uint8_t fresh;                   /* 1 if the frame arrived since the last cycle */
} gro_tach_input_t;

typedef struct {
    gro_tacpro_cfg_t cfg;          /* RAM copy of the DBCs                    */
    uint8_t minit;                    /* MINIT (from MODECON)                    */
    uint16_t owhl[GRO_TACH_WHEELS];   /* OWHL_i [counts]                         */
    uint8_t owhl_valid[GRO_TACH_WHEELS];
    int32_t nw[GRO_TACH_WHEELS];      /* NW_i [counts per 256 ms]                */
    double hw[GRO_TACH_WHEELS];       /* HW_i [ft lbf s]                         */
    double hw_nms[GRO_TACH_WHEELS];   /* HW_i in SI [N m s]                      */
    uint8_t hw_valid[GRO_TACH_WHEELS];/* 1 if HW_i was computed this cycle       */
    uint32_t n_cycles;
    uint32_t n_stale;                 /* cycles without a fresh frame            */
    uint32_t n_bad_count;             /* counts > 4095                           */
    uint32_t n_rollover;              /* rollover corrections (R5)               */
    uint32_t n_implausible;           /* |NW| > nw_max                           */
    uint32_t n_wheel_off;             /* wheel-cycles with RWON = 0 (processed)  */
    uint32_t n_rejected_loads;
} gro_tacpro_state_t;

/* KWS_i > 0, finite, <= GRO_KWS_MAX; 0 < nw_max <= 2047. Returns GRO_TACPRO_OK / _EINVAL. */
int gro_tacpro_cfg_check(const gro_tacpro_cfg_t *cfg);

/* Power-on: default DBCs, MINIT = 1, outputs 0, counters 0. GRO-5.2.1.4-R2. */
void gro_tacpro_init(gro_tacpro_state_t *s);

/* Validated whole-table load; rejected entirely (counted) on any error. */
int gro_tacpro_load(gro_tacpro_state_t *s, const gro_tacpro_cfg_t *cfg);

/* MINIT = 1 (MODECON / MOMINIT on SM entry, Table 5-6). GRO-5.2.1.4-R2. */
void gro_tacpro_request_init(gro_tacpro_state_t *s);

/* One 256-ms TACPRO cycle. GRO-5.2.1.4-R1, R2, R4..R8. */
void gro_tacpro_step(gro_tacpro_state_t *s, const gro_tach_input_t *in);

/* The rollover-corrected difference of R4/R5 for two register values (pure; counts need not be
 * reduced: any int32 pair). GRO-5.2.1.4-R4, -R5. */
int32_t gro_tach_nw(int32_t whl, int32_t owhl);

#ifdef __cplusplus
}
#endif

#endif /* GRO_TACPRO_H */
