/*
 * gro_wheel_geom.c - GRO reaction wheel pyramid geometry (seed Sec 5.2.4.4, 5.2.4.5; D-101).
 * Requirements: GRO-5.2.4.4-R3, R4, GRO-5.2.4.5-R11. See gro_wheel_geom.h.
 */
#include "gro_wheel_geom.h"

#include <math.h>
#include <stddef.h>

/* alpha = 45 deg, beta = 61 deg (ACE CCALPHA/CSALPHA/CCBETA/CSBETA, digest E sec 2.4, D-049). */
const gro_wheel_geom_t GRO_WHEEL_GEOM_DEFAULT = {
    0.70710678118654752, 0.70710678118654752, 0.48480962024633706, 0.87461970713939582
};

static int trig_ok(double c, double s)
{
    return isfinite(c) && isfinite(s) && (c > 0.0) && (s > 0.0) &&
           (fabs(c * c + s * s - 1.0) <= GRO_WHEEL_GEOM_TRIG_TOL);
}

int gro_wheel_geom_check(const gro_wheel_geom_t *g)
{
    if (g == NULL) {
        return GRO_WHEEL_GEOM_EINVAL;
    }
    if (!trig_ok(g->calphaw, g->salphaw) || !trig_ok(g->cbetaw, g->sbetaw)) {
        return GRO_WHEEL_GEOM_EINVAL;
    }
    return GRO_WHEEL_GEOM_OK;
}

void gro_wheel_axes(const gro_wheel_geom_t *g, double a[GRO_RW_WHEELS][3])
{
    const double ca = g->calphaw, sa = g->salphaw, cb = g->cbetaw, sb = g->sbetaw;
    a[0][0] = cb; a[0][1] = -ca * sb; a[0][2] = sa * sb;
    a[1][0] = cb; a[1][1] = sa * sb;  a[1][2] = ca * sb;
    a[2][0] = cb; a[2][1] = -sa * sb; a[2][2] = -ca * sb;
    a[3][0] = cb; a[3][1] = ca * sb;  a[3][2] = -sa * sb;
}

/* GRO-5.2.4.4-R4, the seed's equations as printed. */
void gro_wheel_body_momentum(const gro_wheel_geom_t *g, const double thw[GRO_RW_WHEELS], double h[3])
{
    h[0] = (thw[0] + thw[1] + thw[2] + thw[3]) * g->cbetaw;
    h[1] = ((thw[3] - thw[0]) * g->calphaw + (thw[1] - thw[2]) * g->salphaw) * g->sbetaw;
    h[2] = ((thw[0] - thw[3]) * g->salphaw + (thw[1] - thw[2]) * g->calphaw) * g->sbetaw;
}

/* GRO-5.2.4.4-R3 (THW_FAILW = 0), R4. */
void gro_wheel_body_momentum_failw(const gro_wheel_geom_t *g, const double hw[GRO_RW_WHEELS], uint8_t failw,
                                   double h[3])
{
    double thw[GRO_RW_WHEELS];
    int j;
    for (j = 0; j < GRO_RW_WHEELS; j++) {
        thw[j] = hw[j];
    }
    if ((failw >= 1u) && (failw <= GRO_RW_FAILW_MAX)) {
        thw[failw - 1u] = 0.0;
    }
    gro_wheel_body_momentum(g, thw, h);
}

/* Inverse of a 3x3 by cofactors; returns 0 when |det| is below tol. */
static int inv3(double m[3][3], double r[3][3])
{
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!(fabs(det) > 1.0e-9)) {
        return 0;
    }
    r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
    r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
    r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
    r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return 1;
}

int gro_wheel_dist_matrix(const gro_wheel_geom_t *g, uint8_t k, double dw[GRO_RW_WHEELS][3])
{
    double a[GRO_RW_WHEELS][3];
    double m[3][3], mi[3][3];
    int i, j, l;

    if ((k > GRO_RW_FAILW_MAX) || (gro_wheel_geom_check(g) != GRO_WHEEL_GEOM_OK)) {
        return GRO_WHEEL_GEOM_EINVAL;
    }
    gro_wheel_axes(g, a);
    if (k == 0u) {
        /* -pinv(A) = -A^T (A A^T)^-1 */
        for (i = 0; i < 3; i++) {
            for (l = 0; l < 3; l++) {
                m[i][l] = 0.0;
                for (j = 0; j < GRO_RW_WHEELS; j++) {
                    m[i][l] += a[j][i] * a[j][l];
                }
            }
        }
        if (!inv3(m, mi)) {
            return GRO_WHEEL_GEOM_EINVAL;
        }
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            for (l = 0; l < 3; l++) {
                double v = 0.0;
                for (i = 0; i < 3; i++) {
                    v += a[j][i] * mi[i][l];
                }
                dw[j][l] = -v;
            }
        }
        return GRO_WHEEL_GEOM_OK;
    }
    /* three wheels: B = [a_j, j != k] (3x3, columns), DW rows of the working wheels = -(B^-1) rows */
    {
        int col = 0;
        int idx[3];
        double out[GRO_RW_WHEELS][3];
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            if (j == (int)k - 1) {
                continue;
            }
            idx[col] = j;
            for (i = 0; i < 3; i++) {
                m[i][col] = a[j][i];
            }
            col++;
        }
        if (!inv3(m, mi)) {
            return GRO_WHEEL_GEOM_EINVAL;
        }
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            for (l = 0; l < 3; l++) {
                out[j][l] = 0.0;
            }
        }
        for (col = 0; col < 3; col++) {
            for (l = 0; l < 3; l++) {
                out[idx[col]][l] = -mi[col][l];
            }
        }
        for (j = 0; j < GRO_RW_WHEELS; j++) {
            for (l = 0; l < 3; l++) {
                dw[j][l] = out[j][l];
            }
        }
    }
    return GRO_WHEEL_GEOM_OK;
}
