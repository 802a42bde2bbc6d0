// Unit tests: GRO three-axis magnetometer model (sim/devices/gro_tam).
// Expected values are hand calculations from the seed / gro.dbc constants (worked in the comments), closed forms
// written here, or published check values (digest B sec 9). Noise tests compare sample statistics with the
// configured sigma (10 % tolerance, >= 5000 samples: the standard error of a sample sigma is 1/sqrt(2N) < 1 %).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "devices/gro_tam.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using sim::DeviceFault;
using sim::Rng;

using gro_device_testutil::Stats;
using gro_device_testutil::stats;

// =============================================================================================== TAM

sim::GroTamConfig quiet_tam() {
  sim::GroTamConfig c;
  for (auto& u : c.units) {
    u.noise_sigma_T = 0.0;
    u.coupling_T_per_Am2.setZero();
  }
  return c;
}

TEST(GroSensTam, CountsForThreeTenthsGauss) {  // GRO-4.2.4.6-R1, gro.dbc TAM (CMS = -3.315e-4 G/count)
  sim::GroTam tam(quiet_tam(), Rng(50));
  // 0.3 G = 3e-5 T: round(0.3 / -3.315e-4) = round(-904.98) = -905.
  sim::GroTamSample s = tam.sample(Eigen::Vector3d(3e-5, -3e-5, 0.0), Eigen::Vector3d::Zero());
  for (const auto& u : s.units) {
    EXPECT_EQ(u.counts[0], -905);
    EXPECT_EQ(u.counts[1], 905);
    EXPECT_EQ(u.counts[2], 0);
    EXPECT_EQ(u.on, 1);
    EXPECT_EQ(u.saturated[0], 0);
  }
  EXPECT_NEAR(sim::kGroTamLsbT, -3.315e-8, 1e-20);
}

TEST(GroSensTam, SaturationFlag) {  // digest I K11 (+-4095, flag), GRO-4.2.4.6-R1
  sim::GroTam tam(quiet_tam(), Rng(51));
  // 1.4 G -> -4223.2 -> clamped to -4095, SAT; 1.3 G -> -3921.6 -> -3922, no SAT; -1.4 G -> +4095, SAT.
  const sim::GroTamSample s = tam.sample(Eigen::Vector3d(1.4e-4, 1.3e-4, -1.4e-4), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.units[0].counts[0], -4095);
  EXPECT_EQ(s.units[0].saturated[0], 1);
  EXPECT_EQ(s.units[0].counts[1], -3922);
  EXPECT_EQ(s.units[0].saturated[1], 0);
  EXPECT_EQ(s.units[0].counts[2], 4095);
  EXPECT_EQ(s.units[0].saturated[2], 1);
  // Full scale 4095 * 3.315e-4 = 1.3575 G: a reading of exactly 4095 counts is flagged, 4094 is not.
  EXPECT_NEAR(4095 * -sim::kGroTamCmsGaussPerCount, 1.3574925, 1e-9);
  const sim::GroTamSample e =
      tam.sample(Eigen::Vector3d(-1.3574925e-4, -1.3571610e-4, 1.3574925e-4), Eigen::Vector3d::Zero());
  EXPECT_EQ(e.units[0].counts[0], 4095);
  EXPECT_EQ(e.units[0].saturated[0], 1);
  EXPECT_EQ(e.units[0].counts[1], 4094);  // 1.3571610e-4 / 3.315e-8 = 4094
  EXPECT_EQ(e.units[0].saturated[1], 0);
  EXPECT_EQ(e.units[0].counts[2], -4095);
  EXPECT_EQ(e.units[0].saturated[2], 1);
}

