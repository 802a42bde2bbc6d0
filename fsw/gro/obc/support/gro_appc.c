/*
 * gro_appc.c - GRO OBC App. C utilities, FASTOX and SMPOS (seed App. C L9845-10238; digest C sec 4).
 * Requirements: GRO-C.1.1-R1 .. GRO-C.1.14-R1 (no C.1.8), GRO-C.2.1-R1, GRO-C.2.2-R1.
 * Own C99 implementation (no sim code); see gro_appc.h for conventions and decisions.
 */
#include "gro_appc.h"

#include <math.h>
#include <stddef.h>

#include "fsw_vec.h"

#define DEG2RAD (GRO_PI / 180.0)
#define ARCSEC2RAD (DEG2RAD / 3600.0)

static void set_identity(double m[3][3])
{
    int r, c;
    for (r = 0; r < 3; ++r) {
        for (c = 0; c < 3; ++c) {
            m[r][c] = (r == c) ? 1.0 : 0.0;
        }
    }
}

static int m3_finite(const double m[3][3])
{
    return fsw_v3_finite(m[0]) && fsw_v3_finite(m[1]) && fsw_v3_finite(m[2]);
}

/* x mod 2 pi in [0, 2 pi). x finite. */
static double wrap_2pi(double x)
{
    double y = fmod(x, GRO_TWO_PI);
    if (y < 0.0) {
        y += GRO_TWO_PI;
    }
    if (y >= GRO_TWO_PI) {
        y = 0.0;
    }
    return y;
}

/* x mod 360 in [0, 360). */
static double wrap_360(double x)
{
    double y = fmod(x, 360.0);
    if (y < 0.0) {
        y += 360.0;
    }
    return y;
}

static double sind(double x)
{
    return sin(wrap_360(x) * DEG2RAD);
}

static double cosd(double x)
{
    return cos(wrap_360(x) * DEG2RAD);
}

/* ------------------------------------------------------------------------------------ CEULER / EULERC */

/* Seed C.1.1 Eqs C-2..C-5; GRO-C.1.1-R1. Indices: Cij = c[i-1][j-1]. */
int gro_ceuler(const double c[3][3], double eps, double q[4], int *branch)
{
    double t1, t2, t3, t4, d, n, err = 0.0;
    int r, k, b;

    if (branch != NULL) {
        *branch = 0;
    }
    if (q == NULL) {
        return GRO_APPC_EBADIN;
    }
    q[0] = q[1] = q[2] = 0.0;
    q[3] = 1.0;
    if ((c == NULL) || !m3_finite(c) || !isfinite(eps) || (eps < 0.0)) {
        return GRO_APPC_EBADIN;
    }
    for (r = 0; r < 3; ++r) {
        for (k = 0; k < 3; ++k) {
            const double e = (c[r][0] * c[k][0] + c[r][1] * c[k][1] + c[r][2] * c[k][2]) - ((r == k) ? 1.0 : 0.0);
            err = fmax(err, fabs(e));
        }
    }
    if (!(err <= GRO_CEULER_ORTHO_TOL) || !(fsw_m3_det(c) > 0.0)) {
        return GRO_APPC_EBADIN;
    }
    t1 = 1.0 + c[0][0] + c[1][1] + c[2][2];
    t2 = 1.0 + c[0][0] - c[1][1] - c[2][2];
    t3 = 1.0 - c[0][0] + c[1][1] - c[2][2];
    t4 = 1.0 - c[0][0] - c[1][1] + c[2][2];
    if (t1 > eps) { /* C-2 */
        q[3] = 0.5 * sqrt(t1);
        d = 4.0 * q[3];
        q[0] = (c[1][2] - c[2][1]) / d;
        q[1] = (c[2][0] - c[0][2]) / d;
        q[2] = (c[0][1] - c[1][0]) / d;
        b = 1;
    } else if (t2 > eps) { /* C-3 */
        q[0] = 0.5 * sqrt(t2);
        d = 4.0 * q[0];
        q[1] = (c[0][1] + c[1][0]) / d;
        q[2] = (c[2][0] + c[0][2]) / d;
        q[3] = (c[1][2] - c[2][1]) / d;
        b = 2;
    } else if (t3 > eps) { /* C-4 */
        q[1] = 0.5 * sqrt(t3);
        d = 4.0 * q[1];
        q[0] = (c[0][1] + c[1][0]) / d;
        q[2] = (c[1][2] + c[2][1]) / d;
        q[3] = (c[2][0] - c[0][2]) / d;
        b = 3;
    } else { /* C-5: for a rotation t1 + t2 + t3 + t4 = 4, so t4 >= 4 - 3 eps > 0 for eps < 4/3 */
        if (!(t4 > 0.0)) {
            q[0] = q[1] = q[2] = 0.0;
            q[3] = 1.0;
            return GRO_APPC_EBADIN;
        }
        q[2] = 0.5 * sqrt(t4);
        d = 4.0 * q[2];
        q[0] = (c[2][0] + c[0][2]) / d;
        q[1] = (c[1][2] + c[2][1]) / d;
        q[3] = (c[0][1] - c[1][0]) / d;
        b = 4;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 0.0) || !isfinite(n)) {
        q[0] = q[1] = q[2] = 0.0;
        q[3] = 1.0;
        return GRO_APPC_EBADIN;
    }
    for (k = 0; k < 4; ++k) {
        q[k] /= n;
    }
    if (branch != NULL) {
        *branch = b;
    }
    return GRO_APPC_OK;
}

