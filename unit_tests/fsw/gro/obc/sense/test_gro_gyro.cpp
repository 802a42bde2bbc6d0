// Unit tests: GRO OBC IRU processing GYROD + GYROCOMP (seed Sec 5.2.1.1; digest C sec 2.1, 2.2, 5).
// Requirements: GRO-5.2.1.1-R1..R3, GRO-5.2.1.1.1-R1..R11, GRO-5.2.1.1.2-R1..R8.
// Expected values: hand calculations in the comments, the digest's sec 5 figures, the closed-form impulse
// response of the first-order cascade, Eigen, and counter values written in closed form from the bus
// definition (digest I sec 1.1: 0.8"/0.05" per count, width from fsw/icd/gen/gro_icd_scales.h). The
// simulator's IRU model meets GYROD/GYROCOMP only in unit_tests/hil/test_gro_sensor_chain.cpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_gyro.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGsfh = 0.8 * kPi / 648000.0;   // 0.8" per count (Sec 1.2.1.2)
constexpr double kGsfl = 0.05 * kPi / 648000.0;  // 0.05" per count
// IRU counter modulus: the six IRU_CHn registers are GRO_ICD_IRU_*_BITS = 16 bits wide (gro.dbc BO_ 256/257).
constexpr int32_t kNgs = int32_t{1} << GRO_ICD_IRU_A_IRU_CH1_BITS;
static_assert(GRO_ICD_IRU_A_IRU_CH2_BITS == GRO_ICD_IRU_A_IRU_CH1_BITS &&
                  GRO_ICD_IRU_A_IRU_CH3_BITS == GRO_ICD_IRU_A_IRU_CH1_BITS &&
                  GRO_ICD_IRU_A_IRU_CH4_BITS == GRO_ICD_IRU_A_IRU_CH1_BITS &&
                  GRO_ICD_IRU_B_IRU_CH5_BITS == GRO_ICD_IRU_A_IRU_CH1_BITS &&
                  GRO_ICD_IRU_B_IRU_CH6_BITS == GRO_ICD_IRU_A_IRU_CH1_BITS,
              "IRU channel widths differ");
static_assert(kNgs == 65536, "the hand calculations assume 16-bit counters");
const double kNaN = std::numeric_limits<double>::quiet_NaN();

gro_iru_sample_t Sample(uint16_t xa, uint16_t xb, uint16_t ya, uint16_t yb, uint16_t za, uint16_t zb)
{
    gro_iru_sample_t s{};
    s.ng[0][0] = xa;
    s.ng[0][1] = xb;
    s.ng[1][0] = ya;
    s.ng[1][1] = yb;
    s.ng[2][0] = za;
    s.ng[2][1] = zb;
    for (int k = 0; k < 3; ++k) {
        s.low_range[k] = GRO_SENSTA_HIGH;
        s.power[k] = 1u;
    }
    s.valid = 1u;
    return s;
}

gro_iru_sample_t Uniform(uint16_t n) { return Sample(n, n, n, n, n, n); }

// Fresh state with the default table; FLTRON as requested.
gro_gyro_state_t Fresh(uint8_t fltron)
{
    gro_gyro_state_t s;
    gro_gyro_init(&s);
    EXPECT_EQ(gro_gyro_set_prefilter(&s, fltron), GRO_GYRO_OK);
    return s;
}

// Closed-form impulse response of NGF/TNG = GPBS (1 + z^-1)^2 / (1 - a z^-1)^2 (digest C sec 2.1 [DER]):
// 1/(1 - a z^-1)^2 has impulse response g[k] = (k + 1) a^k, so h[n] = GPBS (g[n] + 2 g[n-1] + g[n-2]).
double CascadeH(int n, double a, double gpbs)
{
    auto g = [a](int k) { return k < 0 ? 0.0 : (k + 1) * std::pow(a, k); };
    return gpbs * (g(n) + 2.0 * g(n - 1) + g(n - 2));
}

}  // namespace

// ---------------------------------------------------------------- configuration

// GRO-5.2.1.1-R2: two first-order stages, 0.1 Hz, below the 0.36 Hz bending mode, above 0.013 Hz.
TEST(GroGyro, DefaultTableIsValidAndMatchesSpec)
{
    const gro_gyro_cfg_t &c = GRO_GYRO_CFG_DEFAULT;
    EXPECT_EQ(gro_gyro_cfg_check(&c), GRO_GYRO_OK);
    // Sec 1.2.1.2 resolutions, by hand: 0.8" = 0.8 * pi / 648000 rad.
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 2; ++j) {
            EXPECT_NEAR(c.gsfh[i][j], 3.878509448876288e-6, 1e-18);
            EXPECT_NEAR(c.gsfl[i][j], 2.42406840554768e-7, 1e-19);
        }
    }
    // Tustin of w/(s + w) at w = 2 pi 0.1 rad/s, T = 0.256 s: x = wT/2, GPA = (1-x)/(1+x), GPB = x/(1+x).
    const double x = 2.0 * kPi * 0.1 * 0.256 / 2.0;
    EXPECT_NEAR(c.gpa, (1.0 - x) / (1.0 + x), 1e-15);
    EXPECT_NEAR(c.gpb, x / (1.0 + x), 1e-15);
    EXPECT_NEAR(c.gpbs, c.gpb * c.gpb, 1e-17);
    EXPECT_NEAR(c.gpa, 0.85112379, 1e-8);  // digest C sec 5 test DBC
    EXPECT_EQ(c.ngs, kNgs);  // 2^16
    EXPECT_EQ(c.nglc, 32768);
    // Frequency response of the cascade, evaluated independently with complex arithmetic.
    auto mag = [&](double f) {
        const std::complex<double> zi = std::exp(std::complex<double>(0.0, -2.0 * kPi * f * 0.256));
        const std::complex<double> h1 = c.gpb * (1.0 + zi) / (1.0 - c.gpa * zi);
        return std::abs(h1 * h1);
    };
    EXPECT_NEAR(mag(0.0), 1.0, 1e-12);  // unity DC gain
    EXPECT_GT(mag(0.013), 0.98);        // control bandwidth passes
    EXPECT_NEAR(mag(0.1), 0.5, 0.01);   // each stage -3 dB at 0.1 Hz
    EXPECT_LT(mag(0.36), 0.08);         // first bending mode attenuated
}

