/*
 * gro_magproc.h - GRO OBC magnetometer data processing (MAGPROC). Seed 000 Sec 5.2.1.5, Table 5-2
 * (lines 3135-3219); digest C sec 2.6, 5 (T-MAG-*), 6 item 5, 7; digest I K11, K13; decision D-048.
 * Requirements: GRO-5.2.1.5-R1..R6.
 *
 * Interface (decision): the bus gives TAM counts (frames TAM1, TAM2: int16 holding 13-bit signed
 * counts, -3.315e-8 T = -3.315e-4 G per count) and the measured torquer dipoles of the active TDE side
 * (frame MTA_DPM: int16 counts of 0.97821 A m^2, side bit 0 = A, 1 = B). The seed's tesla and A m^2
 * inputs are recovered with the bus LSBs (tam_lsb_t, dpm_lsb_am2), and the seed equations are then
 * applied literally:
 *   s = SELMAG (1 = TAM1, 2 = TAM2)                               (R2)
 *   B0_G = B0*KMS  (a local: the DBC B0 is never overwritten)     (R3; digest C sec 7 "in place")
 *   B_j  = TTOG*TAM_{s,j} - B0_G,  TAM_{s,j} = tam_lsb_t*count     (R3) [G]
 *   MD_i = XTDE_i*DPM(MAGFIG, i) - M0, DPM = dpm_lsb_am2*count     (R4) [counts]
 *   BE   = B + KB*MD + BB                                          (R5) [G]
 * KMS must equal TTOG*tam_lsb_t (B0 is in bus counts; K11 sets KMS := -3.315e-4 G/count); the load
 * rejects a table where it does not. KB and BB are added as printed (digest C sec 2.6 [CONFLICT]):
 * the true torquer coupling is -KB and the true residual bias is -BB.
 * MAGFIG: 0 = TDE side A, 1 = side B (App D and the DPM_TDE_SIDE bit; Table 5-2 prints 1/2).
 * The frame carries one side only; the state keeps the latest dipoles of each side.
 *
 * gro_magproc_step() runs every 512 ms (R1), before MAGCON and STARDAT.
 * Bad input (selected TAM stale, off, saturated or beyond +-4095 counts): BE held, be_valid = 0,
 * counted. DPM of the selected side not fresh this cycle: the held dipoles are used, counted.
 * Module shape (issue 12): gro_magproc_cfg_t (const GRO_MAGPROC_CFG_DEFAULT, gro_magproc_cfg_default,
 * gro_magproc_cfg_check, validated gro_magproc_load), caller-owned gro_magproc_state_t, gro_magproc_init,
 * one gro_magproc_step per 512-ms cycle.
 * All state lives in gro_magproc_state_t; no statics, heap or I/O.
 */
#ifndef GRO_MAGPROC_H
#define GRO_MAGPROC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_TAM_UNITS 2
#define GRO_TDE_SIDES 2
#define GRO_TAM_MAX_COUNT 4095  /* 13-bit signed register (K11) */
#define GRO_DPM_MAX_COUNT 2047  /* +-2047 counts (K13)          */
#define GRO_MAGFIG_A 0u
#define GRO_MAGFIG_B 1u
#define GRO_SELMAG_TAM1 1u
#define GRO_SELMAG_TAM2 2u
#define GRO_MAG_KB_MAX 1.0e-2   /* |KB_ij| bound [G/count]     */
#define GRO_MAG_BB_MAX 1.0      /* |BB_i| bound [G]            */
#define GRO_MAG_KMS_TOL 1.0e-6  /* relative KMS vs TTOG*LSB    */

#define GRO_MAGPROC_OK 0
#define GRO_MAGPROC_EINVAL (-1)

