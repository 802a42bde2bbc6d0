// Unit tests: GRO OBC fine Sun sensor processing FSSPROC (seed Sec 5.2.1.2; digest C sec 2.3, sec 5
// T-FSS-1..5). Requirements: GRO-5.2.1.2-R1..R6.
// Expected values: hand calculations written out in the comments, closed forms (tan addition), and the
// bus encoding of ACE Table 6-3 / D-048 K16 (count = round((tan a + 0.62487)/7.628e-5)) written here
// from the DBC, with offset, LSB and width read from fsw/icd/gen/gro_icd_scales.h, independent of the
// flight code and of the simulator (the simulator's FSS model meets FSSPROC only in
// unit_tests/hil/test_gro_sensor_chain.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "gro_icd.h"
#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_fssproc.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kTanOffset = GRO_ICD_FSS_FSS_H1_ALPHA_OFFSET;  // -0.62487 tan (ACE Table 6-3 AF11)
constexpr double kTanLsb = GRO_ICD_FSS_FSS_H1_ALPHA_SCALE;      // 7.628e-5 tan per count (AF12)
constexpr unsigned kCountMax = (1u << GRO_ICD_FSS_FSS_H1_ALPHA_BITS) - 1u;  // 14 bits: 16383
// The hand calculations below use one offset, LSB and width for both heads and both axes (gro.dbc BO_ 264).
static_assert(GRO_ICD_FSS_FSS_H1_BETA_OFFSET == kTanOffset && GRO_ICD_FSS_FSS_H2_ALPHA_OFFSET == kTanOffset &&
                  GRO_ICD_FSS_FSS_H2_BETA_OFFSET == kTanOffset, "FSS offsets differ");
static_assert(GRO_ICD_FSS_FSS_H1_BETA_SCALE == kTanLsb && GRO_ICD_FSS_FSS_H2_ALPHA_SCALE == kTanLsb &&
                  GRO_ICD_FSS_FSS_H2_BETA_SCALE == kTanLsb, "FSS LSBs differ");
static_assert(GRO_ICD_FSS_FSS_H1_BETA_BITS == GRO_ICD_FSS_FSS_H1_ALPHA_BITS &&
                  GRO_ICD_FSS_FSS_H2_ALPHA_BITS == GRO_ICD_FSS_FSS_H1_ALPHA_BITS &&
                  GRO_ICD_FSS_FSS_H2_BETA_BITS == GRO_ICD_FSS_FSS_H1_ALPHA_BITS, "FSS widths differ");
static_assert(kCountMax == 16383u, "the hand calculations assume a 14-bit register");

// Bus encoding of a tangent (gro.dbc CM_ BO_ 264): round half away from zero, 14 bits.
uint16_t TanToCount(double t)
{
    const double n = std::round((t - kTanOffset) / kTanLsb);
    return static_cast<uint16_t>(n);
}

gro_fss_input_t Input(uint16_t a1, uint16_t b1, uint8_t p1, uint16_t a2, uint16_t b2, uint8_t p2)
{
    gro_fss_input_t in{};
    in.alpha[0] = a1;
    in.beta[0] = b1;
    in.prs[0] = p1;
    in.alpha[1] = a2;
    in.beta[1] = b2;
    in.prs[1] = p2;
    return in;
}

// A config with X = AF11 + AF12*C on both axes and heads, everything else 0.
gro_fss_cfg_t LinearCfg(double af11, double af12)
{
    gro_fss_cfg_t c{};
    gro_fss_cfg_default(&c);
    for (int k = 0; k < 2; ++k) {
        for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 9; ++j) {
                c.af[k][i][j] = 0.0;
            }
            c.af[k][i][0] = af11;
            c.af[k][i][1] = af12;
        }
    }
    return c;
}

}  // namespace

