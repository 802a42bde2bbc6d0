// Unit tests: GRO OBC magnetometer processing MAGPROC (seed Sec 5.2.1.5, Table 5-2; digest C sec 2.6, 5 T-MAG-*).
// Requirements: GRO-5.2.1.5-R1..R6. Expected values: hand calculations in the comments, Eigen, Table 5-2 written
// out here, and for the closed loop TAM counts made in closed form from the seed's Sec 4.2.4.6 sensor equation
// and the bus LSB (fsw/icd/gen/gro_icd_scales.h). The simulator's TAM model meets MAGPROC only in
// unit_tests/hil/test_gro_sensor_chain.cpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <limits>

#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_magproc.h"
}

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTamLsbT = GRO_ICD_TAM1_TAM1_X_SCALE;       // -3.315e-8 T per count (K11: CMS = -3.315e-4 G)
constexpr double kTamMaxCount = GRO_ICD_TAM1_TAM1_X_MAX / -kTamLsbT;  // 4095: the 13-bit signed register
constexpr double kDpmLsbDbc = GRO_ICD_MTA_DPM_DPM_X_SCALE;   // 0.97821 A m^2 per count, as printed in gro.dbc
constexpr double kTtog = 1.0e4;                              // Table 5-2 TTOG [G/T]
constexpr double kXtde = 1.02228;                            // Table 5-2 XTDE [count/(A m^2)]
// Table 5-2 KB [G/count], rows = field axis X, Y, Z, columns = MD_X, MD_Y, MD_Z (seed lines 3146-3150).
constexpr double kKbTable[3][3] = {
    {-5.662e-5, -4.426e-6, -3.901e-6}, {0.0, 1.923e-5, -1.835e-5}, {1.656e-5, 2.184e-5, 2.083e-5}};

gro_mag_input_t In(int16_t x1, int16_t y1, int16_t z1, int16_t x2, int16_t y2, int16_t z2)
{
    gro_mag_input_t in{};
    in.tam[0][0] = x1;
    in.tam[0][1] = y1;
    in.tam[0][2] = z1;
    in.tam[1][0] = x2;
    in.tam[1][1] = y2;
    in.tam[1][2] = z2;
    in.tam_on[0] = in.tam_on[1] = 1u;
    in.tam_fresh[0] = in.tam_fresh[1] = 1u;
    in.dpm_fresh = 1u;
    in.dpm_side = GRO_MAGFIG_A;
    return in;
}

}  // namespace

TEST(GroMagproc, DefaultTableAndRejects)
{
    const gro_magproc_cfg_t &d = GRO_MAGPROC_CFG_DEFAULT;
    EXPECT_EQ(gro_magproc_cfg_check(&d), GRO_MAGPROC_OK);
    EXPECT_EQ(d.kms, -3.315e-4);  // K11
    EXPECT_EQ(d.kb[0][0], -5.662e-5);  // Table 5-2
    EXPECT_EQ(d.kb[2][2], 2.083e-5);
    EXPECT_EQ(d.xtde[1], 1.02228);
    EXPECT_NEAR(d.dpm_lsb_am2, kDpmLsbDbc, 5e-6);  // gro.dbc MTA_DPM scale (printed to 5 digits)
    EXPECT_NEAR(d.dpm_lsb_am2, 1.0 / kXtde, 1e-15);  // exact: a DPM count is XTDE A m^2 (Table 5-2)
    // The bus LSB of both TAMs is the DBC's, and KMS = TTOG * LSB (K11).
    EXPECT_EQ(d.tam_lsb_t, kTamLsbT);
    EXPECT_EQ(GRO_ICD_TAM2_TAM2_X_SCALE, kTamLsbT);
    EXPECT_NEAR(d.kms, kTtog * kTamLsbT, 1e-18);
    EXPECT_NEAR(kTamMaxCount, 4095.0, 1e-9);
    EXPECT_EQ(d.ttog, kTtog);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(d.xtde[i], kXtde);
        for (int j = 0; j < 3; ++j) EXPECT_EQ(d.kb[i][j], kKbTable[i][j]) << i << " " << j;  // Table 5-2
    }
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    int n = 0;
    auto reject = [&](auto f) {
        gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
        f(c);
        EXPECT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_EINVAL) << "case " << n;
        ++n;
    };
    reject([](gro_magproc_cfg_t &c) { c.kms = kNaN; });
    reject([](gro_magproc_cfg_t &c) { c.kms = -0.003315; });  // the seed's KMS: inconsistent with the bus LSB
    reject([](gro_magproc_cfg_t &c) { c.ttog = 0.0; });
    reject([](gro_magproc_cfg_t &c) { c.tam_lsb_t = 0.0; });
    reject([](gro_magproc_cfg_t &c) { c.kb[1][2] = kNaN; });
    reject([](gro_magproc_cfg_t &c) { c.kb[0][0] = 1.0; });
    reject([](gro_magproc_cfg_t &c) { c.xtde[2] = 0.0; });
    reject([](gro_magproc_cfg_t &c) { c.dpm_lsb_am2 = -1.0; });
    reject([](gro_magproc_cfg_t &c) { c.bb[0] = kNaN; });
    reject([](gro_magproc_cfg_t &c) { c.bb[2] = 5.0; });
    reject([](gro_magproc_cfg_t &c) { c.b0 = 5000; });
    reject([](gro_magproc_cfg_t &c) { c.m0 = -3000; });
    reject([](gro_magproc_cfg_t &c) { c.selmag = 0u; });
    reject([](gro_magproc_cfg_t &c) { c.selmag = 3u; });
    reject([](gro_magproc_cfg_t &c) { c.magfig = 2u; });
    EXPECT_EQ(gro_magproc_load(&s, nullptr), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_select(&s, 3u, 0u), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_select(&s, 1u, 2u), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, static_cast<uint32_t>(n + 3));
    EXPECT_EQ(s.cfg.kms, -3.315e-4);
    gro_magproc_init(nullptr);
    gro_magproc_step(nullptr, nullptr);
    gro_magproc_step(&s, nullptr);
    EXPECT_EQ(s.be_valid, 0u);
}

