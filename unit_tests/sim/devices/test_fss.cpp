// Unit tests: sim/devices/fss (HESSI fine Sun sensor). Expected values come from the digest's golden data (the
// E-FSS golden table), from closed forms written out here, or from the flight-side E-FSS decode implemented
// independently below -- never from running the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "devices/fss.hpp"
#include "sim/devices/sun_sensor_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using sun_sensor_testutil::Stats;
using sun_sensor_testutil::stats;
using sun_sensor_testutil::sun_from_angles_deg;

// ============================================================================================================ FSS

// Flight-side E-FSS decode (HESSI-4.3-R2..R7), written from the digest independently of the model.
int gray_to_binary6(int g) {
  int prev = (g >> 5) & 1;  // b5 = g5
  int b = prev << 5;
  for (int i = 4; i >= 0; --i) {
    const int bi = prev ^ ((g >> i) & 1);  // b_i = b_{i+1} XOR g_i
    b |= bi << i;
    prev = bi;
  }
  return b;
}

double decode_total_count(std::uint8_t gray, std::int16_t v_sin, std::int16_t v_cos) {
  double nf = std::atan2(static_cast<double>(v_sin), static_cast<double>(v_cos)) / (2.0 * kPi);
  if (nf < 0.0) {
    nf += 1.0;
  }
  const int nd = gray_to_binary6(gray);
  int nbar = nd;
  if (nf < 0.25) {
    nbar = nd + 1;
  } else if (nf >= 0.75) {
    nbar = nd - 1;
  }
  const double ni = std::floor(nbar / 2.0);
  return ni + nf;
}

// Returns (alpha, beta) in degrees.
Eigen::Vector2d decode_fss_deg(const sim::FssSample& s, double alpha0_deg = 0.0, double beta0_deg = 0.0) {
  const double x = 0.011 * decode_total_count(s.coarse_x, s.sin_x, s.cos_x) - 0.176;
  const double y = 0.011 * decode_total_count(s.coarse_y, s.sin_y, s.cos_y) - 0.176;
  const double d = std::sqrt(0.202644 - 1.117898 * (x * x + y * y));
  return Eigen::Vector2d(std::atan(1.4553 * x / d) / kDeg + alpha0_deg, std::atan(1.4553 * y / d) / kDeg + beta0_deg);
}

TEST(SimSunSensorsFss, GrayCodeOfGoldenTable) {  // HESSI-4.3-R1: 6-bit Gray; digest U-09 pairs
  const int pairs[][2] = {{32, 48}, {41, 61}, {27, 22}, {1, 1}, {50, 43}, {55, 44}, {0, 0}, {63, 32}};
  for (const auto& p : pairs) {
    EXPECT_EQ(sim::gray_encode6(p[0]), p[1]) << p[0];
    EXPECT_EQ(gray_to_binary6(p[1]), p[0]) << p[1];
  }
  EXPECT_EQ(sim::fss_coarse_decimal(-0.3), 0);    // clamp
  EXPECT_EQ(sim::fss_coarse_decimal(40.0), 63);   // clamp
  EXPECT_EQ(sim::fss_coarse_decimal(20.90845), 41);
  EXPECT_EQ(sim::fss_coarse_decimal(20.90845, 0.2), 42);  // misregistration shifts the code transitions
}

TEST(SimSunSensorsFss, GoldenTable) {  // digest E-FSS golden vectors (alpha0 = beta0 = 0)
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
  sim::FineSunSensor fss;
  for (const Row& r : rows) {
    const Eigen::Vector2d xy = sim::fss_image_plane(r.a * kDeg, r.b * kDeg);
    EXPECT_NEAR(xy.x(), r.x, 6e-7) << r.a << "," << r.b;
    EXPECT_NEAR(xy.y(), r.y, 6e-7) << r.a << "," << r.b;
    const double nx = sim::fss_total_count(xy.x());
    const double ny = sim::fss_total_count(xy.y());
    EXPECT_NEAR(nx, r.nx, 6e-6);
    EXPECT_NEAR(ny, r.ny, 6e-6);
    EXPECT_EQ(sim::fss_coarse_decimal(nx), r.ndx);
    EXPECT_EQ(sim::fss_coarse_decimal(ny), r.ndy);
    // Through the device: Gray words, SPI and sin/cos = round(4 V sin(2 pi N) / (5/32768 V)) +- 1 count.
    const sim::FssSample s = fss.sample_noiseless(sun_from_angles_deg(r.a, r.b), 1.0);
    EXPECT_EQ(s.spi, 1);
    EXPECT_EQ(s.coarse_x, r.gx);
    EXPECT_EQ(s.coarse_y, r.gy);
    const double lsb = 5.0 / 32768.0;
    EXPECT_NEAR(s.sin_x, 4.0 * std::sin(2 * kPi * r.nx) / lsb, 1.0);
    EXPECT_NEAR(s.cos_x, 4.0 * std::cos(2 * kPi * r.nx) / lsb, 1.0);
    EXPECT_NEAR(s.sin_y, 4.0 * std::sin(2 * kPi * r.ny) / lsb, 1.0);
    EXPECT_NEAR(s.cos_y, 4.0 * std::cos(2 * kPi * r.ny) / lsb, 1.0);
  }
}

