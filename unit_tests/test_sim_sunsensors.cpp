// Unit tests: sim/devices Sun sensors (CSS, FSS, SAS). Expected values come from the digest's golden data (U-06 CSS
// currents, the E-FSS golden table), from closed forms written out here (cosine law, counts = round(I / 25 nA),
// 1/128-deg SAS counts, Gaussian tail probabilities), or from the flight-side E-FSS decode implemented
// independently below -- never from running the models.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "devices/css.hpp"
#include "devices/fss.hpp"
#include "devices/sas.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

const Eigen::Vector3d kNoNadir = Eigen::Vector3d::Zero();  // albedo off: nadir irrelevant with E = 0

// Unit Sun vector with aspect angles tan(alpha) = Sx/Sz, tan(beta) = Sy/Sz, Sz > 0 (HESSI §4.3 step 6).
Eigen::Vector3d sun_from_angles_deg(double alpha_deg, double beta_deg) {
  return Eigen::Vector3d(std::tan(alpha_deg * kDeg), std::tan(beta_deg * kDeg), 1.0).normalized();
}

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v) {
    s.mean += x;
  }
  s.mean /= static_cast<double>(v.size());
  for (const double x : v) {
    s.sd += (x - s.mean) * (x - s.mean);
  }
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

// ============================================================================================================ CSS

TEST(SimSunSensorsCss, BoresightsMatchP05) {  // HESSI-3.1-R3 (two per array tip), P-05
  const auto b = sim::css_boresights_p05();
  const double t[8][3] = {{0.816497, 0, 0.577350},  {0.816497, 0, -0.577350},  {0, 0.816497, 0.577350},
                          {0, 0.816497, -0.577350}, {-0.816497, 0, 0.577350},  {-0.816497, 0, -0.577350},
                          {0, -0.816497, 0.577350}, {0, -0.816497, -0.577350}};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(b[i].x(), t[i][0], 1e-6) << "CSS" << i + 1;
    EXPECT_NEAR(b[i].y(), t[i][1], 1e-6) << "CSS" << i + 1;
    EXPECT_NEAR(b[i].z(), t[i][2], 1e-6) << "CSS" << i + 1;
    EXPECT_NEAR(b[i].norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::abs(std::asin(b[i].z())) / kDeg, 35.26, 0.01);  // cant +-35.26 deg out of the array plane
  }
  const sim::CssConfig cfg;
  EXPECT_EQ(cfg.scale_A[0], 1.3e-3);   // P-04
  EXPECT_EQ(cfg.lsb_A, 25e-9);         // §6.1
  EXPECT_NEAR(cfg.full_scale_A, 1.6384e-3, 1e-15);
  EXPECT_EQ(cfg.noise_sigma_A, 1e-6);  // digest §7
}

TEST(SimSunSensorsCss, U06CurrentsSunAlongZ) {  // HESSI-4.2-R1: I = sf cos(angle); digest U-06
  const sim::CoarseSunSensors css;
  const sim::CssSample s = css.sample_noiseless(Eigen::Vector3d(0.0, 0.0, 1.0), 1.0, kNoNadir, 0.0);
  for (std::size_t i = 0; i < 8; ++i) {
    if (i % 2 == 0) {  // CSS1, 3, 5, 7 (tilted towards +Z)
      EXPECT_NEAR(s.current_A[i], 0.75056e-3, 5e-9) << "CSS" << i + 1;
      EXPECT_EQ(s.counts[i], 30022) << "CSS" << i + 1;  // 1.3e-3 / sqrt(3) / 25e-9 = 30022.21
    } else {
      EXPECT_EQ(s.current_A[i], 0.0);
      EXPECT_EQ(s.counts[i], 0);
    }
  }
}

