/*
 * gro_staravg.h - GRO OBC star data averaging, STARAVG (seed Sec 5.2.1.6, L3221-3334; digest C
 * sec 2.7, sec 5 T-STARAVG-1..8, sec 6 item 6, sec 7).
 * Requirements: GRO-5.2.1.6-R1..R9.
 *
 * Every 256 ms in SM and NPM, before ATTEST (R1; the scheduler's job: GRO_STARAVG_PERIOD_MS),
 * for each FHST i = 0, 1 independently:
 *   CBT_i = 0 (one-cycle pulse, decision)
 *   if TFSCAN_i == 0:                                                                        (R2)
 *     H, V = FHSTn_H, FHSTn_V [counts]; PRS = FHSTn_STAR; FHT_i = TEMP; FHM_i = MAG
 *     if STRAVG_i == 0: TSPRS_ij, TSH_ij, TSV_ij = PRS, H, V for j = 1..3; STRAVG_i = 1       (R3)
 *     if PRS and TSPRS_i1..3 all 1:                                                          (R4)
 *       FHHA_i = (H + TSH_i1 + TSH_i2 + TSH_i3)/4
 *       FHVA_i = (V + TSV_i1 + TSV_i2 + TSV_i3)/4  (the seed prints TSH_i3: OCR, digest C sec 7)
 *       IVASD_i = 1
 *     else IVASD_i = 0 (FHHA, FHVA hold)
 *     if IVASD_i and any of the 8 |average - sample| > STLIM: IVASD_i = 0 (strict >)         (R5)
 *     shift: j = 3 <- 2 <- 1 <- current                                                      (R6)
 *   else:                                                                                    (R7, R8)
 *     ISTCNT_i += 1; if ISTCNT_i >= IBKTK: CBT_i = 1, ISTCNT_i = 0
 *     IVASD_i = 0; STRAVG_i = 0
 *   outputs CBT, FHHA, FHVA, FHM, FHT, IVASD; state ISTCNT, STRAVG, TSH, TSV, TSPRS          (R9)
 *
 * Decisions (digest C sec 6 item 6): STLIM default 10 counts (70 arcsec, ~8 sigma of the spread of
 * a 4-sample mean for the 10 arcsec tracker noise); IBKTK default 48 cycles (12.288 s: one full
 * 10 s TFOV raster, D-054, plus margin); ISTCNT = 0 at power-up; CBT is a one-cycle pulse;
 * FHHA/FHVA hold when IVASD = 0; ">=" IBKTK so a smaller IBKTK loaded mid-count fires next cycle
 * instead of after a counter wrap; a gap in the 256-ms cycle number (cycle != previous + 1) clears
 * STRAVG, so the history is re-seeded (digest C sec 2.7 [REC]).
 *
 * Inputs are the raw FHSTn register values (gro.dbc frames 0x110/0x111): H, V 12-bit signed KST
 * counts (|.| <= 2047), MAG 0.01 mag, TEMP degC, STAR (presence, valid in track).
 * Fault handling: |H| or |V| > 2047 -> the sample is stored with PRS = 0 (n_bad_input), so it is
 * never averaged; an invalid TFSCAN value (not 0/1) or FHST index is refused by the setter and
 * counted; a configuration that fails gro_staravg_cfg_check is not loaded (n_load_rejected).
 *
 * All state lives in gro_staravg_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef GRO_STARAVG_H
#define GRO_STARAVG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_STARAVG_UNITS 2
#define GRO_STARAVG_HIST 3
#define GRO_STARAVG_PERIOD_MS 256u     /* R1: 256 ms = 2 bus ticks of 128 ms */
#define GRO_STARAVG_MAX_COUNT 2047     /* 12-bit signed H, V */
#define GRO_STARAVG_STLIM_DEFAULT 10.0 /* [counts] */
#define GRO_STARAVG_IBKTK_DEFAULT 48u  /* [cycles of 256 ms] */
#define GRO_STARAVG_IBKTK_MAX 65535u

typedef enum {
    GRO_STARAVG_CFG_OK = 0,
    GRO_STARAVG_CFG_NULL = 1,
    GRO_STARAVG_CFG_STLIM = 2, /* STLIM not finite or outside [0, 4094] */
    GRO_STARAVG_CFG_IBKTK = 3  /* IBKTK outside 1..65535 */
} gro_staravg_cfg_status_t;

