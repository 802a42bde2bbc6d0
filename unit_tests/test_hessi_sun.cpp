// Unit tests: HESSI Sun sensor processing (seed Sec 4.2 CSS, Sec 4.3 FSS, Sec 4.4 SAS;
// digest E-CSS, E-CSS-2, E-FSS, E-SAS; U-06..U-10, S-11 coverage in unit form).
// Requirements: HESSI-4.2-R1..R9, HESSI-4.3-R1..R7, HESSI-4.4-R1..R5, HESSI-3.2-R8, HESSI-3.3-R1,
// HESSI-3.3-R2, HESSI-3.3-R5.
// Expected values come from the digest (golden tables and examples) or from independent models
// written here: CSS currents I_i = sf * max(0, n_i . S) with the P-05 boresights rebuilt from their
// definition; the FSS closed-form inverse model of digest E-FSS; the SAS truth of an inertially
// fixed Sun seen from a body spinning at +Omega about Z_B, S_body(t) = R_z(-Omega t) S_I.
#include <gtest/gtest.h>
#include "test_rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

extern "C" {
#include "hessi_params.h"
#include "hessi_css.h"
#include "hessi_fss.h"
#include "hessi_sas.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  // [rad/deg]
constexpr double kSf = 1.3e-3;        // sf_CSS [A] (P-04)
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using testutil::Rng;

struct V3 {
    double x, y, z;
};

double Dot(const V3 &a, const V3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 Cross(const V3 &a, const V3 &b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 Unit(const V3 &a)
{
    const double l = std::sqrt(Dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}
V3 FromArr(const double *s) { return {s[0], s[1], s[2]}; }
// Angle between two vectors [rad] (atan2 form, accurate for small angles).
double Angle(const V3 &a, const V3 &b)
{
    const V3 c = Cross(a, b);
    return std::atan2(std::sqrt(Dot(c, c)), Dot(a, b));
}
std::string Sci(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3e", v);
    return buf;
}
bool AllFinite(const double *v, int n)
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
V3 Boresight(int i)
{
    const double e = std::atan(1.0 / std::sqrt(2.0));
    const double psi = (i / 2) * 90.0 * kDeg;
    const double sgn = (i % 2 == 0) ? 1.0 : -1.0;
    return {std::cos(e) * std::cos(psi), std::cos(e) * std::sin(psi), sgn * std::sin(e)};
}

// Ideal CSS currents for Sun direction s [A] (digest Sec 7: I_i = sf * max(0, n_i . S)).
void Currents(const V3 &s, double out[8], double sf = kSf)
{
    for (int i = 0; i < 8; i++) {
        out[i] = sf * std::max(0.0, Dot(Boresight(i), s));
    }
}

class HessiSunCss : public ::testing::Test {
protected:
    void SetUp() override
    {
        hessi_params_init(&p_);
        hessi_css_cfg_default(&cal_);
        hessi_css_init(&st_);
    }
    void Step(const double cur[8]) { hessi_css_step(&st_, &p_, cur); }
    hessi_params_t p_;
    hessi_css_cfg_t cal_;  // the P-05 table (hessi_css_init loads the same into st_.cfg)
    hessi_css_state_t st_;
};

// ------------------------------------------------------------------------------------------------
// CSS (seed Sec 4.2)
// ------------------------------------------------------------------------------------------------

// HESSI-4.2-R1, HESSI-3.1-R3, P-05: the default calibration is the printed P-05 table (6 decimals)
// and the boresights are unit vectors.
TEST_F(HessiSunCss, CalDefaultIsP05Table_HESSI_4_2_R1)
{
    const double table[8][3] = {
        {+0.816497, 0, +0.577350}, {+0.816497, 0, -0.577350}, {0, +0.816497, +0.577350},
        {0, +0.816497, -0.577350}, {-0.816497, 0, +0.577350}, {-0.816497, 0, -0.577350},
        {0, -0.816497, +0.577350}, {0, -0.816497, -0.577350}};
    for (int i = 0; i < 8; i++) {
        double l2 = 0.0;
        for (int c = 0; c < 3; c++) {
            EXPECT_NEAR(cal_.n[i][c], table[i][c], 1e-6) << "CSS " << i + 1 << " comp " << c;
            l2 += cal_.n[i][c] * cal_.n[i][c];
        }
        EXPECT_NEAR(l2, 1.0, 1e-14);
        const V3 b = Boresight(i);
        EXPECT_NEAR(Angle(FromArr(cal_.n[i]), b), 0.0, 1e-12);
    }
}

// U-06 golden case 1, HESSI-4.2-R7 (k >= 4 least squares), HESSI-4.2-R3: S = (0,0,1) lights
// CSS 1, 3, 5, 7 at 0.75056 mA.
TEST_F(HessiSunCss, U06_Zenith_FourSensorsLeastSquares_HESSI_4_2_R7)
{
    double cur[8];
    Currents({0, 0, 1}, cur);
    const double golden_ma[8] = {0.75056, 0, 0.75056, 0, 0.75056, 0, 0.75056, 0};
    for (int i = 0; i < 8; i++) {
        EXPECT_NEAR(cur[i] * 1e3, golden_ma[i], 5e-6) << "CSS " << i + 1;
    }
    Step(cur);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.k, 4u);
    EXPECT_EQ(st_.lit_mask, 0x55u);
    EXPECT_NEAR(st_.s[0], 0.0, 1e-12);
    EXPECT_NEAR(st_.s[1], 0.0, 1e-12);
    EXPECT_NEAR(st_.s[2], 1.0, 1e-12);
    EXPECT_EQ(st_.n_degenerate, 0u);
}

// U-06 golden case 2, HESSI-4.2-R6 (k = 3 inverse), HESSI-4.2-R3 (CSS2 at 0.036 mA below threshold).
TEST_F(HessiSunCss, U06_ThreeSensorsInverse_HESSI_4_2_R6)
{
    double cur[8];
    Currents({0.6, 0, 0.8}, cur);
    const double golden_ma[8] = {1.23731, 0.03642, 0.60044, 0, 0, 0, 0.60044, 0};
    for (int i = 0; i < 8; i++) {
        EXPECT_NEAR(cur[i] * 1e3, golden_ma[i], 5e-6) << "CSS " << i + 1;
    }
    Step(cur);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.k, 3u);
    EXPECT_EQ(st_.lit_mask, 0x45u);  // CSS 1, 3, 7
    EXPECT_NEAR(st_.s[0], 0.6, 1e-12);
    EXPECT_NEAR(st_.s[1], 0.0, 1e-12);
    EXPECT_NEAR(st_.s[2], 0.8, 1e-12);
}

// U-06 golden case 3, HESSI-4.2-R5 (k = 2): S = +X_B lights CSS 1 and 2 at 1.06145 mA; S1 = 0.
TEST_F(HessiSunCss, U06_TwoSensorsOnXAxis_HESSI_4_2_R5)
{
    double cur[8];
    Currents({1, 0, 0}, cur);
    EXPECT_NEAR(cur[0] * 1e3, 1.06145, 5e-6);
    EXPECT_NEAR(cur[1] * 1e3, 1.06145, 5e-6);
    Step(cur);
    EXPECT_EQ(st_.k, 2u);
    EXPECT_NEAR(st_.s[0], 1.0, 1e-7);
    EXPECT_NEAR(st_.s[1], 0.0, 1e-7);
    EXPECT_NEAR(st_.s[2], 0.0, 1e-7);
    EXPECT_NEAR(std::sqrt(Dot(FromArr(st_.s), FromArr(st_.s))), 1.0, 1e-12);
}

// U-06 golden case 4, HESSI-4.2-R5: S = (0.3, -0.5, 0.812404)/|.| lights CSS1 (0.92819 mA) and
// CSS7 (1.14048 mA); exact on the first pass (S_prev = (0,0,1)).
TEST_F(HessiSunCss, U06_TwoSensorsFirstPass_HESSI_4_2_R5)
{
    const V3 s = Unit({0.3, -0.5, 0.812404});
    double cur[8];
    Currents(s, cur);
    EXPECT_NEAR(cur[0] * 1e3, 0.92819, 5e-6);
    EXPECT_NEAR(cur[6] * 1e3, 1.14048, 5e-6);
    Step(cur);
    EXPECT_EQ(st_.k, 2u);
    EXPECT_EQ(st_.lit_mask, 0x41u);
    EXPECT_LT(Angle(FromArr(st_.s), s), 2e-6 * kDeg);
    EXPECT_EQ(st_.have_prev, 1u);
    EXPECT_NEAR(st_.s_prev[0], s.x, 1e-9);
}

// U-07, HESSI-4.2-R5: both candidates distinct; S_prev = truth picks the truth, S_prev = mirror
// picks the mirror (reflection of S in the plane of n_1, n_2).
TEST_F(HessiSunCss, U07_TwoSensorDisambiguationBothWays_HESSI_4_2_R5)
{
    const V3 s = Unit({0.3, -0.5, 0.812404});
    const V3 e1 = Unit(Cross(Boresight(6), Boresight(0)));  // (n_2 x n_1)/|.|, n_1 = CSS1, n_2 = CSS7
    const double s1 = Dot(s, e1);
    ASSERT_GT(std::fabs(s1), 0.1);  // candidates clearly distinct
    const V3 mirror = {s.x - 2 * s1 * e1.x, s.y - 2 * s1 * e1.y, s.z - 2 * s1 * e1.z};
    double cur[8];
    Currents(s, cur);

    st_.have_prev = 1u;
    st_.s_prev[0] = s.x;
    st_.s_prev[1] = s.y;
    st_.s_prev[2] = s.z;
    Step(cur);
    EXPECT_LT(Angle(FromArr(st_.s), s), 1e-9);
    EXPECT_EQ(st_.sign_choice, s1 >= 0 ? HESSI_CSS_SIGN_PLUS : HESSI_CSS_SIGN_MINUS);

    st_.s_prev[0] = mirror.x;
    st_.s_prev[1] = mirror.y;
    st_.s_prev[2] = mirror.z;
    Step(cur);
    EXPECT_LT(Angle(FromArr(st_.s), mirror), 1e-9);
    EXPECT_EQ(st_.sign_choice, s1 >= 0 ? HESSI_CSS_SIGN_MINUS : HESSI_CSS_SIGN_PLUS);
    EXPECT_GT(Angle(s, mirror), 0.2);
}

// U-07, HESSI-4.2-R5, OCR-13: radicand < 0 (currents x 1.05) -> S1 = 0, unit result, no NaN.
TEST_F(HessiSunCss, U07_NegativeRadicandClampedNoNaN_HESSI_4_2_R5)
{
    double cur[8];
    Currents({1, 0, 0}, cur);
    for (double &c : cur) {
        c *= 1.05;
    }
    Step(cur);
    EXPECT_EQ(st_.k, 2u);
    EXPECT_EQ(st_.n_clamp, 1u);
    ASSERT_TRUE(AllFinite(st_.s, 3));
    EXPECT_NEAR(std::sqrt(Dot(FromArr(st_.s), FromArr(st_.s))), 1.0, 1e-12);
    // S1 = 0: the result lies in the plane of n_1, n_2 (e1 = +-Y), i.e. along +X here
    EXPECT_NEAR(st_.s[1], 0.0, 1e-12);
    EXPECT_NEAR(st_.s[0], 1.0, 1e-12);

    // an asymmetric case: S in the CSS1/CSS7 pair region, scaled so 1 - S2^2 - S3^2 < 0
    hessi_css_init(&st_);
    Currents(Unit({0.3, -0.5, 0.812404}), cur);
    cur[0] *= 1.6;
    cur[6] *= 1.6;
    Step(cur);
    EXPECT_EQ(st_.n_clamp, 1u);
    ASSERT_TRUE(AllFinite(st_.s, 3));
    const V3 e1 = Unit(Cross(Boresight(6), Boresight(0)));
    EXPECT_NEAR(Dot(FromArr(st_.s), e1), 0.0, 1e-12);
}

// U-08, HESSI-4.2-R3, HESSI-4.2-R8, OCR-12: all currents <= threshold -> SPI = 0, k = 0, S held.
TEST_F(HessiSunCss, U08_AllBelowThresholdHoldsVector_HESSI_4_2_R8)
{
    double cur[8];
    Currents(Unit({0.2, 0.1, 0.9}), cur);
    Step(cur);
    ASSERT_EQ(st_.spi, 1u);
    const double held[3] = {st_.s[0], st_.s[1], st_.s[2]};
    const double below[8] = {4.9e-4, 0, 3e-4, 1e-4, 0.0004999, 0, 0, 2e-4};
    Step(below);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.k, 0u);
    EXPECT_EQ(st_.lit_mask, 0u);
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], held[i]);
    }
    // before any solution the held vector is the zero "no data" vector
    hessi_css_init(&st_);
    Step(below);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.s[0], 0.0);
    EXPECT_EQ(st_.s[2], 0.0);
}

