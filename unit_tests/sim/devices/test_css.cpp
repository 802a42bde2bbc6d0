// Unit tests: sim/devices/css (HESSI coarse Sun sensors). Expected values come from the digest's golden data
// (U-06 CSS currents) and from closed forms written out here (cosine law, counts = round(I / 25 nA), Gaussian tail
// probabilities) -- never from running the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "devices/css.hpp"
#include "sim/devices/sun_sensor_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

const Eigen::Vector3d kNoNadir = Eigen::Vector3d::Zero();  // albedo off: nadir irrelevant with E = 0

using sun_sensor_testutil::Stats;
using sun_sensor_testutil::stats;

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

}  // namespace
