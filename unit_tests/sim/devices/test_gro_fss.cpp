// Unit tests: GRO fine Sun sensor model (sim/devices/gro_fss).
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
#include "devices/gro_fss.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using sim::DeviceFault;
using sim::Rng;

using gro_device_testutil::Stats;
using gro_device_testutil::stats;

// =============================================================================================== FSS

sim::GroFssConfig quiet_fss() {
  sim::GroFssConfig c;
  for (auto& h : c.heads) {
    h.noise_sigma_alpha_rad = 0.0;
    h.noise_sigma_beta_rad = 0.0;
  }
  return c;
}

// Body vector whose head-h frame components are ss.
Eigen::Vector3d from_head(int h, const Eigen::Vector3d& ss) { return sim::gro_fss_mounting(h).transpose() * ss; }

TEST(GroSensFss, MountingsMatchAppendixA) {  // GRO-1.2.1-R1, App. A.9 (digest A sec 4)
  Eigen::Matrix3d f1;
  f1 << 0, 1, 0, -0.86603, 0, 0.5, 0.5, 0, 0.86603;
  Eigen::Matrix3d f2;
  f2 << 0, 1, 0, 0.034899, 0, 0.999391, 0.999391, 0, -0.034899;
  EXPECT_TRUE(sim::gro_fss_mounting(0).isApprox(f1, 1e-5));
  EXPECT_LT((sim::gro_fss_mounting(1) - f2).cwiseAbs().maxCoeff(), 1e-6);
  for (int h = 0; h < 2; ++h) {
    const Eigen::Matrix3d m = sim::gro_fss_mounting(h);
    EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(m.determinant(), 1.0, 1e-12);
  }
  // Boresights 62 deg apart (digest A sec 5 item 4).
  const double sep = std::acos(sim::gro_fss_mounting(0).row(2).dot(sim::gro_fss_mounting(1).row(2)));
  EXPECT_NEAR(sep / kDeg, 62.0, 1e-9);
  EXPECT_THROW(sim::gro_fss_mounting(2), std::out_of_range);
}

TEST(GroSensFss, TanLinearCounts) {  // GRO-4.2.4.2-R3 (counts), gro.dbc: tan = -0.62487 + 7.628e-5 N
  EXPECT_EQ(sim::gro_fss_tan_count(0.5), 14747);     // (0.5 + 0.62487) / 7.628e-5 = 14746.59
  EXPECT_EQ(sim::gro_fss_tan_count(0.0), 8192);      // 8191.79
  EXPECT_EQ(sim::gro_fss_tan_count(0.3), 12125);     // 12124.67
  EXPECT_EQ(sim::gro_fss_tan_count(-0.62487), 0);
  EXPECT_EQ(sim::gro_fss_tan_count(0.7), 16383);     // clamped to 14 bits
  EXPECT_EQ(sim::gro_fss_tan_count(-0.9), 0);
  EXPECT_EQ(sim::gro_fss_tan_count(std::nan("")), 0);
}

