// Unit tests: HESSI LP_a and BDF2 operators (digest H Sec 2 preamble; seed Sec 4.1.1, 6.1, 6.2.2).
// Requirements: HESSI-4.1.1-R4 (single-pole LP), HESSI-6.1-R2 (LP o BDF2, unity DC gain, OCR-02);
// P-16 initialisation. Digest vectors U-02 (LP step responses) and U-05 (BDF2 exactness).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

extern "C" {
#include "hessi_filt.h"
}

namespace {
constexpr double kH = 0.125;  // 8 Hz cycle [s], digest Sec 0
}

// U-02, HESSI-4.1.1-R4: unit step from rest, a = 15.708 rad/s -> digest values (6 decimals).
TEST(HessiFilt, U02_StepResponseA15708_HESSI_4_1_1_R4)
{
    hessi_lp_state_t f;
    hessi_lp_preset(&f, 0.0);
    const double expect[] = {0.662561, 0.886135, 0.961578, 0.987035};
    const double pole = 1.0 / (1.0 + 15.708 * kH);  // closed form: y_n = 1 - pole^n
    for (int n = 1; n <= 4; ++n) {
        const double y = hessi_lp_step(&f, 15.708, kH, 1.0);
        EXPECT_NEAR(y, expect[n - 1], 6e-7) << n;
        EXPECT_NEAR(y, 1.0 - std::pow(pole, n), 1e-12) << n;
    }
}

// U-02: a = 10 and a = 1.0.
TEST(HessiFilt, U02_StepResponseA10AndA1_HESSI_4_1_1_R4)
{
    struct Case {
        double a;
        double v[4];
    };
    const Case cases[] = {
        {10.0, {0.555556, 0.802469, 0.912209, 0.960982}},
        {1.0, {0.111111, 0.209877, 0.297668, 0.375705}},
    };
    for (const Case &c : cases) {
        hessi_lp_state_t f;
        hessi_lp_preset(&f, 0.0);
        for (int n = 0; n < 4; ++n) {
            EXPECT_NEAR(hessi_lp_step(&f, c.a, kH, 1.0), c.v[n], 6e-7) << c.a << " " << n;
        }
    }
}

// U-02: DC gain 1 (OCR-02): a long constant input converges to the input for each a.
TEST(HessiFilt, U02_UnityDcGain_OCR02_HESSI_6_1_R2)
{
    for (double a : {0.5, 1.0, 10.0, 15.708, 25.0}) {
        hessi_lp_state_t f;
        hessi_lp_preset(&f, 0.0);
        double y = 0.0;
        for (int n = 0; n < 2000; ++n) {
            y = hessi_lp_step(&f, a, kH, 3.7);
        }
        EXPECT_NEAR(y, 3.7, 1e-12) << a;
    }
}

// P-16: after reset the first output equals the input (state initialised to x).
TEST(HessiFilt, LpFirstSampleInitialises_P16)
{
    hessi_lp_state_t f;
    hessi_lp_reset(&f);
    EXPECT_DOUBLE_EQ(hessi_lp_step(&f, 15.708, kH, -2.5e-5), -2.5e-5);
    // next sample follows the difference equation
    const double ah = 15.708 * kH;
    EXPECT_NEAR(hessi_lp_step(&f, 15.708, kH, 1.0e-5), (-2.5e-5 + ah * 1.0e-5) / (1.0 + ah), 1e-20);
}

// LP robustness: NaN input or invalid h holds the state.
TEST(HessiFilt, LpHoldsOnBadInput)
{
    hessi_lp_state_t f;
    hessi_lp_preset(&f, 0.3);
    EXPECT_DOUBLE_EQ(hessi_lp_step(&f, 1.0, kH, std::numeric_limits<double>::quiet_NaN()), 0.3);
    EXPECT_DOUBLE_EQ(hessi_lp_step(&f, 1.0, 0.0, 1.0), 0.3);
    EXPECT_DOUBLE_EQ(hessi_lp_step(&f, -1.0, kH, 1.0), 0.3);
    EXPECT_DOUBLE_EQ(f.y, 0.3);
}