// T-MAG-1; GRO-5.2.1.5-R2, -R3, -R5, -R6: B = TTOG * (LSB * count), LSB = GRO_ICD_TAM1_TAM1_X_SCALE = -3.315e-8 T.
TEST(GroMagproc, CountsToGauss)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    const gro_mag_input_t in = In(-600, 300, -900, 1, 2, 3);
    gro_magproc_step(&s, &in);
    ASSERT_EQ(s.be_valid, 1u);
    // -600 * -3.315e-8 T = 1.989e-5 T = 0.1989 G; 300 -> -0.09945 G; -900 -> 0.29835 G.
    EXPECT_NEAR(s.be[0], 0.1989, 1e-12);
    EXPECT_NEAR(s.be[1], -0.09945, 1e-12);
    EXPECT_NEAR(s.be[2], 0.29835, 1e-12);
    EXPECT_EQ(s.md[0], 0.0);
}

// T-MAG-2, T-MAG-3; GRO-5.2.1.5-R3: B0 = 10 counts -> B0_G = 10 * -3.315e-4 = -3.315e-3 G, subtracted
// -> +3.315e-3 G on each axis. Calling twice gives the same BE: B0 is not compounded (in-place OCR error).
TEST(GroMagproc, ZeroOffsetNotCompounded)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
    c.b0 = 10;
    ASSERT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
    const gro_mag_input_t in = In(-600, 300, -900, 0, 0, 0);
    gro_magproc_step(&s, &in);
    EXPECT_NEAR(s.be[0], 0.1989 + 3.315e-3, 1e-12);
    EXPECT_NEAR(s.be[1], -0.09945 + 3.315e-3, 1e-12);
    EXPECT_NEAR(s.be[2], 0.29835 + 3.315e-3, 1e-12);
    const double be0 = s.be[0];
    for (int k = 0; k < 5; ++k) gro_magproc_step(&s, &in);
    EXPECT_EQ(s.be[0], be0);
    EXPECT_EQ(s.cfg.b0, 10);
}

// T-MAG-4; GRO-5.2.1.5-R4, -R5: DPM_A = (100, 0, 0) counts = 97.8206 A m^2 -> MD_X = 1.02228 * 97.8206 = 100
// counts; the KB column X times 100: (-5.662e-3, 0, +1.656e-3) G. With M0 = 5: MD = (95, -5, -5).
TEST(GroMagproc, TorquerCompensation)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_mag_input_t in = In(0, 0, 0, 0, 0, 0);
    in.dpm[0] = 100;
    gro_magproc_step(&s, &in);
    EXPECT_NEAR(s.md[0], 100.0, 1e-9);
    EXPECT_EQ(s.md_fresh, 1u);
    EXPECT_NEAR(s.be[0], -5.662e-3, 1e-12);
    EXPECT_NEAR(s.be[1], 0.0, 1e-15);
    EXPECT_NEAR(s.be[2], 1.656e-3, 1e-12);
    gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
    c.m0 = 5;
    c.bb[1] = 0.01;
    ASSERT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
    in.dpm[1] = -200;
    in.dpm[2] = 300;
    gro_magproc_step(&s, &in);
    const Eigen::Vector3d md(95.0, -205.0, 295.0);
    Eigen::Matrix3d kb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) kb(i, j) = c.kb[i][j];
    const Eigen::Vector3d be = kb * md + Eigen::Vector3d(0.0, 0.01, 0.0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.md[i], md(i), 1e-9);
        EXPECT_NEAR(s.be[i], be(i), 1e-12);
    }
}

