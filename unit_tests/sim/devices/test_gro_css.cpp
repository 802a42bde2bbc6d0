// Unit tests: GRO coarse Sun sensor model (sim/devices/gro_css).
// Expected values are hand calculations from the seed / gro.dbc constants (worked in the comments), closed forms
// written here, or published check values (digest B sec 9). Noise tests compare sample statistics with the
// configured sigma (10 % tolerance, >= 5000 samples: the standard error of a sample sigma is 1/sqrt(2N) < 1 %).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "devices/gro_css.hpp"
#include "devices/gro_fault.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using sim::DeviceFault;
using sim::Rng;

using gro_device_testutil::stats;

// =============================================================================================== CSS

sim::GroCssConfig quiet_css() { return sim::GroCssConfig{}; }  // nominal: no noise, no scale error

TEST(GroSensCss, NormalsFollowSection4) {  // GRO-4.2.4.3-R1, V-CSS-1
  const double h = std::sqrt(0.5);
  const std::array<Eigen::Vector3d, 4> expect = {Eigen::Vector3d(0, h, -h), Eigen::Vector3d(0, h, h),
                                                 Eigen::Vector3d(0, -h, h), Eigen::Vector3d(0, -h, -h)};
  const sim::GroCssConfig c;
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_LT((sim::gro_css_normal(0.0, c.azimuth_B_rad[i]) - expect[i]).norm(), 1e-15) << i;
  }
  // Array at 90 deg: (sin B, cos B, 0).
  EXPECT_LT((sim::gro_css_normal(kPi / 2, 45.0 * kDeg) - Eigen::Vector3d(h, h, 0)).norm(), 1e-15);
  // Unit length for any angles, and a small dA rotates within the panel plane (x stays 0 at array angle 0).
  Rng r(30);
  for (int k = 0; k < 100; ++k) {
    EXPECT_NEAR(sim::gro_css_normal(r.uniform(-kPi, kPi), r.uniform(-kPi, kPi)).norm(), 1.0, 1e-14);
  }
  EXPECT_NEAR(sim::gro_css_normal(0.0, 45.0 * kDeg, 0.01, 0.0).x(), 0.0, 1e-15);
  EXPECT_LT(sim::gro_css_normal(0.0, 45.0 * kDeg, 0.0, 0.01).x(), -0.0099);  // dE tilts along -x
}

TEST(GroSensCss, CosineLawCounts) {  // GRO-1.2.1.5-R1 (cosine), GRO-4.2.4.3-R2; digest I K15
  sim::GroCss css(quiet_css(), Rng(31));
  const double h = std::sqrt(0.5);
  // 60 deg from cell 2's normal (0, h, h), in the plane of that normal and +X: K_c / 2 = 1653.8 -> 1654.
  const Eigen::Vector3d sun(std::sin(60 * kDeg), h * std::cos(60 * kDeg), h * std::cos(60 * kDeg));
  sim::GroCssSample s = css.sample(sun, false);
  EXPECT_EQ(s.counts[1], 1654);
  EXPECT_EQ(s.counts[0], 0);  // 90 deg
  EXPECT_EQ(s.counts[2], 0);  // 90 deg
  EXPECT_EQ(s.counts[3], 0);  // 120 deg: back side, no negative current
  EXPECT_NEAR(s.incidence_rad[1], 60.0 * kDeg, 1e-12);
  // Normal incidence: round(3307.6) = 3308.
  s = css.sample(Eigen::Vector3d(0.0, h, h), false);
  EXPECT_EQ(s.counts[1], 3308);
  // Sun = +X_B (V-CSS-2 geometry): every cell at 90 deg -> 0.
  s = css.sample(Eigen::Vector3d::UnitX(), false);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.counts[i], 0) << i;
    EXPECT_EQ(s.on[i], 1);
  }
}

TEST(GroSensCss, AceDecodeRecoversTheSunComponent) {  // GRO-4.2.4.3-R2 with ACE Sec 6.1.2 (CSF = 2.1379e-4)
  // Sun 0.05 rad off +X toward +Y: cells 1, 2 read K_c sqrt(1/2) sin 0.05 = 116.89 -> 117, cells 3, 4 read 0.
  // ACE: SC_y = ((N2 - N4) + (N1 - N3)) CSF = 234 * 2.1379e-4 = 0.050027 ~ sin 0.05 = 0.049979.
  sim::GroCss css(quiet_css(), Rng(32));
  const sim::GroCssSample s = css.sample(Eigen::Vector3d(std::cos(0.05), std::sin(0.05), 0.0), false);
  EXPECT_EQ(s.counts[0], 117);
  EXPECT_EQ(s.counts[1], 117);
  EXPECT_EQ(s.counts[2], 0);
  EXPECT_EQ(s.counts[3], 0);
  const double sc_y = ((s.counts[1] - s.counts[3]) + (s.counts[0] - s.counts[2])) * 2.1379e-4;
  EXPECT_NEAR(sc_y, std::sin(0.05), 1e-4);
}