TEST(GroGyro, LoadRejectsBadTablesWhole)
{
    gro_gyro_state_t s;
    gro_gyro_init(&s);
    std::vector<gro_gyro_cfg_t> bad;
    auto mk = [&](auto f) {
        gro_gyro_cfg_t c = GRO_GYRO_CFG_DEFAULT;
        f(c);
        bad.push_back(c);
    };
    mk([](gro_gyro_cfg_t &c) { c.gsfh[1][0] = kNaN; });
    mk([](gro_gyro_cfg_t &c) { c.gsfl[2][1] = 0.0; });
    mk([](gro_gyro_cfg_t &c) { c.gsfl[0][0] = -1e-7; });
    mk([](gro_gyro_cfg_t &c) { c.gsfh[0][1] = std::numeric_limits<double>::infinity(); });
    mk([](gro_gyro_cfg_t &c) { c.gc[1][2] = kNaN; });
    mk([](gro_gyro_cfg_t &c) { c.gc[2][2] = 0.0; c.gc[2][0] = 0.0; c.gc[2][1] = 0.0; });  // det 0
    mk([](gro_gyro_cfg_t &c) { c.thetb[1] = kNaN; });
    mk([](gro_gyro_cfg_t &c) { c.thetb[0] = 0.1; });
    mk([](gro_gyro_cfg_t &c) { c.gpa = 1.0; });
    mk([](gro_gyro_cfg_t &c) { c.gpa = kNaN; });
    mk([](gro_gyro_cfg_t &c) { c.gpb = 0.08; });    // not (1-GPA)/2: DC gain != 1
    mk([](gro_gyro_cfg_t &c) { c.gpbs = 0.006; });  // not GPB^2
    mk([](gro_gyro_cfg_t &c) { c.ngs = 32768; });
    mk([](gro_gyro_cfg_t &c) { c.nglc = 4000; });   // < dng_max
    mk([](gro_gyro_cfg_t &c) { c.dng_max = 0; });
    mk([](gro_gyro_cfg_t &c) { c.nglc = 64000; });  // NGS - NGLC < dng_max
    mk([](gro_gyro_cfg_t &c) { c.igy[2] = 2; });
    mk([](gro_gyro_cfg_t &c) { c.fltron = 2u; });
    for (size_t n = 0; n < bad.size(); ++n) {
        EXPECT_EQ(gro_gyro_cfg_check(&bad[n]), GRO_GYRO_EINVAL) << "case " << n;
        EXPECT_EQ(gro_gyro_load(&s, &bad[n]), GRO_GYRO_EINVAL) << "case " << n;
    }
    EXPECT_EQ(s.n_rejected_loads, bad.size());
    EXPECT_EQ(s.cfg.gpa, GRO_GYRO_CFG_DEFAULT.gpa);
    EXPECT_EQ(s.cfg.gsfh[1][0], GRO_GYRO_CFG_DEFAULT.gsfh[1][0]);
    EXPECT_EQ(gro_gyro_load(&s, nullptr), GRO_GYRO_EINVAL);
    gro_gyro_cfg_t good = GRO_GYRO_CFG_DEFAULT;
    good.gsfh[0][0] = 3.9e-6;
    EXPECT_EQ(gro_gyro_load(&s, &good), GRO_GYRO_OK);
    EXPECT_EQ(s.cfg.gsfh[0][0], 3.9e-6);
}

TEST(GroGyro, SettersValidate)
{
    gro_gyro_state_t s;
    gro_gyro_init(&s);
    EXPECT_EQ(gro_gyro_set_channel(&s, 3, GRO_IGY_A), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_set_channel(&s, -1, GRO_IGY_A), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_set_channel(&s, 0, 2), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_set_prefilter(&s, 7u), GRO_GYRO_EINVAL);
    const double nan3[3] = {0.0, kNaN, 0.0};
    const double huge3[3] = {0.0, 0.0, 1.0};
    EXPECT_EQ(gro_gyro_set_bias(&s, nan3), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_set_bias(&s, huge3), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_set_bias(&s, nullptr), GRO_GYRO_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 7u);
    EXPECT_EQ(s.thetb[1], 0.0);
    EXPECT_EQ(s.igy[0], GRO_IGY_A);
    // NULL state everywhere: no crash.
    gro_gyro_init(nullptr);
    gro_gyro_sample(nullptr, nullptr);
    gro_gyrod(nullptr);
    gro_gyrocomp(nullptr, 512u);
    gro_gyro_request_init(nullptr);
    gro_gyro_request_fltinit(nullptr);
    EXPECT_EQ(gro_gyro_channel_gyro(3, 0), -1);
    // Table 5-1: XA 1, XB 3, YA 2, YB 3, ZA 1, ZB 2 (1-based gyros).
    EXPECT_EQ(gro_gyro_channel_gyro(0, 0), 0);
    EXPECT_EQ(gro_gyro_channel_gyro(0, 1), 2);
    EXPECT_EQ(gro_gyro_channel_gyro(1, 0), 1);
    EXPECT_EQ(gro_gyro_channel_gyro(1, 1), 2);
    EXPECT_EQ(gro_gyro_channel_gyro(2, 0), 0);
    EXPECT_EQ(gro_gyro_channel_gyro(2, 1), 1);
}

// ---------------------------------------------------------------- GYROD

