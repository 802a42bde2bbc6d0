/*
 * gro_appc.h - GRO OBC utilities of seed App. C (C.1 utilities, C.2 FASTOX and SMPOS).
 *
 * Requirements: GRO-C.1.1-R1 .. GRO-C.1.14-R1 (except C.1.8 GAUSS), GRO-C.2.1-R1, GRO-C.2.2-R1.
 * Digest C sec 4, sec 5 (T-C-*), sec 6 item 10, sec 7 (errata). Decisions: see the header comments
 * of each function (EULERC C11 sign, FASTOX C-13 cos i, SMPOS node rate, ROTMAT angle order, ...).
 *
 * Conventions (all functions):
 *   - Quaternion (Euler symmetric parameters) q[0..2] = q1..q3 vector part, q[3] = q4 scalar (seed).
 *   - DCM C = EULERC(q) is the Wertz matrix C-1 (transforms reference-frame components into body
 *     components: v_body = C v_ref). Row-major double[3][3], as fsw/lib/fsw_vec.h.
 *   - DGMPRD / DGMTRA keep the seed's FORTRAN storage: column-major linear arrays, element (r, c)
 *     of an m x n matrix at index r + m*c (0-based).
 *   - Angles in rad, distances in km, time in s; TCON time = seconds since 1957-09-01 0h UT.
 *   - Every function validates its inputs. On bad input it returns a non-zero GRO_APPC_E* code and
 *     writes a safe, finite output (zero vector, identity matrix, identity quaternion); it never
 *     writes NaN. Stateless: callers count the returned faults in their own state.
 *   - GAUSS / RANDU (C.1.8) are simulator-only (random numbers) and are not implemented here.
 */
#ifndef GRO_APPC_H
#define GRO_APPC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes. */
#define GRO_APPC_OK 0
#define GRO_APPC_EBADIN 1    /* NaN/Inf, out-of-range value, bad index or dimension, NULL pointer */
#define GRO_APPC_ESINGULAR 2 /* singular / degenerate geometry (INVERT, ORTHO, DUNVEC zero vector) */
#define GRO_APPC_ENOCONV 3   /* FASTOX: Kepler iteration hit the 75-iteration cap (output still finite) */

#define GRO_PI 3.14159265358979323846
#define GRO_TWO_PI (2.0 * GRO_PI)

/* CEULER default branch tolerance epsilon (digest C sec 6 item 10: TBD; project value). With 0.1 the
 * divisor 4 q_k in the chosen branch is at least 4 * 0.5 * sqrt(0.1) = 0.63. */
#define GRO_CEULER_EPS 0.1
/* CEULER rejects matrices whose max |C C^T - I| element exceeds this (not a rotation). */
#define GRO_CEULER_ORTHO_TOL 1.0e-3
/* EULERC with normalisation rejects q with sum q_i^2 below this. */
#define GRO_EULERC_MIN_NORM2 1.0e-12

/* JD / DATE / TCON valid calendar range (Gregorian): 1583-01-01 .. 9999-12-31. */
#define GRO_JD_MIN 2299238.5
#define GRO_JD_MAX 5373484.5
/* TCON epoch: JD of 1957-09-01 0h UT (digest C sec 4 C.1.9 anchor). */
#define GRO_TCON_EPOCH_JD 2436082.5
/* TCON20 accepts 0 <= t <= this (2099-12-31 23:59:59.999 is 4.481e9 s). */
#define GRO_TCON_MAX_S 4.4e9

/* FASTOX (seed C.2.1, GRO-C.2.1-R1). */
#define GRO_FASTOX_TOL 1.0e-7     /* Newton correction tolerance [rad] (seed) */
#define GRO_FASTOX_MAX_ITER 75    /* iteration cap (seed) */
#define GRO_FASTOX_OPT_J2 1u      /* option: Earth perturbations = first-order J2 secular rates */
#define GRO_FASTOX_OPT_VEL 2u     /* option: compute the velocity */
#define GRO_MU_EARTH_KM3S2 398600.4418 /* km^3/s^2 (digest C sec 4 C.2.1 REC) */
#define GRO_J2_EARTH 1.08262668e-3     /* EGM96/WGS-84 J2, as the sim (D-051) */
#define GRO_RE_EARTH_KM 6378.137       /* WGS-84 equatorial radius [km] */
#define GRO_FASTOX_MAX_DT_S 3.2e8      /* |t - t0| cap (~10 yr): keeps M = M0 + n dt well conditioned */

