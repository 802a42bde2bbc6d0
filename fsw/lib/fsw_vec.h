/*
 * fsw_vec.h - 3-vector and 3x3-matrix helpers shared by every flight node (GRO OBC, GRO ACE, HESSI).
 *
 * Header-only (static inline), double precision, no state, C99. Matrices are row-major double[3][3]:
 * m[r][c]. Each function evaluates its sums in the order written (x0*y0 + x1*y1 + x2*y2), so that a
 * module that moves onto these from a private copy computes the same bits.
 */
#ifndef FSW_VEC_H
#define FSW_VEC_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* a . b */
static inline double fsw_v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out = a x b (out may alias a or b) */
static inline void fsw_v3_cross(const double a[3], const double b[3], double out[3])
{
    const double x = a[1] * b[2] - a[2] * b[1];
    const double y = a[2] * b[0] - a[0] * b[2];
    const double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* |a| */
static inline double fsw_v3_norm(const double a[3])
{
    return sqrt(fsw_v3_dot(a, a));
}

/* out = a / |a|; returns |a|. A zero or non-finite vector leaves out = 0 and returns 0. */
static inline double fsw_v3_unit(const double a[3], double out[3])
{
    const double n = fsw_v3_norm(a);
    if (!(n > 0.0) || !isfinite(n)) {
        out[0] = out[1] = out[2] = 0.0;
        return 0.0;
    }
    out[0] = a[0] / n;
    out[1] = a[1] / n;
    out[2] = a[2] / n;
    return n;
}

/* 1 if every component is finite */
static inline int fsw_v3_finite(const double a[3])
{
    return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

/* out = m * v (out may alias v) */
static inline void fsw_m3_mul_v(const double m[3][3], const double v[3], double out[3])
{
    const double x = m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2];
    const double y = m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2];
    const double z = m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = m^T * v (out may alias v) */
static inline void fsw_m3t_mul_v(const double m[3][3], const double v[3], double out[3])
{
    const double x = m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2];
    const double y = m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2];
    const double z = m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = a * b (out may alias neither a nor b) */
static inline void fsw_m3_mul(const double a[3][3], const double b[3][3], double out[3][3])
{
    int r, c;
    for (r = 0; r < 3; ++r) {
        for (c = 0; c < 3; ++c) {
            out[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
        }
    }
}

/* det m, expanded along the first row */
static inline double fsw_m3_det(const double m[3][3])
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

#ifdef __cplusplus
}
#endif

#endif /* FSW_VEC_H */