TEST(GroSensCss, ScaleErrorSaturationEclipseEnable) {  // GRO-4.2.4.3-R2, digest I (4095, eclipse -> 0)
  sim::GroCssConfig c = quiet_css();
  c.scale_factor_error = {0.05, 0.30, 0.0, 0.0};
  sim::GroCss css(c, Rng(33));
  const double h = std::sqrt(0.5);
  sim::GroCssSample s = css.sample(Eigen::Vector3d(0.0, h, -h), false);  // normal to cell 1
  EXPECT_EQ(s.counts[0], 3473);  // 3307.6 * 1.05 = 3472.98
  s = css.sample(Eigen::Vector3d(0.0, h, h), false);  // normal to cell 2: 3307.6 * 1.3 = 4299.9 -> 4095
  EXPECT_EQ(s.counts[1], 4095);
  s = css.sample(Eigen::Vector3d(0.0, h, h), true);
  EXPECT_EQ(s.counts[1], 0);
  css.set_enabled(1, false);
  s = css.sample(Eigen::Vector3d(0.0, h, h), false);
  EXPECT_EQ(s.counts[1], 0);
  EXPECT_EQ(s.on[1], 0);
  EXPECT_FALSE(css.enabled(1));
}

TEST(GroSensCss, ArrayAngleRotatesTheNormals) {  // GRO-4.2.4.3-R1 (normals follow the array angle alpha)
  sim::GroCss css(quiet_css(), Rng(34));
  const double h = std::sqrt(0.5);
  // +Y array at 90 deg: cell 2 normal (h, h, 0); -Y array at 0: cell 3 normal (0, -h, h).
  const sim::GroCssSample s = css.sample(Eigen::Vector3d(h, h, 0.0), false, std::array<double, 2>{{kPi / 2, 0.0}});
  EXPECT_EQ(s.counts[1], 3308);
  EXPECT_EQ(s.counts[2], 0);  // (0, -h, h) . (h, h, 0) = -1/2
  // The -Y array stays at 0: cell 3 still reads normal incidence along (0, -h, h) (it would read 0 at 90 deg).
  const sim::GroCssSample t = css.sample(Eigen::Vector3d(0.0, -h, h), false, std::array<double, 2>{{kPi / 2, 0.0}});
  EXPECT_EQ(t.counts[2], 3308);
  EXPECT_EQ(t.counts[1], 0);  // (h, h, 0) . (0, -h, h) = -1/2
}

TEST(GroSensCss, AngleNoise) {  // GRO-4.2.4.3-R3 (n_i = xi STD + AM on the angle)
  sim::GroCssConfig c = quiet_css();
  c.noise_sigma_rad[1] = 1.0 * kDeg;
  c.noise_mean_rad[2] = 0.0;
  sim::GroCss css(c, Rng::stream(35, "gro.css"));
  const double h = std::sqrt(0.5);
  const Eigen::Vector3d sun(std::sin(60 * kDeg), h * std::cos(60 * kDeg), h * std::cos(60 * kDeg));
  std::vector<double> n;
  for (int k = 0; k < 5000; ++k) {
    n.push_back(css.sample(sun, false).counts[1]);
  }
  // d(K_c cos t)/dt at 60 deg = K_c sin 60 = 2864.5 counts/rad -> 49.99 counts per degree.
  EXPECT_NEAR(stats(n).sigma, 49.99, 5.0);
  // A mean of 1 deg at 60 deg: 3307.6 cos 61 deg = 1603.56 -> 1604.
  sim::GroCssConfig m = quiet_css();
  m.noise_mean_rad[1] = 1.0 * kDeg;
  sim::GroCss cm(m, Rng(35));
  EXPECT_EQ(cm.sample(sun, false).counts[1], 1604);
}

TEST(GroSensCss, FaultModesAndUnitDraws) {  // GRO-4.2.4-R1, GRO-1.2.1-R1 (Sec 1.2.1.5: 12.6 %)
  sim::GroCss css(quiet_css(), Rng(36));
  const double h = std::sqrt(0.5);
  const Eigen::Vector3d sun(0.0, h, h);
  (void)css.sample(sun, false);
  css.set_fault(1, DeviceFault::stuck());
  css.set_fault(0, DeviceFault::biased(100.0));
  sim::GroCssSample s = css.sample(sun, true);
  EXPECT_EQ(s.counts[1], 3308);  // stuck at the lit value in eclipse
  EXPECT_EQ(s.counts[0], 0);     // eclipse wins over the bias (no light, no current)
  s = css.sample(Eigen::Vector3d(0.0, h, -h), false);
  EXPECT_EQ(s.counts[0], 3408);  // 3307.6 + 100
  css.set_fault(1, DeviceFault::dead());
  EXPECT_EQ(css.sample(sun, false).counts[1], 0);
  EXPECT_THROW(css.set_fault(4, DeviceFault::dead()), std::out_of_range);

  sim::GroCssConfig c;
  Rng r = Rng::stream(36, "gro.css.unit");
  double lo = 1.0;
  double hi = -1.0;
  for (int k = 0; k < 500; ++k) {
    sim::draw_gro_css_unit_errors(c, r);
    for (const double e : c.scale_factor_error) {
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  EXPECT_GE(lo, -0.063);
  EXPECT_LE(hi, 0.063);
  EXPECT_GT(hi - lo, 0.12);  // spans the 12.6 % variation
}

}  // namespace