TEST(SimSunSensorsCss, U06CurrentsOffAxis) {  // HESSI-4.2-R1, digest U-06
  const sim::CoarseSunSensors css;
  // S = (0.6, 0, 0.8): I = (1.23731, 0.03642, 0.60044, 0, 0, 0, 0.60044, 0) mA.
  const sim::CssSample a = css.sample_noiseless(Eigen::Vector3d(0.6, 0.0, 0.8), 1.0, kNoNadir, 0.0);
  const double ia[8] = {1.23731e-3, 0.03642e-3, 0.60044e-3, 0.0, 0.0, 0.0, 0.60044e-3, 0.0};
  // counts = round(52000 * cos): 52000 * 0.951778 = 49492.46, 52000 * 0.028018 = 1456.92, 52000 * 0.461880 = 24017.77.
  const std::uint16_t ca[8] = {49492, 1457, 24018, 0, 0, 0, 24018, 0};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(a.current_A[i], ia[i], 5e-9) << "CSS" << i + 1;
    EXPECT_EQ(a.counts[i], ca[i]) << "CSS" << i + 1;
  }
  // S = (1, 0, 0): I1 = I2 = 1.06145 mA (52000 * 0.816497 = 42457.82), the rest dark.
  const sim::CssSample b = css.sample_noiseless(Eigen::Vector3d(1.0, 0.0, 0.0), 1.0, kNoNadir, 0.0);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(b.current_A[i], i < 2 ? 1.06145e-3 : 0.0, 5e-9) << "CSS" << i + 1;
    EXPECT_EQ(b.counts[i], i < 2 ? 42458 : 0) << "CSS" << i + 1;
  }
  // Per-sensor scale factor: sf_1 = 1.0 mA -> I1 = 0.816497 mA (count 32659.86 -> 32660).
  sim::CssConfig cfg;
  cfg.scale_A[0] = 1.0e-3;
  const sim::CssSample c = sim::CoarseSunSensors(cfg).sample_noiseless(Eigen::Vector3d(1, 0, 0), 1.0, kNoNadir, 0.0);
  EXPECT_NEAR(c.current_A[0], 0.816497e-3, 5e-10);
  EXPECT_EQ(c.counts[0], 32660);
  EXPECT_EQ(c.counts[1], 42458);
}

TEST(SimSunSensorsCss, ShadowAndAlbedo) {  // HESSI-4.2-R2: albedo <= 37 % of full Sun, below the 0.5 mA threshold
  const sim::CoarseSunSensors css;
  const auto n = sim::css_boresights_p05();
  // Eclipse: no direct Sun.
  const sim::CssSample dark = css.sample_noiseless(Eigen::Vector3d(1.0, 0.0, 0.0), 0.0, kNoNadir, 0.0);
  for (const std::uint16_t c : dark.counts) {
    EXPECT_EQ(c, 0);
  }
  // Penumbra: the direct term scales with the sunlit fraction (0.5 * 42457.82 = 21228.91).
  EXPECT_EQ(css.sample_noiseless(Eigen::Vector3d(1.0, 0.0, 0.0), 0.5, kNoNadir, 0.0).counts[0], 21229);
  // Peak albedo (E = 0.37) with nadir along a boresight, in eclipse: 0.37 * 1.3 mA = 0.481 mA = 19240 counts.
  for (std::size_t i = 0; i < 8; ++i) {
    const sim::CssSample s = css.sample_noiseless(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, n[i], 0.37);
    EXPECT_NEAR(s.current_A[i], 0.481e-3, 1e-12);
    EXPECT_EQ(s.counts[i], 19240);
    EXPECT_LT(s.current_A[i], 0.5e-3);  // Table 7-1 CSS_THRESH
  }
  // Any nadir direction: every sensor's albedo current <= 0.37 sf.
  for (int k = 0; k < 500; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / 500.0;
    const double ph = k * 2.399963229728653;
    const Eigen::Vector3d nadir(std::sqrt(1 - z * z) * std::cos(ph), std::sqrt(1 - z * z) * std::sin(ph), z);
    const auto i_a = css.currents_A(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, nadir, 0.37);
    for (const double i : i_a) {
      ASSERT_LE(i, 0.37 * 1.3e-3 + 1e-15);
      ASSERT_GE(i, 0.0);
    }
  }
}