/* SMPOS (seed C.2.2). */
#define GRO_AU_KM 1.495978707e8        /* 1 au (IAU 2012); the seed prints 1.495e8 (D-051) */
#define GRO_SMPOS_MOON_RHO_KM 6378.388 /* parallax radius of R_m = 6378.388 / sin p (seed) */
#define GRO_JD_1900 2415020.0          /* 1900 January 0.5 ET */
#define GRO_JD_J2000 2451545.0

/* ---------------------------------------------------------------------------------- C.1 utilities */

/* CEULER (C.1.1, GRO-C.1.1-R1): DCM -> quaternion by the seed's 4 branches (C-2 .. C-5), tested in
 * that order against eps (eps < 0 or non-finite -> GRO_CEULER_EPS is NOT substituted: EBADIN).
 * branch (may be NULL) receives 1..4. The result is normalised to |q| = 1; its sign is the branch's.
 * Bad input (non-finite, not orthonormal to GRO_CEULER_ORTHO_TOL, det < 0): q = (0,0,0,1), EBADIN. */
int gro_ceuler(const double c[3][3], double eps, double q[4], int *branch);

/* EULERC (C.1.2, GRO-C.1.2-R1): quaternion -> DCM (C-1). Decision: C11 = q1^2 - q2^2 - q3^2 + q4^2
 * (Wertz C-1); the printed -q4^2 (digest C sec 7) is an OCR sign error. normalize != 0 divides by
 * E_norm = sum q_i^2. Bad input (non-finite; E_norm < GRO_EULERC_MIN_NORM2 when normalising):
 * c = I, EBADIN. */
int gro_eulerc(const double q[4], int normalize, double c[3][3]);

/* Quaternion product in the seed's ORIENT form (Sec 5.2.2.2): r = a (x) b with
 * EULERC(r) = EULERC(a) * EULERC(b), i.e. rotate by b first, then by a. r may alias a or b. */
void gro_quat_mul(const double a[4], const double b[4], double r[4]);

/* Calendar date and time of day. */
typedef struct {
    int32_t year;   /* Gregorian */
    int32_t month;  /* 1..12 */
    int32_t day;    /* 1..31 */
    int32_t hour;   /* 0..23 */
    int32_t minute; /* 0..59 */
    double second;  /* [0, 60) */
} gro_cal_t;

/* JD (C.1.9, GRO-C.1.9-R1): calendar date -> Julian date (Fliegel & Van Flandern integer day number,
 * then the day fraction). Range 1583..9999, fields validated (day vs month length, leap years);
 * bad input -> *jd = 0, EBADIN. */
int gro_jd(const gro_cal_t *cal, double *jd);

/* DATE (C.1.3, GRO-C.1.3-R1): Julian date -> calendar date (inverse Fliegel & Van Flandern).
 * jd in [GRO_JD_MIN, GRO_JD_MAX]; bad input -> 1957-09-01 00:00:00, EBADIN. */
int gro_date(double jd, gro_cal_t *cal);

/* DCROSS (C.1.4, GRO-C.1.4-R1): c = a x b (c may alias a or b). Non-finite -> c = 0, EBADIN. */
int gro_dcross(const double a[3], const double b[3], double c[3]);

/* Largest dimension accepted by DGMPRD / DGMTRA. */
#define GRO_DGM_MAX_DIM 6

/* DGMPRD (C.1.5, GRO-C.1.5-R1): C (m x p) = A (m x n) * B (n x p), column-major linear storage.
 * 1 <= m, n, p <= GRO_DGM_MAX_DIM; c may alias a or b. Bad dims / non-finite -> c zeroed (m*p
 * entries when the dims are valid), EBADIN. */
int gro_dgmprd(const double *a, const double *b, int m, int n, int p, double *c);

/* DGMTRA (C.1.6, GRO-C.1.6-R1): AT (n x m) = transpose of A (m x n), column-major. at may alias a. */
int gro_dgmtra(const double *a, int m, int n, double *at);