// GRO-5.2.1.2-R1: 32.768 s = 256 bus ticks of 128 ms (D-048) = 32 * 1.024 s; the constant is in ms.
TEST(GroFssproc, PeriodIs32768ms_R1)
{
    // Verifies: GRO-5.2.1.2-R1
    EXPECT_EQ(GRO_FSSPROC_PERIOD_MS, 32768u);
    EXPECT_EQ(GRO_FSSPROC_PERIOD_MS % 128u, 0u);
    EXPECT_EQ(GRO_FSSPROC_PERIOD_MS / 128u, 256u);
}

// GRO-5.2.1.2-R4, -R5, -R6: the default coefficients invert the bus's tan-linear counts. For each angle the
// count is encoded by the DBC formula; TA must be tan(alpha) within half an LSB, and equal the DBC decoding
// -0.62487 + 7.628e-5 N to rounding.
TEST(GroFssproc, DefaultCalibrationInvertsBusCounts_R4_R5)
{
    // Verifies: GRO-5.2.1.2-R4 GRO-5.2.1.2-R5 GRO-5.2.1.2-R6
    gro_fss_state_t s;
    gro_fss_init(&s);
    ASSERT_EQ(gro_fss_cfg_check(&s.cfg), GRO_FSS_CFG_OK);
    EXPECT_EQ(s.hn, 1u);  // App. D D050: HN2 default
    const double alphas[] = {-31.0, -10.0, 0.0, 12.5, 31.9};
    const double betas[] = {20.0, -31.5, 5.0, 0.0, -0.01};
    for (int n = 0; n < 5; ++n) {
        const double ta = std::tan(alphas[n] * kDeg);
        const double tb = std::tan(betas[n] * kDeg);
        const uint16_t na = TanToCount(ta);
        const uint16_t nb = TanToCount(tb);
        for (unsigned hn = 0; hn < 2; ++hn) {
            const gro_fss_input_t in = (hn == 0) ? Input(na, nb, 1, 0, 0, 0) : Input(0, 0, 0, na, nb, 1);
            gro_fss_step(&s, &in, hn);
            ASSERT_EQ(s.sunprs, 1u);
            EXPECT_EQ(s.hn, hn);
            EXPECT_NEAR(s.ta, ta, 0.5 * kTanLsb + 1e-12) << alphas[n];
            EXPECT_NEAR(s.tb, tb, 0.5 * kTanLsb + 1e-12) << betas[n];
            EXPECT_NEAR(s.ta, kTanOffset + kTanLsb * na, 1e-12);
            EXPECT_NEAR(s.tb, kTanOffset + kTanLsb * nb, 1e-12);
        }
    }
    EXPECT_EQ(s.n_computed, 10u);
}

// GRO-5.2.1.2-R4..R6: random Sun angles over the whole +-32 deg field (|tan| < 0.62487, the register's span) on a
// random head, counts by the K16 rule N = round((tan a - AF11)/AF12) (the test RNG, SplitMix64): TA, TB within
// half an LSB of the true tangents and equal to the DBC decoding of the counts; N inside the 14-bit register.
TEST(GroFssproc, RandomAnglesWithinHalfLsb_R4_R5_R6)
{
    // Verifies: GRO-5.2.1.2-R4 GRO-5.2.1.2-R5 GRO-5.2.1.2-R6
    testutil::Rng rng(0xF55u);
    gro_fss_state_t s;
    gro_fss_init(&s);
    for (int n = 0; n < 2000; ++n) {
        const double a = rng.U(-31.99, 31.99) * kDeg, b = rng.U(-31.99, 31.99) * kDeg;
        const unsigned hn = rng.P(0.5) ? 1u : 0u;
        const double ta = std::tan(a), tb = std::tan(b);
        const uint16_t na = TanToCount(ta), nb = TanToCount(tb);
        ASSERT_LE(na, kCountMax);
        ASSERT_LE(nb, kCountMax);
        const gro_fss_input_t in = (hn == 0) ? Input(na, nb, 1, 0, 0, 0) : Input(0, 0, 0, na, nb, 1);
        gro_fss_step(&s, &in, hn);
        ASSERT_EQ(s.sunprs, 1u);
        ASSERT_NEAR(s.ta, ta, 0.5 * kTanLsb + 1e-12) << a / kDeg;
        ASSERT_NEAR(s.tb, tb, 0.5 * kTanLsb + 1e-12) << b / kDeg;
        ASSERT_NEAR(s.ta, kTanOffset + kTanLsb * na, 1e-12);
        ASSERT_NEAR(s.tb, kTanOffset + kTanLsb * nb, 1e-12);
    }
}