TEST(SimSunSensorsCss, SaturationAndQuantisation) {  // digest §6.1 (uint16, 25 nA), OCR-34 (full scale 1.6384 mA)
  const sim::CoarseSunSensors css;
  const auto n = sim::css_boresights_p05();
  // Sun along CSS1 plus peak albedo facing it: 1.3 * 1.37 = 1.781 mA > 1.6384 mA -> clipped, 65535.
  const sim::CssSample s = css.sample_noiseless(n[0], 1.0, n[0], 0.37);
  EXPECT_NEAR(css.currents_A(n[0], 1.0, n[0], 0.37)[0], 1.781e-3, 1e-12);
  EXPECT_DOUBLE_EQ(s.current_A[0], 1.6384e-3);
  EXPECT_EQ(s.counts[0], 65535);
  // A larger scale factor alone also saturates.
  sim::CssConfig big;
  big.scale_A[2] = 2.0e-3;
  EXPECT_EQ(sim::CoarseSunSensors(big).sample_noiseless(n[2], 1.0, kNoNadir, 0.0).counts[2], 65535);
  // Round to nearest: 100.4 LSB -> 100, 100.6 LSB -> 101 (via the sunlit fraction, Sun along CSS1).
  EXPECT_EQ(css.sample_noiseless(n[0], 100.4 * 25e-9 / 1.3e-3, kNoNadir, 0.0).counts[0], 100);
  EXPECT_EQ(css.sample_noiseless(n[0], 100.6 * 25e-9 / 1.3e-3, kNoNadir, 0.0).counts[0], 101);
  // Negative noise at a dark sensor clips at 0 (never wraps).
  sim::CssConfig noisy;
  noisy.noise_sigma_A = 1e-3;
  const sim::CoarseSunSensors loud(noisy);
  sim::Rng rng(7);
  for (int k = 0; k < 100; ++k) {
    const sim::CssSample q = loud.sample(Eigen::Vector3d(0.0, 0.0, 1.0), 1.0, kNoNadir, 0.0, rng);
    EXPECT_LE(q.counts[1], 65535);
    EXPECT_GE(q.current_A[1], 0.0);
    EXPECT_LE(q.current_A[0], 1.6384e-3);
  }
}

TEST(SimSunSensorsCss, NoiseSigmaAndClipAtZero) {  // digest §7: sigma ~ 1 uA
  const sim::CoarseSunSensors css;
  sim::Rng rng = sim::Rng::stream(2024, "hessi.css");
  const int n = 20000;
  std::vector<double> lit;
  std::vector<double> dark;
  for (int k = 0; k < n; ++k) {
    const sim::CssSample s = css.sample(Eigen::Vector3d(0.0, 0.0, 1.0), 1.0, kNoNadir, 0.0, rng);
    lit.push_back(s.counts[0] * 25e-9);
    dark.push_back(s.counts[1] * 25e-9);
  }
  const Stats a = stats(lit);
  // Quantisation adds LSB^2/12: sqrt(1e-12 + 25e-9^2/12) = 1.000026e-6 A.
  EXPECT_NEAR(a.sd / 1.0e-6, 1.0, 0.03);
  EXPECT_NEAR(a.mean, 1.3e-3 / std::sqrt(3.0), 4.0 * 1e-6 / std::sqrt(n));
  // Dark sensor: current max(0, noise): mean sigma / sqrt(2 pi) = 0.3989 uA.
  EXPECT_NEAR(stats(dark).mean / (1e-6 / std::sqrt(2.0 * kPi)), 1.0, 0.05);
}

