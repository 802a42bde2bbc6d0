/*
 * gro_occult.h - GRO OBC Earth occultation OCCULT (seed Sec 5.2.2.3, L3416-3459; digest C
 * sec 2.10). Requirements: GRO-5.2.2.3-R1 .. R4.
 *
 * Every 2.048 s, after EPHEM and ORIENT:
 *   ORBRAD = |GROP|; EANG = asin(GEORAD/ORBRAD); ORBRAD <= GEORAD -> EANG = pi/2 (counted)  (R2)
 *   cos ANG_i = cos INSEL_i cos GEOEL + sin INSEL_i sin GEOEL cos(INSAZ_i - GEOAZ), clamped (R3)
 *   OCSTAT_i = 1 if ANG_i < EANG + IFOV_i (strict), else 0                               (R4)
 * Decisions (digest C sec 6 item 9 TBDs):
 *   - Default DBCs: GEORAD = 6500 km (seed); FHST boresights at +-45 deg from -X in the X-Y
 *     plane, INSEL = pi/2, INSAZ_1 = 3pi/4, INSAZ_2 = 5pi/4 (digest C sec 2.10 hint, FHST 1 = 3pi/4
 *     assigned); IFOV = 4 sqrt(2) deg = 5.657 deg, the circumscribed cone of the 8 x 8 deg TFOV
 *     (conservative: occulted as soon as any part of the square FOV may see the Earth).
 *   - Bad input (NaN/Inf GEOAZ, GEOEL outside [0, pi], bad GROP): fail safe, OCSTAT_1 = OCSTAT_2 = 1
 *     (ATTEST then does not use the trackers), counted.
 *   - DBC loads are validated as a set: GEORAD in (0, 1e5] km, IFOV in (0, pi/2), INSEL in [0, pi],
 *     INSAZ finite with |INSAZ| <= 4 pi; a rejected set leaves the active one, counted.
 *
 * Module shape (issue 12): gro_occult_cfg_t (gro_occult_cfg_default, gro_occult_cfg_check, validated
 * gro_occult_load) held in the caller-owned gro_occult_state_t, gro_occult_init, one gro_occult_step.
 */
#ifndef GRO_OCCULT_H
#define GRO_OCCULT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_OCCULT_FHST 2
#define GRO_OCCULT_GEORAD_KM 6500.0

/* OCCULT DBCs (ground loadable as a validated set). */
typedef struct {
    double georad_km;                  /* GEORAD occulting Earth radius [km], (0, 1e5]               */
    double ifov_rad[GRO_OCCULT_FHST];  /* IFOV_i FHST field half-angle margin [rad], (0, pi/2)       */
    double insaz_rad[GRO_OCCULT_FHST]; /* INSAZ_i FHST boresight azimuth, body axes [rad], |.| <= 4pi */
    double insel_rad[GRO_OCCULT_FHST]; /* INSEL_i FHST boresight elevation from +Z [rad], [0, pi]    */
} gro_occult_cfg_t;

typedef struct {
    gro_occult_cfg_t cfg;             /* active DBC set                                  */
    double orbrad_km;                 /* ORBRAD = |GROP| [km]                            */
    double eang_rad;                  /* EANG Earth angular radius [rad]                 */
    double ang_rad[GRO_OCCULT_FHST];  /* ANG_i boresight to Earth centre [rad]           */
    uint8_t ocstat[GRO_OCCULT_FHST]; /* 1 = FHST i occulted (to ATTEST) */
    uint32_t n_step;
    uint32_t n_bad_input;
    uint32_t n_below_georad;
    uint32_t n_load_ok;
    uint32_t n_load_rejected;
} gro_occult_state_t;

/* Default DBCs (above); OCSTAT = 1 (occulted) until the first good step. */
void gro_occult_init(gro_occult_state_t *s);
/* The default DBC set (above). NULL ignored. */
void gro_occult_cfg_default(gro_occult_cfg_t *p);
/* Validate a DBC set (limits above; a NaN/Inf anywhere fails). Returns GRO_APPC_OK or GRO_APPC_EBADIN
 * (also for NULL). */
int gro_occult_cfg_check(const gro_occult_cfg_t *p);
/* Validated load: GRO_APPC_OK, or GRO_APPC_EBADIN (rejected, counted, active set unchanged). */
int gro_occult_load(gro_occult_state_t *s, const gro_occult_cfg_t *p);
/* One OCCULT execution with ORIENT's GEOAZ, GEOEL and EPHEM's GROP. Returns OK or EBADIN. */
int gro_occult_step(gro_occult_state_t *s, double geoaz_rad, double geoel_rad, const double grop_km[3]);

#ifdef __cplusplus
}
#endif

#endif /* GRO_OCCULT_H */