// T-FSS-1, GRO-5.2.1.2-R2: SUNPRS = 0 -> no further processing: TA, TB hold, SUNPRS output 0, and no
// divide is attempted (the config would make 1 - AF19 X = 0 if it were).
TEST(GroFssproc, SunAbsentSkipsProcessing_R2)
{
    // Verifies: GRO-5.2.1.2-R2
    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_input_t in = Input(0, 0, 0, TanToCount(0.1), TanToCount(-0.2), 1);
    gro_fss_step(&s, &in, 1);
    ASSERT_EQ(s.sunprs, 1u);
    const double ta0 = s.ta, tb0 = s.tb;

    gro_fss_cfg_t c = LinearCfg(1.0, 0.0);  // X = Y = 1
    c.af[1][0][8] = 1.0;                    // AF19 = 1 -> 1 - AF19 X = 0 if processed
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    in = Input(0, 0, 1, 5000, 6000, 0);  // head 1 present, head 2 (selected) absent
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.sunprs, 0u);
    EXPECT_EQ(s.ta, ta0);
    EXPECT_EQ(s.tb, tb0);
    EXPECT_EQ(s.n_no_sun, 1u);
    EXPECT_EQ(s.n_singular, 0u);
    EXPECT_EQ(s.valid, 1u);
}

// T-FSS-2, GRO-5.2.1.2-R3: B_CONV = 0, A_CONV = 1e-4 rad/count, FSSA = 0.2 rad -> C = 0.2/1e-4 = 2000;
// with AF12 = 1e-4 (others 0): X = 1e-4 * 2000 = 0.2 = TA. B_CONV = 0.01: C = 0.19/1e-4 = 1900.
TEST(GroFssproc, RadianToCountConversion_R3)
{
    // Verifies: GRO-5.2.1.2-R3
    gro_fss_cfg_t c = LinearCfg(0.0, 1e-4);
    c.b_conv = 0.0;
    c.a_conv = 1e-4;
    ASSERT_EQ(gro_fss_cfg_check(&c), GRO_FSS_CFG_OK);
    const double cnt = gro_fss_rad_to_counts(&c, 0.2);
    EXPECT_NEAR(cnt, 2000.0, 1e-9);
    EXPECT_NEAR(gro_fss_calibrate(&c, 0, 0, cnt), 0.2, 1e-12);
    c.b_conv = 0.01;
    EXPECT_NEAR(gro_fss_rad_to_counts(&c, 0.2), 1900.0, 1e-9);
    // bad input: not finite, A_CONV = 0, NULL -> 0, never NaN
    EXPECT_EQ(gro_fss_rad_to_counts(&c, std::numeric_limits<double>::quiet_NaN()), 0.0);
    EXPECT_EQ(gro_fss_rad_to_counts(&c, std::numeric_limits<double>::infinity()), 0.0);
    EXPECT_EQ(gro_fss_rad_to_counts(nullptr, 0.2), 0.0);
    c.a_conv = 0.0;
    EXPECT_EQ(gro_fss_rad_to_counts(&c, 0.2), 0.0);
    EXPECT_EQ(gro_fss_cfg_check(&c), GRO_FSS_CFG_A_CONV);
}