TEST(SimSunSensorsCss, FailuresDeadAndStuckKeepStreamPosition) {  // digest §7 failures
  sim::CoarseSunSensors healthy;
  sim::CoarseSunSensors broken;
  broken.set_failure(2, sim::CssFailure::kDead);
  broken.set_failure(4, sim::CssFailure::kStuck, 12345);
  EXPECT_THROW(broken.set_failure(8, sim::CssFailure::kDead), std::out_of_range);
  sim::Rng r1 = sim::Rng::stream(5, "hessi.css");
  sim::Rng r2 = sim::Rng::stream(5, "hessi.css");
  const Eigen::Vector3d s(0.0, 0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const sim::CssSample h = healthy.sample(s, 1.0, kNoNadir, 0.0, r1);
    const sim::CssSample b = broken.sample(s, 1.0, kNoNadir, 0.0, r2);
    EXPECT_GT(h.counts[2], 29000);
    EXPECT_EQ(b.counts[2], 0);
    EXPECT_EQ(b.counts[4], 12345);
    EXPECT_EQ(b.current_A[4], 12345 * 25e-9);
    for (const std::size_t i : {0U, 1U, 3U, 5U, 6U, 7U}) {
      EXPECT_EQ(b.counts[i], h.counts[i]);  // same noise draws: the failure did not shift the stream
    }
  }
  broken.set_failure(2, sim::CssFailure::kNone);
  EXPECT_EQ(broken.sample_noiseless(s, 1.0, kNoNadir, 0.0).counts[2], 30022);
}

TEST(SimSunSensorsCss, Deterministic) {  // DESIGN §4/§6: same seed, same counts
  const sim::CoarseSunSensors css;
  sim::Rng r1 = sim::Rng::stream(99, "hessi.css");
  sim::Rng r2 = sim::Rng::stream(99, "hessi.css");
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d s = Eigen::Vector3d(std::cos(0.3 * k), std::sin(0.3 * k), 0.4).normalized();
    EXPECT_EQ(css.sample(s, 1.0, kNoNadir, 0.0, r1).counts, css.sample(s, 1.0, kNoNadir, 0.0, r2).counts);
  }
}

TEST(SimSunSensorsCss, FourPiCoverage) {  // HESSI-3.2-R8, HESSI-3.3-R1: some CSS above threshold everywhere
  const sim::CoarseSunSensors css;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double ph = k * 2.399963229728653;  // golden angle: near-uniform Fibonacci sphere
    const Eigen::Vector3d s(std::sqrt(1 - z * z) * std::cos(ph), std::sqrt(1 - z * z) * std::sin(ph), z);
    const sim::CssSample q = css.sample_noiseless(s, 1.0, kNoNadir, 0.0);
    const double best = *std::max_element(q.current_A.begin(), q.current_A.end());
    ASSERT_GT(best, 0.5e-3) << "direction " << s.transpose();  // CSS_THRESH default (and hence 0.45 mA)
  }
}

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

// ============================================================================================================ SAS

sim::SasConfig quiet_sas() {
  sim::SasConfig cfg;
  cfg.noise_sigma_rad = 0.0;
  return cfg;
}

TEST(SimSunSensorsSas, CountsFovAndEclipse) {  // HESSI-4.4-R3, HESSI-3.3-R5: 1/128 deg, -128 = no solution
  const sim::SolarAspectSystem sas(quiet_sas());
  using P = std::array<std::int8_t, 2>;
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(0.5, 0.0), 1.0), (P{64, 0}));
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(-0.5, 0.25), 1.0), (P{-64, 32}));
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(10.4 / 128, 10.6 / 128), 1.0), (P{10, 11}));  // round to nearest
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(0.999, -0.999), 1.0), (P{127, -127}));        // clamp
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(127.9 / 128, 0.0), 1.0), (P{127, 0}));        // 128 -> 127
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(1.01, 0.0), 1.0), (P{-128, -128}));           // outside FOV
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(0.0, -1.01), 1.0), (P{-128, -128}));
  EXPECT_EQ(sas.sample_pair(sun_from_angles_deg(0.5, 0.5), 0.0), (P{-128, -128}));            // eclipse
  EXPECT_EQ(sas.sample_pair(Eigen::Vector3d(0.0, 0.0, -1.0), 1.0), (P{-128, -128}));          // Sun behind
  // Noise enters before quantisation: +0.6 sigma at 9.4" = 5.64" = 0.2 count.
  sim::SasConfig noisy;
  const sim::SolarAspectSystem sas2(noisy);
  EXPECT_EQ(sas2.sample_pair(sun_from_angles_deg(10.4 / 128, 0.0), 1.0, 0.6, 0.0), (P{11, 0}));
}

