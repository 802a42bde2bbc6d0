/*
 * gro_ephem.h - GRO OBC onboard ephemeris EPHEM (seed Sec 5.2.2.1, L3340-3363; digest C sec 2.8).
 *
 * Requirements: GRO-5.2.2-R1, GRO-5.2.2.1-R1, GRO-5.2.2.1-R3, GRO-5.1.1-R9; GRO-5.2.2.1-R2 is
 * superseded (decision below).
 *
 * Decision (issue 5 vs seed): the seed's EPHEM passes Truth-Model vectors through (R2); the issue
 * and R4.1.9 (GRO-5.1.1-R9) want GRO and TDRS ephemerides from ground-uplinked data. EPHEM here
 * propagates uplinked mean Keplerian elements with FASTOX (gro_appc.h) every 2.048 s:
 *   GRO    : FASTOX with J2 secular rates (load flag), position and velocity -> GROP, GROV
 *   TDRS-E : FASTOX two-body, position -> TDREP;  TDRS-W : -> TDRWP
 * all ECI = J2000 mean equator and equinox, km and km/s (units fixed by GEORAD = 6500 km, digest C
 * sec 2.8). Time t = TCON seconds since 1957-09-01 0h UT (gro_appc.h), epoch in the same scale.
 * EPHEM also outputs SI, the SMPOS Sun unit vector (J2000), for ATTEST (digest C sec 2.8 REC), and
 * VE, the Earth's orbital velocity (J2000, km/s) that ATTEST's aberration correction needs (seed
 * Eq 2-12; D-069): VE = -(R_S(t + h) - R_S(t - h)) / 2h with SMPOS's geocentric Sun position and
 * h = GRO_EPHEM_VE_HALF_S. A failed SMPOS call holds VE (counted with the Sun vector).
 *
 * Element loads (ground command) are validated as a whole set; a rejected set leaves the active
 * set untouched and is counted. Rejected: NULL, any NaN/Inf, a <= 0, e < 0, e >= 1, perigee radius
 * a(1-e) < GRO_RE_EARTH_KM, i outside [0, pi], |angle| > GRO_EPHEM_MAX_ANGLE_RAD, epoch < 0 or above
 * GRO_TCON_MAX_S, a above GRO_EPHEM_MAX_A_KM, bad body index, unknown option bits.
 *
 * Defaults (before any load): GRO 450 km circular, i = 28.5 deg, Omega = omega = M0 = 0, J2 on;
 * TDRS-E and TDRS-W geostationary (a = 42164.17 km, e = i = 0) above 41 deg W and 171 deg W at the
 * default epoch 1991-04-07 0h UT (the GRO launch day): M0 = GMST(epoch) + east longitude.
 *
 * Step: bad time (NaN/Inf, < 0) -> outputs held, counted. A body whose FASTOX call fails holds its
 * last output (counted per body); a Kepler non-convergence still updates (finite) and is counted.
 * |t - epoch| > GRO_EPHEM_STALE_S sets the stale flag of that body (outputs still produced).
 *
 * Module shape (issue 12): gro_ephem_cfg_t (the three element sets; gro_ephem_cfg_default,
 * gro_ephem_cfg_check, validated gro_ephem_cfg_load, and the per-body ground load gro_ephem_load of
 * EPHLOAD) in the caller-owned gro_ephem_state_t, gro_ephem_init, one gro_ephem_step.
 */
#ifndef GRO_EPHEM_H
#define GRO_EPHEM_H

#include <stdint.h>

#include "gro_appc.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_EPHEM_PERIOD_S 2.048          /* execution period (GRO-5.2.2.1-R1) */
#define GRO_EPHEM_PERIOD_TICKS 32u        /* in 64-ms scheduler ticks (digest C sec 0 REC) */
#define GRO_EPHEM_BODIES 3
#define GRO_EPHEM_GRO 0u
#define GRO_EPHEM_TDRE 1u
#define GRO_EPHEM_TDRW 2u
#define GRO_EPHEM_MAX_ANGLE_RAD 100.0     /* element angle sanity bound (any real is a valid angle) */
#define GRO_EPHEM_MAX_A_KM 1.0e6          /* semi-major axis sanity bound (beyond the Moon) */
#define GRO_EPHEM_STALE_S (14.0 * 86400.0) /* element age flagged stale */
#define GRO_TDRS_E_LON_DEG (-41.0)        /* TDRS-East default sub-satellite longitude (41 W) */
#define GRO_TDRS_W_LON_DEG (-171.0)       /* TDRS-West default (171 W) */
#define GRO_GEO_A_KM 42164.17             /* (mu / omega_E^2)^(1/3), omega_E = 7.2921159e-5 rad/s */
#define GRO_EPHEM_VE_HALF_S 3600.0       /* VE central-difference half baseline [s] */
#define GRO_EPHEM_DEFAULT_EPOCH_JD 2448353.5 /* 1991-04-07 0h UT */