TEST(GroSensTam, TorquerCouplingFromKbCancelsInTheObcSum) {  // GRO-4.2.4.6-R2, Table 5-2 KB, digest C sec 2.6
  sim::GroTamConfig c = quiet_tam();
  c.units[0].coupling_T_per_Am2 = sim::gro_tam_coupling_from_kb(sim::gro_tam_kb_table());
  sim::GroTam tam(c, Rng(52));
  // m = 1000 A m2 on torquer 1: C m = -1e-4 * 1.02228 * 1000 * (-5.662e-5, 0, 1.656e-5) T
  //   = (5.78815e-6, 0, -1.69290e-6) T -> counts (-174.60, 0, 51.07) -> (-175, 0, 51).
  const Eigen::Vector3d m(1000.0, 0.0, 0.0);
  const sim::GroTamSample s = tam.sample(Eigen::Vector3d::Zero(), m);
  EXPECT_EQ(s.units[0].counts[0], -175);
  EXPECT_EQ(s.units[0].counts[1], 0);
  EXPECT_EQ(s.units[0].counts[2], 51);
  EXPECT_EQ(s.units[1].counts[0], 0);  // unit 2's coupling zeroed in this config
  // OBC MAGPROC: BE = CMS * counts + KB * (XTDE m) must be ~0 (within one count, 3.3e-4 G).
  const Eigen::Matrix3d kb = sim::gro_tam_kb_table();
  const Eigen::Vector3d md = 1.02228 * m;
  for (int j = 0; j < 3; ++j) {
    const double be = -3.315e-4 * s.units[0].counts[static_cast<size_t>(j)] + kb.row(j).dot(md);
    EXPECT_LT(std::fabs(be), 3.315e-4) << j;
  }
  // The default config carries that coupling on both units.
  EXPECT_TRUE(sim::GroTamConfig{}.units[1].coupling_T_per_Am2.isApprox(c.units[0].coupling_T_per_Am2));
}

TEST(GroSensTam, TwoPoleBarModel) {  // GRO-4.2.4.6-R2 ((4-50)..(4-52)), V-TAM-2, V-TAM-3
  // On the axis at 2 m, d = 0.5 m, m = 1000 A m2, K = 1: 1e-7 * 2000 * (1/1.75^2 - 1/2.25^2) = 2.58000e-5 T.
  const Eigen::Vector3d b = sim::gro_torquer_bar_field(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0.5, 0, 0), 1.0,
                                                       1000.0);
  EXPECT_NEAR(b.x(), 2.5800e-5, 0.00005e-5);
  EXPECT_NEAR(b.y(), 0.0, 1e-20);
  // Dipole limit (d -> 0): 2 * 1e-7 * 1000 / 8 = 2.5e-5 on the axis, -1.25e-5 broadside.
  EXPECT_NEAR(sim::gro_torquer_bar_field(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1e-3, 0, 0), 1.0, 1000.0).x(),
              2.5e-5, 1e-10);
  EXPECT_NEAR(sim::gro_torquer_bar_field(Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(1e-3, 0, 0), 1.0, 1000.0).x(),
              -1.25e-5, 1e-10);
  // Superposition: ETQCPL m = sum of the three bar fields.
  const std::array<Eigen::Vector3d, 3> r = {Eigen::Vector3d(1, 0.5, 0.2), Eigen::Vector3d(-0.3, 1.2, 0.1),
                                            Eigen::Vector3d(0.4, -0.2, 1.5)};
  const std::array<Eigen::Vector3d, 3> d = {Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d(0, 0.6, 0),
                                            Eigen::Vector3d(0, 0, 0.6)};
  const std::array<double, 3> k = {1.0, 0.9, 1.1};
  const Eigen::Matrix3d q = sim::gro_torquer_coupling(r, d, k);
  const Eigen::Vector3d m(300.0, -700.0, 1200.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < 3; ++i) {
    sum += sim::gro_torquer_bar_field(r[i], d[i], k[i], m[static_cast<Eigen::Index>(i)]);
  }
  EXPECT_LT((q * m - sum).norm(), 1e-18);
}