TEST(GroSensFss, HeadFrameMapping) {  // GRO-4.2.4.2-R1, GRO-4.2.4.2-R3; App. A.9
  sim::GroFss fss(quiet_fss(), Rng(20));
  // Sun = (0.5, 0.3, sqrt(3)/2) in body: head 1 (index 0) sees SS = (0.3, 0, 1) -> tan alpha = 0.3, beta = 0.
  sim::GroFssSample s = fss.sample(Eigen::Vector3d(0.5, 0.3, std::sqrt(3.0) / 2.0), false);
  EXPECT_EQ(s.heads[0].present, 1);
  EXPECT_EQ(s.heads[0].alpha_counts, 12125);
  EXPECT_EQ(s.heads[0].beta_counts, 8192);
  EXPECT_EQ(s.on, 1);
  // Head 2 sees that Sun at beta = atan((sin2 0.5 + cos2 0.866) / (cos2 0.5 - sin2 0.866)) = 62 deg: outside.
  EXPECT_EQ(s.heads[1].present, 0);
  EXPECT_EQ(s.heads[1].alpha_counts, 0);
  EXPECT_EQ(s.heads[1].beta_counts, 0);
  // Sun = +X_B (Sun pointing): head 2 has SS = (0, sin 2, cos 2): alpha 0 -> 8192, tan beta = tan 2 deg
  // = 0.0349208 -> (0.0349208 + 0.62487) / 7.628e-5 = 8649.59 -> 8650. Head 1 sees beta = -60 deg: absent.
  s = fss.sample(Eigen::Vector3d::UnitX(), false);
  EXPECT_EQ(s.heads[1].present, 1);
  EXPECT_EQ(s.heads[1].alpha_counts, 8192);
  EXPECT_EQ(s.heads[1].beta_counts, 8650);
  EXPECT_NEAR(s.heads[1].beta_rad, 2.0 * kDeg, 1e-5);
  EXPECT_EQ(s.heads[0].present, 0);
  // V-FSS-2 in head 1: SS = (sin 10, 0, cos 10) -> alpha 10 deg -> (0.176327 + 0.62487) / 7.628e-5 = 10503.37.
  s = fss.sample(from_head(0, Eigen::Vector3d(std::sin(10 * kDeg), 0.0, std::cos(10 * kDeg))), false);
  EXPECT_EQ(s.heads[0].alpha_counts, 10503);
  EXPECT_EQ(s.heads[0].beta_counts, 8192);
  EXPECT_NEAR(s.heads[0].alpha_rad, 10.0 * kDeg, 1e-12);
  // beta = -20 deg in head 2: (-0.363970 + 0.62487) / 7.628e-5 = 3420.29 -> 3420; Sun not normalised on input.
  s = fss.sample(3.0 * from_head(1, Eigen::Vector3d(0.0, std::sin(-20 * kDeg), std::cos(-20 * kDeg))), false);
  EXPECT_EQ(s.heads[1].present, 1);
  EXPECT_EQ(s.heads[1].alpha_counts, 8192);
  EXPECT_EQ(s.heads[1].beta_counts, 3420);
}

TEST(GroSensFss, FieldOfViewEdges) {  // GRO-4.2.4.2-R4 (|alpha| <= A, |beta| <= A, A = 32 deg), V-FSS-3
  sim::GroFss fss(quiet_fss(), Rng(21));
  auto at = [&](double a_deg, double b_deg) {
    // SS direction with tan alpha = tan a, tan beta = tan b.
    return from_head(0, Eigen::Vector3d(std::tan(a_deg * kDeg), std::tan(b_deg * kDeg), 1.0));
  };
  sim::GroFssSample s = fss.sample(at(31.9, 0.0), false);
  EXPECT_EQ(s.heads[0].present, 1);
  EXPECT_EQ(s.heads[0].alpha_counts, 16352);  // (tan 31.9 + 0.62487) / 7.628e-5 = 16351.80
  s = fss.sample(at(32.1, 0.0), false);
  EXPECT_EQ(s.heads[0].present, 0);
  EXPECT_EQ(s.heads[0].alpha_counts, 0);
  s = fss.sample(at(0.0, -31.9), false);
  EXPECT_EQ(s.heads[0].present, 1);
  EXPECT_EQ(s.heads[0].beta_counts, 32);  // 31.79
  s = fss.sample(at(0.0, -32.1), false);
  EXPECT_EQ(s.heads[0].present, 0);
  // Both within 32 deg: present (square FOV, not a cone).
  s = fss.sample(at(31.0, 31.0), false);
  EXPECT_EQ(s.heads[0].present, 1);
  // Sun behind the head (SS3 < 0).
  s = fss.sample(from_head(0, Eigen::Vector3d(0.01, 0.0, -1.0)), false);
  EXPECT_EQ(s.heads[0].present, 0);
  EXPECT_FALSE(s.heads[0].in_fov);
}

TEST(GroSensFss, ShadowAndPowerGivePresenceZero) {  // GRO-4.2.4.2-R1 (shadow first), digest I (counts 0)
  sim::GroFss fss(quiet_fss(), Rng(22));
  sim::GroFssSample s = fss.sample(Eigen::Vector3d::UnitX(), true);
  EXPECT_EQ(s.heads[1].present, 0);
  EXPECT_EQ(s.heads[1].alpha_counts, 0);
  EXPECT_EQ(s.heads[1].beta_counts, 0);
  EXPECT_TRUE(s.heads[1].in_fov);  // the geometry is fine: it is the shadow
  fss.set_power(false);
  s = fss.sample(Eigen::Vector3d::UnitX(), false);
  EXPECT_EQ(s.on, 0);
  EXPECT_EQ(s.heads[1].present, 0);
  EXPECT_EQ(s.heads[1].beta_counts, 0);
  s = fss.sample(Eigen::Vector3d::Zero(), false);  // no Sun vector at all
  EXPECT_EQ(s.heads[0].present + s.heads[1].present, 0);
}

