/*
 * gro_gyro.h - GRO OBC IRU processing: GYROD (gyro data acquisition) and GYROCOMP (gyro data
 * compensation). Seed 000 Sec 5.2.1.1, 5.2.1.1.1, 5.2.1.1.2 (lines 2560-2782); digest C sec 2.1, 2.2.
 * Requirements: GRO-5.2.1.1-R1..R3, GRO-5.2.1.1.1-R1..R11, GRO-5.2.1.1.2-R1..R8.
 *
 * Interface (decision, see the report / docs/decisions.md "GRO OBC gyro"):
 *   - The bus (fsw/icd/gro.dbc IRU_A, IRU_B; D-048, digest I K1/K5) carries the six uint16 wrapping
 *     pulse counters NG_ij every 128 ms tick, plus the range (SENSTA), power and valid bits per gyro.
 *     The seed's "radians to counts" step (GRO-5.2.1.1.1-R4) is the IRU electronics and lives in the
 *     simulator (sim/devices/gro_iru.*); the OBC starts from the counts.
 *   - gro_gyro_sample() is called once per received IRU sample set (normally every 128 ms tick, i.e.
 *     2 sets per 256 ms cycle; up to GRO_GYRO_MAX_SAMPLES = 4, so a 64-ms IRU_FAST feed also fits:
 *     4 current sets + the last set of the previous cycle held in PNG = the seed's 5 sets, R2).
 *   - gro_gyrod() is called every 256 ms (R1) and consumes the buffered sets in order; TNG is
 *     path-independent, so 2 or 4 sets per cycle give the same TNG.
 *   - gro_gyrocomp() is called after gro_gyrod(), every 512 ms (NPM, NMM) or 256 ms (TMM, VCM), with
 *     ACSINT in milliseconds (Table 5-6); it converts to seconds internally (digest C sec 0).
 *
 * Indexing (0-based, seed order): axis i = 0 X (roll), 1 Y (pitch), 2 Z (yaw); channel j = 0 A, 1 B;
 * gyro k = 0..2 (= gyro 1..3). Bus channel IRU_CHn (n = 1..6) = ng[(n-1)/2][(n-1)%2]:
 * XA, XB, YA, YB, ZA, ZB. Table 5-1 channel -> gyro: XA 1, XB 3, YA 2, YB 3, ZA 1, ZB 2.
 *
 * Units: counts (NG, DNG, TNG, NGI, NGL, NGF, PNGF, CNF), rad/count (GSFH, GSFL), rad (THETC, WG,
 * THETA), rad/s (THETB, W), ms (ACSINT argument).
 *
 * Module shape (issue 12): gro_gyro_cfg_t (const GRO_GYRO_CFG_DEFAULT, gro_gyro_cfg_default,
 * gro_gyro_cfg_check, validated gro_gyro_load), caller-owned gro_gyro_state_t, gro_gyro_init (power-on)
 * and gro_gyro_request_init / _request_fltinit (re-initialisation at the next GYROD). GYROD and GYROCOMP
 * stay two steps because the seed runs them at different rates (256 ms; 256 or 512 ms by mode),
 * gro_gyro_sample buffers the bus sets between them.
 * All state lives in gro_gyro_state_t (caller owned); no statics, no heap, no I/O.
 */
#ifndef GRO_GYRO_H
#define GRO_GYRO_H

#include <stdint.h>

#include "gro_icd_scales.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_GYRO_AXES 3
#define GRO_GYRO_CHANNELS 2
#define GRO_GYRO_GYROS 3
#define GRO_GYRO_MAX_SAMPLES 4        /* sample sets buffered per GYROD cycle (64-ms feed = 4) */
#define GRO_IRU_COUNTER_MODULUS (1 << GRO_ICD_IRU_A_IRU_CH1_BITS) /* 65536: 16-bit pulse counters on the bus (D-048, K1) */

/* SENSTA, the IRU range status word per gyro (digest F sec 5.1 / digest I K2 polarity conflict).
 * The values are those of the bus bits IRU_LOW_G1..3 (1 = low), which follow Sec 5.2.1.1.2 and
 * SAFECON; App D's GYnHI/GYnLO mnemonics keep their meaning (high / low). Code never compares
 * SENSTA with a bare 0/1. */
#define GRO_SENSTA_HIGH 0u
#define GRO_SENSTA_LOW 1u

/* IGY_i channel selection (seed: 0 = A, 1 = B, -1 = axis data bad). */
#define GRO_IGY_A 0
#define GRO_IGY_B 1
#define GRO_IGY_BAD (-1)

