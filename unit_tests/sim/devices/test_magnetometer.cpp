// Unit tests: sim/devices/magnetometer. Expected counts are hand-calculated:
// MAG field counts = round(V * 32768 / 5) = round(V * 6553.6), temperature counts = round(V * 13107.2).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"
#include "core/rng.hpp"
#include "devices/magnetometer.hpp"

namespace {

using sim::Magnetometer;
using sim::MagnetometerConfig;

// ----------------------------------------------------------------------------------------------- magnetometer

TEST(SimMagnetometer, DefaultsMatchSpec) {  // HESSI-3.3-R3, P-07, digest §6.1
  const MagnetometerConfig cfg;
  EXPECT_EQ(cfg.alignment, Eigen::Matrix3d::Identity());
  EXPECT_EQ(cfg.scale_T_per_V, Eigen::Vector3d::Constant(1.2e-5));
  EXPECT_NEAR(cfg.scale_T_per_V.x() * cfg.full_scale_V, 6e-5, 1e-18);  // +-600 mG over +-5 V
  EXPECT_NEAR(3.0 * cfg.noise_sigma_T, 4e-7, 0.001e-7);                // 4 mG 3-sigma
  EXPECT_EQ(cfg.tqr_coupling_V_per_A, Eigen::Matrix3d::Zero());
  EXPECT_EQ(cfg.field_lsb_V, 5.0 / 32768.0);
  EXPECT_EQ(cfg.temperature_lsb_V, 5.0 / 65536.0);
  EXPECT_DOUBLE_EQ(cfg.temperature_V, 2.5);
}

TEST(SimMagnetometer, ZeroNoiseConversionIdentityAlignment) {  // HESSI-4.1.1-R1 (inverse of B = A F V)
  const Magnetometer mag;
  // B = (1.2e-5, -2.4e-5, 6e-6) T -> V = B / 1.2e-5 = (1, -2, 0.5) V -> (6553.6, -13107.2, 3276.8) -> rounded.
  const sim::MagnetometerSample s = mag.sample_noiseless(Eigen::Vector3d(1.2e-5, -2.4e-5, 6e-6), Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.field_V.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.field_V.y(), -2.0, 1e-12);
  EXPECT_NEAR(s.field_V.z(), 0.5, 1e-12);
  EXPECT_EQ(s.field_counts[0], 6554);
  EXPECT_EQ(s.field_counts[1], -13107);
  EXPECT_EQ(s.field_counts[2], 3277);
  EXPECT_EQ(s.temperature_counts, 32768);  // 2.5 V * 13107.2
}

TEST(SimMagnetometer, ZeroNoiseConversionWithAlignmentAndScale) {  // HESSI-4.1.1-R1/R2
  MagnetometerConfig cfg;
  cfg.alignment << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // sensor axes rotated 90 deg about Z
  cfg.scale_T_per_V = Eigen::Vector3d(1e-5, 2e-5, 1.2e-5);
  cfg.noise_sigma_T = 0.0;
  const Magnetometer mag(cfg);
  // A^-1 B = (By, -Bx, Bz) = (-2.4e-5, -1.2e-5, 6e-6); F^-1 -> (-2.4, -0.6, 0.5) V.
  const Eigen::Vector3d b(1.2e-5, -2.4e-5, 6e-6);
  const Eigen::Vector3d v = mag.analog_voltages(b, Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.x(), -2.4, 1e-12);
  EXPECT_NEAR(v.y(), -0.6, 1e-12);
  EXPECT_NEAR(v.z(), 0.5, 1e-12);
  sim::Rng rng(1);
  const sim::MagnetometerSample s = mag.sample(b, Eigen::Vector3d::Zero(), rng);  // sigma = 0
  EXPECT_EQ(s.field_counts[0], -15729);  // -15728.64
  EXPECT_EQ(s.field_counts[1], -3932);   // -3932.16
  EXPECT_EQ(s.field_counts[2], 3277);    // 3276.8
  // Flight-side formula B = A F V recovers the field.
  const Eigen::Vector3d b_back = cfg.alignment * cfg.scale_T_per_V.asDiagonal() * v;
  EXPECT_NEAR((b_back - b).norm(), 0.0, 1e-18);
}

TEST(SimMagnetometer, BiasAndTorqueRodCoupling) {  // HESSI-4.1.1-R1 (V_bias, C_TQR I_M), P-21
  MagnetometerConfig cfg;
  cfg.bias_V = Eigen::Vector3d(0.1, -0.2, 0.0);
  cfg.tqr_coupling_V_per_A = sim::kMagTqrCouplingP21;
  const Magnetometer mag(cfg);
  // C I with I = (0.1, 0, -0.05): (0.6 + 0.025, 0.08 - 0.015, -0.05 + 0.15) = (0.625, 0.065, 0.1) V.
  // V = (1, -2, 0.5) + (0.1, -0.2, 0) + C I = (1.725, -2.135, 0.6) V.
  const sim::MagnetometerSample s =
      mag.sample_noiseless(Eigen::Vector3d(1.2e-5, -2.4e-5, 6e-6), Eigen::Vector3d(0.1, 0.0, -0.05));
  EXPECT_NEAR(s.field_V.x(), 1.725, 1e-12);
  EXPECT_NEAR(s.field_V.y(), -2.135, 1e-12);
  EXPECT_NEAR(s.field_V.z(), 0.6, 1e-12);
  EXPECT_EQ(s.field_counts[0], 11305);   // 11304.96
  EXPECT_EQ(s.field_counts[1], -13992);  // -13991.936
  EXPECT_EQ(s.field_counts[2], 3932);    // 3932.16
}

TEST(SimMagnetometer, P21CouplingConstant) {
  const Eigen::Matrix3d& c = sim::kMagTqrCouplingP21;
  EXPECT_EQ(c(0, 0), 6.0);
  EXPECT_EQ(c(0, 1), 0.8);
  EXPECT_EQ(c(0, 2), -0.5);
  EXPECT_EQ(c(1, 0), 0.8);
  EXPECT_EQ(c(1, 1), -3.0);
  EXPECT_EQ(c(1, 2), 0.3);
  EXPECT_EQ(c(2, 0), -0.5);
  EXPECT_EQ(c(2, 1), 0.3);
  EXPECT_EQ(c(2, 2), -3.0);
  EXPECT_LE(c.cwiseAbs().maxCoeff(), 20.0);  // inside the TQR_COMP range +-20 V/A (Table 7-1)
}

TEST(SimMagnetometer, ClipsAtFiveVolts) {  // HESSI-3.3-R3 (range +-600 mG)
  const Magnetometer mag;
  // (1e-4, -1e-4, 3e-5) T -> (8.33, -8.33, 2.5) V -> clipped to (5, -5, 2.5).
  const sim::MagnetometerSample s = mag.sample_noiseless(Eigen::Vector3d(1e-4, -1e-4, 3e-5), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.field_V.x(), 5.0);
  EXPECT_EQ(s.field_V.y(), -5.0);
  EXPECT_NEAR(s.field_V.z(), 2.5, 1e-12);
  EXPECT_EQ(s.field_counts[0], 32767);   // +5 V = 32768 LSB saturates to int16 max
  EXPECT_EQ(s.field_counts[1], -32768);  // -5 V
  EXPECT_EQ(s.field_counts[2], 16384);
  // Just inside range (6e-5 T * 0.999) is not clipped: 4.995 V -> 32735.2 -> 32735.
  EXPECT_EQ(mag.sample_noiseless(Eigen::Vector3d(6e-5 * 0.999, 0, 0), Eigen::Vector3d::Zero()).field_counts[0],
            32735);
}

TEST(SimMagnetometer, QuantisationStep) {
  const double lsb = 5.0 / 32768.0;  // 1.52587890625e-4 V, exact in binary
  EXPECT_EQ(sim::adc_signed16(0.0, lsb), 0);
  EXPECT_EQ(sim::adc_signed16(0.4 * lsb, lsb), 0);
  EXPECT_EQ(sim::adc_signed16(0.5 * lsb, lsb), 1);    // ties away from zero
  EXPECT_EQ(sim::adc_signed16(-0.5 * lsb, lsb), -1);  // symmetric
  EXPECT_EQ(sim::adc_signed16(1000.4 * lsb, lsb), 1000);
  EXPECT_EQ(sim::adc_signed16(1000.6 * lsb, lsb), 1001);
  EXPECT_EQ(sim::adc_signed16(-1000.6 * lsb, lsb), -1001);
  EXPECT_EQ(sim::adc_signed16(1e9, lsb), 32767);
  EXPECT_EQ(sim::adc_signed16(-1e9, lsb), -32768);
  EXPECT_EQ(sim::adc_signed16(std::nan(""), lsb), 0);
  // One field LSB = F * LSB = 1.2e-5 * 1.52587890625e-4 = 1.8310546875e-9 T (digest §6.1: ~1.8 nT).
  const Magnetometer mag;
  const double b_lsb = 1.2e-5 * lsb;
  const auto c0 = mag.sample_noiseless(Eigen::Vector3d(1000.25 * b_lsb, 0, 0), Eigen::Vector3d::Zero());
  const auto c1 = mag.sample_noiseless(Eigen::Vector3d(1001.25 * b_lsb, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_EQ(c0.field_counts[0], 1000);
  EXPECT_EQ(c1.field_counts[0], 1001);
}

TEST(SimMagnetometer, TemperatureChannel) {  // HESSI-4.1.1-R6, seed §7.3 (0-5 V, nominal 2.5 V)
  const double lsb = 5.0 / 65536.0;
  EXPECT_EQ(sim::adc_unsigned16(2.5, lsb), 32768);
  EXPECT_EQ(sim::adc_unsigned16(1.0, lsb), 13107);  // 13107.2
  EXPECT_EQ(sim::adc_unsigned16(5.0, lsb), 65535);  // 65536 saturates
  EXPECT_EQ(sim::adc_unsigned16(-0.1, lsb), 0);
  MagnetometerConfig cfg;
  cfg.temperature_V = 3.3;  // 43253.76 -> 43254
  EXPECT_EQ(Magnetometer(cfg).sample_noiseless(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).temperature_counts,
            43254);
}

TEST(SimMagnetometer, NoiseSigmaFrom20000Samples) {  // HESSI-3.3-R3 (4 mG 3-sigma)
  const Magnetometer mag;
  sim::Rng rng = sim::Rng::stream(20240601, "mag");
  const Eigen::Vector3d b(2e-5, -1e-5, 3e-5);
  constexpr int kN = 20000;
  const double t_per_count = 1.2e-5 * 5.0 / 32768.0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d s2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < kN; ++i) {
    const sim::MagnetometerSample s = mag.sample(b, Eigen::Vector3d::Zero(), rng);
    for (int k = 0; k < 3; ++k) {
      const double bt = s.field_counts[static_cast<std::size_t>(k)] * t_per_count;
      s1[k] += bt;
      s2[k] += bt * bt;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = s1[k] / kN;
    const double sd = std::sqrt(s2[k] / kN - mean * mean);
    // sd(sigma_hat) = sigma / sqrt(2N) = 0.5 %: 3 % is a 6-sigma bound. Quantisation adds LSB^2/12 (negligible).
    EXPECT_NEAR(sd, 1.333e-7, 0.03 * 1.333e-7) << "axis " << k;
    EXPECT_NEAR(mean, b[k], 5.0 * 1.333e-7 / std::sqrt(static_cast<double>(kN))) << "axis " << k;
  }
}

TEST(SimMagnetometer, DeterministicAndDrawsThreeNormalsPerSample) {
  const Magnetometer mag;
  sim::Rng a = sim::Rng::stream(7, "mag");
  sim::Rng b = sim::Rng::stream(7, "mag");
  for (int i = 0; i < 100; ++i) {
    const auto sa = mag.sample(Eigen::Vector3d(1e-5, 2e-5, -3e-5), Eigen::Vector3d::Zero(), a);
    const auto sb = mag.sample(Eigen::Vector3d(1e-5, 2e-5, -3e-5), Eigen::Vector3d::Zero(), b);
    ASSERT_EQ(sa.field_counts, sb.field_counts);
  }
  sim::Rng c = sim::Rng::stream(8, "mag");
  sim::Rng d = c;
  MagnetometerConfig quiet;
  quiet.noise_sigma_T = 0.0;  // still draws, so the stream position does not depend on the configuration
  (void)Magnetometer(quiet).sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), c);
  (void)d.gaussian();
  (void)d.gaussian();
  (void)d.gaussian();
  EXPECT_EQ(c.gaussian(), d.gaussian());
}

TEST(SimMagnetometer, RejectsSingularConfiguration) {
  MagnetometerConfig cfg;
  cfg.alignment = Eigen::Matrix3d::Zero();
  EXPECT_THROW(Magnetometer{cfg}, std::invalid_argument);
  MagnetometerConfig cfg2;
  cfg2.scale_T_per_V.y() = 0.0;
  EXPECT_THROW(Magnetometer{cfg2}, std::invalid_argument);
}

}  // namespace
