/*
 * gro_wheel_geom.h - GRO reaction wheel pyramid geometry, the one place both WHECON and MAGCON take it
 * from. Seed 000 Sec 5.2.4.4 (lines 5614-5622: the body-momentum equations with CALPHAW, SALPHAW,
 * CBETAW, SBETAW) and Sec 5.2.4.5 (the distribution matrices DW_ijk); digest E sec 2.4, 2.5; ACE Table
 * 6-2 (digest G sec 2.10) for the printed DW values; decisions D-049 (the simulator's pyramid), D-101.
 * Requirements: GRO-5.2.4.4-R4 (H = A THW), GRO-5.2.4.5-R11 (DW[FAILW]).
 *
 * Geometry (alpha = base angle 45 deg, beta = inclination from +X_B 61 deg; the simulator's
 * sim/devices/gro_rwa gro_pyramid_axes uses the same axes): the spin unit vectors in ACAD body axes,
 * the columns of A, are
 *   a1 = ( cb, -ca sb,  sa sb)   a2 = ( cb,  sa sb,  ca sb)
 *   a3 = ( cb, -sa sb, -ca sb)   a4 = ( cb,  ca sb, -sa sb)
 * so that the seed's equations are H = A THW:
 *   H_X = (THW1 + THW2 + THW3 + THW4) CBETAW
 *   H_Y = [(THW4 - THW1) CALPHAW + (THW2 - THW3) SALPHAW] SBETAW
 *   H_Z = [(THW1 - THW4) SALPHAW + (THW2 - THW3) CALPHAW] SBETAW
 * Sign convention (digest E sec 5 item 14; the simulator's wheel model): a positive wheel torque TW_j
 * increases h_j along a_j, the body feels -A TW. A body torque demand TF is therefore produced by
 * TW = DW TF with A DW = -I3: DW_0 = -pinv(A) = -A^T (A A^T)^-1, DW_k (k = failed wheel) = -(A without
 * column k)^-1 with row k = 0. n = (1, -1, -1, 1) spans the null space (A n = 0): HDIS moves momentum
 * along n without a body torque.
 * Units: momentum in whatever unit THW carries (WHECON and MAGCON: ft lbf s); the matrices are unitless.
 * Pure functions; no statics, heap or I/O.
 */
#ifndef GRO_WHEEL_GEOM_H
#define GRO_WHEEL_GEOM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_RW_WHEELS 4
#define GRO_RW_FAILW_MAX 4        /* FAILW = 0 (none) or the failed wheel 1..4            */
#define GRO_WHEEL_GEOM_TRIG_TOL 1.0e-6 /* |c^2 + s^2 - 1| accepted for a loaded geometry */

#define GRO_WHEEL_GEOM_OK 0
#define GRO_WHEEL_GEOM_EINVAL (-1)

typedef struct {
    double calphaw; /* CALPHAW cos(base angle alpha) [-], 0.70710678 (45 deg)           */
    double salphaw; /* SALPHAW sin(alpha) [-], 0.70710678                                */
    double cbetaw;  /* CBETAW cos(pyramid inclination beta from +X_B) [-], 0.48480962 (61 deg) */
    double sbetaw;  /* SBETAW sin(beta) [-], 0.87461971                                  */
} gro_wheel_geom_t;

extern const gro_wheel_geom_t GRO_WHEEL_GEOM_DEFAULT;

/* Every value finite and > 0 (a pyramid about +X_B with all four wheels contributing to every axis),
 * c^2 + s^2 = 1 within GRO_WHEEL_GEOM_TRIG_TOL for alpha and beta. GRO_WHEEL_GEOM_OK / _EINVAL (NULL too). */
int gro_wheel_geom_check(const gro_wheel_geom_t *g);

/* a[j] = spin unit vector of wheel j+1 in ACAD body axes (column j of A). */
void gro_wheel_axes(const gro_wheel_geom_t *g, double a[GRO_RW_WHEELS][3]);

/* H = A THW with the seed's three equations (GRO-5.2.4.4-R4); THW as given (the caller zeroes a failed
 * wheel: gro_wheel_body_momentum_failw). */
void gro_wheel_body_momentum(const gro_wheel_geom_t *g, const double thw[GRO_RW_WHEELS], double h[3]);

/* GRO-5.2.4.4-R3 + R4: THW = HW, THW_FAILW = 0 when failw in 1..4, then H = A THW. failw > 4 is
 * treated as 0 here; the modules reject it before calling. */
void gro_wheel_body_momentum_failw(const gro_wheel_geom_t *g, const double hw[GRO_RW_WHEELS], uint8_t failw,
                                   double h[3]);

/* DW_k from the geometry: k = 0 -> -pinv(A); k = 1..4 -> -(A without column k)^-1, row k-1 = 0.
 * Returns GRO_WHEEL_GEOM_EINVAL (dw untouched) for k > 4, a geometry that fails the check, or a
 * singular three-wheel set. Used to derive and check the WHECON DBC defaults. */
int gro_wheel_dist_matrix(const gro_wheel_geom_t *g, uint8_t k, double dw[GRO_RW_WHEELS][3]);

#ifdef __cplusplus
}
#endif

#endif /* GRO_WHEEL_GEOM_H */