/* Plausibility limits used by the validated load. */
#define GRO_GYRO_GSF_MAX 1.0e-3     /* rad/count, upper bound on a scale factor          */
#define GRO_GYRO_THETB_MAX 1.0e-3   /* rad/s, |THETB| bound (AIDR is ~1.7e-5 rad/s)      */
#define GRO_GYRO_GC_ELEM_MAX 1.5    /* |GC_ij| bound                                     */
#define GRO_GYRO_GC_DET_MIN 0.5     /* |det GC| lower bound (a calibrated rotation ~1)   */
#define GRO_GYRO_DC_TOL 1.0e-6      /* relative tolerance of GPB = (1-GPA)/2, GPBS = GPB^2 */

/* Return codes of the load / setter functions. */
#define GRO_GYRO_OK 0
#define GRO_GYRO_EINVAL (-1)

/* Data base constants (fixed table: const default, RAM copy in the state, validated load). */
typedef struct {
    double gsfh[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* GSFH_ij high-rate scale factor [rad/count] */
    double gsfl[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* GSFL_ij low-rate scale factor [rad/count]  */
    double gc[3][3];      /* GC_ij alignment, gyro sensor axes (col j) -> ACAD body (row i) [-] */
    double thetb[3];      /* THETB_i initial gyro rate bias, ACAD body axes [rad/s]           */
    double gpa;           /* GPA prefilter pole coefficient [-], 0 < GPA < 1                   */
    double gpb;           /* GPB = (1 - GPA)/2 [-] (unity DC gain)                             */
    double gpbs;          /* GPBS = GPB^2 [-]                                                  */
    int32_t ngs;          /* NGS counter wrap modulus [counts] (= GRO_IRU_COUNTER_MODULUS)     */
    int32_t nglc;         /* NGLC overflow test limit [counts]                                 */
    int32_t dng_max;      /* largest plausible |DNG| between two sample sets [counts]          */
    int8_t igy[GRO_GYRO_AXES]; /* IGY_i at init: GRO_IGY_A, GRO_IGY_B or GRO_IGY_BAD [-]      */
    uint8_t fltron;       /* FLTRON: 1 = prefilter runs, 0 = bypass (OFF branch each cycle) [-] */
} gro_gyro_cfg_t;

/* Default table. GSFH = 0.8", GSFL = 0.05" per count (Sec 1.2.1.2); GC = I; THETB = 0;
 * prefilter 0.1 Hz per stage, Tustin at T = 0.256 s without prewarp (digest C sec 2.1):
 * GPA = 0.85112379, GPB = 0.07443810, GPBS = 5.541031e-3; NGS = 65536, NGLC = 32768;
 * dng_max = 4608 (4 ticks at the 2 deg/s high-rate limit, 1152 counts per 128 ms); IGY = A, A, A;
 * FLTRON = 1. */
extern const gro_gyro_cfg_t GRO_GYRO_CFG_DEFAULT;

/* Copy GRO_GYRO_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_gyro_cfg_default(gro_gyro_cfg_t *cfg);

/* One IRU sample set as carried by IRU_A / IRU_B. */
typedef struct {
    uint16_t ng[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* NG_ij pulse counters [counts, mod 65536] */
    uint8_t low_range[GRO_GYRO_GYROS];             /* SENSTA per gyro k: GRO_SENSTA_HIGH / LOW  */
    uint8_t power[GRO_GYRO_GYROS];                 /* IRU_PWR_Gk: 1 = powered                   */
    uint8_t valid;                                 /* IRU_VALID: 1 = all three gyros powered    */
} gro_iru_sample_t;

typedef struct {
    gro_gyro_cfg_t cfg;                  /* RAM copy of the DBCs                          */
    gro_iru_sample_t buf[GRO_GYRO_MAX_SAMPLES]; /* sample sets of the current 256-ms cycle   */
    uint8_t nbuf;                           /* sets in buf, 0..GRO_GYRO_MAX_SAMPLES          */
    uint8_t sensta[GRO_GYRO_GYROS];         /* latest SENSTA per gyro                        */
    uint8_t gyrinit;                        /* GYRINIT request (from MODECON)                */
    uint8_t fltinit;                        /* FLTINIT one-shot preconditioning request      */
    uint8_t precond[GRO_GYRO_AXES];         /* per-axis preconditioning request (IGY change) */
    int8_t igy[GRO_GYRO_AXES];              /* IGY_i live channel selection                  */
    int32_t png[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* PNG_ij past counter value [counts]      */
    uint8_t png_valid[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* 0: next powered sample re-seeds  */
    int64_t tng[GRO_GYRO_AXES][GRO_GYRO_CHANNELS]; /* TNG_ij cumulative counter [counts]     */
    double ngi[GRO_GYRO_AXES];   /* NGI_i prefilter state (stage 1) [counts]                 */
    double ngl[GRO_GYRO_AXES];   /* NGL_i prefilter state (stage 2) [counts]                 */
    double ngf[GRO_GYRO_AXES];   /* NGF_i filtered counts [counts]                           */
    double pngf[GRO_GYRO_AXES];  /* PNGF_i past filtered counts [counts]                     */
    double thetb[3];             /* THETB_i gyro rate bias, ACAD axes [rad/s]                */
    double cnf[GRO_GYRO_AXES];   /* CNF_i filtered count change [counts]                     */
    double thetc[GRO_GYRO_AXES]; /* THETC_i gyro-axis angle increment [rad] (0 if axis bad)  */
    double wg[3];                /* WG_i uncompensated increment, ACAD axes [rad]            */
    double theta[3];             /* THETA_i compensated increment, ACAD axes [rad]           */
    double w[3];                 /* W_i compensated body rate, ACAD axes [rad/s]             */
    uint8_t axis_bad[GRO_GYRO_AXES];   /* 1 if IGY_i = -1 at the last GYROCOMP               */
    uint8_t axis_fresh[GRO_GYRO_AXES]; /* 1 if the prime channel counted in the last GYROD   */
    uint8_t rates_valid;               /* 1 after a GYROCOMP on valid input                  */
    /* telemetry counters (wrap) */
    uint32_t n_samples;        /* sample sets accepted                                      */
    uint32_t n_sample_overrun; /* sets beyond GRO_GYRO_MAX_SAMPLES (latest set overwrote)   */
    uint32_t n_iru_invalid;    /* sets with IRU_VALID = 0                                   */
    uint32_t n_bad_flags;      /* sets with a flag byte not 0/1 (rejected whole)             */
    uint32_t n_chan_unpowered; /* channel samples skipped because their gyro was off        */
    uint32_t n_wraps;          /* overflow corrections applied (R6)                          */
    uint32_t n_dng_implausible;/* |DNG| > dng_max after correction: not accumulated          */
    uint32_t n_range_change;   /* SENSTA changes seen per gyro                               */
    uint32_t n_gyrod;          /* GYROD cycles                                               */
    uint32_t n_gyrod_empty;    /* GYROD cycles with no new sample set                        */
    uint32_t n_prime_stale;    /* axis-cycles whose prime channel did not count              */
    uint32_t n_gyrocomp;       /* GYROCOMP cycles                                            */
    uint32_t n_bad_acsint;     /* GYROCOMP calls rejected for ACSINT not 256 or 512 ms       */
    uint32_t n_bad_output;     /* GYROCOMP results rejected as non-finite (state held)       */
    uint32_t n_rejected_loads; /* config loads / setter calls rejected                       */
} gro_gyro_state_t;

/* Validate a DBC table: every value finite, 0 < GSF <= GRO_GYRO_GSF_MAX, |GC_ij| <= 1.5 and
 * |det GC| >= 0.5, |THETB| <= GRO_GYRO_THETB_MAX, 0 < GPA < 1, GPB = (1-GPA)/2 and GPBS = GPB^2
 * within GRO_GYRO_DC_TOL (the unity-DC-gain and transient-free preconditioning conditions,
 * digest C sec 2.1 [DER]), NGS = 65536, 0 < dng_max < NGLC <= NGS - dng_max, IGY in {-1, 0, 1},
 * FLTRON in {0, 1}. Returns GRO_GYRO_OK or GRO_GYRO_EINVAL. Seed Sec 5.2.1.1.1/5.2.1.1.2 inputs. */
int gro_gyro_cfg_check(const gro_gyro_cfg_t *cfg);

/* Power-on: RAM DBCs = default, GYRINIT = 1, FLTINIT = 0, IGY and THETB from the table, outputs 0,
 * counters 0. Seed Sec 5.2.1.1.1; GRO-5.2.1.1.1-R3. */
void gro_gyro_init(gro_gyro_state_t *s);

/* Validated whole-table load into the RAM copy: rejected entirely (counted) on any error. The live
 * IGY and THETB are not changed by a load (they have their own setters); FLTRON takes effect at the
 * next GYROD. Returns GRO_GYRO_OK / GRO_GYRO_EINVAL. Design guide sec 7 (fixed tables). */
int gro_gyro_load(gro_gyro_state_t *s, const gro_gyro_cfg_t *cfg);

/* GYRINIT = 1 (MODECON, SM entry, Table 5-6): applied at the next GYROD. GRO-5.2.1.1.1-R3. */
void gro_gyro_request_init(gro_gyro_state_t *s);

/* FLTINIT = 1 (MODECON, SM/NPM/SRPM/SHM entry): the next GYROD runs the transient-free
 * preconditioning branch once on every good axis. GRO-5.2.1.1.1-R10. */
void gro_gyro_request_fltinit(gro_gyro_state_t *s);

/* FLTRON / FLTROFF ground command: 1 = prefilter runs, 0 = bypass. Returns GRO_GYRO_EINVAL for a
 * value other than 0/1. GRO-5.2.1.1.1-R9, -R10. */
int gro_gyro_set_prefilter(gro_gyro_state_t *s, uint8_t fltron);

/* IGY_i (ground XCHANA/XCHANB etc., SAFECON). axis 0..2, igy in {-1, 0, 1}. On a change between
 * two good channels the prefilter states, NGF and PNGF are shifted by the DC offset
 * TNG_new - TNG_old, so the filter continues without a transient (the filter is linear and the
 * shift is its exact steady state, digest C sec 2.1). On a change from -1 to a good channel the
 * axis is preconditioned at the next GYROD and PNGF = TNG_new, so the first CNF holds only counts
 * from after the switch. GRO-5.2.1.1.1-R8, -R9; GRO-5.2.1.1.2-R2. */
int gro_gyro_set_channel(gro_gyro_state_t *s, int axis, int igy);

/* THETB (ESTIMAT via KININT, or ground). Rejected (counted, state held) if any component is
 * non-finite or above GRO_GYRO_THETB_MAX. GRO-5.2.1.1.2-R6. */
int gro_gyro_set_bias(gro_gyro_state_t *s, const double thetb[3]);

/* Buffer one IRU sample set (one per bus tick). Flags other than 0/1 reject the set (counted);
 * SENSTA is latched per gyro (range changes counted). A set beyond GRO_GYRO_MAX_SAMPLES overwrites
 * the newest buffered set (TNG is path-independent as long as |DNG| stays below NGLC), counted.
 * GRO-5.2.1.1-R3, GRO-5.2.1.1.1-R2. */
void gro_gyro_sample(gro_gyro_state_t *s, const gro_iru_sample_t *smp);

/* GYROD, every 256 ms, before GYROCOMP. Seed Sec 5.2.1.1.1; GRO-5.2.1.1.1-R1..R3, R5..R11,
 * GRO-5.2.1.1-R1, -R2:
 *   GYRINIT: TNG = 0, NGI = NGL = PNGF = NGF = 0, every PNG re-seeded by the next sample (DNG = 0).
 *   per buffered set, per channel: skipped if its gyro is off (PNG re-seeded on power-on);
 *     DNG = NG - PNG; PNG = NG; if |DNG| > NGLC: DNG -= sign(DNG)*NGS;
 *     |DNG| > dng_max -> not accumulated (counted); else TNG += DNG.
 *   per axis with IGY != -1, j = IGY: FLTRON=1 and no preconditioning request -> filter ON
 *     NGT1 = TNG + GPA*NGI; NGT2 = NGT1 + NGI + GPA*NGL; NGI = NGT1; NGF = GPBS*(NGT2 + NGL);
 *     NGL = NGT2; otherwise OFF: NGF = TNG, NGI = TNG/(2 GPB), NGL = TNG/(2 GPBS). */
void gro_gyrod(gro_gyro_state_t *s);

/* GYROCOMP, after GYROD; acsint_ms = ACSINT from MODECON in ms, 256 or 512 (else rejected, counted,
 * outputs held). Seed Sec 5.2.1.1.2; GRO-5.2.1.1.2-R1..R8, GRO-5.2.1.1-R1:
 *   good axis: CNF = NGF - PNGF; PNGF = NGF; k = gyro of (i, IGY_i);
 *              THETC = (SENSTA_k == HIGH ? GSFH_ij : GSFL_ij) * CNF;
 *   bad axis (IGY = -1): THETC = 0, PNGF held, axis_bad = 1 (digest C sec 2.2 [REC]);
 *   WG = GC*THETC; THETA = WG - THETB*ACSINT_s; W = THETA/ACSINT_s. */
void gro_gyrocomp(gro_gyro_state_t *s, uint32_t acsint_ms);

/* Table 5-1: gyro index k (0..2) of axis i (0..2), channel j (0..1); -1 for a bad index. */
int gro_gyro_channel_gyro(int axis, int channel);

#ifdef __cplusplus
}
#endif

#endif /* GRO_GYRO_H */