/* DUNVEC (C.1.7, GRO-C.1.7-R1): u = v/|v|, *mag = |v| (thin, over fsw_v3_unit). Zero vector:
 * u = 0, *mag = 0, ESINGULAR; non-finite: u = 0, *mag = 0, EBADIN (digest C sec 4 C.1.7 REC). */
int gro_dunvec(const double v[3], double u[3], double *mag);

/* INVERT (C.1.10, GRO-C.1.10-R1), 3 x 3: ainv = A^-1 (Gauss-Jordan, partial pivoting) and, if c and
 * x are both non-NULL, x = A^-1 c. Singular when a pivot is below 1e-12 * max|a_ij|:
 * ainv = 0 and x = 0, ESINGULAR. x may alias c. */
int gro_invert3(const double a[3][3], const double c[3], double ainv[3][3], double x[3]);

/* ORTHO (C.1.11, GRO-C.1.11-R1): A rotating S' -> S. (i, j, k) is a permutation of 1, 2, 3: column
 * i = u_hat (u is normalised here), column j = u_hat x (v x u_hat)/|v x u_hat|, column
 * k = +-(v x u_hat)/|v x u_hat| (normalised; digest C sec 7), sign chosen so that det A = +1.
 * v parallel to u (|v x u_hat| <= 1e-9 |v|): A = I, ESINGULAR. */
int gro_ortho(const double u[3], const double v[3], int i, int j, int k, double a[3][3]);

/* ROTMAT (C.1.12, GRO-C.1.12-R1): Euler-sequence DCM. axis[n] in {1, 2, 3} (X, Y, Z) and ang[n]
 * are given in the order the rotations are performed (axis[0] by ang[0] first). Decision (digest C
 * sec 4 C.1.12 TBD): T = A_axis[2](ang[2]) * A_axis[1](ang[1]) * A_axis[0](ang[0]), i.e. the seed's
 * A_i A_j A_k with one angle per factor and the first rotation as the rightmost factor. A_1, A_2,
 * A_3 are the seed's frame rotations (A_3(phi) = [c s 0; -s c 0; 0 0 1]). Repeated axes (3-1-3)
 * are allowed. Bad axis / non-finite angle: T = I, EBADIN. */
int gro_rotmat(const int axis[3], const double ang[3], double t[3][3]);
/* ROTMT4: single-precision twin of ROTMAT (computed in double, rounded to float). */
int gro_rotmt4(const int axis[3], const float ang[3], float t[3][3]);
/* One frame rotation A_axis(phi) (axis 1..3); bad input -> I, EBADIN. */
int gro_axis_rot(int axis, double phi, double t[3][3]);

/* TCON calendar format YYMMDD.HHMMSSMMM as two integers (exact) and as one double. YY = year - 1900,
 * so years from 2000 give a 3-digit YY (2000-01-01 -> 1000101). */
typedef struct {
    int32_t yymmdd;    /* (year - 1900) * 10000 + month * 100 + day */
    int32_t hhmmssmmm; /* hour * 1e7 + minute * 1e5 + second * 1e3 + millisecond */
} gro_tcon_t;

/* TCON20 (C.1.13, GRO-C.1.13-R1): seconds since 1957-09-01 0h UT -> calendar format, rounded to the
 * nearest millisecond (integer arithmetic, digest C sec 4 C.1.14 REC). 0 <= t <= GRO_TCON_MAX_S;
 * bad input -> 570901 / 0, EBADIN. */
int gro_tcon20(double t_s, gro_tcon_t *out);
/* Same, packed as yymmdd + hhmmssmmm * 1e-9 (900601.123456789). */
int gro_tcon20_packed(double t_s, double *packed);
/* TCON40 (C.1.14, GRO-C.1.14-R1): inverse of TCON20. Fields validated (month, day of month, hour,
 * minute, second, date >= 1957-09-01); bad input -> *t_s = 0, EBADIN. */
int gro_tcon40(const gro_tcon_t *in, double *t_s);
/* Same from the packed double (the 9 fraction digits are recovered by rounding). */
int gro_tcon40_packed(double packed, double *t_s);