// U-08, HESSI-4.2-R3: exactly at threshold is not lit (strict >); one ulp above is lit (k = 1).
TEST_F(HessiSunCss, U08_ExactlyAtThresholdNotLit_HESSI_4_2_R3)
{
    const double thr = p_.v[HESSI_P_CSS_THRESH];
    double cur[8] = {thr, thr, thr, thr, thr, thr, thr, thr};
    Step(cur);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.k, 0u);
    cur[2] = std::nextafter(thr, 1.0);
    Step(cur);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.k, 1u);
    EXPECT_EQ(st_.lit_mask, 0x04u);
}

// HESSI-4.2-R4: k = 1 -> S_CSS = boresight of the lit sensor.
TEST_F(HessiSunCss, OneSensorGivesBoresight_HESSI_4_2_R4)
{
    double cur[8] = {0, 0, 0, 0, 0, 1.2e-3, 0, 0};
    Step(cur);
    EXPECT_EQ(st_.k, 1u);
    const V3 b = Boresight(5);
    EXPECT_NEAR(st_.s[0], b.x, 1e-12);
    EXPECT_NEAR(st_.s[1], b.y, 1e-12);
    EXPECT_NEAR(st_.s[2], b.z, 1e-12);
}

// HESSI-4.2-R5, digest E-CSS: the first-pass reference is (0,0,1); after a valid vector S_prev
// follows the last valid S_CSS, also through k = 0 cycles.
TEST_F(HessiSunCss, PreviousVectorReference_HESSI_4_2_R5)
{
    EXPECT_EQ(st_.have_prev, 0u);
    EXPECT_EQ(st_.s_prev[2], 1.0);
    // Sun below the XY plane in the CSS2/CSS8 (-Z) pair region: first pass picks the +Z-most
    // candidate (wrong one), after S_prev is seeded with a -Z vector it picks the right one.
    const V3 s = Unit({0.3, -0.5, -0.812404});
    double cur[8];
    Currents(s, cur);
    Step(cur);
    ASSERT_EQ(st_.k, 2u);
    const V3 e1 = Unit(Cross(Boresight(7), Boresight(1)));
    const V3 s_first = FromArr(st_.s);
    EXPECT_GE(Dot(s_first, e1) * e1.z, 0.0);  // sign(S1) = sign(e1 . (0,0,1))
    const double zero[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    Step(zero);  // k = 0: S_prev unchanged
    EXPECT_LT(Angle(FromArr(st_.s_prev), s_first), 1e-15);
    hessi_css_init(&st_);
    st_.have_prev = 1u;
    st_.s_prev[0] = 0.0;
    st_.s_prev[1] = 0.0;
    st_.s_prev[2] = -1.0;
    Step(cur);
    EXPECT_LT(Angle(FromArr(st_.s), s), 1e-9);
}

// DESIGN Sec 7 bad input, HESSI-4.2-R3: NaN / Inf currents are not lit and counted; bad
// CSS_THRESH / SF_CSS fall back to the launch defaults and are counted; never a NaN output.
TEST_F(HessiSunCss, BadInputCountedNoNaN_HESSI_4_2_R3)
{
    const V3 s = {0.6, 0, 0.8};
    double cur[8];
    Currents(s, cur);
    cur[1] = kNan;
    cur[3] = kInf;
    Step(cur);
    EXPECT_EQ(st_.n_bad_input, 1u);
    EXPECT_EQ(st_.k, 3u);
    EXPECT_LT(Angle(FromArr(st_.s), s), 1e-9);

    double all_nan[8];
    for (double &c : all_nan) {
        c = kNan;
    }
    Step(all_nan);
    EXPECT_EQ(st_.n_bad_input, 2u);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_TRUE(AllFinite(st_.s, 3));

    Currents(s, cur);
    p_.v[HESSI_P_CSS_THRESH] = kNan;
    p_.v[HESSI_P_SF_CSS] = 0.0;
    Step(cur);
    EXPECT_EQ(st_.n_bad_input, 3u);
    EXPECT_EQ(st_.k, 3u);  // default 0.5 mA threshold used
    EXPECT_LT(Angle(FromArr(st_.s), s), 1e-9);

    // huge currents: k = 8 least squares, finite unit result
    p_.v[HESSI_P_CSS_THRESH] = 0.0;
    p_.v[HESSI_P_SF_CSS] = 1.3e-3;
    double big[8] = {1e300, 1e300, 1e300, 1e300, 1e300, 1e300, 1e300, 1e300};
    Step(big);
    EXPECT_TRUE(AllFinite(st_.s, 3));
    EXPECT_EQ(st_.spi, 1u);
}

// E-CSS degenerate guards (HESSI-4.2-R5..R7): parallel boresights (k = 2) and a coplanar 3-set
// (|det N| = 0) fall back to the brightest lit boresight and are counted.
TEST_F(HessiSunCss, DegenerateGeometryFallsBack_HESSI_4_2_R6)
{
    hessi_css_cfg_t cal = cal_;
    for (int c = 0; c < 3; c++) {
        cal.n[1][c] = cal.n[0][c];  // CSS2 parallel to CSS1
    }
    ASSERT_EQ(hessi_css_load(&st_, &cal), HESSI_SUN_OK);  // unit boresights: a valid table
    double cur[8] = {0.9e-3, 1.1e-3, 0, 0, 0, 0, 0, 0};
    hessi_css_step(&st_, &p_, cur);
    EXPECT_EQ(st_.k, 2u);
    EXPECT_EQ(st_.n_degenerate, 1u);
    EXPECT_EQ(st_.fallback, 1u);
    EXPECT_NEAR(st_.s[0], cal.n[1][0], 1e-12);
    EXPECT_NEAR(st_.s[2], cal.n[1][2], 1e-12);

    // coplanar: CSS3 = (CSS1 + CSS5)/|.| = +Z, lies in the plane of CSS1 and CSS5
    cal = cal_;
    cal.n[2][0] = 0.0;
    cal.n[2][1] = 0.0;
    cal.n[2][2] = 1.0;
    ASSERT_EQ(hessi_css_load(&st_, &cal), HESSI_SUN_OK);
    double cur3[8] = {0.8e-3, 0, 1.2e-3, 0, 0.7e-3, 0, 0, 0};
    hessi_css_step(&st_, &p_, cur3);
    EXPECT_EQ(st_.k, 3u);
    EXPECT_EQ(st_.n_degenerate, 2u);
    EXPECT_NEAR(st_.s[2], 1.0, 1e-12);

    // a calibration full of NaN: the validated load rejects it whole (counted, nothing changed) ...
    for (int i = 0; i < 8; i++) {
        for (int c = 0; c < 3; c++) {
            cal.n[i][c] = kNan;
        }
    }
    EXPECT_EQ(hessi_css_load(&st_, &cal), HESSI_SUN_EINVAL);
    EXPECT_EQ(st_.n_rejected_loads, 1u);
    EXPECT_DOUBLE_EQ(st_.cfg.n[2][2], 1.0);
    // ... and a RAM table corrupted to NaN behind the load's back: no NaN out, SPI dropped
    st_.cfg = cal;
    const double s_before[3] = {st_.s[0], st_.s[1], st_.s[2]};
    hessi_css_step(&st_, &p_, cur3);
    EXPECT_EQ(st_.spi, 0u);
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], s_before[i]);
    }
}