typedef struct {
    double stlim;   /* STLIM [counts] */
    uint32_t ibktk; /* IBKTK [cycles] */
} gro_staravg_cfg_t;

/* One FHSTn frame (the fields STARAVG uses). */
typedef struct {
    int16_t h;    /* FHSTn_H, SCU [counts] */
    int16_t v;    /* FHSTn_V, SCV [counts] */
    int16_t mag;  /* FHSTn_MAG, SCM [0.01 mag] */
    int8_t temp;  /* FHSTn_TEMP, STT [degC] */
    uint8_t star; /* FHSTn_STAR, SCPRS: nonzero = present */
} gro_staravg_input_t;

/* Per-FHST state and outputs. */
typedef struct {
    int16_t tsh[GRO_STARAVG_HIST];   /* TSH_ij, j = 1..3 -> [0..2], [2] oldest [counts] */
    int16_t tsv[GRO_STARAVG_HIST];   /* TSV_ij [counts] */
    uint8_t tsprs[GRO_STARAVG_HIST]; /* TSPRS_ij [-] */
    uint8_t stravg;  /* STRAVG_i [-] */
    uint8_t tfscan;  /* TFSCAN_i [-] (set by MODECON / ground via gro_staravg_set_tfscan) */
    uint8_t ivasd;   /* IVASD_i output [-] */
    uint8_t cbt;     /* CBT(i) output, one-cycle pulse [-] */
    uint32_t istcnt; /* ISTCNT_i [cycles] */
    double fhha;     /* FHHA_i output [counts] */
    double fhva;     /* FHVA_i output [counts] */
    int16_t fhm;     /* FHM_i output [0.01 mag] */
    int8_t fht;      /* FHT_i output [degC] */
    uint8_t have_cycle;  /* 1 once last_cycle is set */
    uint32_t last_cycle; /* cycle number of the previous call */
    uint32_t n_cycles;      /* telemetry: calls */
    uint32_t n_valid;       /* telemetry: cycles with IVASD = 1 */
    uint32_t n_stlim;       /* telemetry: averages rejected by STLIM (R5) */
    uint32_t n_bad_input;   /* telemetry: samples with |H| or |V| > 2047 */
    uint32_t n_gaps;        /* telemetry: cycle-number gaps that cleared STRAVG */
    uint32_t n_break_track; /* telemetry: CBT pulses */
} gro_staravg_unit_t;

typedef struct {
    gro_staravg_cfg_t cfg;
    gro_staravg_unit_t u[GRO_STARAVG_UNITS]; /* FHST 1, 2 */
    uint32_t n_bad_input;     /* telemetry: NULL input or bad index / TFSCAN value to a setter */
    uint32_t n_load_ok;       /* telemetry */
    uint32_t n_load_rejected; /* telemetry */
} gro_staravg_state_t;

void gro_staravg_cfg_default(gro_staravg_cfg_t *cfg);
gro_staravg_cfg_status_t gro_staravg_cfg_check(const gro_staravg_cfg_t *cfg);

/* Power-on: default DBCs, STRAVG = TFSCAN = ISTCNT = 0, history and outputs 0. */
void gro_staravg_init(gro_staravg_state_t *s);

/* Validated load (the active set is unchanged on failure). */
gro_staravg_cfg_status_t gro_staravg_load(gro_staravg_state_t *s, const gro_staravg_cfg_t *cand);

/* TFSCAN_i = value (0/1), i = 0/1. Returns 0 on success, -1 (counted) on a bad index or value. */
int gro_staravg_set_tfscan(gro_staravg_state_t *s, unsigned i, unsigned value);

/* Mode entry (App. D Table 5-6: SM, NPM, SRPM, SHM): ISTCNT_i = 0, STRAVG_i = 0 for both units.
 * TFSCAN is set separately (gro_staravg_set_tfscan; 1 on SRPM/SHM entry). */
void gro_staravg_mode_entry(gro_staravg_state_t *s);

/* One 256-ms cycle for both FHSTs: in[0] = FHST1 frame, in[1] = FHST2 frame; cycle = the 256-ms
 * cycle number (consecutive calls differ by 1). GRO-5.2.1.6-R1..R9. */
void gro_staravg_step(gro_staravg_state_t *s, const gro_staravg_input_t in[GRO_STARAVG_UNITS], uint32_t cycle);

#ifdef __cplusplus
}
#endif

#endif /* GRO_STARAVG_H */