// T-MAG-5; GRO-5.2.1.5-R2, -R4: SELMAG = 2 reads TAM2; MAGFIG = B uses the side-B dipoles. A frame from side A
// while MAGFIG = B leaves the held side-B dipoles in use (counted as stale).
TEST(GroMagproc, SelmagAndMagfigSelect)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    ASSERT_EQ(gro_magproc_select(&s, GRO_SELMAG_TAM2, GRO_MAGFIG_B), GRO_MAGPROC_OK);
    gro_mag_input_t in = In(-600, 300, -900, 1000, -2000, 3000);
    in.dpm_side = GRO_MAGFIG_B;
    in.dpm[2] = 50;
    gro_magproc_step(&s, &in);
    // 1000 * -3.315e-4 = -0.3315; -2000 -> 0.663; 3000 -> -0.9945; + KB column Z * 50.
    EXPECT_NEAR(s.b[0], -0.3315, 1e-12);
    EXPECT_NEAR(s.b[1], 0.663, 1e-12);
    EXPECT_NEAR(s.b[2], -0.9945, 1e-12);
    EXPECT_NEAR(s.md[2], 50.0, 1e-9);
    EXPECT_NEAR(s.be[0], -0.3315 + 50.0 * -3.901e-6, 1e-12);
    in.dpm_side = GRO_MAGFIG_A;
    in.dpm[2] = 1000;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_dpm_stale, 1u);
    EXPECT_EQ(s.md_fresh, 0u);
    EXPECT_NEAR(s.md[2], 50.0, 1e-9);        // side B held
    EXPECT_NEAR(s.dpm_am2[0][2], 1000.0 / 1.02228, 1e-9);  // side A stored for a later MAGFIG = A
    ASSERT_EQ(gro_magproc_select(&s, GRO_SELMAG_TAM1, GRO_MAGFIG_A), GRO_MAGPROC_OK);
    in.dpm_fresh = 0u;
    gro_magproc_step(&s, &in);
    EXPECT_NEAR(s.md[2], 1000.0, 1e-9);
    EXPECT_NEAR(s.b[0], 0.1989, 1e-12);
}