// DESIGN.md Sec 7, P-05: the boresight table is validated whole (finite unit vectors); a rejected load
// is counted and leaves the table in effect unchanged; reset keeps the table.
TEST_F(HessiSunCss, BoresightLoadValidatedWhole_HESSI_4_2_R1)
{
    EXPECT_EQ(hessi_css_cfg_check(&cal_), HESSI_SUN_OK);
    EXPECT_EQ(hessi_css_cfg_check(nullptr), HESSI_SUN_EINVAL);
    hessi_css_cfg_t bad = cal_;
    bad.n[4][0] = 2.0 * bad.n[4][0];  // not a unit vector
    EXPECT_EQ(hessi_css_cfg_check(&bad), HESSI_SUN_EINVAL);
    EXPECT_EQ(hessi_css_load(&st_, &bad), HESSI_SUN_EINVAL);
    bad = cal_;
    bad.n[7][1] = kNan;
    EXPECT_EQ(hessi_css_load(&st_, &bad), HESSI_SUN_EINVAL);
    EXPECT_EQ(st_.n_rejected_loads, 2u);
    for (int i = 0; i < 8; i++) {
        for (int c = 0; c < 3; c++) {
            EXPECT_EQ(st_.cfg.n[i][c], cal_.n[i][c]);
        }
    }
    hessi_css_cfg_t swapped = cal_;  // CSS1 and CSS2 exchanged: still a valid table
    for (int c = 0; c < 3; c++) {
        swapped.n[0][c] = cal_.n[1][c];
        swapped.n[1][c] = cal_.n[0][c];
    }
    EXPECT_EQ(hessi_css_load(&st_, &swapped), HESSI_SUN_OK);
    double cur[8] = {1.0e-3, 0, 0, 0, 0, 0, 0, 0};  // only CSS1 lit: S = its (new) boresight
    Step(cur);
    EXPECT_NEAR(st_.s[2], cal_.n[1][2], 1e-12);
    hessi_css_reset(&st_);
    EXPECT_EQ(st_.cfg.n[0][2], cal_.n[1][2]);
    EXPECT_EQ(st_.n_rejected_loads, 2u);
    EXPECT_EQ(st_.n_cycles, 0u);
}