/* ------------------------------------------------------------------------------------ C.2 FASTOX */

/* Mean Keplerian elements (in the frame they are defined in; the OBC uses J2000 ECI). */
typedef struct {
    double a_km;     /* semi-major axis [km] */
    double e;        /* eccentricity, 0 <= e < 1 [-] */
    double i_rad;    /* inclination, 0..pi [rad] */
    double raan_rad; /* right ascension of the ascending node [rad] */
    double argp_rad; /* argument of perigee [rad] */
    double m0_rad;   /* mean anomaly at epoch [rad] */
    double epoch_s;  /* epoch t0 (TCON seconds since 1957-09-01 0h UT) [s] */
} gro_kep_t;

/* FASTOX (C.2.1, GRO-C.2.1-R1): position (and with GRO_FASTOX_OPT_VEL velocity) at t.
 *   n = sqrt(mu/a^3); M = M0 + n (t - t0) reduced to [-pi, pi) (C-7);
 *   Newton (C-8): E_0 = M (seed) for e < 0.8, E_0 = pi sign(M) for e >= 0.8 (decision: the seed's
 *   start can cycle near perigee for e -> 1); stop when |correction| < 1e-7 or after 75 iterations;
 *   M == 0 -> E = 0 (seed).
 *   r = a(1 - e cos E); x, y, z from C-12..C-14 with C-13 repaired to cos i (digest C sec 7: the
 *   printed "sin i" is an OCR/sign error), velocity from C-18..C-20 as rebuilt in digest C sec 4.
 *   GRO_FASTOX_OPT_J2: Omega, omega and M advance at the first-order J2 secular rates
 *   (-3/2 n J2 (Re/p)^2 cos i; 3/4 n J2 (Re/p)^2 (4 - 5 sin^2 i); n (1 + 3/4 J2 (Re/p)^2 sqrt(1-e^2)
 *   (3 cos^2 i - 1))), the velocity then is the exact time derivative of that position.
 * iters (may be NULL) receives the Newton iteration count. Bad input (NULL, non-finite, a <= 0,
 * e outside [0, 1), mu <= 0, |t - t0| > GRO_FASTOX_MAX_DT_S): r = v = 0, EBADIN. Iteration cap hit:
 * finite r, v from the last iterate, ENOCONV. v may be NULL when OPT_VEL is not set. */
int gro_fastox(const gro_kep_t *el, double t_s, double mu, unsigned opts, double r[3], double v[3],
               int *iters);

/* Kepler solver used by FASTOX (exposed for tests): E for mean anomaly m (any real), e in [0, 1). */
int gro_kepler(double m_rad, double e, double *ecc_rad, int *iters);

/* ------------------------------------------------------------------------------------- C.2 SMPOS */

typedef struct {
    double sun_lon_rad;    /* ecliptic longitude of the Sun, mean equinox of date, [0, 2pi) */
    double sun_dist_km;    /* R_S = a(1 - e^2)/(1 + e cos f) */
    double moon_lon_rad;   /* ecliptic longitude of the Moon, [0, 2pi) */
    double moon_lat_rad;   /* ecliptic latitude of the Moon */
    double moon_dist_km;   /* R_m = 6378.388 / sin p */
    double sun_eci_km[3];  /* Sun position, J2000 mean equator and equinox */
    double moon_eci_km[3]; /* Moon position, J2000 */
} gro_smpos_t;

/* SMPOS (C.2.2, GRO-C.2.2-R1): Sun and Moon from the Julian date only (ET = UT, as the seed).
 * Decisions: node rate 0.0529539222 deg/day (printed 0.529..., digest C sec 7); 1 au = GRO_AU_KM;
 * moon longitude quadrant by atan2; ecliptic of date -> equator of date by the Newcomb mean
 * obliquity (digest C sec 4 C.2.2 REC), then precession of date -> J2000 (IAU 1976 zeta, z, theta).
 * jd in [GRO_JD_MIN, GRO_JD_MAX]; bad input: all outputs 0, EBADIN. */
int gro_smpos(double jd, gro_smpos_t *out);

#ifdef __cplusplus
}
#endif

#endif /* GRO_APPC_H */
