// Unit tests: HESSI coarse Sun sensors, fsw/hessi/sense/hessi_css (seed Sec 4.2; digest E-CSS, E-CSS-2; U-06..U-08, S-11 coverage).
// Requirements: HESSI-4.2-R1..R9, HESSI-3.2-R8, HESSI-3.3-R1.
// Split from test_hessi_sun.cpp (issue 12: tests named after the module they test); expected values come from
// the digest (golden tables and examples) or from independent models written in the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "fsw/hessi/sense/hessi_sun_testutil.hpp"

extern "C" {
#include "hessi_params.h"
#include "hessi_css.h"
}

namespace {

using namespace hessi_sun_test;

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


}  // namespace
