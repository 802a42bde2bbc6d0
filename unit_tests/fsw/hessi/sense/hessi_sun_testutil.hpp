// Shared helpers of the HESSI Sun sensor tests (test_hessi_css.cpp, test_hessi_fss.cpp, test_hessi_sas.cpp):
// an independent vector algebra and the ideal CSS model I_i = sf * max(0, n_i . S) with the P-05
// boresights rebuilt from their definition (digest Sec 7), never the flight code's own tables.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "test_rng.hpp"

namespace hessi_sun_test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  // [rad/deg]
constexpr double kSf = 1.3e-3;        // sf_CSS [A] (P-04)
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using testutil::Rng;

struct V3 {
    double x, y, z;
};

inline double Dot(const V3 &a, const V3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 Cross(const V3 &a, const V3 &b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 Unit(const V3 &a)
{
    const double l = std::sqrt(Dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}
inline V3 FromArr(const double *s) { return {s[0], s[1], s[2]}; }
// Angle between two vectors [rad] (atan2 form, accurate for small angles).
inline double Angle(const V3 &a, const V3 &b)
{
    const V3 c = Cross(a, b);
    return std::atan2(std::sqrt(Dot(c, c)), Dot(a, b));
}
inline std::string Sci(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3e", v);
    return buf;
}
inline bool AllFinite(const double *v, int n)
{
    for (int i = 0; i < n; i++) {
        if (!std::isfinite(v[i])) {
            return false;
        }
    }
    return true;
}

// P-05 boresights rebuilt from their definition: psi_j = 0, 90, 180, 270 deg, cant e = atan(1/sqrt 2),
// CSS 2j+1 has +sin e, CSS 2j+2 has -sin e.
inline V3 Boresight(int i)
{
    const double e = std::atan(1.0 / std::sqrt(2.0));
    const double psi = (i / 2) * 90.0 * kDeg;
    const double sgn = (i % 2 == 0) ? 1.0 : -1.0;
    return {std::cos(e) * std::cos(psi), std::cos(e) * std::sin(psi), sgn * std::sin(e)};
}

// Ideal CSS currents for Sun direction s [A] (digest Sec 7: I_i = sf * max(0, n_i . S)).
inline void Currents(const V3 &s, double out[8], double sf = kSf)
{
    for (int i = 0; i < 8; i++) {
        out[i] = sf * std::max(0.0, Dot(Boresight(i), s));
    }
}


}  // namespace hessi_sun_test