// Drives the SAS with a Sun whose offsets, in counts, equal +-(tick index mod 100); collects the deliveries.
struct Delivery {
  std::uint64_t tick;
  sim::SasPacket packet;
};

std::vector<Delivery> run_ramp(sim::SolarAspectSystem& sas, int ticks, double sunlit = 1.0) {
  std::vector<Delivery> out;
  sim::Rng rng(1);
  for (int k = 0; k < ticks; ++k) {
    const double c = k % 100;
    const Eigen::Vector3d s = sun_from_angles_deg(c / 128.0, -c / 128.0);
    const std::optional<sim::SasPacket> p = sas.tick(static_cast<std::uint64_t>(k) * 125000U, s, sunlit, rng);
    if (p) {
      out.push_back({static_cast<std::uint64_t>(k), *p});
    }
  }
  return out;
}

TEST(SimSunSensorsSas, PacketTimingAndTimeTag) {  // HESSI-4.4-R1 (8 pairs, 1 Hz), HESSI-4.4-R2 (2.5 s), P-10, P-24
  sim::SolarAspectSystem sas(quiet_sas());
  const std::vector<Delivery> d = run_ramp(sas, 81);  // t = 0 .. 10 s
  // Packet j (T0 = j s) is delivered at T0 + 2.5 s = tick 20 + 8 j; none at other ticks.
  ASSERT_EQ(d.size(), 8U);
  for (std::size_t j = 0; j < d.size(); ++j) {
    const sim::SasPacket& p = d[j].packet;
    EXPECT_EQ(d[j].tick, 20 + 8 * j);
    EXPECT_EQ(p.time_ticks, 8 * j);  // SAS_time = T0 in 1/8-s ticks
    EXPECT_EQ(p.t0_us, static_cast<std::int64_t>(j) * 1000000);
    EXPECT_EQ(p.counter, j);
    for (std::size_t i = 0; i < 8; ++i) {  // pair i+1 sampled at T0 + i * 0.125 s = tick 8 j + i
      EXPECT_EQ(p.x[i], static_cast<int>(8 * j + i)) << "packet " << j << " pair " << i + 1;
      EXPECT_EQ(p.y[i], -static_cast<int>(8 * j + i)) << "packet " << j << " pair " << i + 1;
    }
  }
  EXPECT_EQ(sas.pending(), 3U);  // T0 = 8 s (complete), 9 s (complete), 10 s (accumulating)
}

TEST(SimSunSensorsSas, EpochAndPartialFirstPacket) {  // PACI 1 Hz boundaries on SC_time
  sim::SasConfig cfg = quiet_sas();
  cfg.time_epoch_ticks = 8003;  // SC_time = 1000.375 s at t = 0: the first second started 0.375 s before t = 0
  sim::SolarAspectSystem sas(cfg);
  const std::vector<Delivery> d = run_ramp(sas, 40);
  ASSERT_GE(d.size(), 2U);
  // First packet: T0 = SC tick 8000 = t -0.375 s; pairs 1-3 were never sampled; due at -0.375 + 2.5 = 2.125 s.
  EXPECT_EQ(d[0].tick, 17U);
  EXPECT_EQ(d[0].packet.time_ticks, 8000U);
  EXPECT_EQ(d[0].packet.t0_us, -375000);
  const std::int8_t first[8] = {-128, -128, -128, 0, 1, 2, 3, 4};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(d[0].packet.x[i], first[i]);
  }
  // Second: T0 = SC tick 8008 = tick 5 (0.625 s), due at tick 25.
  EXPECT_EQ(d[1].tick, 25U);
  EXPECT_EQ(d[1].packet.time_ticks, 8008U);
  EXPECT_EQ(d[1].packet.x[0], 5);
  EXPECT_EQ(d[1].packet.x[7], 12);
  EXPECT_EQ(d[1].packet.counter, 1U);
}