// T-GYROD-1; GRO-5.2.1.1.1-R3.
TEST(GroGyro, GyrinitZeroesAndSeedsPng)
{
    gro_gyro_state_t s = Fresh(1u);
    EXPECT_EQ(s.gyrinit, 1u);
    gro_iru_sample_t a = Sample(12345, 400, 65000, 7, 31000, 2);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    EXPECT_EQ(s.gyrinit, 0u);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 2; ++j) {
            EXPECT_EQ(s.tng[i][j], 0);
            EXPECT_EQ(s.png[i][j], static_cast<int32_t>(a.ng[i][j]));
        }
        EXPECT_EQ(s.ngi[i], 0.0);
        EXPECT_EQ(s.ngl[i], 0.0);
        EXPECT_EQ(s.pngf[i], 0.0);
    }
    // The next set differences against the seeded PNG: +50 on XA.
    gro_iru_sample_t b = Sample(12395, 400, 65000, 7, 31000, 2);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[0][0], 50);
    // A second GYRINIT mid-run zeroes TNG and the filter again.
    gro_gyro_request_init(&s);
    gro_iru_sample_t c = Sample(20000, 401, 65001, 8, 31001, 3);
    gro_gyro_sample(&s, &c);
    gro_gyrod(&s);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.tng[i][0], 0);
        EXPECT_EQ(s.tng[i][1], 0);
        EXPECT_EQ(s.ngf[i], 0.0);
    }
}

// T-GYROD-2; GRO-5.2.1.1.1-R1, -R2, -R5, -R7; GRO-5.2.1.1-R3: 2 sets per 256 ms (128-ms bus) and
// 4 sets per 256 ms (64-ms feed: the 4 current sets + the last of the previous cycle = 5 sets) give the
// same TNG: 50 + 60 + 70 + 80 = 260.
TEST(GroGyro, NoWrapTwoAndFourSetsPerCycle)
{
    for (int per_cycle : {2, 4}) {
        gro_gyro_state_t s = Fresh(1u);
        const uint16_t seq[5] = {100, 150, 210, 280, 360};
        gro_iru_sample_t a = Uniform(seq[0]);
        gro_gyro_sample(&s, &a);
        gro_gyrod(&s);
        int n = 1;
        while (n < 5) {
            for (int m = 0; m < per_cycle && n < 5; ++m, ++n) {
                gro_iru_sample_t b = Uniform(seq[n]);
                gro_gyro_sample(&s, &b);
            }
            gro_gyrod(&s);
            if (per_cycle == 2 && n == 3) {
                EXPECT_EQ(s.tng[0][0], 110);  // 50 + 60
            }
        }
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(s.tng[i][0], 260);
            EXPECT_EQ(s.tng[i][1], 260);
        }
        EXPECT_EQ(s.n_wraps, 0u);
        EXPECT_EQ(s.n_sample_overrun, 0u);
    }
}

// T-GYROD-3, -4, -5; GRO-5.2.1.1.1-R6.
TEST(GroGyro, WrapCorrectionBothDirections)
{
    gro_gyro_state_t s = Fresh(1u);
    gro_iru_sample_t a = Sample(65500, 30, 32760, 0, 0, 0);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    // XA 65500 -> 30: raw -65470, |.| > 32768 -> -65470 + 65536 = +66.
    // XB 30 -> 65500: raw +65470 -> 65470 - 65536 = -66.
    // YA 32760 -> (uint16)(-32766) = 32770: a two's-complement register reads +10 without correction.
    gro_iru_sample_t b = Sample(30, 65500, static_cast<uint16_t>(static_cast<int16_t>(-32766)), 0, 0, 0);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[0][0], 66);
    EXPECT_EQ(s.tng[0][1], -66);
    EXPECT_EQ(s.tng[1][0], 10);
    EXPECT_EQ(s.n_wraps, 2u);
}

// T-GYROD-6; GRO-5.2.1.1.1-R6: the test is strict (|DNG| > NGLC). |DNG| = NGLC is not corrected, NGLC + 1 is.
// Both are then beyond dng_max (implausible) and not accumulated.
TEST(GroGyro, WrapBoundaryStrictAndImplausibleRejected)
{
    gro_gyro_state_t s = Fresh(1u);
    gro_iru_sample_t a = Uniform(0);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t b = Sample(32768, 32769, 0, 0, 0, 0);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    EXPECT_EQ(s.n_wraps, 1u);            // only XB (32769) was corrected
    EXPECT_EQ(s.n_dng_implausible, 2u);  // +32768 and 32769 - 65536 = -32767
    EXPECT_EQ(s.tng[0][0], 0);
    EXPECT_EQ(s.tng[0][1], 0);
    // PNG was re-referenced: the next +5 is accumulated normally.
    gro_iru_sample_t c = Sample(32773, 32774, 0, 0, 0, 0);
    gro_gyro_sample(&s, &c);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[0][0], 5);
    EXPECT_EQ(s.tng[0][1], 5);
    // A 10000-count jump (a corrupt frame; 2 deg/s gives 1152 per tick) is rejected too.
    gro_iru_sample_t d = Sample(42773, 32775, 0, 0, 0, 0);
    gro_gyro_sample(&s, &d);
    gro_gyrod(&s);
    EXPECT_EQ(s.n_dng_implausible, 3u);
    EXPECT_EQ(s.tng[0][0], 5);
    EXPECT_EQ(s.tng[0][1], 6);
}

// T-GYROD-7; GRO-5.2.1.1.1-R7, -R8, -R11: all six TNG accumulate whatever IGY is; with IGY_X = -1 the X
// prefilter states and NGF are untouched.
TEST(GroGyro, BadAxisSkipsPrefilterButAccumulates)
{
    gro_gyro_state_t s = Fresh(1u);
    gro_iru_sample_t a = Uniform(1000);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t b = Uniform(1100);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    const double ngf0 = s.ngf[0], ngi0 = s.ngi[0], ngl0 = s.ngl[0];
    ASSERT_GT(ngf0, 0.0);
    ASSERT_EQ(gro_gyro_set_channel(&s, 0, GRO_IGY_BAD), GRO_GYRO_OK);
    for (int n = 1; n <= 5; ++n) {
        gro_iru_sample_t c = Uniform(static_cast<uint16_t>(1100 + 100 * n));
        gro_gyro_sample(&s, &c);
        gro_gyrod(&s);
    }
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.tng[i][0], 600);
        EXPECT_EQ(s.tng[i][1], 600);
    }
    EXPECT_EQ(s.ngf[0], ngf0);
    EXPECT_EQ(s.ngi[0], ngi0);
    EXPECT_EQ(s.ngl[0], ngl0);
    EXPECT_NE(s.ngf[1], ngf0);  // Y kept filtering
}