/* Uplinked element set for one body. */
typedef struct {
    gro_kep_t el;  /* mean elements, J2000 ECI (units in gro_kep_t: km, rad, s) */
    unsigned opts; /* GRO_FASTOX_OPT_J2 allowed; OPT_VEL is added internally for GRO [-] */
} gro_ephem_set_t;

/* EPHEM configuration: the element sets of the three bodies (ground loadable, per body with
 * gro_ephem_load or as a whole with gro_ephem_cfg_load). */
typedef struct {
    gro_ephem_set_t set[GRO_EPHEM_BODIES]; /* [GRO_EPHEM_GRO / _TDRE / _TDRW] element sets */
} gro_ephem_cfg_t;

typedef struct {
    gro_ephem_cfg_t cfg; /* active element sets */
    /* outputs (GRO-5.2.2.1-R3), ECI J2000 */
    double grop[3];  /* GRO position [km] */
    double grov[3];  /* GRO velocity [km/s] */
    double tdrep[3]; /* TDRS-East position [km] */
    double tdrwp[3]; /* TDRS-West position [km] */
    double si[3];    /* Sun unit vector (SMPOS) [-] */
    double ve[3];    /* VE: Earth orbital velocity, J2000 [km/s] (ATTEST aberration, D-069) */
    double t_last_s; /* time of the last good step */
    uint8_t valid;   /* 1 after the first good step */
    uint8_t stale[GRO_EPHEM_BODIES];
    /* counters */
    uint32_t n_step;
    uint32_t n_bad_time;
    uint32_t n_load_ok[GRO_EPHEM_BODIES];
    uint32_t n_load_rejected;
    uint32_t n_fastox_fail[GRO_EPHEM_BODIES];
    uint32_t n_kepler_noconv[GRO_EPHEM_BODIES];
    uint32_t n_smpos_fail;
} gro_ephem_state_t;

/* The default element sets (above). NULL ignored. */
void gro_ephem_cfg_default(gro_ephem_cfg_t *cfg);

/* Validate all three sets (gro_ephem_set_ok each). Returns GRO_APPC_OK or GRO_APPC_EBADIN (also NULL). */
int gro_ephem_cfg_check(const gro_ephem_cfg_t *cfg);

/* Whole-table load: GRO_APPC_OK (n_load_ok of every body counted), or GRO_APPC_EBADIN (rejected,
 * counted in n_load_rejected, active sets unchanged). */
int gro_ephem_cfg_load(gro_ephem_state_t *s, const gro_ephem_cfg_t *cfg);

/* Defaults above; outputs zero, valid = 0. NULL ignored. */
void gro_ephem_init(gro_ephem_state_t *s);

/* Ground load of the element set of one body (GRO_EPHEM_GRO/TDRE/TDRW). Returns GRO_APPC_OK or
 * GRO_APPC_EBADIN (rejected, counted in n_load_rejected, active set unchanged). */
int gro_ephem_load(gro_ephem_state_t *s, unsigned body, const gro_ephem_set_t *set);

/* Validation used by gro_ephem_load (exposed for the command handler): 1 = acceptable. */
int gro_ephem_set_ok(const gro_ephem_set_t *set);

/* One EPHEM execution at TCON time t_s (call every GRO_EPHEM_PERIOD_S, before ORIENT and OCCULT). */
void gro_ephem_step(gro_ephem_state_t *s, double t_s);

/* Greenwich mean sidereal time (IAU 1982, Meeus eq. 12.4) at UT Julian date jd, in [0, 2pi);
 * used for the TDRS defaults. Non-finite jd -> 0. */
double gro_gmst_rad(double jd_ut);

#ifdef __cplusplus
}
#endif

#endif /* GRO_EPHEM_H */