// 3-vector LP equals three scalar LPs (and first sample initialises, P-16).
TEST(HessiFilt, Lp3MatchesScalar_HESSI_4_1_1_R4)
{
    hessi_lp3_state_t f3;
    hessi_lp_state_t f[3];
    hessi_lp3_reset(&f3);
    for (auto &g : f) {
        hessi_lp_reset(&g);
    }
    for (int n = 0; n < 20; ++n) {
        const double x[3] = {std::sin(0.3 * n), 2.0 * std::cos(0.1 * n), -1.0 + 0.01 * n};
        double y[3];
        hessi_lp3_step(&f3, 15.708, kH, x, y);
        for (int i = 0; i < 3; ++i) {
            const double ys = hessi_lp_step(&f[i], 15.708, kH, x[i]);
            EXPECT_DOUBLE_EQ(y[i], ys);
            if (n == 0) {
                EXPECT_DOUBLE_EQ(y[i], x[i]);
            }
        }
    }
    // preset + aliasing y == x
    const double y0[3] = {0.0, 0.0, 0.0};
    hessi_lp3_preset(&f3, y0);
    double v[3] = {1.0, 1.0, 1.0};
    hessi_lp3_step(&f3, 1.0, kH, v, v);
    for (double c : v) {
        EXPECT_NEAR(c, 0.111111, 6e-7);  // U-02 a = 1 first value
    }
}

// U-05, HESSI-6.1-R2: BDF2 is exact for quadratics: x = 2t^2 + 3t, dx/dt(1) = 4*1 + 3 = 7.
TEST(HessiFilt, U05_Bdf2ExactOnQuadratic_HESSI_6_1_R2)
{
    hessi_d_state_t d;
    hessi_d_reset(&d);
    auto x = [](double t) { return 2.0 * t * t + 3.0 * t; };
    double y = 0.0;
    for (double t : {1.0 - 2 * kH, 1.0 - kH, 1.0}) {
        y = hessi_d_step(&d, kH, x(t));
    }
    EXPECT_NEAR(y, 7.0, 1e-12);
    // and at a later time: dx/dt(2.5) = 4*2.5 + 3 = 13
    for (double t = 1.0 + kH; t <= 2.5 + 1e-9; t += kH) {
        y = hessi_d_step(&d, kH, x(t));
    }
    EXPECT_NEAR(y, 13.0, 1e-11);
}

// U-05 / P-16: first sample gives derivative 0; a constant input stays 0.
TEST(HessiFilt, U05_ConstantGivesZero_P16)
{
    hessi_d_state_t d;
    hessi_d_reset(&d);
    for (int n = 0; n < 5; ++n) {
        EXPECT_DOUBLE_EQ(hessi_d_step(&d, kH, 4.2e-5), 0.0) << n;
    }
    // a reset then a different value: still 0 on the first sample (no x/h spike)
    hessi_d_reset(&d);
    EXPECT_DOUBLE_EQ(hessi_d_step(&d, kH, -3.0e-5), 0.0);
    // second sample: taps (x0, x0) -> (3 x1 - 3 x0)/(2h)
    EXPECT_NEAR(hessi_d_step(&d, kH, -1.0e-5), 3.0 * (2.0e-5) / (2.0 * kH), 1e-18);
}

// 3-vector BDF2 matches the scalar form; invalid h gives 0.
TEST(HessiFilt, D3MatchesScalar_HESSI_6_1_R2)
{
    hessi_d3_state_t d3;
    hessi_d_state_t d[3];
    hessi_d3_reset(&d3);
    for (auto &g : d) {
        hessi_d_reset(&g);
    }
    for (int n = 0; n < 12; ++n) {
        const double t = n * kH;
        const double x[3] = {2.0 * t * t + 3.0 * t, -t * t, 5.0};
        double y[3];
        hessi_d3_step(&d3, kH, x, y);
        for (int i = 0; i < 3; ++i) {
            EXPECT_DOUBLE_EQ(y[i], hessi_d_step(&d[i], kH, x[i]));
        }
        if (n >= 2) {
            EXPECT_NEAR(y[0], 4.0 * t + 3.0, 1e-12);
            EXPECT_NEAR(y[1], -2.0 * t, 1e-12);
            EXPECT_NEAR(y[2], 0.0, 1e-15);
        }
    }
    double x[3] = {1.0, 2.0, 3.0};
    double y[3] = {9.0, 9.0, 9.0};
    hessi_d3_step(&d3, 0.0, x, y);
    for (double c : y) {
        EXPECT_DOUBLE_EQ(c, 0.0);
    }
}