// T-GYROD-10; GRO-5.2.1.1.1-R10: bypass is bit exact, states preconditioned.
TEST(GroGyro, BypassIsExactAndPreconditions)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t a = Uniform(0);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t b = Sample(1234, 0, 77, 0, 4000, 0);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    const double tng[3] = {1234.0, 77.0, 4000.0};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.ngf[i], tng[i]);
        EXPECT_DOUBLE_EQ(s.ngi[i], tng[i] / (2.0 * GRO_GYRO_CFG_DEFAULT.gpb));
        EXPECT_DOUBLE_EQ(s.ngl[i], tng[i] / (2.0 * GRO_GYRO_CFG_DEFAULT.gpbs));
    }
}

// T-GYROD-8; GRO-5.2.1.1.1-R9, -R10: bypass once at TNG = 1000, then filter with TNG held: no transient.
TEST(GroGyro, PreconditionedFilterHasNoTransient)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t a = Uniform(0);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t b = Uniform(1000);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    ASSERT_EQ(gro_gyro_set_prefilter(&s, 1u), GRO_GYRO_OK);
    for (int n = 0; n < 100; ++n) {
        gro_gyro_sample(&s, &b);
        gro_gyrod(&s);
        for (int i = 0; i < 3; ++i) {
            ASSERT_NEAR(s.ngf[i], 1000.0, 1e-9) << "cycle " << n;
        }
    }
}

// T-GYROD-9; GRO-5.2.1.1-R2, GRO-5.2.1.1.1-R9: ramp TNG = 10 n from zero states against the closed-form
// cascade impulse response convolved with the ramp; steady lag = 10 * 2 (1/2 + a/(1-a)) = 124.34 counts.
TEST(GroGyro, RampResponseMatchesClosedFormCascade)
{
    gro_gyro_state_t s = Fresh(1u);
    const double a = GRO_GYRO_CFG_DEFAULT.gpa;
    const double gpbs = GRO_GYRO_CFG_DEFAULT.gpbs;
    gro_iru_sample_t smp = Uniform(60000);  // near the wrap: the ramp crosses 65535 at n = 554
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);  // n = 0: TNG = 0
    const int N = 800;
    std::vector<double> h(N + 1);
    for (int k = 0; k <= N; ++k) h[k] = CascadeH(k, a, gpbs);
    double prev = 0.0;
    for (int n = 1; n <= N; ++n) {
        smp = Uniform(static_cast<uint16_t>((60000 + 10 * n) % kNgs));
        gro_gyro_sample(&s, &smp);
        gro_gyrod(&s);
        ASSERT_EQ(s.tng[0][0], 10 * n);
        double y = 0.0;
        for (int k = 0; k <= n; ++k) y += h[k] * 10.0 * (n - k);
        ASSERT_NEAR(s.ngf[0], y, 1e-9 * (1.0 + std::fabs(y))) << "n = " << n;
        if (n == 200) {
            EXPECT_NEAR(s.ngf[0] - prev, 10.0, 1e-6);  // increment has converged to the input rate
        }
        prev = s.ngf[0];
    }
    const double lag = 10.0 * 2.0 * (0.5 + a / (1.0 - a));
    EXPECT_NEAR(lag, 124.34, 0.01);
    EXPECT_NEAR(10.0 * N - s.ngf[0], lag, 1e-6);
    EXPECT_EQ(s.n_wraps, 6u * 1u);  // one wrap per channel
}

// GRO-5.2.1.1.1-R10 (FLTINIT one-shot): preconditioning at TNG = T0, then a step r: the filter restarts from
// the steady state of T0, so NGF = T0 + r h[0] = T0 + r GPBS exactly.
TEST(GroGyro, FltinitPreconditionsOnce)
{
    gro_gyro_state_t s = Fresh(1u);
    gro_iru_sample_t smp = Uniform(0);
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);
    for (int n = 1; n <= 30; ++n) {
        smp = Uniform(static_cast<uint16_t>(7 * n));
        gro_gyro_sample(&s, &smp);
        gro_gyrod(&s);
    }
    ASSERT_GT(std::fabs(s.ngf[0] - 210.0), 10.0);  // lagging (filter ON)
    gro_gyro_request_fltinit(&s);
    smp = Uniform(217);
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);
    EXPECT_EQ(s.ngf[0], 217.0);
    EXPECT_EQ(s.fltinit, 0u);
    smp = Uniform(317);
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);
    EXPECT_NEAR(s.ngf[0], 217.0 + 100.0 * GRO_GYRO_CFG_DEFAULT.gpbs, 1e-9);
}

// T-GYROD-11; GRO-5.2.1.1.1-R9: IGY = 1 filters channel B.
TEST(GroGyro, IgyOneReadsChannelB)
{
    gro_gyro_state_t s = Fresh(0u);
    ASSERT_EQ(gro_gyro_set_channel(&s, 1, GRO_IGY_B), GRO_GYRO_OK);
    gro_iru_sample_t a = Uniform(0);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t b = Sample(10, 20, 30, 40, 50, 60);
    gro_gyro_sample(&s, &b);
    gro_gyrod(&s);
    EXPECT_EQ(s.ngf[0], 10.0);  // XA
    EXPECT_EQ(s.ngf[1], 40.0);  // YB
    EXPECT_EQ(s.ngf[2], 50.0);  // ZA
}

