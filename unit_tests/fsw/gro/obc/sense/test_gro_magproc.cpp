// Unit tests: GRO OBC magnetometer processing MAGPROC (seed Sec 5.2.1.5, Table 5-2; digest C sec 2.6, 5 T-MAG-*).
// Requirements: GRO-5.2.1.5-R1..R6. Expected values: hand calculations in the comments, Eigen, and the
// simulator's TAM model (sim/devices/gro_tam) for the closed loop.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/rng.hpp"
#include "devices/gro_tam.hpp"

extern "C" {
#include "gro_magproc.h"
}

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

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
    const gro_magproc_config_t &d = GRO_MAGPROC_CONFIG_DEFAULT;
    EXPECT_EQ(gro_magproc_config_check(&d), GRO_MAGPROC_OK);
    EXPECT_EQ(d.kms, -3.315e-4);  // K11
    EXPECT_EQ(d.kb[0][0], -5.662e-5);  // Table 5-2
    EXPECT_EQ(d.kb[2][2], 2.083e-5);
    EXPECT_EQ(d.xtde[1], 1.02228);
    EXPECT_NEAR(d.dpm_lsb_am2, 0.97821, 5e-6);  // gro.dbc MTA_DPM scale
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    int n = 0;
    auto reject = [&](auto f) {
        gro_magproc_config_t c = GRO_MAGPROC_CONFIG_DEFAULT;
        f(c);
        EXPECT_EQ(gro_magproc_load_config(&s, &c), GRO_MAGPROC_EINVAL) << "case " << n;
        ++n;
    };
    reject([](gro_magproc_config_t &c) { c.kms = kNaN; });
    reject([](gro_magproc_config_t &c) { c.kms = -0.003315; });  // the seed's KMS: inconsistent with the bus LSB
    reject([](gro_magproc_config_t &c) { c.ttog = 0.0; });
    reject([](gro_magproc_config_t &c) { c.tam_lsb_t = 0.0; });
    reject([](gro_magproc_config_t &c) { c.kb[1][2] = kNaN; });
    reject([](gro_magproc_config_t &c) { c.kb[0][0] = 1.0; });
    reject([](gro_magproc_config_t &c) { c.xtde[2] = 0.0; });
    reject([](gro_magproc_config_t &c) { c.dpm_lsb_am2 = -1.0; });
    reject([](gro_magproc_config_t &c) { c.bb[0] = kNaN; });
    reject([](gro_magproc_config_t &c) { c.bb[2] = 5.0; });
    reject([](gro_magproc_config_t &c) { c.b0 = 5000; });
    reject([](gro_magproc_config_t &c) { c.m0 = -3000; });
    reject([](gro_magproc_config_t &c) { c.selmag = 0u; });
    reject([](gro_magproc_config_t &c) { c.selmag = 3u; });
    reject([](gro_magproc_config_t &c) { c.magfig = 2u; });
    EXPECT_EQ(gro_magproc_load_config(&s, nullptr), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_select(&s, 3u, 0u), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(gro_magproc_select(&s, 1u, 2u), GRO_MAGPROC_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, static_cast<uint32_t>(n + 3));
    EXPECT_EQ(s.cfg.kms, -3.315e-4);
    gro_magproc_init(nullptr);
    gro_magproc(nullptr, nullptr);
    gro_magproc(&s, nullptr);
    EXPECT_EQ(s.be_valid, 0u);
}

// T-MAG-1; GRO-5.2.1.5-R2, -R3, -R5, -R6: B = TTOG * (LSB * count), LSB = -3.315e-8 T.
TEST(GroMagproc, CountsToGauss)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    const gro_mag_input_t in = In(-600, 300, -900, 1, 2, 3);
    gro_magproc(&s, &in);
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
    gro_magproc_config_t c = GRO_MAGPROC_CONFIG_DEFAULT;
    c.b0 = 10;
    ASSERT_EQ(gro_magproc_load_config(&s, &c), GRO_MAGPROC_OK);
    const gro_mag_input_t in = In(-600, 300, -900, 0, 0, 0);
    gro_magproc(&s, &in);
    EXPECT_NEAR(s.be[0], 0.1989 + 3.315e-3, 1e-12);
    EXPECT_NEAR(s.be[1], -0.09945 + 3.315e-3, 1e-12);
    EXPECT_NEAR(s.be[2], 0.29835 + 3.315e-3, 1e-12);
    const double be0 = s.be[0];
    for (int k = 0; k < 5; ++k) gro_magproc(&s, &in);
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
    gro_magproc(&s, &in);
    EXPECT_NEAR(s.md[0], 100.0, 1e-9);
    EXPECT_EQ(s.md_fresh, 1u);
    EXPECT_NEAR(s.be[0], -5.662e-3, 1e-12);
    EXPECT_NEAR(s.be[1], 0.0, 1e-15);
    EXPECT_NEAR(s.be[2], 1.656e-3, 1e-12);
    gro_magproc_config_t c = GRO_MAGPROC_CONFIG_DEFAULT;
    c.m0 = 5;
    c.bb[1] = 0.01;
    ASSERT_EQ(gro_magproc_load_config(&s, &c), GRO_MAGPROC_OK);
    in.dpm[1] = -200;
    in.dpm[2] = 300;
    gro_magproc(&s, &in);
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
    gro_magproc(&s, &in);
    // 1000 * -3.315e-4 = -0.3315; -2000 -> 0.663; 3000 -> -0.9945; + KB column Z * 50.
    EXPECT_NEAR(s.b[0], -0.3315, 1e-12);
    EXPECT_NEAR(s.b[1], 0.663, 1e-12);
    EXPECT_NEAR(s.b[2], -0.9945, 1e-12);
    EXPECT_NEAR(s.md[2], 50.0, 1e-9);
    EXPECT_NEAR(s.be[0], -0.3315 + 50.0 * -3.901e-6, 1e-12);
    in.dpm_side = GRO_MAGFIG_A;
    in.dpm[2] = 1000;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_dpm_stale, 1u);
    EXPECT_EQ(s.md_fresh, 0u);
    EXPECT_NEAR(s.md[2], 50.0, 1e-9);        // side B held
    EXPECT_NEAR(s.dpm_am2[0][2], 1000.0 / 1.02228, 1e-9);  // side A stored for a later MAGFIG = A
    ASSERT_EQ(gro_magproc_select(&s, GRO_SELMAG_TAM1, GRO_MAGFIG_A), GRO_MAGPROC_OK);
    in.dpm_fresh = 0u;
    gro_magproc(&s, &in);
    EXPECT_NEAR(s.md[2], 1000.0, 1e-9);
    EXPECT_NEAR(s.b[0], 0.1989, 1e-12);
}