// 4 pi coverage sweep, HESSI-3.2-R8, HESSI-3.3-R1, HESSI-4.2-R2 (0.45 mA and 0.5 mA, OCR-14),
// HESSI-4.2-R4..R7, HESSI-4.2-R9: 20 000 random Sun directions, ideal sensors, P-05 geometry.
// SPI always 1; k >= 3 exact to 1e-6 rad; k = 2 is the truth or its mirror and exactly the truth
// with S_prev = truth; k = 1 within 6.5 deg. k fractions compared with the digest P-05 table.
TEST_F(HessiSunCss, CoverageSweep4Pi_HESSI_3_2_R8_HESSI_3_3_R1)
{
    const double thresholds[2] = {0.45e-3, 0.5e-3};
    // digest P-05 fractions [%] for k = 1, 2, 3, 4 at 69.7 deg (0.45 mA) and 67.4 deg (0.5 mA)
    const double frac_ref[2][4] = {{0.07, 51.0, 36.5, 12.4}, {1.0, 60.7, 29.4, 8.9}};
    const int kN = 20000;
    for (int t = 0; t < 2; t++) {
        p_.v[HESSI_P_CSS_THRESH] = thresholds[t];
        Rng rng(0x5EED0000u + static_cast<uint64_t>(t));
        int count[9] = {0};
        double max_err[9] = {0};
        for (int n = 0; n < kN; n++) {
            const double z = 2.0 * rng.Uniform() - 1.0;
            const double az = 2.0 * kPi * rng.Uniform();
            const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
            const V3 s = {r * std::cos(az), r * std::sin(az), z};
            double cur[8];
            Currents(s, cur);
            hessi_css_init(&st_);
            Step(cur);
            ASSERT_EQ(st_.spi, 1u) << "no coverage at " << s.x << "," << s.y << "," << s.z;
            ASSERT_TRUE(AllFinite(st_.s, 3));
            const int k = st_.k;
            count[k]++;
            double err = Angle(FromArr(st_.s), s);
            if (k == 2) {
                // first pass: the truth or its mirror in the plane of the two lit boresights
                int lit[2];
                int m = 0;
                for (int i = 0; i < 8; i++) {
                    if (st_.lit_mask & (1u << i)) {
                        lit[m++] = i;
                    }
                }
                const V3 e1 = Unit(Cross(Boresight(lit[1]), Boresight(lit[0])));
                const double s1 = Dot(s, e1);
                const V3 mir = {s.x - 2 * s1 * e1.x, s.y - 2 * s1 * e1.y, s.z - 2 * s1 * e1.z};
                const double e_m = Angle(FromArr(st_.s), mir);
                EXPECT_LT(std::min(err, e_m), 1e-6);
                // with the previous vector = truth the pick is the truth
                hessi_css_init(&st_);
                st_.have_prev = 1u;
                st_.s_prev[0] = s.x;
                st_.s_prev[1] = s.y;
                st_.s_prev[2] = s.z;
                Step(cur);
                err = Angle(FromArr(st_.s), s);
                EXPECT_LT(err, 1e-6);
            } else if (k >= 3) {
                EXPECT_LT(err, 1e-6);
            } else {
                EXPECT_LT(err, 6.5 * kDeg);
            }
            EXPECT_EQ(st_.n_degenerate, 0u);
            max_err[k] = std::max(max_err[k], err);
        }
        EXPECT_EQ(count[0], 0);
        EXPECT_EQ(count[5] + count[6] + count[7] + count[8], 0);  // never more than 4 lit
        for (int k = 1; k <= 4; k++) {
            const double pct = 100.0 * count[k] / kN;
            // binomial 1-sigma at 20 000 samples is <= 0.36 %; allow 1.5 % absolute
            EXPECT_NEAR(pct, frac_ref[t][k - 1], 1.5) << "threshold " << thresholds[t] << " k " << k;
            RecordProperty("thr" + std::to_string(t) + "_k" + std::to_string(k) + "_pct",
                           std::to_string(pct));
            RecordProperty("thr" + std::to_string(t) + "_k" + std::to_string(k) + "_maxerr_deg",
                           Sci(max_err[k] / kDeg));
        }
    }
}

// ------------------------------------------------------------------------------------------------
// FSS (seed Sec 4.3)
// ------------------------------------------------------------------------------------------------

// FSS inverse model (digest E-FSS closed form), written independently of the FSW decoder.
constexpr double kFssN = 1.4553;                // refractive index n
const double kFssT = std::sqrt(0.202644);       // reticle thickness t
constexpr double kFssAmp = 4.0;                 // A_fss [V] (P-09)

struct FssIn {
    uint8_t gx, gy;
    double v[4];  // sinx, cosx, siny, cosy [V]
    double nx, ny;
    double x, y;
    bool spi;
};

// s = Sun in the FSS frame; a0, b0 = offsets [rad]; mis = coarse misregistration [fine cycles].
FssIn FssForward(const V3 &s, double a0, double b0, double mis)
{
    FssIn in{};
    const double u = std::tan(std::atan(s.x / s.z) - a0);
    const double v = std::tan(std::atan(s.y / s.z) - b0);
    const double d = kFssT / std::sqrt(1.0 + (kFssN * kFssN - 1.0) * (u * u + v * v) / (kFssN * kFssN));
    in.x = u * d / kFssN;
    in.y = v * d / kFssN;
    in.nx = (in.x + 0.176) / 0.011;
    in.ny = (in.y + 0.176) / 0.011;
    auto code = [mis](double nn) {
        int nd = static_cast<int>(std::floor(2.0 * (nn - mis)));
        nd = std::min(63, std::max(0, nd));
        return static_cast<uint8_t>(nd ^ (nd >> 1));
    };
    in.gx = code(in.nx);
    in.gy = code(in.ny);
    in.v[0] = kFssAmp * std::sin(2.0 * kPi * in.nx);
    in.v[1] = kFssAmp * std::cos(2.0 * kPi * in.nx);
    in.v[2] = kFssAmp * std::sin(2.0 * kPi * in.ny);
    in.v[3] = kFssAmp * std::cos(2.0 * kPi * in.ny);
    in.spi = s.z > 0 && std::fabs(in.x) < 0.176 && std::fabs(in.y) < 0.176;
    return in;
}

V3 FromAngles(double a, double b) { return Unit({std::tan(a), std::tan(b), 1.0}); }

// Independent binary -> Gray (b XOR b>>1).
uint8_t ToGray(int b) { return static_cast<uint8_t>(b ^ (b >> 1)); }

