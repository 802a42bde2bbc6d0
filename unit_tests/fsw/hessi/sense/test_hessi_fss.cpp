// Unit tests: HESSI fine Sun sensor, fsw/hessi/sense/hessi_fss (seed Sec 4.3; digest E-FSS; U-09).
// Requirements: HESSI-4.3-R1..R7, HESSI-3.3-R2. The FSS closed-form inverse model of digest E-FSS is written here.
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
#include "hessi_fss.h"
}

namespace {

using namespace hessi_sun_test;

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


}  // namespace