TEST(SimSunSensorsFss, RoundTripThroughFlightDecode) {  // HESSI-4.3-R1..R7, digest §9 (round trip <= 1.2e-6 deg)
  for (const double misreg : {0.0, 0.2, -0.2}) {
    for (const double a0 : {0.0, 0.3}) {
      sim::FssConfig cfg;
      cfg.coarse_misregistration_x_cycles = misreg;
      cfg.coarse_misregistration_y_cycles = -misreg;
      cfg.alpha0_rad = a0 * kDeg;
      cfg.beta0_rad = -0.5 * a0 * kDeg;
      sim::FineSunSensor fss(cfg);
      double worst = 0.0;
      for (double a = -31.0; a <= 31.0; a += 1.55) {
        for (double b = -31.0; b <= 31.0; b += 1.55) {
          const sim::FssSample s = fss.sample_noiseless(sun_from_angles_deg(a, b), 1.0);
          ASSERT_EQ(s.spi, 1) << a << "," << b;
          const Eigen::Vector2d d = decode_fss_deg(s, a0, -0.5 * a0);
          worst = std::max({worst, std::abs(d.x() - a), std::abs(d.y() - b)});
        }
      }
      EXPECT_LT(worst, 1e-4) << "misregistration " << misreg << ", offset " << a0;
    }
  }
}

TEST(SimSunSensorsFss, SpiEdgesAt32Degrees) {  // HESSI-3.3-R2 (+-32 deg per axis), HESSI-4.3-R8
  // Edge where X = 0.176 on one axis (other axis 0): alpha = atan(n 0.176 / sqrt(t^2 - (n^2 - 1) 0.176^2)).
  const double edge = std::atan(1.4553 * 0.176 / std::sqrt(0.202644 - 1.117898 * 0.176 * 0.176)) / kDeg;
  EXPECT_NEAR(edge, 32.0, 1e-3);
  sim::FineSunSensor fss;
  for (const double sgn : {1.0, -1.0}) {
    EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(sgn * (edge - 0.005), 0.0), 1.0).spi, 1);
    EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(sgn * (edge + 0.005), 0.0), 1.0).spi, 0);
    EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(0.0, sgn * (edge - 0.005)), 1.0).spi, 1);
    EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(0.0, sgn * (edge + 0.005)), 1.0).spi, 0);
  }
  // Square FOV: the corner X = Y = 0.176 is at alpha = beta = 35.04 deg (OCR-33).
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(34.9, 34.9), 1.0).spi, 1);
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(35.2, 35.2), 1.0).spi, 0);
  // Sun behind the sensor, or in eclipse: SPI 0 and zero outputs.
  for (const sim::FssSample& s : {fss.sample_noiseless(Eigen::Vector3d(0.1, 0.0, -1.0).normalized(), 1.0),
                                  fss.sample_noiseless(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0),
                                  fss.sample_noiseless(sun_from_angles_deg(40.0, 0.0), 1.0)}) {
    EXPECT_EQ(s.spi, 0);
    EXPECT_EQ(s.coarse_x, 0);
    EXPECT_EQ(s.coarse_y, 0);
    EXPECT_EQ(s.sin_x, 0);
    EXPECT_EQ(s.cos_x, 0);
    EXPECT_EQ(s.sin_y, 0);
    EXPECT_EQ(s.cos_y, 0);
  }
}