// Bad input: flags not 0/1, unpowered gyros, IRU_VALID = 0, more sets than the buffer, empty cycles.
TEST(GroGyro, BadSamplesAreCountedAndSurvived)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t a = Uniform(500);
    gro_gyro_sample(&s, &a);
    gro_gyrod(&s);
    gro_iru_sample_t junk = Uniform(9999);
    junk.low_range[1] = 2u;
    gro_gyro_sample(&s, &junk);
    junk = Uniform(9999);
    junk.power[0] = 5u;
    gro_gyro_sample(&s, &junk);
    junk = Uniform(9999);
    junk.valid = 3u;
    gro_gyro_sample(&s, &junk);
    gro_gyro_sample(&s, nullptr);
    EXPECT_EQ(s.n_bad_flags, 4u);
    EXPECT_EQ(s.nbuf, 0u);
    // Gyro 1 (XA, ZA) off: those channels skip and re-seed from the power-on count (0) on return.
    gro_iru_sample_t off = Uniform(600);
    off.power[0] = 0u;
    off.valid = 0u;
    off.ng[0][0] = 0;
    off.ng[2][0] = 0;
    gro_gyro_sample(&s, &off);
    gro_gyrod(&s);
    EXPECT_EQ(s.n_iru_invalid, 1u);
    EXPECT_EQ(s.n_chan_unpowered, 2u);
    EXPECT_EQ(s.tng[0][0], 0);
    EXPECT_EQ(s.tng[0][1], 100);
    EXPECT_EQ(s.axis_fresh[0], 0u);  // prime XA did not count
    EXPECT_EQ(s.n_prime_stale, 2u);  // X and Z
    gro_iru_sample_t on = Uniform(700);
    on.ng[0][0] = 0;  // counter restarted at power-on
    on.ng[2][0] = 0;
    gro_gyro_sample(&s, &on);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[0][0], 0);  // re-seeded, no spurious -600
    on.ng[0][0] = 25;
    on.ng[2][0] = 25;
    gro_gyro_sample(&s, &on);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[0][0], 25);
    EXPECT_EQ(s.tng[2][0], 25);
    // Buffer overrun: 6 sets before one GYROD; the latest overwrites the last slot; TNG is still right.
    for (int n = 1; n <= 6; ++n) {
        gro_iru_sample_t m = Uniform(static_cast<uint16_t>(700 + 10 * n));
        gro_gyro_sample(&s, &m);
    }
    EXPECT_EQ(s.n_sample_overrun, 2u);
    gro_gyrod(&s);
    EXPECT_EQ(s.tng[1][0], 200 + 60);
    gro_gyrod(&s);
    EXPECT_EQ(s.n_gyrod_empty, 1u);
}

// ---------------------------------------------------------------- GYROCOMP

namespace {
// Bypass filter (NGF = TNG) so that CNF is exactly the counts of the cycle; one GYROD + GYROCOMP per call.
void Cycle(gro_gyro_state_t &s, const gro_iru_sample_t &smp, uint32_t acsint)
{
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);
    gro_gyrocomp(&s, acsint);
}
}  // namespace

// T-GYROCOMP-1, -2, -3; GRO-5.2.1.1.2-R1..R3, R6, R7.
TEST(GroGyro, LowRateScaleBiasAndAcsintUnits)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t smp = Uniform(0);
    for (int k = 0; k < 3; ++k) smp.low_range[k] = GRO_SENSTA_LOW;
    Cycle(s, smp, 512u);
    EXPECT_EQ(s.w[0], 0.0);
    smp.ng[0][0] = 2000;  // CNF_X = 2000 counts over 512 ms
    Cycle(s, smp, 512u);
    // 2000 * 2.42406840554768e-7 = 4.84813681e-4 rad; / 0.512 s = 9.46901721e-4 rad/s.
    EXPECT_NEAR(s.cnf[0], 2000.0, 0.0);
    EXPECT_NEAR(s.thetc[0], 4.84813681e-4, 1e-12);
    EXPECT_NEAR(s.w[0], 9.46901721e-4, 1e-12);
    EXPECT_EQ(s.pngf[0], 2000.0);
    // T-GYROCOMP-2: THETB = 1e-5 rad/s -> THETA = 4.84813681e-4 - 5.12e-6 = 4.79693681e-4; W = 9.36901721e-4.
    const double tb[3] = {1e-5, 0.0, 0.0};
    ASSERT_EQ(gro_gyro_set_bias(&s, tb), GRO_GYRO_OK);
    smp.ng[0][0] = 4000;
    Cycle(s, smp, 512u);
    EXPECT_NEAR(s.theta[0], 4.79693681e-4, 1e-12);
    EXPECT_NEAR(s.w[0], 9.36901721e-4, 1e-12);
    // T-GYROCOMP-3: the same CNF over 256 ms doubles W (bias removed as a rate): 2*9.46901721e-4 - 1e-5.
    smp.ng[0][0] = 6000;
    Cycle(s, smp, 256u);
    EXPECT_NEAR(s.w[0], 2.0 * 9.46901721e-4 - 1e-5, 1e-12);
    EXPECT_LT(std::fabs(s.w[0]), 0.1);  // ACSINT in ms was converted (512 treated as s would give 1e-6)
    EXPECT_GT(std::fabs(s.w[0]), 1e-3);
}

// GRO-5.2.1.1.2-R1: ACSINT other than 256 / 512 ms rejected, outputs and PNGF held.
TEST(GroGyro, BadAcsintRejected)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t smp = Uniform(0);
    Cycle(s, smp, 512u);
    smp.ng[1][0] = 300;
    gro_gyro_sample(&s, &smp);
    gro_gyrod(&s);
    for (uint32_t bad : {0u, 1u, 128u, 1000u, 512000u, 0xFFFFFFFFu}) gro_gyrocomp(&s, bad);
    EXPECT_EQ(s.n_bad_acsint, 6u);
    EXPECT_EQ(s.w[1], 0.0);
    EXPECT_EQ(s.pngf[1], 0.0);
    gro_gyrocomp(&s, 256u);
    EXPECT_NEAR(s.w[1], 300.0 * kGsfh / 0.256, 1e-15);
}