TEST(GroSensFss, EarthShadowTest) {  // GRO-4.2.4.2-R2, V-FSS-4
  // Re = 6378.140 km, h = 400 km: sqrt(R^2 - Re^2) / R = 0.338443.
  const double re = 6378.140e3;
  const double r = re + 400e3;
  const Eigen::Vector3d e = Eigen::Vector3d::UnitX();
  auto sun = [](double c) { return Eigen::Vector3d(c, std::sqrt(1.0 - c * c), 0.0); };
  EXPECT_TRUE(sim::gro_in_earth_shadow(sun(0.34), e, r, re));
  EXPECT_FALSE(sim::gro_in_earth_shadow(sun(0.33), e, r, re));
  EXPECT_TRUE(sim::gro_in_earth_shadow(sun(0.338444), e, r, re));
  EXPECT_FALSE(sim::gro_in_earth_shadow(sun(0.338443), e, r, re));
  EXPECT_THROW(sim::gro_in_earth_shadow(e, e, re, re), std::invalid_argument);
}

TEST(GroSensFss, NoiseMeanAndSigma) {  // GRO-4.2.4.2-R3 (N(M, D) on the angles), GRO-1.2.1-R1
  // Default D = 0.019 deg (Sec 1.2.1.4 accuracy).
  EXPECT_NEAR(sim::GroFssConfig{}.heads[0].noise_sigma_alpha_rad / kDeg, 0.019, 1e-12);
  sim::GroFssConfig c = quiet_fss();
  c.heads[1].noise_mean_alpha_rad = 0.5 * kDeg;  // tan 0.5 deg -> 8306.20 -> 8306
  sim::GroFss biased(c, Rng(23));
  EXPECT_EQ(biased.sample(Eigen::Vector3d::UnitX(), false).heads[1].alpha_counts, 8306);
  c.heads[1].noise_mean_alpha_rad = 0.0;
  c.heads[1].noise_sigma_alpha_rad = 0.1 * kDeg;  // near null: 0.0017453 / 7.628e-5 = 22.88 counts
  sim::GroFss fss(c, Rng::stream(23, "gro.fss"));
  std::vector<double> n;
  for (int k = 0; k < 5000; ++k) {
    n.push_back(fss.sample(Eigen::Vector3d::UnitX(), false).heads[1].alpha_counts);
  }
  const Stats st = stats(n);
  EXPECT_NEAR(st.sigma, 22.88, 2.29);
  EXPECT_NEAR(st.mean, 8191.79, 1.5);
}

TEST(GroSensFss, FaultModes) {  // GRO-4.2.4-R1
  sim::GroFss fss(quiet_fss(), Rng(24));
  const Eigen::Vector3d sun = Eigen::Vector3d::UnitX();
  (void)fss.sample(sun, false);
  fss.set_fault(1, DeviceFault::stuck());
  sim::GroFssSample s = fss.sample(sun, true);  // eclipse, but the register is stuck at the lit reading
  EXPECT_EQ(s.heads[1].present, 1);
  EXPECT_EQ(s.heads[1].beta_counts, 8650);
  fss.set_fault(1, DeviceFault::dead());
  s = fss.sample(sun, false);
  EXPECT_EQ(s.heads[1].present, 0);
  EXPECT_EQ(s.heads[1].alpha_counts, 0);
  fss.set_fault(1, DeviceFault::biased(1.0 * kDeg));  // alpha 1 deg: 8420.62 -> 8421; beta 3 deg:
  s = fss.sample(sun, false);                          // (0.0524078 + 0.62487) / 7.628e-5 = 8878.82 -> 8879
  EXPECT_EQ(s.heads[1].alpha_counts, 8421);
  EXPECT_EQ(s.heads[1].beta_counts, 8879);
  fss.set_fault(1, DeviceFault::intermittent(0.25));
  int lost = 0;
  for (int k = 0; k < 4000; ++k) {
    lost += fss.sample(sun, false).heads[1].present == 0;
  }
  EXPECT_NEAR(lost / 4000.0, 0.25, 0.03);
  EXPECT_THROW(fss.set_fault(2, DeviceFault::dead()), std::out_of_range);
}

}  // namespace