// Seed Sec 4.3 steps 4-5: the reticle constants are a validated table (defaults = the seed's
// numbers); a rejected load is counted and changes nothing; reset keeps the table.
TEST(HessiSunFss, ReticleConstantsValidatedWhole_HESSI_4_3_R5)
{
    hessi_fss_state_t st;
    hessi_fss_init(&st);
    EXPECT_DOUBLE_EQ(st.cfg.pitch, 0.011);
    EXPECT_DOUBLE_EQ(st.cfg.offset, 0.176);
    EXPECT_DOUBLE_EQ(st.cfg.t2, 0.202644);
    EXPECT_DOUBLE_EQ(st.cfg.n2m1, 1.117898);
    EXPECT_DOUBLE_EQ(st.cfg.n, 1.4553);
    EXPECT_EQ(hessi_fss_cfg_check(&st.cfg), HESSI_SUN_OK);
    EXPECT_EQ(hessi_fss_cfg_check(nullptr), HESSI_SUN_EINVAL);
    hessi_fss_cfg_t c = st.cfg;
    c.pitch = 0.0;
    EXPECT_EQ(hessi_fss_load(&st, &c), HESSI_SUN_EINVAL);
    c = st.cfg;
    c.t2 = kNan;
    EXPECT_EQ(hessi_fss_load(&st, &c), HESSI_SUN_EINVAL);
    c = st.cfg;
    c.n = 1.5;  // n^2 - 1 = 1.25, not 1.117898
    EXPECT_EQ(hessi_fss_load(&st, &c), HESSI_SUN_EINVAL);
    EXPECT_EQ(st.n_rejected_loads, 3u);
    EXPECT_DOUBLE_EQ(st.cfg.n, 1.4553);
    c = st.cfg;
    c.offset = 0.17;  // a valid table: N = 16 now decodes to X = 0.176 - 0.17
    EXPECT_EQ(hessi_fss_load(&st, &c), HESSI_SUN_OK);
    hessi_params_t p;
    hessi_params_init(&p);
    const double v[4] = {0.0, 4.0, 0.0, 4.0};  // N_f = 0 -> Nbar = N_d + 1 = 33 -> N = 16
    hessi_fss_step(&st, &p, ToGray(32), ToGray(32), v);
    ASSERT_EQ(st.valid, 1u);
    EXPECT_NEAR(st.xy[0], 0.011 * 16.0 - 0.17, 1e-15);
    hessi_fss_reset(&st);
    EXPECT_EQ(st.valid, 0u);
    EXPECT_DOUBLE_EQ(st.cfg.offset, 0.17);
    EXPECT_EQ(st.n_rejected_loads, 3u);
}

// U-09, HESSI-4.3-R3, OCR-08: the digest Gray -> binary pairs, and the full 6-bit bijection.
TEST(HessiSunFss, U09_GrayToBinary_HESSI_4_3_R3)
{
    const uint8_t pairs[6][2] = {{48, 32}, {61, 41}, {22, 27}, {1, 1}, {43, 50}, {44, 55}};
    for (const auto &pr : pairs) {
        EXPECT_EQ(hessi_gray_to_binary6(pr[0]), pr[1]) << "gray " << int(pr[0]);
    }
    for (int b = 0; b < 64; b++) {
        EXPECT_EQ(hessi_gray_to_binary6(ToGray(b)), b);
    }
    EXPECT_EQ(hessi_gray_to_binary6(0x40u | 48u), 32u);  // bits above bit 5 ignored
}

// U-09 golden table, HESSI-4.3-R2..R7: (1) the independent inverse model reproduces the digest's
// X, N, N_d, Gray; (2) decoding the table's own (Gray, N) gives alpha, beta within 2e-5 deg (the
// table's N has 5 decimals: 5e-6 cycles = 1e-5 deg); (3) decoding the exact forward N is < 1e-5 deg.
TEST(HessiSunFss, U09_GoldenTable_HESSI_4_3_R6)
{
    struct Row {
        double a, b, x, nx;
        int ndx, gx;
        double y, ny;
        int ndy, gy;
    };
    const Row rows[] = {
        {0, 0, 0, 16.00000, 32, 48, 0, 16.00000, 32, 48},
        {0.1, 0, 0.000540, 16.04908, 32, 48, 0, 16.00000, 32, 48},
        {10, -5, 0.053993, 20.90845, 41, 61, -0.026790, 13.56456, 27, 22},
        {-31, 20, -0.165546, 0.95037, 1, 1, 0.100279, 25.11628, 50, 43},
        {25, 25, 0.130081, 27.82556, 55, 44, 0.130081, 27.82556, 55, 44},
    };
    hessi_params_t p;
    hessi_params_init(&p);
    for (const Row &r : rows) {
        const FssIn in = FssForward(FromAngles(r.a * kDeg, r.b * kDeg), 0, 0, 0);
        EXPECT_NEAR(in.x, r.x, 5e-7);
        EXPECT_NEAR(in.y, r.y, 5e-7);
        EXPECT_NEAR(in.nx, r.nx, 5e-6);
        EXPECT_NEAR(in.ny, r.ny, 5e-6);
        EXPECT_EQ(in.gx, r.gx);
        EXPECT_EQ(in.gy, r.gy);
        EXPECT_EQ(hessi_gray_to_binary6(in.gx), r.ndx);
        EXPECT_EQ(hessi_gray_to_binary6(in.gy), r.ndy);

        // (2) from the table's numbers
        const double v[4] = {kFssAmp * std::sin(2 * kPi * r.nx), kFssAmp * std::cos(2 * kPi * r.nx),
                             kFssAmp * std::sin(2 * kPi * r.ny), kFssAmp * std::cos(2 * kPi * r.ny)};
        hessi_fss_state_t out;
        hessi_fss_init(&out);
        hessi_fss_step(&out, &p, static_cast<uint8_t>(r.gx), static_cast<uint8_t>(r.gy), v);
        ASSERT_EQ(out.valid, 1u);
        EXPECT_EQ(out.nd[0], r.ndx);
        EXPECT_EQ(out.nd[1], r.ndy);
        EXPECT_NEAR(out.n[0], r.nx, 1e-9);
        EXPECT_NEAR(out.n[1], r.ny, 1e-9);
        EXPECT_NEAR(out.xy[0], r.x, 1e-6);
        EXPECT_NEAR(out.xy[1], r.y, 1e-6);
        EXPECT_NEAR(out.alpha / kDeg, r.a, 2e-5);
        EXPECT_NEAR(out.beta / kDeg, r.b, 2e-5);

        // (3) from the exact forward model
        hessi_fss_step(&out, &p, in.gx, in.gy, in.v);
        ASSERT_EQ(out.valid, 1u);
        EXPECT_NEAR(out.alpha / kDeg, r.a, 1e-5);
        EXPECT_NEAR(out.beta / kDeg, r.b, 1e-5);
        const V3 s = FromAngles(r.a * kDeg, r.b * kDeg);
        EXPECT_LT(Angle(FromArr(out.s), s), 1e-5 * kDeg);
        EXPECT_NEAR(std::sqrt(Dot(FromArr(out.s), FromArr(out.s))), 1.0, 1e-12);
    }
}

// U-09 round trip, HESSI-4.3-R1..R7, HESSI-3.3-R2 (+-32 deg FOV), OCR-39: a grid over the FOV with
// coarse misregistration 0 and +-0.2 fine cycle; |alpha, beta error| < 1e-5 deg everywhere the
// inverse model reports the Sun in view.
TEST(HessiSunFss, U09_RoundTripFovGridWithMisregistration_HESSI_4_3_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const double mis[3] = {-0.2, 0.0, 0.2};
    int n_in = 0;
    double max_err_deg = 0.0;
    for (double m : mis) {
        for (int i = 0; i <= 129; i++) {
            // -31.995 .. +31.995 deg in 0.496 deg steps, endpoints included
            const double a = (-31.995 + i * (63.99 / 129.0)) * kDeg;
            for (int j = 0; j <= 129; j++) {
                const double b = (-31.995 + j * (63.99 / 129.0)) * kDeg;
                const FssIn in = FssForward(FromAngles(a, b), 0, 0, m);
                if (!in.spi) {
                    continue;
                }
                n_in++;
                hessi_fss_state_t out;
        hessi_fss_init(&out);
                hessi_fss_step(&out, &p, in.gx, in.gy, in.v);
                ASSERT_EQ(out.valid, 1u) << "a " << a / kDeg << " b " << b / kDeg << " mis " << m;
                const double ea = std::fabs(out.alpha - a) / kDeg;
                const double eb = std::fabs(out.beta - b) / kDeg;
                max_err_deg = std::max(max_err_deg, std::max(ea, eb));
                ASSERT_LT(ea, 1e-5);
                ASSERT_LT(eb, 1e-5);
            }
        }
    }
    EXPECT_GT(n_in, 3 * 129 * 129);  // the whole +-32 deg square is in view
    RecordProperty("max_err_deg", Sci(max_err_deg));
}