// T-GYROCOMP-4; GRO-5.2.1.1.2-R5: WG = GC THETC, checked against the permutation by hand and a general GC by Eigen.
TEST(GroGyro, AlignmentMatrix)
{
    gro_gyro_cfg_t c = GRO_GYRO_CFG_DEFAULT;
    c.fltron = 0u;  // bypass: CNF is exactly the counts of the cycle
    const double p[3][3] = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c.gc[i][j] = p[i][j];
    gro_gyro_state_t s = Fresh(0u);
    ASSERT_EQ(gro_gyro_load(&s, &c), GRO_GYRO_OK);
    gro_iru_sample_t smp = Uniform(0);
    Cycle(s, smp, 512u);
    smp = Sample(100, 0, 200, 0, 300, 0);
    Cycle(s, smp, 512u);
    // THETC = (1, 2, 3) * 100 GSFH -> WG = (THETC_Y, THETC_Z, THETC_X) = (2, 3, 1) * 100 GSFH.
    EXPECT_NEAR(s.wg[0], 200.0 * kGsfh, 1e-18);
    EXPECT_NEAR(s.wg[1], 300.0 * kGsfh, 1e-18);
    EXPECT_NEAR(s.wg[2], 100.0 * kGsfh, 1e-18);

    Eigen::Matrix3d gc;
    gc << 0.999, 0.01, -0.02, -0.011, 1.001, 0.003, 0.021, -0.004, 0.998;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c.gc[i][j] = gc(i, j);
    gro_gyro_state_t s2 = Fresh(0u);
    ASSERT_EQ(gro_gyro_load(&s2, &c), GRO_GYRO_OK);
    smp = Uniform(0);
    Cycle(s2, smp, 512u);
    smp = Sample(1000, 0, 65036, 0, 250, 0);  // Y = -500 counts
    Cycle(s2, smp, 512u);
    const Eigen::Vector3d w = gc * (Eigen::Vector3d(1000.0, -500.0, 250.0) * kGsfh) / 0.512;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s2.w[i], w(i), 1e-15);
}

// T-GYROCOMP-5; GRO-5.2.1.1.2-R2, -R8: a bad axis keeps PNGF, gives THETC = 0 and is flagged.
TEST(GroGyro, BadAxisHoldsPngfAndFlags)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t smp = Uniform(0);
    Cycle(s, smp, 512u);
    smp = Uniform(100);
    Cycle(s, smp, 512u);
    ASSERT_EQ(gro_gyro_set_channel(&s, 2, GRO_IGY_BAD), GRO_GYRO_OK);
    smp = Uniform(300);
    Cycle(s, smp, 512u);
    EXPECT_EQ(s.axis_bad[2], 1u);
    EXPECT_EQ(s.axis_bad[0], 0u);
    EXPECT_EQ(s.pngf[2], 100.0);
    EXPECT_EQ(s.thetc[2], 0.0);
    EXPECT_EQ(s.w[2], 0.0);
    EXPECT_NEAR(s.w[0], 200.0 * kGsfh / 0.512, 1e-15);
    // Back to channel A: the first CNF holds only counts after the switch (PNGF = TNG at the switch).
    ASSERT_EQ(gro_gyro_set_channel(&s, 2, GRO_IGY_A), GRO_GYRO_OK);
    smp = Uniform(350);
    Cycle(s, smp, 512u);
    EXPECT_EQ(s.axis_bad[2], 0u);
    EXPECT_NEAR(s.w[2], 50.0 * kGsfh / 0.512, 1e-15);
}

// T-GYROCOMP-6; GRO-5.2.1.1.2-R3, -R4: mixed rate modes. SENSTA is per gyro; the axis uses the gyro of its
// prime channel (Table 5-1): X = XA (gyro 1), Y = YA (gyro 2), Z = ZA (gyro 1) or ZB (gyro 2).
TEST(GroGyro, MixedRateModesPerAxis)
{
    gro_gyro_state_t s = Fresh(0u);
    gro_iru_sample_t smp = Uniform(0);
    smp.low_range[0] = GRO_SENSTA_HIGH;  // gyro 1
    smp.low_range[1] = GRO_SENSTA_LOW;   // gyro 2
    smp.low_range[2] = GRO_SENSTA_HIGH;  // gyro 3
    Cycle(s, smp, 512u);
    gro_iru_sample_t b = smp;
    for (int i = 0; i < 3; ++i) b.ng[i][0] = b.ng[i][1] = 1000;
    Cycle(s, b, 512u);
    EXPECT_NEAR(s.thetc[0], 1000.0 * kGsfh, 1e-18);  // H
    EXPECT_NEAR(s.thetc[1], 1000.0 * kGsfl, 1e-18);  // L
    EXPECT_NEAR(s.thetc[2], 1000.0 * kGsfh, 1e-18);  // H
    // Z on channel B -> gyro 2 -> low; Y on channel B -> gyro 3 -> high.
    ASSERT_EQ(gro_gyro_set_channel(&s, 2, GRO_IGY_B), GRO_GYRO_OK);
    ASSERT_EQ(gro_gyro_set_channel(&s, 1, GRO_IGY_B), GRO_GYRO_OK);
    for (int i = 0; i < 3; ++i) b.ng[i][0] = b.ng[i][1] = 3000;
    Cycle(s, b, 512u);
    EXPECT_NEAR(s.thetc[1], 2000.0 * kGsfh, 1e-18);
    EXPECT_NEAR(s.thetc[2], 2000.0 * kGsfl, 1e-18);
    // A range change is latched from the sample and counted.
    b.low_range[0] = GRO_SENSTA_LOW;
    for (int i = 0; i < 3; ++i) b.ng[i][0] = b.ng[i][1] = 3500;
    Cycle(s, b, 512u);
    EXPECT_NEAR(s.thetc[0], 500.0 * kGsfl, 1e-18);
    EXPECT_EQ(s.n_range_change, 2u);  // gyro 2 at the first sample, gyro 1 now
}