TEST(SimSunSensorsFss, NoiseSigmaInsideAndOutsideTenDegreeCone) {  // HESSI-3.3-R2: 3 sigma 0.05 / 0.1 deg
  struct Case {
    double a, b, sigma_deg;
  };
  for (const Case c : {Case{2.0, 1.0, 0.0167}, Case{15.0, 5.0, 0.033}}) {
    sim::FineSunSensor fss;
    sim::Rng rng = sim::Rng::stream(11, "hessi.fss");
    std::vector<double> ea;
    std::vector<double> eb;
    for (int k = 0; k < 20000; ++k) {
      const sim::FssSample s = fss.sample(sun_from_angles_deg(c.a, c.b), 1.0, rng);
      ASSERT_EQ(s.spi, 1);
      const Eigen::Vector2d d = decode_fss_deg(s);
      ea.push_back(d.x() - c.a);
      eb.push_back(d.y() - c.b);
    }
    const Stats sa = stats(ea);
    const Stats sb = stats(eb);
    EXPECT_NEAR(sa.sd / c.sigma_deg, 1.0, 0.03) << c.a;
    EXPECT_NEAR(sb.sd / c.sigma_deg, 1.0, 0.03) << c.a;
    EXPECT_NEAR(sa.mean, 0.0, 4.0 * c.sigma_deg / std::sqrt(20000.0));
    EXPECT_NEAR(sb.mean, 0.0, 4.0 * c.sigma_deg / std::sqrt(20000.0));
  }
}

TEST(SimSunSensorsFss, DeadFailureFreezesOutputs) {  // digest S-09 (FSS failure -> SAS)
  sim::FineSunSensor fss;
  sim::Rng rng = sim::Rng::stream(3, "hessi.fss");
  const sim::FssSample before = fss.sample(sun_from_angles_deg(10.0, -5.0), 1.0, rng);
  ASSERT_EQ(before.spi, 1);
  fss.set_failed(true);
  EXPECT_TRUE(fss.failed());
  for (int k = 0; k < 5; ++k) {
    const sim::FssSample s = fss.sample(sun_from_angles_deg(-20.0, 3.0 * k), 1.0, rng);
    EXPECT_EQ(s.spi, 0);
    EXPECT_EQ(s.coarse_x, before.coarse_x);
    EXPECT_EQ(s.coarse_y, before.coarse_y);
    EXPECT_EQ(s.sin_x, before.sin_x);
    EXPECT_EQ(s.cos_x, before.cos_x);
    EXPECT_EQ(s.sin_y, before.sin_y);
    EXPECT_EQ(s.cos_y, before.cos_y);
  }
  fss.set_failed(false);
  const sim::FssSample after = fss.sample_noiseless(sun_from_angles_deg(-20.0, 3.0), 1.0);
  EXPECT_EQ(after.spi, 1);
  EXPECT_NEAR(decode_fss_deg(after).x(), -20.0, 1e-4);
  // Stream position: a failed sensor still draws two normals per sample.
  sim::FineSunSensor a;
  sim::FineSunSensor b;
  b.set_failed(true);
  sim::Rng ra = sim::Rng::stream(8, "hessi.fss");
  sim::Rng rb = sim::Rng::stream(8, "hessi.fss");
  for (int k = 0; k < 3; ++k) {
    (void)a.sample(sun_from_angles_deg(1.0, 1.0), 1.0, ra);
    (void)b.sample(sun_from_angles_deg(1.0, 1.0), 1.0, rb);
  }
  EXPECT_EQ(ra.next_u64(), rb.next_u64());
}

}  // namespace

// Seed §7.3 (FSS_SOH 0-5 V, nominal 3.5 V), D-092: the state-of-health counts are the nominal voltage whatever
// the Sun (lit, behind the sensor, eclipse), and 0 V while failed. Hand arithmetic: 3.5 V / (5/65536 V) =
// 45875.2 -> 45875 counts; 0 V -> 0.
TEST(SimSunSensorsFss, StateOfHealthNominalAndFailed) {
  sim::FineSunSensor fss;
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(1.0, -2.0), 1.0).soh_counts, 45875);
  EXPECT_EQ(fss.sample_noiseless(Eigen::Vector3d(0.0, 0.0, -1.0), 1.0).soh_counts, 45875);  // Sun behind
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(1.0, -2.0), 0.0).soh_counts, 45875);   // eclipse
  fss.set_failed(true);
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(1.0, -2.0), 1.0).soh_counts, 0);
  fss.set_failed(false);
  EXPECT_EQ(fss.sample_noiseless(sun_from_angles_deg(1.0, -2.0), 1.0).soh_counts, 45875);
}