// P-09, HESSI-4.3-R6: FSS_ALPHA0/BETA0 are added to the decoded angles.
TEST(HessiSunFss, OffsetsApplied_HESSI_4_3_R6)
{
    hessi_params_t p;
    hessi_params_init(&p);
    p.v[HESSI_P_FSS_ALPHA0] = 0.005;
    p.v[HESSI_P_FSS_BETA0] = -0.003;
    const double a = 7.0 * kDeg;
    const double b = -12.0 * kDeg;
    const V3 s = FromAngles(a, b);
    const FssIn in = FssForward(s, 0.005, -0.003, 0);
    hessi_fss_state_t out;
        hessi_fss_init(&out);
    hessi_fss_step(&out, &p, in.gx, in.gy, in.v);
    ASSERT_EQ(out.valid, 1u);
    EXPECT_NEAR(out.alpha, a, 1e-5 * kDeg);
    EXPECT_NEAR(out.beta, b, 1e-5 * kDeg);
    EXPECT_LT(Angle(FromArr(out.s), s), 2e-5 * kDeg);
}

// U-09 N_f wrap, HESSI-4.3-R2, OCR-09: V_sin = -0.01, V_cos = 4 -> N_f = 0.9996 (not negative).
TEST(HessiSunFss, U09_FineFractionWrap_HESSI_4_3_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const double v[4] = {-0.01, 4.0, 0.0, 4.0};
    hessi_fss_state_t out;
        hessi_fss_init(&out);
    hessi_fss_step(&out, &p, ToGray(33), ToGray(32), v);
    EXPECT_NEAR(out.nf[0], 0.9996, 1e-5);
    EXPECT_NEAR(out.nf[0], 1.0 - std::atan2(0.01, 4.0) / (2 * kPi), 1e-13);
    EXPECT_EQ(out.nf[1], 0.0);
    ASSERT_EQ(out.valid, 1u);
    // N_d = 33, N_f >= 0.75 -> Nbar = 32 -> N_i = 16 -> N = 16.9996; N_d = 32, N_f < 0.25 -> 16.0
    EXPECT_NEAR(out.n[0], 16.0 + 0.9996021, 1e-6);
    EXPECT_NEAR(out.n[1], 16.0, 1e-12);
}

// HESSI-4.3-R3 (seed Sec 4.3 step 2 boundaries): N_f = 0.25 belongs to "0.25 <= N_f < 0.75"
// (Nbar = N_d) and N_f = 0.75 to "N_f >= 0.75" (Nbar = N_d - 1). atan2(+-4, 0)/(2 pi) is exactly
// 0.25 / -0.25 in binary floating point.
TEST(HessiSunFss, U09_MergeBoundaries_HESSI_4_3_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_fss_state_t out;
        hessi_fss_init(&out);
    const double q1[4] = {4.0, 0.0, 0.0, 4.0};   // N_f,x = 0.25
    hessi_fss_step(&out, &p, ToGray(33), ToGray(32), q1);
    ASSERT_EQ(out.valid, 1u);
    EXPECT_EQ(out.nf[0], 0.25);
    EXPECT_EQ(out.n[0], 16.25);  // Nbar = 33 -> N_i = 16
    const double q3[4] = {-4.0, 0.0, 0.0, 4.0};  // N_f,x = 0.75
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), q3);
    ASSERT_EQ(out.valid, 1u);
    EXPECT_EQ(out.nf[0], 0.75);
    EXPECT_EQ(out.n[0], 15.75);  // Nbar = 31 -> N_i = 15
}

// OCR-11, OCR-08, HESSI-4.3-R3, DESIGN Sec 7: Nbar < 0, Nbar > 63, a code > 63, NaN / Inf
// voltages, a dead fine signal and NaN offsets give valid = 0 and a finite (zero) output.
TEST(HessiSunFss, InvalidInputs_OCR11_HESSI_4_3_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_fss_state_t out;
        hessi_fss_init(&out);
    auto expect_invalid = [&out](uint8_t status) {
        EXPECT_EQ(out.valid, 0u);
        EXPECT_EQ(out.status, status);
        EXPECT_TRUE(AllFinite(out.s, 3));
        EXPECT_TRUE(std::isfinite(out.alpha) && std::isfinite(out.beta));
        EXPECT_EQ(out.s[2], 0.0);
    };
    const double ok[4] = {0.0, 4.0, 0.0, 4.0};   // N_f = 0
    const double f08[4] = {-4.0 * std::sin(0.4 * kPi), 4.0 * std::cos(0.4 * kPi), 0.0, 4.0};  // N_f = 0.8
    hessi_fss_step(&out, &p, ToGray(0), ToGray(32), f08);  // Nbar = -1
    expect_invalid(HESSI_FSS_NBAR_RANGE);
    hessi_fss_step(&out, &p, ToGray(63), ToGray(32), ok);  // Nbar = 64
    expect_invalid(HESSI_FSS_NBAR_RANGE);
    hessi_fss_step(&out, &p, ToGray(32), ToGray(63), ok);  // y axis Nbar = 64
    expect_invalid(HESSI_FSS_NBAR_RANGE);
    hessi_fss_step(&out, &p, 64u, ToGray(32), ok);
    expect_invalid(HESSI_FSS_BAD_CODE);
    hessi_fss_step(&out, &p, 255u, ToGray(32), ok);
    expect_invalid(HESSI_FSS_BAD_CODE);
    const double vnan[4] = {kNan, 4.0, 0.0, 4.0};
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), vnan);
    expect_invalid(HESSI_FSS_BAD_INPUT);
    const double vinf[4] = {0.0, 4.0, kInf, 4.0};
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), vinf);
    expect_invalid(HESSI_FSS_BAD_INPUT);
    const double vzero[4] = {0.0, 0.0, 0.0, 4.0};
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), vzero);
    expect_invalid(HESSI_FSS_LOW_SIGNAL);
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), nullptr);
    expect_invalid(HESSI_FSS_BAD_INPUT);
    p.v[HESSI_P_FSS_ALPHA0] = kNan;
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), ok);
    expect_invalid(HESSI_FSS_BAD_PARAM);
    p.v[HESSI_P_FSS_ALPHA0] = 0.0;
    hessi_fss_step(&out, &p, ToGray(32), ToGray(32), ok);
    EXPECT_EQ(out.valid, 1u);
    EXPECT_EQ(out.status, HESSI_FSS_OK);
    EXPECT_NEAR(out.s[2], 1.0, 1e-15);
    // every code x every quadrant: never a NaN, valid only with Nbar in 0..63
    for (int g = 0; g < 256; g += 1) {
        for (int q = 0; q < 8; q++) {
            const double ang = q * kPi / 4 + 0.1;
            const double v[4] = {4 * std::sin(ang), 4 * std::cos(ang), 4 * std::cos(ang), 4 * std::sin(ang)};
            hessi_fss_step(&out, &p, static_cast<uint8_t>(g), static_cast<uint8_t>(63 - (g & 63)), v);
            ASSERT_TRUE(AllFinite(out.s, 3));
            ASSERT_TRUE(std::isfinite(out.alpha) && std::isfinite(out.beta));
            if (out.valid) {
                ASSERT_LT(g, 64);
                ASSERT_NEAR(std::sqrt(Dot(FromArr(out.s), FromArr(out.s))), 1.0, 1e-12);
            }
        }
    }
}

