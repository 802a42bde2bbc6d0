/*
 * gro_vec.h - small 3-vector / 3x3-matrix helpers shared by the GRO OBC functions.
 *
 * Header-only (static inline), double precision, no state. Matrices are row-major double[3][3]:
 * m[r][c]. The App. C utilities (DCROSS, DGMPRD, DGMTRA, DUNVEC; seed App. C.1.4-C.1.7) are built
 * on these in gro_appc.c; flight functions use these directly.
 */
#ifndef GRO_VEC_H
#define GRO_VEC_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

static inline double gro_v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void gro_v3_cross(const double a[3], const double b[3], double out[3])
{
    const double x = a[1] * b[2] - a[2] * b[1];
    const double y = a[2] * b[0] - a[0] * b[2];
    const double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static inline double gro_v3_norm(const double a[3])
{
    return sqrt(gro_v3_dot(a, a));
}

/* out = a / |a|; returns |a|. A zero or non-finite vector leaves out = 0 and returns 0. */
static inline double gro_v3_unit(const double a[3], double out[3])
{
    const double n = gro_v3_norm(a);
    if (!(n > 0.0) || !isfinite(n)) {
        out[0] = out[1] = out[2] = 0.0;
        return 0.0;
    }
    out[0] = a[0] / n;
    out[1] = a[1] / n;
    out[2] = a[2] / n;
    return n;
}

/* out = m * v */
static inline void gro_m3_mul_v(const double m[3][3], const double v[3], double out[3])
{
    const double x = m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2];
    const double y = m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2];
    const double z = m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = m^T * v */
static inline void gro_m3t_mul_v(const double m[3][3], const double v[3], double out[3])
{
    const double x = m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2];
    const double y = m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2];
    const double z = m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = a * b (out may alias neither a nor b) */
static inline void gro_m3_mul(const double a[3][3], const double b[3][3], double out[3][3])
{
    int r, c;
    for (r = 0; r < 3; ++r) {
        for (c = 0; c < 3; ++c) {
            out[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
        }
    }
}

static inline int gro_v3_finite(const double a[3])
{
    return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

#ifdef __cplusplus
}
#endif

#endif /* GRO_VEC_H */
