/*
 * hessi_sun_common.h - what the three HESSI Sun-sensor modules share: the load status codes and the
 * normalisation of seed Sec 4.2 (E-CSS) and Sec 4.4 (P-10 fusion). Seed Sec 4.2-4.4.
 * Header-only (static inline), no state, C99.
 */
#ifndef HESSI_SUN_COMMON_H
#define HESSI_SUN_COMMON_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_SUN_OK 0          /* *_cfg_check / *_load: table accepted */
#define HESSI_SUN_EINVAL (-1)   /* table rejected (nothing changed) */
#define HESSI_SUN_NORM_MIN 1.0e-9 /* smallest vector length that is normalised [-] */

/* Dot product a.b [-]. Seed Sec 4.2 (E-CSS-2). */
static inline double hessi_sun_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* |a| [-]. Seed Sec 4.2. */
static inline double hessi_sun_norm(const double a[3])
{
    return sqrt(hessi_sun_dot(a, a));
}

/* out = a/|a| if |a| is finite and > HESSI_SUN_NORM_MIN; returns 1 on success, 0 otherwise
 * (out untouched). Seed Sec 4.2 (normalisation, OCR-12), Sec 4.4 (P-10 fusion). */
static inline int hessi_sun_normalise(const double a[3], double out[3])
{
    double len = hessi_sun_norm(a);
    int i;

    if (!isfinite(len) || !(len > HESSI_SUN_NORM_MIN)) {
        return 0;
    }
    for (i = 0; i < 3; i++) {
        out[i] = a[i] / len;
    }
    return 1;
}

#ifdef __cplusplus
}
#endif

#endif /* HESSI_SUN_COMMON_H */