// T-FSS-3, GRO-5.2.1.2-R5: AF19 = 0.1, X = 0.2 -> TA = 0.3/0.98 = 0.306122449; AF29 = -0.2, Y = 0.1 ->
// TB = -0.1/1.02 = -0.0980392157. With AF19 = tan 5 deg and X = tan 20 deg, TA = tan 25 deg (tan addition).
TEST(GroFssproc, AlignmentRotation_R5)
{
    // Verifies: GRO-5.2.1.2-R5
    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_cfg_t c = LinearCfg(0.0, 1e-4);
    c.af[0][0][8] = 0.1;
    c.af[0][1][8] = -0.2;
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    gro_fss_input_t in = Input(2000, 1000, 1, 0, 0, 0);  // X = 0.2, Y = 0.1
    gro_fss_step(&s, &in, 0);
    ASSERT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.x, 0.2, 1e-15);
    EXPECT_NEAR(s.y, 0.1, 1e-15);
    EXPECT_NEAR(s.ta, 0.306122449, 1e-9);
    EXPECT_NEAR(s.tb, -0.0980392157, 1e-10);

    // tan(a + b) = (tan a + tan b)/(1 - tan a tan b): X = tan 20 deg from the default (bus) calibration
    gro_fss_cfg_default(&c);
    c.af[1][0][8] = std::tan(5.0 * kDeg);
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    const uint16_t n20 = TanToCount(std::tan(20.0 * kDeg));
    in = Input(0, 0, 0, n20, 8192, 1);
    gro_fss_step(&s, &in, 1);
    const double x = kTanOffset + kTanLsb * n20;  // decoded X (DBC formula)
    EXPECT_NEAR(s.ta, std::tan(std::atan(x) + 5.0 * kDeg), 1e-12);
    EXPECT_NEAR(s.ta, std::tan(25.0 * kDeg), 1e-4);
}

// T-FSS-4, GRO-5.2.1.2-R4: the two sine terms, with arguments chosen to give known sines at C = 1000:
// AF14 = (pi/2)/1000, AF15 = 0 -> sin = 1, X gains AF13 = 0.01; AF17 = (pi/6)/1000, AF18 = 0 -> sin = 1/2,
// X gains AF16/2 = 0.0015 for AF16 = 0.003. Phase only: AF17 = 0, AF18 = pi/2 -> AF16 * 1; AF18 = pi -> 0.
TEST(GroFssproc, SineCalibrationTerms_R4)
{
    // Verifies: GRO-5.2.1.2-R4
    gro_fss_cfg_t c = LinearCfg(0.05, 1e-4);  // linear part at C = 1000: 0.05 + 0.1 = 0.15
    c.af[0][0][2] = 0.01;
    c.af[0][0][3] = (kPi / 2.0) / 1000.0;
    c.af[0][0][4] = 0.0;
    EXPECT_NEAR(gro_fss_calibrate(&c, 0, 0, 1000.0), 0.15 + 0.01, 1e-14);
    c.af[0][0][5] = 0.003;
    c.af[0][0][6] = (kPi / 6.0) / 1000.0;
    c.af[0][0][7] = 0.0;
    EXPECT_NEAR(gro_fss_calibrate(&c, 0, 0, 1000.0), 0.15 + 0.01 + 0.0015, 1e-14);
    // beta axis of head 2: AF23 sin(AF24 C + AF25) with AF24 = 0, AF25 = pi/2 -> +AF23; second sine with
    // AF28 = pi -> sin = 0 (to 1e-16)
    c.af[1][1][2] = -0.02;
    c.af[1][1][3] = 0.0;
    c.af[1][1][4] = kPi / 2.0;
    c.af[1][1][5] = 0.5;
    c.af[1][1][6] = 0.0;
    c.af[1][1][7] = kPi;
    EXPECT_NEAR(gro_fss_calibrate(&c, 1, 1, 1000.0), 0.15 - 0.02, 1e-14);
    // alpha axis of head 2: second sine by its phase alone, AF17 = 0, AF18 = pi/2 -> +AF16 = 0.004
    c.af[1][0][5] = 0.004;
    c.af[1][0][6] = 0.0;
    c.af[1][0][7] = kPi / 2.0;
    EXPECT_NEAR(gro_fss_calibrate(&c, 1, 0, 1000.0), 0.154, 1e-14);
    // through the cycle: head 1 alpha at count 1000 with AF19 = 0 -> TA = X
    gro_fss_state_t s;
    gro_fss_init(&s);
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    gro_fss_input_t in = Input(1000, 1000, 1, 1000, 1000, 1);
    gro_fss_step(&s, &in, 0);
    EXPECT_NEAR(s.ta, 0.1615, 1e-14);
    EXPECT_NEAR(s.tb, 0.15, 1e-14);  // head 1 beta: linear only
    gro_fss_step(&s, &in, 1);
    EXPECT_NEAR(s.ta, 0.154, 1e-14);  // head 2 alpha: linear + phase-only sine
    EXPECT_NEAR(s.tb, 0.13, 1e-14);
    // bad indices -> 0
    EXPECT_EQ(gro_fss_calibrate(&c, 2, 0, 1000.0), 0.0);
    EXPECT_EQ(gro_fss_calibrate(&c, 0, 2, 1000.0), 0.0);
    EXPECT_EQ(gro_fss_calibrate(&c, 0, 0, std::numeric_limits<double>::quiet_NaN()), 0.0);
    EXPECT_EQ(gro_fss_calibrate(nullptr, 0, 0, 1.0), 0.0);
}