// T-MAG-6; GRO-5.2.1.5-R3..R5 closed loop with counts made in closed form. The seed's TAM model (Sec 4.2.4.6:
// H = B_mag + B_bias + [ETQCPL] m) with the coupling that Table 5-2's KB describes under the printed "+" sum (digest
// C sec 2.6: the true coupling is -KB, in G per MD count, MD = XTDE m):
//   H_T = B_T + bias_T - 1e-4 KB MD;  TAM count = round(H_T / LSB), LSB = -3.315e-8 T;  DPM count = MD.
// With BB = -bias (G), BE recovers the true field to within the count quantisation (half an LSB = 1.6575e-4 G).
// By hand, B_T = (2.1, -1.3, 3.4)e-5, bias_T = (3, -2, 1)e-7, MD = (1500, -800, 2000):
//   KB MD = (-5.662e-5*1500 - 4.426e-6*(-800) - 3.901e-6*2000, 1.923e-5*(-800) - 1.835e-5*2000,
//            1.656e-5*1500 + 2.184e-5*(-800) + 2.083e-5*2000) = (-0.0891912, -0.052084, 0.049028) G
//   H_T = (3.021912e-5, -7.9916e-6, 2.91972e-5) T -> H/LSB = (-911.587, 241.074, -880.760) -> (-912, 241, -881)
//   B = TTOG LSB count = (0.302328, -0.0798915, 0.2920515) G
//   BE = B + KB MD - 1e4 bias = (0.2101368, -0.1299755, 0.3400795) G = 1e4 B_T + (1.368, 0.245, 0.795)e-4 G
// (The simulator's TAM model through the TAM1 / MTA_DPM frames: GroSensorChain.TamSimulatorMagproc.)
TEST(GroMagproc, ClosedLoopWithHandEncodedTam)
{
    // Verifies: GRO-5.2.1.5-R3 GRO-5.2.1.5-R4 GRO-5.2.1.5-R5
    const Eigen::Vector3d bias_T(3e-7, -2e-7, 1e-7);
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
    for (int i = 0; i < 3; ++i) c.bb[i] = -bias_T(i) * kTtog;
    ASSERT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
    const Eigen::Vector3d B_T(2.1e-5, -1.3e-5, 3.4e-5);
    const Eigen::Vector3d md(1500.0, -800.0, 2000.0);  // DPM counts = XTDE * dipole [A m^2]
    Eigen::Matrix3d kb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) kb(i, j) = kKbTable[i][j];
    const Eigen::Vector3d kbmd = kb * md;
    EXPECT_NEAR(kbmd(0), -0.0891912, 1e-15);
    EXPECT_NEAR(kbmd(1), -0.052084, 1e-15);
    EXPECT_NEAR(kbmd(2), 0.049028, 1e-15);
    const Eigen::Vector3d h_T = B_T + bias_T - 1e-4 * kbmd;
    gro_mag_input_t in{};
    const int16_t hand[3] = {-912, 241, -881};
    for (int i = 0; i < 3; ++i) {
        const double cnt = std::round(h_T(i) / kTamLsbT);
        ASSERT_LE(std::fabs(cnt), kTamMaxCount);  // not saturated
        in.tam[0][i] = static_cast<int16_t>(cnt);
        EXPECT_EQ(in.tam[0][i], hand[i]) << "axis " << i;
        in.tam_sat[0][i] = 0u;
        in.dpm[i] = static_cast<int16_t>(md(i));
    }
    in.tam_on[0] = 1u;
    in.tam_fresh[0] = 1u;
    in.dpm_side = GRO_MAGFIG_A;
    in.dpm_fresh = 1u;
    gro_magproc_step(&s, &in);
    ASSERT_EQ(s.be_valid, 1u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.md[i], md(i), 1e-9);
    // Without compensation the torquer field is large: check the test would fail uncompensated.
    const Eigen::Vector3d raw = Eigen::Vector3d(s.b[0], s.b[1], s.b[2]);
    EXPECT_GT((raw - B_T * kTtog).norm(), 0.05);
    const double be_hand[3] = {0.2101368, -0.1299755, 0.3400795};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.be[i], B_T(i) * kTtog, 0.5 * -kTamLsbT * kTtog + 1e-9) << "axis " << i;  // 1.6575e-4 G
        EXPECT_NEAR(s.be[i], be_hand[i], 1e-12) << "axis " << i;
    }
}

// GRO-5.2.1.5-R2..R5: the same closed-form TAM encoding for random fields (|B| < 0.6 G per axis), residual biases
// (|bias| < 0.01 G), dipoles (|MD| <= 2047 counts), TAM unit and TDE side (the test RNG, SplitMix64): BE within half
// an LSB of the true field on every draw.
TEST(GroMagproc, ClosedLoopRandomFieldsAndDipoles)
{
    // Verifies: GRO-5.2.1.5-R2 GRO-5.2.1.5-R3 GRO-5.2.1.5-R4 GRO-5.2.1.5-R5
    testutil::Rng rng(0x7A3u);
    Eigen::Matrix3d kb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) kb(i, j) = kKbTable[i][j];
    for (int n = 0; n < 500; ++n) {
        Eigen::Vector3d B_T, bias_T, md;
        for (int i = 0; i < 3; ++i) {
            B_T(i) = rng.U(-6e-5, 6e-5);
            bias_T(i) = rng.U(-1e-6, 1e-6);
            md(i) = std::floor(rng.U(-2047.0, 2048.0));
        }
        const uint8_t selmag = rng.P(0.5) ? GRO_SELMAG_TAM2 : GRO_SELMAG_TAM1;
        const uint8_t magfig = rng.P(0.5) ? GRO_MAGFIG_B : GRO_MAGFIG_A;
        const int t = (selmag == GRO_SELMAG_TAM2) ? 1 : 0;
        gro_magproc_state_t s;
        gro_magproc_init(&s);
        gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
        for (int i = 0; i < 3; ++i) c.bb[i] = -bias_T(i) * kTtog;
        c.selmag = selmag;
        c.magfig = magfig;
        ASSERT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
        const Eigen::Vector3d h_T = B_T + bias_T - 1e-4 * (kb * md);
        gro_mag_input_t in{};
        for (int i = 0; i < 3; ++i) {
            const double cnt = std::round(h_T(i) / kTamLsbT);
            ASSERT_LE(std::fabs(cnt), kTamMaxCount);
            in.tam[t][i] = static_cast<int16_t>(cnt);
            in.tam[1 - t][i] = 1000;  // the other unit must not be used
            in.dpm[i] = static_cast<int16_t>(md(i));
        }
        in.tam_on[0] = in.tam_on[1] = 1u;
        in.tam_fresh[0] = in.tam_fresh[1] = 1u;
        in.dpm_side = magfig;
        in.dpm_fresh = 1u;
        gro_magproc_step(&s, &in);
        ASSERT_EQ(s.be_valid, 1u);
        for (int i = 0; i < 3; ++i) {
            ASSERT_NEAR(s.md[i], md(i), 1e-9) << "draw " << n;
            ASSERT_NEAR(s.be[i], B_T(i) * kTtog, 0.5 * -kTamLsbT * kTtog + 1e-9) << "draw " << n << " axis " << i;
        }
    }
}