// GRO-5.2.1.1.1-R9 + GRO-5.2.1.1.2-R2: switching the prime channel between two good channels with the filter
// running is transient-free (DC re-reference). Channel B had a one-off +5000-count offset long ago; both then
// ramp at the same rate. W after the switch must equal the reference run that stays on A.
TEST(GroGyro, ChannelSwitchIsTransientFree)
{
    gro_gyro_state_t sw = Fresh(1u);
    gro_gyro_state_t ref = Fresh(1u);
    uint16_t na = 100, nb = 100;
    for (int n = 0; n < 400; ++n) {
        if (n == 5) nb = static_cast<uint16_t>(nb + 3000);  // split over two samples: each under dng_max
        if (n == 6) nb = static_cast<uint16_t>(nb + 2000);
        if (n == 300) {
            ASSERT_EQ(gro_gyro_set_channel(&sw, 0, GRO_IGY_B), GRO_GYRO_OK);
        }
        na = static_cast<uint16_t>(na + 37);
        nb = static_cast<uint16_t>(nb + 37);
        const gro_iru_sample_t smp = Sample(na, nb, 0, 0, 0, 0);
        gro_gyro_sample(&sw, &smp);
        gro_gyro_sample(&ref, &smp);
        gro_gyrod(&sw);
        gro_gyrod(&ref);
        if (n % 2 == 1) {
            gro_gyrocomp(&sw, 512u);
            gro_gyrocomp(&ref, 512u);
            ASSERT_NEAR(sw.w[0], ref.w[0], 1e-12) << "n = " << n;
        }
    }
    EXPECT_EQ(sw.tng[0][1] - sw.tng[0][0], 5000);
    EXPECT_NEAR(ref.w[0], 74.0 * kGsfh / 0.512, 1e-12);  // 37 counts per 256 ms
}

namespace {
// The IRU registers in closed form from the bus definition (digest I sec 1.1, D-048): IRU input axes = body axes,
// a positive count is a positive rotation about the channel's axis, the fraction is kept, modulo 2^16, the LSB of
// the range of each channel's gyro (Table 5-1: XA 1, XB 3, YA 2, YB 3, ZA 1, ZB 2):
//   N_c(t) = (N0_c + floor(w_axis(c) t / LSB_c)) mod 65536, t = 0.128 s (tick + 1).
struct ClosedFormIru {
    double w[3];      // body rate [rad/s]
    uint8_t low[3];   // SENSTA per gyro
    int64_t n0[6];    // initial registers XA..ZB
    static constexpr int kGyroOf[6] = {0, 2, 1, 2, 0, 1};
    double Lsb(int c) const { return low[kGyroOf[c]] == GRO_SENSTA_LOW ? kGsfl : kGsfh; }
    // counts accumulated by channel c up to the end of tick k (not reduced)
    int64_t Counted(int c, int k) const
    {
        return static_cast<int64_t>(std::floor(w[c / 2] * (0.128 * (k + 1)) / Lsb(c)));
    }
    static int64_t FloorDiv(int64_t a) { return (a >= 0) ? a / kNgs : -((-a + kNgs - 1) / kNgs); }
    uint16_t Reg(int c, int k) const
    {
        const int64_t n = n0[c] + Counted(c, k);
        return static_cast<uint16_t>(n - FloorDiv(n) * kNgs);
    }
    // register wraps of channel c between tick k - 1 and tick k
    uint32_t Wraps(int c, int k) const
    {
        const int64_t d = FloorDiv(n0[c] + Counted(c, k)) - FloorDiv(n0[c] + Counted(c, k - 1));
        return static_cast<uint32_t>(d < 0 ? -d : d);
    }
    gro_iru_sample_t Sample(int k) const
    {
        gro_iru_sample_t smp{};
        for (int c = 0; c < 6; ++c) smp.ng[c / 2][c % 2] = Reg(c, k);
        for (int g = 0; g < 3; ++g) {
            smp.low_range[g] = low[g];
            smp.power[g] = 1u;
        }
        smp.valid = 1u;
        return smp;
    }
};
constexpr int ClosedFormIru::kGyroOf[6];

// One sample per 128-ms tick, GYROD every 256 ms, GYROCOMP (512 ms) every 4 ticks; after tick 240 every W within
// 2 GSF / ACSINT of the true rate (the high- or low-rate GSF of the axis's prime channel A). Returns the wraps
// the closed form predicts.
uint32_t RunConstantRate(const ClosedFormIru &iru, gro_gyro_state_t &s, int ticks)
{
    uint32_t wraps_expected = 0;
    for (int tick = 0; tick < ticks; ++tick) {
        for (int c = 0; c < 6; ++c) {
            if (tick > 0) wraps_expected += iru.Wraps(c, tick);
        }
        const gro_iru_sample_t smp = iru.Sample(tick);
        gro_gyro_sample(&s, &smp);
        if (tick % 2 == 1) gro_gyrod(&s);
        if (tick % 4 == 3) {
            gro_gyrocomp(&s, 512u);
            if (tick > 4 * 60) {
                for (int i = 0; i < 3; ++i) {
                    const double tol = 2.0 * iru.Lsb(2 * i) / 0.512;
                    EXPECT_NEAR(s.w[i], iru.w[i], tol) << "tick " << tick << " axis " << i;
                }
            }
        }
    }
    return wraps_expected;
}
}  // namespace