// ------------------------------------------------------------------------------------------------
// SAS (seed Sec 4.4)
// ------------------------------------------------------------------------------------------------

class HessiSunSas : public ::testing::Test {
protected:
    void SetUp() override
    {
        hessi_params_init(&p_);
        hessi_sas_init(&st_);
        for (int i = 0; i < 8; i++) {
            x_[i] = -128;
            y_[i] = -128;
        }
    }
    hessi_params_t p_;
    hessi_sas_state_t st_;
    int8_t x_[8];
    int8_t y_[8];
};

// U-10, HESSI-4.4-R4, OCR-28: X = 64, Y = 0, Omega = 1.5708, dT = 2.5 s
// -> (-6.1706e-3, +6.1707e-3, 0.99996192). Pair 1 only, read this cycle (dT_1 = SAS_DELAY).
TEST_F(HessiSunSas, U10_GoldenPropagation_HESSI_4_4_R4)
{
    x_[0] = 64;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 997.5, 1000.0);
    hessi_sas_step(&st_, &p_, 1.5708, 1000.0);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.n_valid, 1u);
    EXPECT_EQ(st_.spi_i[0], 1u);
    for (int i = 1; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], 0u);
    }
    EXPECT_NEAR(st_.s[0], -6.1706e-3, 5e-8);
    EXPECT_NEAR(st_.s[1], +6.1707e-3, 5e-8);
    EXPECT_NEAR(st_.s[2], 0.99996192, 5e-9);
    EXPECT_NEAR(st_.age, 2.5, 1e-12);
    EXPECT_NEAR(st_.latency, 2.5, 1e-12);
}

// U-10, HESSI-4.4-R3: X = -128 or Y = -128 -> SPI_SAS_i = 0; no valid pair -> SPI_SAS = 0, S held.
TEST_F(HessiSunSas, U10_Minus128IsNoSolution_HESSI_4_4_R3)
{
    x_[0] = 10;
    y_[0] = 20;
    hessi_sas_packet(&st_, x_, y_, 0.0, 2.5);
    hessi_sas_step(&st_, &p_, 1.5708, 2.5);
    ASSERT_EQ(st_.spi, 1u);
    const double held[3] = {st_.s[0], st_.s[1], st_.s[2]};
    int8_t x2[8] = {-128, 5, -128, 127, -128, -128, -128, -128};
    int8_t y2[8] = {5, -128, -128, -128, 127, -128, -128, -128};
    x2[3] = -128;  // pair 4: X = -128, Y = -128
    hessi_sas_packet(&st_, x2, y2, 1.0, 3.5);
    hessi_sas_step(&st_, &p_, 1.5708, 3.5);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_valid, 0u);
    for (int i = 0; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], 0u);
    }
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], held[i]);
    }
}

// U-10 mixed packet, HESSI-4.4-R3..R5, P-10, OCR-27: the fused vector is the normalised mean of
// the valid pairs only, each propagated through its own dT_i = SAS_DELAY - (i-1) h + t_since_read.
TEST_F(HessiSunSas, U10_MixedPacketFusesValidPairsOnly_HESSI_4_4_R5)
{
    const int8_t x[8] = {64, -128, 30, 100, -128, -20, 5, 127};
    const int8_t y[8] = {-10, 77, -128, 40, -128, -127, 90, 0};
    // valid: pairs 1, 4, 6, 7, 8 (index 0, 3, 5, 6, 7)
    const bool valid[8] = {true, false, false, true, false, true, true, true};
    const double omega = 1.3;
    const double t_read = 500.0;
    const double t_now = 500.375;  // 3 cycles after the read
    hessi_sas_packet(&st_, x, y, 497.5, t_read);
    hessi_sas_step(&st_, &p_, omega, t_now);
    double sum[3] = {0, 0, 0};
    int nv = 0;
    for (int i = 0; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], valid[i] ? 1u : 0u) << "pair " << i + 1;
        if (!valid[i]) {
            continue;
        }
        const double dt = 2.5 - i * 0.125 + (t_now - t_read);
        const double ph = omega * dt;
        const double sx = (x[i] * std::cos(ph) + y[i] * std::sin(ph)) / 128.0 * kPi / 180.0;
        const double sy = (y[i] * std::cos(ph) - x[i] * std::sin(ph)) / 128.0 * kPi / 180.0;
        sum[0] += sx;
        sum[1] += sy;
        sum[2] += std::sqrt(1 - sx * sx - sy * sy);
        nv++;
    }
    EXPECT_EQ(st_.n_valid, nv);
    EXPECT_EQ(st_.spi, 1u);
    const V3 expect = Unit({sum[0], sum[1], sum[2]});
    EXPECT_NEAR(st_.s[0], expect.x, 1e-14);
    EXPECT_NEAR(st_.s[1], expect.y, 1e-14);
    EXPECT_NEAR(st_.s[2], expect.z, 1e-14);
    EXPECT_NEAR(st_.age, 2.875, 1e-12);
}

// OCR-27, HESSI-4.4-R2, HESSI-4.4-R5, HESSI-3.3-R5: truth test with the simulator's timing (pair i
// sampled at T0 + (i-1) h, SAS_time = T0, delivered at T0 + 2.5 s). Over the 8 cycles until the
// next packet the fused vector stays within 1 count (28.125") of the true body-frame Sun at t_now;
// the spec-literal single dT = SAS_DELAY for all pairs is much worse at 15 rpm.
TEST_F(HessiSunSas, PerPairTimingMatchesTruth_OCR27_HESSI_4_4_R5)
{
    const double omega = 1.5708;  // [rad/s], 15 rpm
    const double t0 = 1234.0;     // [s]
    const double off = 0.6 * kDeg;
    const V3 s_i = {std::sin(off) * std::cos(0.7), std::sin(off) * std::sin(0.7), std::cos(off)};
    auto body = [&](double t) {  // R_z(-Omega t) S_I
        const double c = std::cos(omega * t), s = std::sin(omega * t);
        return V3{c * s_i.x + s * s_i.y, -s * s_i.x + c * s_i.y, s_i.z};
    };
    int8_t x[8];
    int8_t y[8];
    for (int i = 0; i < 8; i++) {
        const V3 b = body(t0 + i * 0.125);
        x[i] = static_cast<int8_t>(std::lround(std::atan2(b.x, b.z) / kDeg * 128.0));
        y[i] = static_cast<int8_t>(std::lround(std::atan2(b.y, b.z) / kDeg * 128.0));
    }
    hessi_sas_packet(&st_, x, y, t0, t0 + 2.5);
    double worst = 0.0;
    double worst_literal = 0.0;
    for (int j = 0; j < 8; j++) {
        const double t_now = t0 + 2.5 + j * 0.125;
        hessi_sas_step(&st_, &p_, omega, t_now);
        ASSERT_EQ(st_.spi, 1u);
        ASSERT_EQ(st_.n_valid, 8u);
        const V3 truth = body(t_now);
        worst = std::max(worst, Angle(FromArr(st_.s), truth));
        // literal spec: one dT = SAS_DELAY for every pair, no time since read
        double sum[3] = {0, 0, 0};
        for (int i = 0; i < 8; i++) {
            const double ph = omega * 2.5;
            const double sx = (x[i] * std::cos(ph) + y[i] * std::sin(ph)) / 128.0 * kDeg;
            const double sy = (y[i] * std::cos(ph) - x[i] * std::sin(ph)) / 128.0 * kDeg;
            sum[0] += sx;
            sum[1] += sy;
            sum[2] += std::sqrt(1 - sx * sx - sy * sy);
        }
        worst_literal = std::max(worst_literal, Angle(Unit({sum[0], sum[1], sum[2]}), truth));
    }
    EXPECT_LT(worst, kDeg / 128.0);
    EXPECT_GT(worst_literal, 10.0 * worst);
    RecordProperty("worst_arcsec", Sci(worst / kDeg * 3600.0));
    RecordProperty("worst_literal_arcsec", Sci(worst_literal / kDeg * 3600.0));
}