// T-FSS-5, GRO-5.2.1.2-R4, -R6: HN selects the coefficient set k = HN + 1 and that head's counts and
// presence bit; HN is echoed. Head 1: AF11 = 0.1, head 2: AF11 = -0.3 (AF12 = 1e-4 both).
// HN = 0 with counts 1000 -> 0.1 + 0.1 = 0.2; HN = 1 with counts 3000 -> -0.3 + 0.3 = 0.0.
TEST(GroFssproc, HeadSelectsCoefficientSetAndCounts_R4_R6)
{
    // Verifies: GRO-5.2.1.2-R4 GRO-5.2.1.2-R6
    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_cfg_t c = LinearCfg(0.0, 1e-4);
    c.af[0][0][0] = c.af[0][1][0] = 0.1;
    c.af[1][0][0] = c.af[1][1][0] = -0.3;
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    const gro_fss_input_t in = Input(1000, 2000, 1, 3000, 4000, 1);
    gro_fss_step(&s, &in, 0);
    EXPECT_EQ(s.hn, 0u);
    EXPECT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, 0.2, 1e-14);
    EXPECT_NEAR(s.tb, 0.3, 1e-14);
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.hn, 1u);
    EXPECT_NEAR(s.ta, 0.0, 1e-14);
    EXPECT_NEAR(s.tb, 0.1, 1e-14);
    // the selected head's presence bit is SUNPRS: head 1 present, head 2 not
    const gro_fss_input_t in2 = Input(1000, 2000, 1, 3000, 4000, 0);
    gro_fss_step(&s, &in2, 1);
    EXPECT_EQ(s.sunprs, 0u);
    gro_fss_step(&s, &in2, 0);
    EXPECT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, 0.2, 1e-14);
}

// Bad input: HN not 0/1, counts above 14 bits, NULL pointers -> counted, outputs held, SUNPRS 0.
TEST(GroFssproc, BadInputsCountedAndSurvived)
{
    // Verifies: GRO-5.2.1.2-R2 GRO-5.2.1.2-R6
    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_input_t in = Input(8192, 8192, 1, 8192, 8192, 1);
    gro_fss_step(&s, &in, 0);
    ASSERT_EQ(s.sunprs, 1u);
    const double ta0 = s.ta, tb0 = s.tb;
    gro_fss_step(&s, &in, 2);
    gro_fss_step(&s, &in, 0xFFFFFFFFu);
    EXPECT_EQ(s.n_bad_input, 2u);
    EXPECT_EQ(s.sunprs, 0u);
    EXPECT_EQ(s.hn, 0u);  // last valid selection kept
    in = Input(static_cast<uint16_t>(kCountMax + 1u), 8192, 1, 8192, 65535, 1);
    gro_fss_step(&s, &in, 0);
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.n_bad_input, 4u);
    EXPECT_EQ(s.sunprs, 0u);
    EXPECT_EQ(s.ta, ta0);
    EXPECT_EQ(s.tb, tb0);
    in = Input(static_cast<uint16_t>(kCountMax), 0, 1, 0, 0, 0);  // both ends of the register are legal
    gro_fss_step(&s, &in, 0);
    EXPECT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, kTanOffset + kTanLsb * 16383.0, 1e-12);
    EXPECT_NEAR(s.tb, kTanOffset, 1e-12);
    const uint32_t cycles = s.n_cycles;
    gro_fss_step(&s, nullptr, 0);
    gro_fss_step(nullptr, &in, 0);
    EXPECT_EQ(s.n_cycles, cycles);
    gro_fss_init(nullptr);
    gro_fss_cfg_default(nullptr);
    EXPECT_EQ(gro_fss_cfg_check(nullptr), GRO_FSS_CFG_NULL);
    EXPECT_EQ(gro_fss_load(nullptr, &s.cfg), GRO_FSS_CFG_NULL);
}