/* Seed C.1.2 (C-1 with +q4^2 in C11, digest C sec 7); GRO-C.1.2-R1. */
int gro_eulerc(const double q[4], int normalize, double c[3][3])
{
    double q1, q2, q3, q4, s1, s2, s3, s4, en;
    int r, k;

    if (c == NULL) {
        return GRO_APPC_EBADIN;
    }
    set_identity(c);
    if ((q == NULL) || !isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]) || !isfinite(q[3])) {
        return GRO_APPC_EBADIN;
    }
    q1 = q[0];
    q2 = q[1];
    q3 = q[2];
    q4 = q[3];
    s1 = q1 * q1;
    s2 = q2 * q2;
    s3 = q3 * q3;
    s4 = q4 * q4;
    en = s1 + s2 + s3 + s4;
    if ((normalize != 0) && !(en >= GRO_EULERC_MIN_NORM2)) {
        return GRO_APPC_EBADIN;
    }
    if (!isfinite(en)) {
        return GRO_APPC_EBADIN;
    }
    c[0][0] = s1 - s2 - s3 + s4;
    c[0][1] = 2.0 * (q1 * q2 + q3 * q4);
    c[0][2] = 2.0 * (q1 * q3 - q2 * q4);
    c[1][0] = 2.0 * (q1 * q2 - q3 * q4);
    c[1][1] = -s1 + s2 - s3 + s4;
    c[1][2] = 2.0 * (q2 * q3 + q1 * q4);
    c[2][0] = 2.0 * (q1 * q3 + q2 * q4);
    c[2][1] = 2.0 * (q2 * q3 - q1 * q4);
    c[2][2] = -s1 - s2 + s3 + s4;
    if (normalize != 0) {
        for (r = 0; r < 3; ++r) {
            for (k = 0; k < 3; ++k) {
                c[r][k] /= en;
            }
        }
    }
    return GRO_APPC_OK;
}

/* Seed Sec 5.2.2.2 EPO = QOA (x) EPA (printed form, verified by digest C sec 2.9). */
void gro_quat_mul(const double a[4], const double b[4], double r[4])
{
    double o[4];
    if ((a == NULL) || (b == NULL) || (r == NULL)) {
        return;
    }
    o[0] = a[3] * b[0] + a[2] * b[1] - a[1] * b[2] + a[0] * b[3];
    o[1] = -a[2] * b[0] + a[3] * b[1] + a[0] * b[2] + a[1] * b[3];
    o[2] = a[1] * b[0] - a[0] * b[1] + a[3] * b[2] + a[2] * b[3];
    o[3] = -a[0] * b[0] - a[1] * b[1] - a[2] * b[2] + a[3] * b[3];
    r[0] = o[0];
    r[1] = o[1];
    r[2] = o[2];
    r[3] = o[3];
}

/* -------------------------------------------------------------------------------------- JD / DATE */

static int is_leap(int32_t y)
{
    return ((y % 4 == 0) && (y % 100 != 0)) || (y % 400 == 0);
}