// T-GYRO-E2E; GRO-5.2.1.1-R1, -R3; GRO-5.2.1.1.1-R1, -R6, -R7: a constant body rate w and the six counters written
// in closed form (ClosedFormIru above), gyro 2 in low range. Counters start near the wrap, one sample per 128-ms
// tick, GYROD every 256 ms, GYROCOMP every 512 ms. After the filter settles, |W - w| <= 2 GSF / ACSINT on every
// cycle, wrap events included. Per channel over 400 ticks (t = 0.128 .. 51.2 s), by hand: w t / LSB per tick =
// 33.0024 (XA, XB: 1e-3 * 0.128 / 3.8785e-6), -105.608 (YA: -2e-4 * 0.128 / 2.4241e-7), -6.6005 (YB), 16.501 (ZA),
// 264.019 (ZB: 5e-4 * 0.128 / 2.4241e-7); so XA, XB 65000 + 33 -> 65000 + 13200 wrap once, YA 500 - 106 ->
// 500 - 42244 once, YB 500 - 7 -> 500 - 2641 once, ZA 65000 + 16 -> 65000 + 6600 once, ZB 65000 + 264 ->
// 65000 + 105607 = 170607 twice: 7 corrections. TNG_c is the count since the first (seeding) sample:
// N(51.2 s) - N(0.128 s) without the modulus, exactly.
// (The simulator's IRU through the IRU_A/IRU_B frames: GroSensorChain.IruSimulatorGyrodGyrocomp.)
TEST(GroGyro, ClosedFormCountersConstantRate)
{
    // Verifies: GRO-5.2.1.1-R1 GRO-5.2.1.1-R3 GRO-5.2.1.1.1-R1 GRO-5.2.1.1.1-R6 GRO-5.2.1.1.1-R7
    const ClosedFormIru iru = {{1e-3, -2e-4, 5e-4},                          // rad/s, body = IRU axes
                               {GRO_SENSTA_HIGH, GRO_SENSTA_LOW, GRO_SENSTA_HIGH},  // gyro 2 low
                               {65000, 65000, 500, 500, 65000, 65000}};  // X, Z count up, Y down: all six wrap
    EXPECT_EQ(iru.Lsb(2), kGsfl);  // YA is gyro 2
    EXPECT_EQ(iru.Lsb(5), kGsfl);  // ZB is gyro 2
    EXPECT_EQ(iru.Lsb(1), kGsfh);  // XB is gyro 3
    gro_gyro_state_t s = Fresh(1u);
    const int ticks = 400;
    const uint32_t wraps_expected = RunConstantRate(iru, s, ticks);
    EXPECT_EQ(wraps_expected, 7u);  // the hand count above
    EXPECT_EQ(s.n_wraps, wraps_expected);
    EXPECT_GE(s.n_wraps, 6u);  // every channel wrapped at least once (ZB, 264 counts/tick, twice)
    EXPECT_EQ(s.n_dng_implausible, 0u);
    const int64_t tng_hand[6] = {13200 - 33, 13200 - 33, -42244 + 106, -2641 + 7, 6600 - 16, 105607 - 264};
    for (int c = 0; c < 6; ++c) {
        EXPECT_EQ(iru.Counted(c, ticks - 1) - iru.Counted(c, 0), tng_hand[c]) << "channel " << c;
        EXPECT_EQ(s.tng[c / 2][c % 2], tng_hand[c]) << "channel " << c;
    }
}

// GRO-5.2.1.1-R1, -R3; GRO-5.2.1.1.1-R6, -R7; GRO-5.2.1.1.2-R3, -R4: the same closed-form counters for random rates
// inside both ranges (|w| < 1.9e-3 rad/s < 400"/s), random ranges per gyro and random starting registers (the test
// RNG, SplitMix64): W within 2 GSF / ACSINT of w after settling, every wrap corrected, TNG exact.
TEST(GroGyro, ClosedFormCountersRandomRates)
{
    // Verifies: GRO-5.2.1.1-R1 GRO-5.2.1.1-R3 GRO-5.2.1.1.1-R6 GRO-5.2.1.1.1-R7 GRO-5.2.1.1.2-R3 GRO-5.2.1.1.2-R4
    testutil::Rng rng(0x5EED0512u);
    for (int run = 0; run < 12; ++run) {
        ClosedFormIru iru{};
        for (int i = 0; i < 3; ++i) {
            iru.w[i] = rng.U(-1.9e-3, 1.9e-3);
            iru.low[i] = rng.P(0.5) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
        }
        for (int c = 0; c < 6; ++c) iru.n0[c] = static_cast<int64_t>(rng.Next() % static_cast<uint64_t>(kNgs));
        gro_gyro_state_t s = Fresh(1u);
        const int ticks = 320;
        const uint32_t wraps_expected = RunConstantRate(iru, s, ticks);
        EXPECT_EQ(s.n_wraps, wraps_expected) << "run " << run;
        EXPECT_EQ(s.n_dng_implausible, 0u) << "run " << run;
        for (int c = 0; c < 6; ++c) {
            EXPECT_EQ(s.tng[c / 2][c % 2], iru.Counted(c, ticks - 1) - iru.Counted(c, 0)) << "run " << run;
        }
    }
}

// Module shape (issue 12): gro_gyro_cfg_default gives the const default (GPA = 0.85112379, GPB = (1 - GPA)/2,
// NGS = 65536), which the validated load accepts; a NaN GPA and GPA = 1 (outside 0 < GPA < 1: the prefilter pole
// on the unit circle) are rejected whole, the active table kept, counted. GRO-5.2.1.1.1-R9, GRO-5.2.1.1.1-R6.
TEST(GroGyro, CfgDefaultAndValidatedLoad)
{
    gro_gyro_state_t s;
    gro_gyro_init(&s);
    gro_gyro_cfg_t c;
    gro_gyro_cfg_default(&c);
    EXPECT_NEAR(c.gpa, 0.85112379, 1e-8);
    EXPECT_NEAR(c.gpb, (1.0 - 0.85112379) / 2.0, 1e-8);
    EXPECT_EQ(c.ngs, 65536);
    EXPECT_EQ(gro_gyro_cfg_check(&c), GRO_GYRO_OK);
    EXPECT_EQ(gro_gyro_load(&s, &c), GRO_GYRO_OK);
    EXPECT_EQ(s.n_rejected_loads, 0u);

    gro_gyro_cfg_t bad = c;
    bad.gpa = kNaN;
    EXPECT_EQ(gro_gyro_cfg_check(&bad), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_load(&s, &bad), GRO_GYRO_EINVAL);
    bad = c;
    bad.gpa = 1.0;
    EXPECT_EQ(gro_gyro_cfg_check(&bad), GRO_GYRO_EINVAL);
    EXPECT_EQ(gro_gyro_load(&s, &bad), GRO_GYRO_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 2u);
    EXPECT_NEAR(s.cfg.gpa, 0.85112379, 1e-8);
    gro_gyro_cfg_default(nullptr);  // ignored
}