TEST(GroSensTam, MisalignmentAndBias) {  // GRO-4.2.4.6-R3 (DCM, non-singular at 0), GRO-4.2.4.6-R1 (B_bias)
  EXPECT_TRUE(sim::gro_tam_misalignment(0, 0, 0).isApprox(Eigen::Matrix3d::Identity()));
  const Eigen::Matrix3d m = sim::gro_tam_misalignment(0.01, -0.02, 0.03);
  EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-14);
  // psi = 90 deg about Z: body X -> TAM -Y.
  EXPECT_LT((sim::gro_tam_misalignment(0, 0, kPi / 2) * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(),
            1e-15);
  sim::GroTamConfig c = quiet_tam();
  c.units[1].body_to_tam = sim::gro_tam_misalignment(0, 0, kPi / 2);
  c.units[0].bias_T = Eigen::Vector3d(3.315e-6, 0.0, 0.0);  // -100 counts
  sim::GroTam tam(c, Rng(53));
  const sim::GroTamSample s = tam.sample(Eigen::Vector3d(3e-5, 0.0, 0.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.units[0].counts[0], -1005);  // -905 - 100 (0.3315 G)
  EXPECT_EQ(s.units[1].counts[0], 0);
  EXPECT_EQ(s.units[1].counts[1], 905);  // -0.3 G along TAM Y
}

TEST(GroSensTam, NoiseSigma) {  // GRO-1.2.1-R1 (Sec 1.2.1.3 noise < 6 mV p-p)
  // Default: 6 mV / 6.25 mV/mG = 0.96 mG p-p = 9.6e-8 T, / 6 = 1.6e-8 T.
  EXPECT_NEAR(sim::kGroTamNoiseSigmaT, 1.6e-8, 1e-20);
  sim::GroTamConfig c = quiet_tam();
  c.units[1].noise_sigma_T = 1e-6;  // 1e-6 / 3.315e-8 = 30.17 counts
  sim::GroTam tam(c, Rng::stream(54, "gro.tam"));
  std::vector<double> n;
  for (int k = 0; k < 5000; ++k) {
    n.push_back(tam.sample(Eigen::Vector3d(1e-5, 0, 0), Eigen::Vector3d::Zero()).units[1].counts[2]);
  }
  const Stats st = stats(n);
  EXPECT_NEAR(st.sigma, 30.17, 3.0);
  EXPECT_NEAR(st.mean, 0.0, 1.5);
}

TEST(GroSensTam, PowerAndFaults) {  // GRO-4.2.4-R1
  sim::GroTam tam(quiet_tam(), Rng(55));
  const Eigen::Vector3d b(3e-5, 3e-5, 3e-5);
  (void)tam.sample(b, Eigen::Vector3d::Zero());
  tam.set_power(1, false);
  tam.set_fault(0, 0, DeviceFault::stuck());
  tam.set_fault(0, 1, DeviceFault::dead());
  tam.set_fault(0, 2, DeviceFault::biased(-3.315e-6));  // +100 counts
  const sim::GroTamSample s = tam.sample(Eigen::Vector3d(1.4e-4, 1.4e-4, 3e-5), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.units[0].counts[0], -905);  // stuck at the previous reading
  EXPECT_EQ(s.units[0].saturated[0], 0);
  EXPECT_EQ(s.units[0].counts[1], 0);
  EXPECT_EQ(s.units[0].saturated[1], 0);
  EXPECT_EQ(s.units[0].counts[2], -805);
  EXPECT_EQ(s.units[1].on, 0);
  EXPECT_EQ(s.units[1].counts[0], 0);
  EXPECT_EQ(s.units[1].saturated[0], 0);
  EXPECT_FALSE(tam.power(1));
  EXPECT_THROW(tam.set_fault(0, 3, DeviceFault::dead()), std::out_of_range);
  EXPECT_THROW(tam.set_fault(0, 0, DeviceFault::noisy(-1.0)), std::invalid_argument);
}

}  // namespace