TEST(SimSunSensorsSas, EclipseGivesNoSolutionAndDelayIsConfigurable) {  // HESSI-4.4-R3, P-10
  sim::SolarAspectSystem dark(quiet_sas());
  const std::vector<Delivery> d = run_ramp(dark, 30, 0.0);
  ASSERT_EQ(d.size(), 2U);
  for (const Delivery& x : d) {
    for (std::size_t i = 0; i < 8; ++i) {
      EXPECT_EQ(x.packet.x[i], -128);
      EXPECT_EQ(x.packet.y[i], -128);
    }
  }
  sim::SasConfig fast = quiet_sas();
  fast.delivery_delay_us = 875000;  // delivered at the tick of its last pair
  sim::SolarAspectSystem sas(fast);
  const std::vector<Delivery> f = run_ramp(sas, 16);
  ASSERT_EQ(f.size(), 2U);
  EXPECT_EQ(f[0].tick, 7U);
  EXPECT_EQ(f[1].tick, 15U);
  sim::SasConfig bad = quiet_sas();
  bad.delivery_delay_us = 2400000;  // not on the 125 ms grid
  EXPECT_THROW(sim::SolarAspectSystem{bad}, std::invalid_argument);
  bad.delivery_delay_us = 750000;  // before the last pair is sampled
  EXPECT_THROW(sim::SolarAspectSystem{bad}, std::invalid_argument);
  sim::Rng rng(1);
  EXPECT_THROW(sas.tick(16 * 125000 + 1, Eigen::Vector3d(0, 0, 1), 1.0, rng), std::invalid_argument);  // off grid
  EXPECT_THROW(sas.tick(15 * 125000, Eigen::Vector3d(0, 0, 1), 1.0, rng), std::invalid_argument);      // not later
}

TEST(SimSunSensorsSas, NoiseSigmaFromQuantisationFlips) {  // P-10: 9.4" 1 sigma; HESSI-3.3-R5 (~28" 3 sigma)
  // At an offset of exactly 38 counts the count differs from 38 iff |noise| > LSB/2 = 14.0625":
  // p = erfc(14.0625 / (9.4 sqrt 2)) = 0.1347 (a 3 % change in sigma moves p by ~0.012).
  sim::SolarAspectSystem sas;
  sim::Rng rng = sim::Rng::stream(17, "hessi.sas");
  const Eigen::Vector3d s = sun_from_angles_deg(38.0 / 128.0, -38.0 / 128.0);
  int flips = 0;
  int total = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::optional<sim::SasPacket> p = sas.tick(static_cast<std::uint64_t>(k) * 125000U, s, 1.0, rng);
    if (p) {
      for (std::size_t i = 0; i < 8; ++i) {
        flips += (p->x[i] != 38) + (p->y[i] != -38);
        total += 2;
        ASSERT_LE(std::abs(p->x[i] - 38), 2);  // 2 counts = 6 sigma
      }
    }
  }
  const double expected = std::erfc(0.5 * (3600.0 / 128.0) / (9.4 * std::sqrt(2.0)));
  EXPECT_NEAR(expected, 0.1347, 1e-4);
  EXPECT_GT(total, 39000);
  EXPECT_NEAR(static_cast<double>(flips) / total, expected, 0.008);
}

TEST(SimSunSensorsSas, Deterministic) {
  sim::SolarAspectSystem a;
  sim::SolarAspectSystem b;
  sim::Rng ra = sim::Rng::stream(4, "hessi.sas");
  sim::Rng rb = sim::Rng::stream(4, "hessi.sas");
  const Eigen::Vector3d s = sun_from_angles_deg(0.3, -0.2);
  for (int k = 0; k < 100; ++k) {
    const auto pa = a.tick(static_cast<std::uint64_t>(k) * 125000U, s, 1.0, ra);
    const auto pb = b.tick(static_cast<std::uint64_t>(k) * 125000U, s, 1.0, rb);
    ASSERT_EQ(pa.has_value(), pb.has_value());
    if (pa) {
      EXPECT_EQ(pa->x, pb->x);
      EXPECT_EQ(pa->y, pb->y);
    }
  }
}

}  // namespace