// T-MAG-6; GRO-5.2.1.5-R3..R5 closed loop: the simulator's TAM (noise off) with its default coupling from the
// Table 5-2 KB (C = -KB sign convention) and a residual bias; BB = -bias. BE recovers the true field to within
// the count quantisation (half an LSB = 1.66e-4 G per axis).
TEST(GroMagproc, ClosedLoopWithSimulatorTam)
{
    sim::GroTamConfig cfg;
    const Eigen::Vector3d bias_T(3e-7, -2e-7, 1e-7);
    for (auto &u : cfg.units) {
        u.noise_sigma_T = 0.0;
        u.bias_T = bias_T;
    }
    sim::GroTam tam(cfg, sim::Rng::stream(11, "gro.tam"));
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_magproc_config_t c = GRO_MAGPROC_CONFIG_DEFAULT;
    for (int i = 0; i < 3; ++i) c.bb[i] = -bias_T(i) * 1e4;
    ASSERT_EQ(gro_magproc_load_config(&s, &c), GRO_MAGPROC_OK);
    const Eigen::Vector3d B_T(2.1e-5, -1.3e-5, 3.4e-5);
    const Eigen::Vector3d dipole_counts(1500.0, -800.0, 2000.0);
    const Eigen::Vector3d dipole_Am2 = dipole_counts / 1.02228;
    const sim::GroTamSample o = tam.sample(B_T, dipole_Am2);
    gro_mag_input_t in{};
    for (int i = 0; i < 3; ++i) {
        in.tam[0][i] = o.units[0].counts[i];
        in.tam_sat[0][i] = o.units[0].saturated[i];
        in.dpm[i] = static_cast<int16_t>(dipole_counts(i));
    }
    in.tam_on[0] = o.units[0].on;
    in.tam_fresh[0] = 1u;
    in.dpm_fresh = 1u;
    gro_magproc(&s, &in);
    ASSERT_EQ(s.be_valid, 1u);
    // Without compensation the torquer field is large: check the test would fail uncompensated.
    const Eigen::Vector3d raw = Eigen::Vector3d(s.b[0], s.b[1], s.b[2]);
    EXPECT_GT((raw - B_T * 1e4).norm(), 0.05);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.be[i], B_T(i) * 1e4, 0.5 * 3.315e-4 + 1e-9) << "axis " << i;
}

// Bad input: the selected TAM stale, off, saturated, out of range, bad flags; bad DPM frames.
TEST(GroMagproc, BadInputHoldsBe)
{
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_mag_input_t good = In(-600, 300, -900, 0, 0, 0);
    gro_magproc(&s, &good);
    const double be0 = s.be[0];
    gro_mag_input_t in = good;
    in.tam[0][0] = 100;  // would change BE if used
    in.tam_fresh[0] = 0u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_tam_stale, 1u);
    in.tam_fresh[0] = 1u;
    in.tam_on[0] = 0u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_tam_off, 1u);
    in.tam_on[0] = 1u;
    in.tam_sat[0][1] = 1u;
    gro_magproc(&s, &in);
    in.tam_sat[0][1] = 0u;
    in.tam[0][2] = 5000;
    gro_magproc(&s, &in);
    in.tam[0][2] = -32768;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_tam_sat, 3u);
    in.tam[0][2] = 0;
    in.tam_on[0] = 7u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_bad_flags, 1u);
    EXPECT_EQ(s.be_valid, 0u);
    EXPECT_EQ(s.be[0], be0);
    // Unselected TAM2 being bad does not matter.
    in = good;
    in.tam_on[1] = 0u;
    in.tam_sat[1][0] = 1u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.be_valid, 1u);
    // DPM frames out of range or with a bad side bit are rejected; the held dipoles stay.
    in = good;
    in.dpm[0] = 40;
    gro_magproc(&s, &in);
    ASSERT_NEAR(s.md[0], 40.0, 1e-9);
    in.dpm[0] = 3000;
    gro_magproc(&s, &in);
    in.dpm[0] = 41;
    in.dpm_side = 2u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_dpm_bad, 2u);
    EXPECT_NEAR(s.md[0], 40.0, 1e-9);
    in.dpm_side = 0u;
    in.dpm_fresh = 4u;
    gro_magproc(&s, &in);
    EXPECT_EQ(s.n_bad_flags, 2u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(s.be[i]));
}