// HESSI-4.4-R5: propagation uses SAS_DELAY (the uplinkable parameter), not SAS_time: with
// SAS_DELAY = 2.0 s the pair-1 angle is Omega (2.0 + t_since_read).
TEST_F(HessiSunSas, UsesSasDelayParameter_HESSI_4_4_R5)
{
    p_.v[HESSI_P_SAS_DELAY] = 2.0;
    x_[0] = 100;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 10.0, 12.5);
    hessi_sas_step(&st_, &p_, 0.4, 12.75);
    const double ph = 0.4 * (2.0 + 0.25);
    EXPECT_NEAR(st_.s[0], 100.0 * std::cos(ph) / 128.0 * kDeg, 1e-12);
    EXPECT_NEAR(st_.s[1], -100.0 * std::sin(ph) / 128.0 * kDeg, 1e-12);
    EXPECT_NEAR(st_.age, 2.25, 1e-12);
}

// Staleness (brief; HESSI-4.4-R1 1-Hz packets): no new packet for more than 5 s -> SPI_SAS = 0,
// counted once; a new packet restores it. Before the first packet SPI_SAS = 0.
TEST_F(HessiSunSas, StalePacketDropsSpi_HESSI_4_4_R1)
{
    hessi_sas_step(&st_, &p_, 1.5708, 0.0);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.s[2], 0.0);
    x_[2] = 3;
    y_[2] = -4;
    hessi_sas_packet(&st_, x_, y_, 100.0, 102.5);
    hessi_sas_step(&st_, &p_, 1.5708, 107.5);  // exactly 5 s: still usable
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.stale, 0u);
    hessi_sas_step(&st_, &p_, 1.5708, 107.625);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.stale, 1u);
    hessi_sas_step(&st_, &p_, 1.5708, 107.75);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_stale, 1u);
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_packet(&st_, x_, y_, 106.0, 108.5);
    hessi_sas_step(&st_, &p_, 1.5708, 108.5);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.stale, 0u);
    EXPECT_EQ(st_.n_packets, 2u);
}

// DESIGN Sec 7 bad input, HESSI-4.4-R4: NaN/Inf Omega, t_now or SAS_DELAY -> SPI = 0, S held,
// counted; a packet with a NaN time is rejected; time running backwards is counted, never NaN.
TEST_F(HessiSunSas, BadInputCountedNoNaN_HESSI_4_4_R4)
{
    x_[0] = 64;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 0.0, 2.5);
    hessi_sas_step(&st_, &p_, 1.5708, 2.5);
    ASSERT_EQ(st_.spi, 1u);
    const double held[3] = {st_.s[0], st_.s[1], st_.s[2]};
    hessi_sas_step(&st_, &p_, kNan, 2.625);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_bad_input, 1u);
    hessi_sas_step(&st_, &p_, 1.5708, kInf);
    EXPECT_EQ(st_.n_bad_input, 2u);
    p_.v[HESSI_P_SAS_DELAY] = kNan;
    hessi_sas_step(&st_, &p_, 1.5708, 2.75);
    EXPECT_EQ(st_.n_bad_input, 3u);
    EXPECT_EQ(st_.spi, 0u);
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], held[i]);
    }
    p_.v[HESSI_P_SAS_DELAY] = 2.5;

    int8_t x2[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    hessi_sas_packet(&st_, x2, x2, kNan, 3.5);
    EXPECT_EQ(st_.n_bad_input, 4u);
    EXPECT_EQ(st_.n_packets, 1u);
    EXPECT_EQ(st_.x[0], 64);  // previous packet kept
    hessi_sas_packet(&st_, nullptr, x2, 1.0, 3.5);
    EXPECT_EQ(st_.n_bad_input, 5u);

    hessi_sas_step(&st_, &p_, 1.5708, 1.0);  // 1.5 s before the read: dT unknown
    EXPECT_EQ(st_.n_bad_time, 1u);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_step(&st_, &p_, 1.5708, 2.5 - 0.01);  // same-cycle rounding: accepted as t_since = 0
    EXPECT_EQ(st_.n_bad_time, 1u);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_NEAR(st_.age, 2.5, 1e-12);
    hessi_sas_step(&st_, &p_, 1e300, 2.625);  // absurd rate: finite output
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_step(nullptr, &p_, 1.0, 1.0);
    hessi_sas_step(&st_, nullptr, 1.0, 1.0);
    EXPECT_EQ(st_.spi, 0u);
}

// Seed Sec 4.4: the packet timing is a validated table (defaults 0.125 s and 5 s); a rejected load
// is counted and changes nothing.
TEST_F(HessiSunSas, TimingValidatedWhole_HESSI_4_4_R5)
{
    EXPECT_DOUBLE_EQ(st_.cfg.h_s, 0.125);
    EXPECT_DOUBLE_EQ(st_.cfg.stale_s, 5.0);
    EXPECT_EQ(hessi_sas_cfg_check(&st_.cfg), HESSI_SUN_OK);
    EXPECT_EQ(hessi_sas_cfg_check(nullptr), HESSI_SUN_EINVAL);
    hessi_sas_cfg_t c = st_.cfg;
    c.h_s = -0.125;
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_EINVAL);
    c = st_.cfg;
    c.stale_s = kNan;
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_EINVAL);
    EXPECT_EQ(st_.n_rejected_loads, 2u);
    EXPECT_DOUBLE_EQ(st_.cfg.h_s, 0.125);
    c = st_.cfg;
    c.stale_s = 1.0;  // valid: a packet read 1.5 s ago is now stale
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_OK);
    x_[0] = 10;
    y_[0] = 10;
    hessi_sas_packet(&st_, x_, y_, 100.0, 102.5);
    hessi_sas_step(&st_, &p_, 0.0, 104.0);
    EXPECT_EQ(st_.stale, 1u);
    EXPECT_EQ(st_.spi, 0u);
    hessi_sas_reset(&st_);
    EXPECT_EQ(st_.have, 0u);
    EXPECT_DOUBLE_EQ(st_.cfg.stale_s, 1.0);
}

}  // namespace