static int32_t days_in_month(int32_t y, int32_t m)
{
    static const int32_t dm[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if ((m < 1) || (m > 12)) {
        return 0;
    }
    return (m == 2 && is_leap(y)) ? 29 : dm[m - 1];
}

static int date_ok(int32_t y, int32_t m, int32_t d)
{
    return (y >= 1583) && (y <= 9999) && (m >= 1) && (m <= 12) && (d >= 1) && (d <= days_in_month(y, m));
}

/* Fliegel & Van Flandern (1968): Gregorian date -> Julian day number (noon). C99 '/' truncates. */
static int64_t jdn_from_date(int32_t y, int32_t m, int32_t d)
{
    const int64_t yy = y, mm = m, dd = d;
    const int64_t a = (mm - 14) / 12;
    return (1461 * (yy + 4800 + a)) / 4 + (367 * (mm - 2 - 12 * a)) / 12 - (3 * ((yy + 4900 + a) / 100)) / 4 + dd -
           32075;
}

static void date_from_jdn(int64_t jdn, int32_t *y, int32_t *m, int32_t *d)
{
    int64_t l = jdn + 68569;
    const int64_t n = (4 * l) / 146097;
    int64_t i, j;
    l = l - (146097 * n + 3) / 4;
    i = (4000 * (l + 1)) / 1461001;
    l = l - (1461 * i) / 4 + 31;
    j = (80 * l) / 2447;
    *d = (int32_t)(l - (2447 * j) / 80);
    l = j / 11;
    *m = (int32_t)(j + 2 - 12 * l);
    *y = (int32_t)(100 * (n - 49) + i + l);
}

/* Seed C.1.9; GRO-C.1.9-R1. */
int gro_jd(const gro_cal_t *cal, double *jd)
{
    if (jd == NULL) {
        return GRO_APPC_EBADIN;
    }
    *jd = 0.0;
    if ((cal == NULL) || !date_ok(cal->year, cal->month, cal->day) || (cal->hour < 0) || (cal->hour > 23) ||
        (cal->minute < 0) || (cal->minute > 59) || !isfinite(cal->second) || (cal->second < 0.0) ||
        !(cal->second < 60.0)) {
        return GRO_APPC_EBADIN;
    }
    *jd = (double)jdn_from_date(cal->year, cal->month, cal->day) - 0.5 +
          ((double)cal->hour * 3600.0 + (double)cal->minute * 60.0 + cal->second) / 86400.0;
    return GRO_APPC_OK;
}

/* Seed C.1.3; GRO-C.1.3-R1. */
int gro_date(double jd, gro_cal_t *cal)
{
    double z, sec;
    int64_t jdn;

    if (cal == NULL) {
        return GRO_APPC_EBADIN;
    }
    cal->year = 1957;
    cal->month = 9;
    cal->day = 1;
    cal->hour = 0;
    cal->minute = 0;
    cal->second = 0.0;
    if (!isfinite(jd) || (jd < GRO_JD_MIN) || (jd > GRO_JD_MAX)) {
        return GRO_APPC_EBADIN;
    }
    z = floor(jd + 0.5);
    sec = (jd + 0.5 - z) * 86400.0;
    jdn = (int64_t)z;
    if (sec >= 86400.0) {
        sec -= 86400.0;
        ++jdn;
    }
    if (sec < 0.0) {
        sec = 0.0;
    }
    date_from_jdn(jdn, &cal->year, &cal->month, &cal->day);
    cal->hour = (int32_t)floor(sec / 3600.0);
    if (cal->hour > 23) {
        cal->hour = 23;
    }
    sec -= 3600.0 * (double)cal->hour;
    cal->minute = (int32_t)floor(sec / 60.0);
    if (cal->minute > 59) {
        cal->minute = 59;
    }
    sec -= 60.0 * (double)cal->minute;
    cal->second = (sec < 0.0) ? 0.0 : sec;
    return GRO_APPC_OK;
}

/* ------------------------------------------------------------------------- DCROSS, DGM*, DUNVEC */

/* Seed C.1.4; GRO-C.1.4-R1. */
int gro_dcross(const double a[3], const double b[3], double c[3])
{
    if (c == NULL) {
        return GRO_APPC_EBADIN;
    }
    if ((a == NULL) || (b == NULL) || !fsw_v3_finite(a) || !fsw_v3_finite(b)) {
        c[0] = c[1] = c[2] = 0.0;
        return GRO_APPC_EBADIN;
    }
    fsw_v3_cross(a, b, c);
    return GRO_APPC_OK;
}

static int dim_ok(int k)
{
    return (k >= 1) && (k <= GRO_DGM_MAX_DIM);
}

/* Seed C.1.5; GRO-C.1.5-R1. Column-major: (r, c) of an m-row matrix at r + m c. */
int gro_dgmprd(const double *a, const double *b, int m, int n, int p, double *c)
{
    double t[GRO_DGM_MAX_DIM * GRO_DGM_MAX_DIM];
    int r, k, j, bad = 0;

    if (c == NULL) {
        return GRO_APPC_EBADIN;
    }
    if (!dim_ok(m) || !dim_ok(n) || !dim_ok(p)) {
        return GRO_APPC_EBADIN;
    }
    if ((a == NULL) || (b == NULL)) {
        bad = 1;
    } else {
        for (k = 0; k < m * n; ++k) {
            bad |= !isfinite(a[k]);
        }
        for (k = 0; k < n * p; ++k) {
            bad |= !isfinite(b[k]);
        }
    }
    if (bad != 0) {
        for (k = 0; k < m * p; ++k) {
            c[k] = 0.0;
        }
        return GRO_APPC_EBADIN;
    }
    for (j = 0; j < p; ++j) {
        for (r = 0; r < m; ++r) {
            double s = 0.0;
            for (k = 0; k < n; ++k) {
                s += a[r + m * k] * b[k + n * j];
            }
            t[r + m * j] = s;
        }
    }
    for (k = 0; k < m * p; ++k) {
        c[k] = t[k];
    }
    return GRO_APPC_OK;
}

/* Seed C.1.6; GRO-C.1.6-R1. */
int gro_dgmtra(const double *a, int m, int n, double *at)
{
    double t[GRO_DGM_MAX_DIM * GRO_DGM_MAX_DIM];
    int r, k, bad = 0;

    if ((at == NULL) || !dim_ok(m) || !dim_ok(n)) {
        return GRO_APPC_EBADIN;
    }
    if (a == NULL) {
        bad = 1;
    } else {
        for (k = 0; k < m * n; ++k) {
            bad |= !isfinite(a[k]);
        }
    }
    if (bad != 0) {
        for (k = 0; k < m * n; ++k) {
            at[k] = 0.0;
        }
        return GRO_APPC_EBADIN;
    }
    for (r = 0; r < m; ++r) {
        for (k = 0; k < n; ++k) {
            t[k + n * r] = a[r + m * k]; /* AT is n x m: (k, r) */
        }
    }
    for (k = 0; k < m * n; ++k) {
        at[k] = t[k];
    }
    return GRO_APPC_OK;
}

/* Seed C.1.7; GRO-C.1.7-R1. */
int gro_dunvec(const double v[3], double u[3], double *mag)
{
    double n;
    if ((u == NULL) || (mag == NULL)) {
        return GRO_APPC_EBADIN;
    }
    u[0] = u[1] = u[2] = 0.0;
    *mag = 0.0;
    if ((v == NULL) || !fsw_v3_finite(v)) {
        return GRO_APPC_EBADIN;
    }
    n = fsw_v3_unit(v, u);
    if (!(n > 0.0)) {
        return isfinite(fsw_v3_norm(v)) ? GRO_APPC_ESINGULAR : GRO_APPC_EBADIN;
    }
    *mag = n;
    return GRO_APPC_OK;
}

/* ----------------------------------------------------------------------------------------- INVERT */

/* Seed C.1.10; GRO-C.1.10-R1. Gauss-Jordan with partial pivoting on [A | I]. */
int gro_invert3(const double a[3][3], const double c[3], double ainv[3][3], double x[3])
{
    double w[3][6];
    double amax = 0.0;
    int r, k, col;

    if (ainv == NULL) {
        return GRO_APPC_EBADIN;
    }
    for (r = 0; r < 3; ++r) {
        for (k = 0; k < 3; ++k) {
            ainv[r][k] = 0.0;
        }
    }
    if (x != NULL && c == NULL) {
        x[0] = x[1] = x[2] = 0.0;
    }
    if ((a == NULL) || !m3_finite(a) || ((c != NULL) && !fsw_v3_finite(c))) {
        if ((x != NULL) && (c != NULL)) {
            x[0] = x[1] = x[2] = 0.0;
        }
        return GRO_APPC_EBADIN;
    }
    for (r = 0; r < 3; ++r) {
        for (k = 0; k < 3; ++k) {
            w[r][k] = a[r][k];
            w[r][k + 3] = (r == k) ? 1.0 : 0.0;
            amax = fmax(amax, fabs(a[r][k]));
        }
    }
    for (col = 0; col < 3; ++col) {
        int piv = col;
        double pv;
        for (r = col + 1; r < 3; ++r) {
            if (fabs(w[r][col]) > fabs(w[piv][col])) {
                piv = r;
            }
        }
        if (!(fabs(w[piv][col]) > 1.0e-12 * amax)) {
            if ((x != NULL) && (c != NULL)) {
                x[0] = x[1] = x[2] = 0.0;
            }
            return GRO_APPC_ESINGULAR;
        }
        if (piv != col) {
            for (k = 0; k < 6; ++k) {
                const double t = w[col][k];
                w[col][k] = w[piv][k];
                w[piv][k] = t;
            }
        }
        pv = w[col][col];
        for (k = 0; k < 6; ++k) {
            w[col][k] /= pv;
        }
        for (r = 0; r < 3; ++r) {
            if (r != col) {
                const double f = w[r][col];
                for (k = 0; k < 6; ++k) {
                    w[r][k] -= f * w[col][k];
                }
            }
        }
    }
    for (r = 0; r < 3; ++r) {
        for (k = 0; k < 3; ++k) {
            ainv[r][k] = w[r][k + 3];
        }
    }
    if ((x != NULL) && (c != NULL)) {
        double cc[3];
        cc[0] = c[0];
        cc[1] = c[1];
        cc[2] = c[2];
        fsw_m3_mul_v((const double(*)[3])ainv, cc, x);
    }
    return GRO_APPC_OK;
}

/* ------------------------------------------------------------------------------------------ ORTHO */

/* Seed C.1.11 (column k normalised, digest C sec 7); GRO-C.1.11-R1. */
int gro_ortho(const double u[3], const double v[3], int i, int j, int k, double a[3][3])
{
    double uh[3], vxu[3], kh[3], jh[3], s, vn;
    int r;

    if (a == NULL) {
        return GRO_APPC_EBADIN;
    }
    set_identity(a);
    if ((u == NULL) || (v == NULL) || !fsw_v3_finite(u) || !fsw_v3_finite(v) || (i < 1) || (i > 3) || (j < 1) ||
        (j > 3) || (k < 1) || (k > 3) || (i == j) || (j == k) || (i == k)) {
        return GRO_APPC_EBADIN;
    }
    if (!(fsw_v3_unit(u, uh) > 0.0)) {
        return GRO_APPC_ESINGULAR;
    }
    vn = fsw_v3_norm(v);
    fsw_v3_cross(v, uh, vxu);
    s = fsw_v3_norm(vxu);
    if (!(s > 1.0e-9 * vn) || !(s > 0.0) || !isfinite(s)) {
        return GRO_APPC_ESINGULAR;
    }
    for (r = 0; r < 3; ++r) {
        kh[r] = vxu[r] / s;
    }
    fsw_v3_cross(uh, kh, jh); /* u x (v x u)/|v x u| */
    for (r = 0; r < 3; ++r) {
        a[r][i - 1] = uh[r];
        a[r][j - 1] = jh[r];
        a[r][k - 1] = kh[r];
    }
    if (fsw_m3_det((const double(*)[3])a) < 0.0) {
        for (r = 0; r < 3; ++r) {
            a[r][k - 1] = -kh[r];
        }
    }
    return GRO_APPC_OK;
}

/* --------------------------------------------------------------------------------- ROTMAT / ROTMT4 */

/* Seed C.1.12 A_1, A_2, A_3. */
int gro_axis_rot(int axis, double phi, double t[3][3])
{
    double c, s;
    if (t == NULL) {
        return GRO_APPC_EBADIN;
    }
    set_identity(t);
    if ((axis < 1) || (axis > 3) || !isfinite(phi)) {
        return GRO_APPC_EBADIN;
    }
    c = cos(phi);
    s = sin(phi);
    if (axis == 1) {
        t[1][1] = c;
        t[1][2] = s;
        t[2][1] = -s;
        t[2][2] = c;
    } else if (axis == 2) {
        t[0][0] = c;
        t[0][2] = -s;
        t[2][0] = s;
        t[2][2] = c;
    } else {
        t[0][0] = c;
        t[0][1] = s;
        t[1][0] = -s;
        t[1][1] = c;
    }
    return GRO_APPC_OK;
}

/* Seed C.1.12 T = A_i(phi1) A_j(phi2) A_k(phi3), first rotation rightmost; GRO-C.1.12-R1. */
int gro_rotmat(const int axis[3], const double ang[3], double t[3][3])
{
    double a0[3][3], a1[3][3], a2[3][3], tmp[3][3];
    int n;

    if (t == NULL) {
        return GRO_APPC_EBADIN;
    }
    set_identity(t);
    if ((axis == NULL) || (ang == NULL)) {
        return GRO_APPC_EBADIN;
    }
    for (n = 0; n < 3; ++n) {
        if ((axis[n] < 1) || (axis[n] > 3) || !isfinite(ang[n])) {
            return GRO_APPC_EBADIN;
        }
    }
    (void)gro_axis_rot(axis[0], ang[0], a0);
    (void)gro_axis_rot(axis[1], ang[1], a1);
    (void)gro_axis_rot(axis[2], ang[2], a2);
    fsw_m3_mul((const double(*)[3])a1, (const double(*)[3])a0, tmp);
    fsw_m3_mul((const double(*)[3])a2, (const double(*)[3])tmp, t);
    return GRO_APPC_OK;
}

int gro_rotmt4(const int axis[3], const float ang[3], float t[3][3])
{
    double ad[3], td[3][3];
    int r, k, rc;
    if (t == NULL) {
        return GRO_APPC_EBADIN;
    }
    if (ang == NULL) {
        for (r = 0; r < 3; ++r) {
            for (k = 0; k < 3; ++k) {
                t[r][k] = (r == k) ? 1.0f : 0.0f;
            }
        }
        return GRO_APPC_EBADIN;
    }
    ad[0] = (double)ang[0];
    ad[1] = (double)ang[1];
    ad[2] = (double)ang[2];
    rc = gro_rotmat(axis, ad, td);
    for (r = 0; r < 3; ++r) {
        for (k = 0; k < 3; ++k) {
            t[r][k] = (float)td[r][k];
        }
    }
    return rc;
}

/* ----------------------------------------------------------------------------------------- TCON */

#define TCON_EPOCH_JDN 2436083 /* Julian day number of 1957-09-01 (JD 2436082.5 at 0h) */
#define MS_PER_DAY 86400000LL

/* Seed C.1.13; GRO-C.1.13-R1. */
int gro_tcon20(double t_s, gro_tcon_t *out)
{
    int64_t ms, days, msd;
    int32_t y, m, d, hh, mi, ss, mmm;

    if (out == NULL) {
        return GRO_APPC_EBADIN;
    }
    out->yymmdd = 570901;
    out->hhmmssmmm = 0;
    if (!isfinite(t_s) || (t_s < 0.0) || (t_s > GRO_TCON_MAX_S)) {
        return GRO_APPC_EBADIN;
    }
    ms = (int64_t)floor(t_s * 1000.0 + 0.5);
    days = ms / MS_PER_DAY;
    msd = ms % MS_PER_DAY;
    date_from_jdn(TCON_EPOCH_JDN + days, &y, &m, &d);
    hh = (int32_t)(msd / 3600000LL);
    mi = (int32_t)((msd / 60000LL) % 60LL);
    ss = (int32_t)((msd / 1000LL) % 60LL);
    mmm = (int32_t)(msd % 1000LL);
    out->yymmdd = (y - 1900) * 10000 + m * 100 + d;
    out->hhmmssmmm = hh * 10000000 + mi * 100000 + ss * 1000 + mmm;
    return GRO_APPC_OK;
}

int gro_tcon20_packed(double t_s, double *packed)
{
    gro_tcon_t c;
    int rc;
    if (packed == NULL) {
        return GRO_APPC_EBADIN;
    }
    rc = gro_tcon20(t_s, &c);
    *packed = (double)c.yymmdd + (double)c.hhmmssmmm * 1.0e-9;
    return rc;
}

/* Seed C.1.14; GRO-C.1.14-R1. */
int gro_tcon40(const gro_tcon_t *in, double *t_s)
{
    int32_t y, m, d, hh, mi, ss, mmm;
    int64_t days, ms;

    if (t_s == NULL) {
        return GRO_APPC_EBADIN;
    }
    *t_s = 0.0;
    if ((in == NULL) || (in->yymmdd < 570901) || (in->hhmmssmmm < 0) || (in->hhmmssmmm > 235959999)) {
        return GRO_APPC_EBADIN;
    }
    y = 1900 + in->yymmdd / 10000;
    m = (in->yymmdd / 100) % 100;
    d = in->yymmdd % 100;
    hh = in->hhmmssmmm / 10000000;
    mi = (in->hhmmssmmm / 100000) % 100;
    ss = (in->hhmmssmmm / 1000) % 100;
    mmm = in->hhmmssmmm % 1000;
    if (!date_ok(y, m, d) || (hh > 23) || (mi > 59) || (ss > 59)) {
        return GRO_APPC_EBADIN;
    }
    days = jdn_from_date(y, m, d) - TCON_EPOCH_JDN;
    if (days < 0) {
        return GRO_APPC_EBADIN;
    }
    ms = days * MS_PER_DAY + (int64_t)hh * 3600000LL + (int64_t)mi * 60000LL + (int64_t)ss * 1000LL + (int64_t)mmm;
    *t_s = (double)ms / 1000.0;
    return GRO_APPC_OK;
}

int gro_tcon40_packed(double packed, double *t_s)
{
    gro_tcon_t c;
    double ip, fr;
    if (t_s == NULL) {
        return GRO_APPC_EBADIN;
    }
    *t_s = 0.0;
    if (!isfinite(packed) || (packed < 570901.0) || (packed >= 2.0e6)) {
        return GRO_APPC_EBADIN;
    }
    ip = floor(packed);
    fr = floor((packed - ip) * 1.0e9 + 0.5);
    if (fr > 235959999.0) {
        return GRO_APPC_EBADIN;
    }
    c.yymmdd = (int32_t)ip;
    c.hhmmssmmm = (int32_t)fr;
    return gro_tcon40(&c, t_s);
}

/* ---------------------------------------------------------------------------------------- FASTOX */

/* Seed C.2.1 C-8 Newton iteration; GRO-C.2.1-R1. */
int gro_kepler(double m_rad, double e, double *ecc_rad, int *iters)
{
    double turns, mr, ecc;
    int k, rc = GRO_APPC_ENOCONV;

    if (iters != NULL) {
        *iters = 0;
    }
    if (ecc_rad == NULL) {
        return GRO_APPC_EBADIN;
    }
    *ecc_rad = 0.0;
    if (!isfinite(m_rad) || !isfinite(e) || (e < 0.0) || !(e < 1.0) || (fabs(m_rad) > 1.0e9)) {
        return GRO_APPC_EBADIN;
    }
    turns = floor((m_rad + GRO_PI) / GRO_TWO_PI);
    mr = m_rad - turns * GRO_TWO_PI; /* [-pi, pi) */
    if (!(fabs(mr) > 0.0)) {         /* seed: M = 0 -> E = 0 */
        *ecc_rad = turns * GRO_TWO_PI;
        return GRO_APPC_OK;
    }
    ecc = (e < 0.8) ? mr : ((mr < 0.0) ? -GRO_PI : GRO_PI);
    for (k = 0; k < GRO_FASTOX_MAX_ITER; ++k) {
        const double corr = (mr + e * sin(ecc) - ecc) / (1.0 - e * cos(ecc));
        ecc += corr;
        if (iters != NULL) {
            *iters = k + 1;
        }
        if (fabs(corr) < GRO_FASTOX_TOL) {
            rc = GRO_APPC_OK;
            break;
        }
    }
    if (!isfinite(ecc)) {
        ecc = mr;
        rc = GRO_APPC_ENOCONV;
    }
    *ecc_rad = ecc + turns * GRO_TWO_PI;
    return rc;
}

/* Seed C.2.1 C-6..C-20 (C-13 with cos i; C-18..C-20 rebuilt); GRO-C.2.1-R1. */
int gro_fastox(const gro_kep_t *el, double t_s, double mu, unsigned opts, double r[3], double v[3], int *iters)
{
    double dt, n, mdot, raan_dot = 0.0, argp_dot = 0.0, raan, argp, m, ecc, ce, se, eta, rr, nu, u;
    double co, so, cw, sw, ci, si, p_hat[3], q_hat[3], h_hat[3], vk, tmp[3];
    int rc, k;
    const int want_v = ((opts & GRO_FASTOX_OPT_VEL) != 0u) ? 1 : 0;

    if (iters != NULL) {
        *iters = 0;
    }
    if (r == NULL || (want_v && v == NULL)) {
        return GRO_APPC_EBADIN;
    }
    r[0] = r[1] = r[2] = 0.0;
    if (v != NULL) {
        v[0] = v[1] = v[2] = 0.0;
    }
    if ((el == NULL) || !isfinite(el->a_km) || !isfinite(el->e) || !isfinite(el->i_rad) ||
        !isfinite(el->raan_rad) || !isfinite(el->argp_rad) || !isfinite(el->m0_rad) || !isfinite(el->epoch_s) ||
        !isfinite(t_s) || !isfinite(mu) || !(el->a_km > 0.0) || (el->e < 0.0) || !(el->e < 1.0) || !(mu > 0.0) ||
        (opts > (GRO_FASTOX_OPT_J2 | GRO_FASTOX_OPT_VEL))) {
        return GRO_APPC_EBADIN;
    }
    dt = t_s - el->epoch_s;
    if (!(fabs(dt) <= GRO_FASTOX_MAX_DT_S)) {
        return GRO_APPC_EBADIN;
    }
    n = sqrt(mu / (el->a_km * el->a_km * el->a_km));
    if (!isfinite(n) || !(n > 0.0)) {
        return GRO_APPC_EBADIN;
    }
    eta = sqrt(1.0 - el->e * el->e);
    mdot = n;
    if ((opts & GRO_FASTOX_OPT_J2) != 0u) {
        const double p = el->a_km * (1.0 - el->e * el->e);
        const double kk = GRO_J2_EARTH * (GRO_RE_EARTH_KM / p) * (GRO_RE_EARTH_KM / p);
        const double c = cos(el->i_rad);
        const double s2 = 1.0 - c * c;
        raan_dot = -1.5 * n * kk * c;
        argp_dot = 0.75 * n * kk * (4.0 - 5.0 * s2);
        mdot = n * (1.0 + 0.75 * kk * eta * (3.0 * c * c - 1.0));
    }
    raan = wrap_2pi(el->raan_rad + raan_dot * dt);
    argp = wrap_2pi(el->argp_rad + argp_dot * dt);
    m = wrap_2pi(el->m0_rad + mdot * dt); /* C-7, reduced (digest C sec 4 C.2.1 REC) */
    rc = gro_kepler(m, el->e, &ecc, iters);
    if (rc == GRO_APPC_EBADIN) {
        return rc;
    }
    ce = cos(ecc);
    se = sin(ecc);
    rr = el->a_km * (1.0 - el->e * ce);                                   /* C-11 */
    nu = atan2(eta * se / (1.0 - el->e * ce), (ce - el->e) / (1.0 - el->e * ce)); /* C-9, C-10 */
    u = argp + nu;
    co = cos(raan);
    so = sin(raan);
    ci = cos(el->i_rad);
    si = sin(el->i_rad);
    r[0] = rr * (cos(u) * co - sin(u) * so * ci); /* C-12 */
    r[1] = rr * (cos(u) * so + sin(u) * co * ci); /* C-13 (cos i, repaired) */
    r[2] = rr * (sin(u) * si);                    /* C-14 */
    if (want_v) {
        cw = cos(argp);
        sw = sin(argp);
        /* (k2, l2, m2) = perigee direction P; (k1, l1, m1) = Q (digest C sec 4 C.2.1). */
        p_hat[0] = co * cw - so * sw * ci;
        p_hat[1] = so * cw + co * sw * ci;
        p_hat[2] = sw * si;
        q_hat[0] = -co * sw - so * cw * ci;
        q_hat[1] = -so * sw + co * cw * ci;
        q_hat[2] = cw * si;
        vk = n * el->a_km / rr; /* dE/dt * a, C-16/C-17 */
        for (k = 0; k < 3; ++k) {
            v[k] = (mdot / n) * vk * (el->a_km * eta * ce * q_hat[k] - el->a_km * se * p_hat[k]); /* C-18..C-20 */
        }
        if ((opts & GRO_FASTOX_OPT_J2) != 0u) {
            const double zhat[3] = {0.0, 0.0, 1.0};
            h_hat[0] = so * si;
            h_hat[1] = -co * si;
            h_hat[2] = ci;
            fsw_v3_cross(h_hat, r, tmp);
            for (k = 0; k < 3; ++k) {
                v[k] += argp_dot * tmp[k];
            }
            fsw_v3_cross(zhat, r, tmp);
            for (k = 0; k < 3; ++k) {
                v[k] += raan_dot * tmp[k];
            }
        }
    }
    if (!fsw_v3_finite(r) || (want_v && !fsw_v3_finite(v))) {
        r[0] = r[1] = r[2] = 0.0;
        if (v != NULL) {
            v[0] = v[1] = v[2] = 0.0;
        }
        return GRO_APPC_EBADIN;
    }
    return rc;
}

/* ----------------------------------------------------------------------------------------- SMPOS */

typedef struct {
    double a;
    int8_t l, lp, f, d; /* multipliers of (C - G'), g, (C - O), D */
} lunar_term_t;

/* Table C-1: longitude terms, A in deg. */
static const lunar_term_t k_lon_terms[12] = {
    {+6.289, 1, 0, 0, 0},  {-1.274, 1, 0, 0, -2}, {+0.658, 0, 0, 0, 2},  {+0.213, 2, 0, 0, 0},
    {-0.185, 0, 1, 0, 0},  {-0.114, 0, 0, 2, 0},  {-0.059, 2, 0, 0, -2}, {-0.057, 1, 1, 0, -2},
    {+0.053, 1, 0, 0, 2},  {-0.046, 0, 1, 0, -2}, {+0.041, 1, -1, 0, 0}, {-0.035, 0, 0, 0, 1},
};

/* Table C-2: parallax terms, A in arcsec. */
static const lunar_term_t k_par_terms[9] = {
    {3422.7, 0, 0, 0, 0},  {186.5398, 1, 0, 0, 0}, {34.3117, 1, 0, 0, -2},
    {28.2373, 0, 0, 0, 2}, {10.1657, 2, 0, 0, 0},  {3.0861, 1, 0, 0, 2},
    {1.9178, 0, 1, 0, -2}, {1.4437, 1, 1, 0, -2},  {1.1528, 1, -1, 0, 0},
};

/* Ecliptic (of date) vector -> J2000 equatorial: P^T A_1(-eps) x. */
static void ecl_date_to_j2000(double jd, const double x[3], double out[3])
{
    const double tn = (jd - GRO_JD_1900) / 36525.0; /* Newcomb obliquity, centuries from 1900 */
    const double eps = (23.452294 - 0.0130125 * tn - 1.64e-6 * tn * tn + 5.03e-7 * tn * tn * tn) * DEG2RAD;
    const double t = (jd - GRO_JD_J2000) / 36525.0;
    const double zeta = t * (2306.2181 + t * (0.30188 + t * 0.017998)) * ARCSEC2RAD;
    const double z = t * (2306.2181 + t * (1.09468 + t * 0.018203)) * ARCSEC2RAD;
    const double theta = t * (2004.3109 + t * (-0.42665 - t * 0.041833)) * ARCSEC2RAD;
    double a1[3][3], pz[3][3], pt[3][3], pzeta[3][3], tmp[3][3], p[3][3], eq[3];
    (void)gro_axis_rot(1, -eps, a1);
    fsw_m3_mul_v((const double(*)[3])a1, x, eq);
    (void)gro_axis_rot(3, -z, pz);
    (void)gro_axis_rot(2, theta, pt);
    (void)gro_axis_rot(3, -zeta, pzeta);
    fsw_m3_mul((const double(*)[3])pt, (const double(*)[3])pzeta, tmp);
    fsw_m3_mul((const double(*)[3])pz, (const double(*)[3])tmp, p); /* J2000 -> date */
    fsw_m3t_mul_v((const double(*)[3])p, eq, out);
}

static void sph_to_vec(double lon, double lat, double dist, double out[3])
{
    out[0] = dist * cos(lat) * cos(lon);
    out[1] = dist * cos(lat) * sin(lon);
    out[2] = dist * sin(lat);
}

/* Seed C.2.2; GRO-C.2.2-R1. */
int gro_smpos(double jd, gro_smpos_t *out)
{
    double d, d2, d3, sl, sg, dl, f, es, lon, perig, node, elong, inc, mp, fa, gw, dw, dlon, par, uu, lmn, x[3];
    int k;

    if (out == NULL) {
        return GRO_APPC_EBADIN;
    }
    out->sun_lon_rad = out->sun_dist_km = 0.0;
    out->moon_lon_rad = out->moon_lat_rad = out->moon_dist_km = 0.0;
    for (k = 0; k < 3; ++k) {
        out->sun_eci_km[k] = 0.0;
        out->moon_eci_km[k] = 0.0;
    }
    if (!isfinite(jd) || (jd < GRO_JD_MIN) || (jd > GRO_JD_MAX)) {
        return GRO_APPC_EBADIN;
    }
    d = jd - GRO_JD_1900;
    d2 = d * d;
    d3 = d2 * d;
    /* Sun (C.2.2.1). */
    sl = wrap_360(279.696678 + 0.9856473354 * d + 2.267e-13 * d2);
    sg = wrap_360(358.475845 + 0.985600267 * d - 1.12e-13 * d2 - 7e-20 * d3);
    es = 0.016751;
    dl = 1.918 * sind(sg) + 0.0201 * sind(2.0 * sg);
    f = sg + dl;
    out->sun_lon_rad = wrap_2pi(wrap_360(sl + dl) * DEG2RAD);
    out->sun_dist_km = GRO_AU_KM * (1.0 - es * es) / (1.0 + es * cosd(f));
    /* Moon (C.2.2.2). */
    lon = 270.434164 + 13.1763965268 * d - 8.5e-13 * d2 + 3.9e-20 * d3;
    perig = 334.329356 + 0.1114040803 * d - 7.739e-12 * d2 - 2.6e-19 * d3;
    node = 259.183275 - 0.0529539222 * d + 1.557e-12 * d2 + 5e-20 * d3; /* printed 0.529539222 */
    elong = 350.737486 + 12.1907491914 * d - 1.076e-12 * d2 + 3.9e-20 * d3;
    inc = 5.145396374 * DEG2RAD;
    mp = wrap_360(lon - perig);
    fa = wrap_360(lon - node);
    gw = sg;
    dw = wrap_360(elong);
    dlon = 0.0;
    for (k = 0; k < 12; ++k) {
        const lunar_term_t *t = &k_lon_terms[k];
        dlon += t->a * sind((double)t->l * mp + (double)t->lp * gw + (double)t->f * fa + (double)t->d * dw);
    }
    par = 0.0;
    for (k = 0; k < 9; ++k) {
        const lunar_term_t *t = &k_par_terms[k];
        par += t->a * cosd((double)t->l * mp + (double)t->lp * gw + (double)t->f * fa + (double)t->d * dw);
    }
    uu = wrap_360(lon + dlon - node) * DEG2RAD;
    lmn = atan2(sin(uu) * cos(inc), cos(uu)); /* lambda - Omega, quadrant of C' - Omega */
    out->moon_lon_rad = wrap_2pi(wrap_360(node) * DEG2RAD + lmn);
    out->moon_lat_rad = atan(sin(lmn) * tan(inc));
    out->moon_dist_km = GRO_SMPOS_MOON_RHO_KM / sin(par * ARCSEC2RAD);
    /* Frames. */
    sph_to_vec(out->sun_lon_rad, 0.0, out->sun_dist_km, x);
    ecl_date_to_j2000(jd, x, out->sun_eci_km);
    sph_to_vec(out->moon_lon_rad, out->moon_lat_rad, out->moon_dist_km, x);
    ecl_date_to_j2000(jd, x, out->moon_eci_km);
    return GRO_APPC_OK;
}