typedef struct {
    double kms;          /* KMS magnetometer scale [G/count], -3.315e-4 (K11)              */
    double ttog;         /* TTOG [G/T], 1e4                                                */
    double tam_lsb_t;    /* bus TAM LSB [T/count], -3.315e-8 (gro.dbc)                     */
    int32_t b0;          /* B0 zero offset [counts], 0                                     */
    double kb[3][3];     /* KB torquer -> magnetometer [G/count], Table 5-2, row = field axis */
    double xtde[3];      /* XTDE_i [count/(A m^2)], 1.02228                                */
    double dpm_lsb_am2;  /* bus DPM LSB [A m^2/count], 1/1.02228 (gro.dbc prints 0.97821)  */
    int32_t m0;          /* M0 dipole zero offset [counts], 0                              */
    double bb[3];        /* BB non-torquer bias [G], 0                                     */
    uint8_t selmag;      /* SELMAG 1 = TAM1, 2 = TAM2 [-]                                  */
    uint8_t magfig;      /* MAGFIG 0 = TDE A, 1 = TDE B [-]                                */
} gro_magproc_cfg_t;

extern const gro_magproc_cfg_t GRO_MAGPROC_CFG_DEFAULT;

/* Copy GRO_MAGPROC_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_magproc_cfg_default(gro_magproc_cfg_t *cfg);

/* Inputs of one 512-ms cycle. */
typedef struct {
    int16_t tam[GRO_TAM_UNITS][3];    /* TAMn_X/Y/Z [counts]            */
    uint8_t tam_on[GRO_TAM_UNITS];    /* TAMn_ON                        */
    uint8_t tam_sat[GRO_TAM_UNITS][3];/* TAMn_SAT_X/Y/Z                 */
    uint8_t tam_fresh[GRO_TAM_UNITS]; /* frame arrived since last cycle */
    int16_t dpm[3];                   /* DPM_X/Y/Z [counts]             */
    uint8_t dpm_side;                 /* DPM_TDE_SIDE 0 = A, 1 = B      */
    uint8_t dpm_fresh;                /* frame arrived since last cycle */
} gro_mag_input_t;

typedef struct {
    gro_magproc_cfg_t cfg;
    double dpm_am2[GRO_TDE_SIDES][3]; /* latest measured dipoles per side [A m^2]    */
    uint8_t dpm_have[GRO_TDE_SIDES];  /* 1 once a side has been received             */
    double b[3];       /* B measured field at the TAM [G]                               */
    double md[3];      /* MD torquer dipoles [counts] (to ATTEST)                       */
    double be[3];      /* BE Earth field along s/c axes [G] (to MAGCON, ATTEST)         */
    uint8_t be_valid;  /* 1 if BE was computed this cycle                               */
    uint8_t md_fresh;  /* 1 if MD used dipoles received this cycle                      */
    uint32_t n_cycles;
    uint32_t n_tam_stale;
    uint32_t n_tam_off;
    uint32_t n_tam_sat;     /* saturation flag set or |count| > 4095              */
    uint32_t n_bad_flags;   /* a flag byte not 0/1                                 */
    uint32_t n_dpm_stale;   /* selected side not received this cycle               */
    uint32_t n_dpm_bad;     /* DPM frame rejected (|count| > 2047 or bad side bit) */
    uint32_t n_rejected_loads;
} gro_magproc_state_t;

/* Every value finite; KMS != 0 and |KMS - TTOG*tam_lsb_t| <= 1e-6 |KMS|; TTOG > 0; XTDE, dpm_lsb > 0;
 * |KB_ij| <= 1e-2; |BB_i| <= 1; |B0| <= 4095; |M0| <= 2047; SELMAG in {1, 2}; MAGFIG in {0, 1}. */
int gro_magproc_cfg_check(const gro_magproc_cfg_t *cfg);

/* Power-on: default DBCs, no dipoles received (0 A m^2 assumed), outputs 0. */
void gro_magproc_init(gro_magproc_state_t *s);

/* Validated whole-table load; rejected entirely (counted) on any error. */
int gro_magproc_load(gro_magproc_state_t *s, const gro_magproc_cfg_t *cfg);

/* Ground TAM1/TAM2 and MAGFIG commands: selmag in {1, 2}, magfig in {0, 1}. */
int gro_magproc_select(gro_magproc_state_t *s, uint8_t selmag, uint8_t magfig);

/* One 512-ms MAGPROC cycle. GRO-5.2.1.5-R1..R6. */
void gro_magproc_step(gro_magproc_state_t *s, const gro_mag_input_t *in);

#ifdef __cplusplus
}
#endif

#endif /* GRO_MAGPROC_H */