// Bad input: the selected TAM stale, off, saturated, out of range, bad flags; bad DPM frames.
TEST(GroMagproc, BadInputHoldsBe)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_mag_input_t good = In(-600, 300, -900, 0, 0, 0);
    gro_magproc_step(&s, &good);
    const double be0 = s.be[0];
    gro_mag_input_t in = good;
    in.tam[0][0] = 100;  // would change BE if used
    in.tam_fresh[0] = 0u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_tam_stale, 1u);
    in.tam_fresh[0] = 1u;
    in.tam_on[0] = 0u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_tam_off, 1u);
    in.tam_on[0] = 1u;
    in.tam_sat[0][1] = 1u;
    gro_magproc_step(&s, &in);
    in.tam_sat[0][1] = 0u;
    in.tam[0][2] = 5000;
    gro_magproc_step(&s, &in);
    in.tam[0][2] = -32768;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_tam_sat, 3u);
    in.tam[0][2] = 0;
    in.tam_on[0] = 7u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_bad_flags, 1u);
    EXPECT_EQ(s.be_valid, 0u);
    EXPECT_EQ(s.be[0], be0);
    // Unselected TAM2 being bad does not matter.
    in = good;
    in.tam_on[1] = 0u;
    in.tam_sat[1][0] = 1u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.be_valid, 1u);
    // DPM frames out of range or with a bad side bit are rejected; the held dipoles stay.
    in = good;
    in.dpm[0] = 40;
    gro_magproc_step(&s, &in);
    ASSERT_NEAR(s.md[0], 40.0, 1e-9);
    in.dpm[0] = 3000;
    gro_magproc_step(&s, &in);
    in.dpm[0] = 41;
    in.dpm_side = 2u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_dpm_bad, 2u);
    EXPECT_NEAR(s.md[0], 40.0, 1e-9);
    in.dpm_side = 0u;
    in.dpm_fresh = 4u;
    gro_magproc_step(&s, &in);
    EXPECT_EQ(s.n_bad_flags, 2u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(s.be[i]));
}

// Module shape (issue 12): gro_magproc_cfg_default gives the const default (Table 5-2 nominal: SELMAG = TAM1,
// XTDE 1.02228), which the validated load accepts; a NaN BB and SELMAG = 3 (R2 allows 1, 2) are rejected whole,
// the active table kept, counted. GRO-5.2.1.5-R2, GRO-5.2.1.5-R5.
TEST(GroMagproc, CfgDefaultAndValidatedLoad)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_magproc_cfg_t c;
    gro_magproc_cfg_default(&c);
    EXPECT_EQ(c.selmag, 1u);
    EXPECT_EQ(c.magfig, 0u);
    EXPECT_DOUBLE_EQ(c.xtde[1], 1.02228);
    EXPECT_DOUBLE_EQ(c.kms, -3.315e-4);
    EXPECT_EQ(gro_magproc_cfg_check(&c), GRO_MAGPROC_OK);
    EXPECT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
    EXPECT_EQ(s.n_rejected_loads, 0u);

    gro_magproc_cfg_t bad = c;
    bad.bb[1] = kNaN;
    EXPECT_EQ(gro_magproc_cfg_check(&bad), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_load(&s, &bad), GRO_MAGPROC_EINVAL);
    bad = c;
    bad.selmag = 3u;
    EXPECT_EQ(gro_magproc_cfg_check(&bad), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_load(&s, &bad), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 2u);
    EXPECT_EQ(s.cfg.selmag, 1u);
    EXPECT_EQ(s.cfg.bb[1], 0.0);
    gro_magproc_cfg_default(nullptr);  // ignored
}