// Validated load: NaN/Inf coefficients, |AF19| > 1, A_CONV = 0 are refused and the active set is unchanged.
TEST(GroFssproc, ConfigLoadValidated)
{
    // Verifies: GRO-5.2.1.2-R4 GRO-5.2.1.2-R5
    gro_fss_state_t s;
    gro_fss_init(&s);
    const double af11 = s.cfg.af[0][0][0];
    gro_fss_cfg_t c = s.cfg;
    c.af[0][0][0] = 5.0;
    c.af[1][1][6] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_NONFINITE);
    c.af[1][1][6] = 0.0;
    c.a_conv = std::numeric_limits<double>::infinity();
    EXPECT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_NONFINITE);
    c.a_conv = 1e-4;
    c.af[1][1][8] = -1.5;
    EXPECT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_AF9_RANGE);
    c.af[1][1][8] = 0.0;
    c.a_conv = 0.0;
    EXPECT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_A_CONV);
    EXPECT_EQ(gro_fss_load(&s, nullptr), GRO_FSS_CFG_NULL);
    EXPECT_EQ(s.n_load_rejected, 5u);
    EXPECT_EQ(s.n_load_ok, 0u);
    EXPECT_EQ(s.cfg.af[0][0][0], af11);
    c.a_conv = 1e-4;
    c.af[1][1][8] = 1.0;  // the bound itself is legal
    EXPECT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    EXPECT_EQ(s.cfg.af[0][0][0], 5.0);
}

// 1 - AF19 X = 0 (AF19 = 1, X = 1) and an overflowing calibration (X = Inf) -> n_singular, held, no NaN.
TEST(GroFssproc, SingularOrOverflowHeld)
{
    // Verifies: GRO-5.2.1.2-R5
    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_input_t in = Input(9000, 7000, 1, 0, 0, 0);
    gro_fss_step(&s, &in, 0);
    const double ta0 = s.ta, tb0 = s.tb;
    gro_fss_cfg_t c = LinearCfg(1.0, 0.0);
    c.af[0][0][8] = 1.0;
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    gro_fss_step(&s, &in, 0);
    EXPECT_EQ(s.n_singular, 1u);
    EXPECT_EQ(s.sunprs, 0u);
    EXPECT_EQ(s.ta, ta0);
    EXPECT_EQ(s.tb, tb0);
    // X = 1e308 + 1e308 * sin(pi/2) = Inf
    c = LinearCfg(1e308, 0.0);
    c.af[0][1][2] = 1e308;
    c.af[0][1][4] = kPi / 2.0;
    ASSERT_EQ(gro_fss_load(&s, &c), GRO_FSS_CFG_OK);
    gro_fss_step(&s, &in, 0);
    EXPECT_EQ(s.n_singular, 2u);
    EXPECT_TRUE(std::isfinite(s.ta));
    EXPECT_TRUE(std::isfinite(s.tb));
    EXPECT_EQ(s.tb, tb0);
}

// End to end over the bus (GRO-5.2.1.2-R2, -R4..R6) with counts made by hand: the Sun at alpha = 10 deg,
// beta = -5 deg in head 1 axes, encoded by the K16 rule N = round((tan a - AF11)/AF12):
//   tan 10 deg = 0.1763269807  -> (0.1763269807 + 0.62487)/7.628e-5 = 10503.37 -> N_alpha = 10503
//   tan -5 deg = -0.0874886635 -> (0.62487 - 0.0874886635)/7.628e-5 = 7044.85  -> N_beta  = 7045
// Head 2 sees no Sun: counts 0, presence 0 (gro.dbc CM_ BO_ 264). The FSS frame is packed and unpacked with the
// generated ICD code, then FSSPROC with HN = 0:
//   TA = -0.62487 + 7.628e-5 * 10503 = 0.17629884  (tan 10 deg - 2.81e-5, inside half an LSB = 3.814e-5)
//   TB = -0.62487 + 7.628e-5 * 7045  = -0.0874774  (tan -5 deg + 1.13e-5)
// HN = 1 follows head 2's own presence bit: absent -> SUNPRS = 0 and TA, TB held; present at the null count
// 8192 -> TA = TB = -0.62487 + 7.628e-5 * 8192 = 1.576e-5.
// (The simulator's FSS model through the same path: GroSensorChain.FssSimulatorBusFssproc.)
TEST(GroFssproc, EndToEndThroughBus)
{
    // Verifies: GRO-5.2.1.2-R2 GRO-5.2.1.2-R4 GRO-5.2.1.2-R5 GRO-5.2.1.2-R6
    const double ta = std::tan(10.0 * kDeg), tb = std::tan(-5.0 * kDeg);
    EXPECT_NEAR(ta, 0.1763269807, 1e-10);
    EXPECT_NEAR(tb, -0.0874886635, 1e-10);
    ASSERT_EQ(TanToCount(ta), 10503u);
    ASSERT_EQ(TanToCount(tb), 7045u);

    gro_icd_fss_t m{};
    m.fss_h1_alpha = 10503u;
    m.fss_h1_beta = 7045u;
    m.fss_h1_prs = 1u;
    m.fss_h2_alpha = 0u;
    m.fss_h2_beta = 0u;
    m.fss_h2_prs = 0u;
    m.fss_on = 1u;
    uint8_t buf[8] = {0};
    ASSERT_EQ(gro_icd_fss_pack(buf, &m, sizeof buf), 8);
    gro_icd_fss_t r{};
    ASSERT_EQ(gro_icd_fss_unpack(&r, buf, sizeof buf), 0);
    EXPECT_EQ(r.fss_h1_alpha, 10503u);
    EXPECT_EQ(r.fss_h1_beta, 7045u);
    EXPECT_EQ(r.fss_h1_prs, 1u);
    EXPECT_EQ(r.fss_h2_prs, 0u);

    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_input_t in = Input(r.fss_h1_alpha, r.fss_h1_beta, r.fss_h1_prs, r.fss_h2_alpha, r.fss_h2_beta,
                               r.fss_h2_prs);
    gro_fss_step(&s, &in, 0);
    ASSERT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, ta, 0.5 * kTanLsb + 1e-12);
    EXPECT_NEAR(s.tb, tb, 0.5 * kTanLsb + 1e-12);
    EXPECT_NEAR(s.ta, 0.17629884, 1e-12);
    EXPECT_NEAR(s.tb, -0.0874774, 1e-12);
    // HN = 1: head 2 absent -> SUNPRS 0, outputs held.
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.sunprs, 0u);
    EXPECT_NEAR(s.ta, 0.17629884, 1e-12);
    // HN = 1: head 2 present at the null count -> its own counts are decoded.
    in = Input(r.fss_h1_alpha, r.fss_h1_beta, r.fss_h1_prs, 8192u, 8192u, 1u);
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, 1.576e-5, 1e-12);
    EXPECT_NEAR(s.tb, 1.576e-5, 1e-12);
}
