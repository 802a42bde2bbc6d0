// Unit tests: GRO inertial reference unit model (sim/devices/gro_iru).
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
#include "devices/gro_iru.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kArcsec = kPi / 648000.0;
constexpr double kDt = 0.128;  // one lockstep tick

using sim::DeviceFault;
using sim::FaultMode;
using sim::Rng;

using gro_device_testutil::Stats;
using gro_device_testutil::stats;

int16_t wrap_diff(uint16_t now, uint16_t before) { return static_cast<int16_t>(static_cast<uint16_t>(now - before)); }

// =============================================================================================== IRU

sim::GroIruConfig quiet_iru() {
  sim::GroIruConfig c;
  c.angle_noise_rad_sqrt_s = 0.0;
  c.rate_random_walk_rad_s15 = 0.0;
  return c;
}

TEST(GroSensIru, DefaultsMatchSeed) {  // GRO-1.2.1.2-R1, GRO-4.2.4.1-R1, GRO-1.2.1-R1
  const sim::GroIruConfig c;
  EXPECT_NEAR(c.high_lsb_rad, 3.878509e-6, 1e-12);  // 0.8" (digest I sec 1.1)
  EXPECT_NEAR(c.low_lsb_rad, 2.424068e-7, 1e-13);   // 0.05"
  EXPECT_NEAR(c.high_range_rad_s / kDeg, 2.0, 1e-12);
  EXPECT_NEAR(c.low_range_rad_s / kArcsec, 400.0, 1e-9);
  // Full-scale counts per 128 ms: 2 deg/s * 0.128 s / 0.8" = 1152; 400"/s * 0.128 / 0.05" = 1024 (digest I).
  EXPECT_NEAR(c.high_range_rad_s * kDt / c.high_lsb_rad, 1152.0, 1e-9);
  EXPECT_NEAR(c.low_range_rad_s * kDt / c.low_lsb_rad, 1024.0, 1e-9);
  // Table 5-1: XA g1, XB g3, YA g2, YB g3, ZA g1, ZB g2 (0-based gyro indices).
  const std::array<int, 6> gyro = {0, 2, 1, 2, 0, 1};
  EXPECT_EQ(sim::kGroIruChannelGyro, gyro);
  EXPECT_EQ(c.input_axis_b[sim::kGroIruXB], Eigen::Vector3d::UnitX());
  EXPECT_EQ(c.input_axis_b[sim::kGroIruYB], Eigen::Vector3d::UnitY());
  EXPECT_EQ(c.input_axis_b[sim::kGroIruZB], Eigen::Vector3d::UnitZ());
  // sigma_u: 0.0003"/s after 6 h -> 0.0003 * 4.8481e-6 / sqrt(21600) = 9.896e-12 rad/s^1.5.
  EXPECT_NEAR(c.rate_random_walk_rad_s15, 9.896e-12, 0.001e-12);
  EXPECT_NEAR(c.angle_noise_rad_sqrt_s, std::sqrt(10.0) * 1e-7, 1e-15);
  EXPECT_NEAR(sim::kGroIruLowBiasSigmaRadS / kArcsec, 0.04, 1e-12);
  EXPECT_NEAR(sim::kGroIruHighBiasSigmaRadS / kDeg, 0.001, 1e-12);
}

TEST(GroSensIru, OneDegPerSecondHighRangeGives576) {  // GRO-4.2.4.1-R1, GRO-4.2.4.1-R2, GRO-1.2.1.2-R1
  sim::GroIru iru(quiet_iru(), Rng(1));
  // 1 deg/s * 0.128 s = 460.8" = 576 * 0.8".
  sim::GroIruSample s = iru.sample(Eigen::Vector3d(1.0 * kDeg, 0.0, 0.0), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 576);
  EXPECT_EQ(s.counts[sim::kGroIruXB], 576);
  for (int ch : {sim::kGroIruYA, sim::kGroIruYB, sim::kGroIruZA, sim::kGroIruZB}) {
    EXPECT_EQ(s.counts[static_cast<size_t>(ch)], 0) << ch;  // V-IRU-1: orthogonal channels read 0
  }
  EXPECT_NEAR(s.delta_theta_rad[0], 1.0 * kDeg * kDt, 1e-15);
  // Negative Y rate: -576 mod 65536 = 64960 on YA and YB.
  s = iru.sample(Eigen::Vector3d(0.0, -1.0 * kDeg, 0.0), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 64960);
  EXPECT_EQ(s.counts[sim::kGroIruYB], 64960);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 576);  // unchanged: no X rate this tick
  EXPECT_EQ(s.valid, 1);
  EXPECT_EQ(s.temperature_degC, 20);
  for (int g = 0; g < 3; ++g) {
    EXPECT_EQ(s.power[static_cast<size_t>(g)], 1);
    EXPECT_EQ(s.low_range[static_cast<size_t>(g)], 0);
  }
}

TEST(GroSensIru, RolloverKeepsTheWrappedDifferenceExact) {  // GRO-4.2.4.1-R1 (digest I K1: uint16, int16 diff)
  sim::GroIruConfig c = quiet_iru();
  c.initial_counts.fill(65000);
  sim::GroIru iru(c, Rng(2));
  uint16_t prev = 65000;
  // +1 deg/s about Z: 65000 + 576 = 65576 -> 40 (mod 65536), then 616, 1192.
  const std::array<uint16_t, 3> expect = {40, 616, 1192};
  for (size_t k = 0; k < expect.size(); ++k) {
    const sim::GroIruSample s = iru.sample(Eigen::Vector3d(0.0, 0.0, 1.0 * kDeg), kDt);
    EXPECT_EQ(s.counts[sim::kGroIruZA], expect[k]);
    EXPECT_EQ(wrap_diff(s.counts[sim::kGroIruZA], prev), 576);
    prev = s.counts[sim::kGroIruZA];
  }
  // Backwards through 0: from 1192, -1 deg/s three times: 616, 40, 40 - 576 + 65536 = 65000.
  const std::array<uint16_t, 3> back = {616, 40, 65000};
  for (size_t k = 0; k < back.size(); ++k) {
    const sim::GroIruSample s = iru.sample(Eigen::Vector3d(0.0, 0.0, -1.0 * kDeg), kDt);
    EXPECT_EQ(s.counts[sim::kGroIruZB], back[k]);
    EXPECT_EQ(wrap_diff(s.counts[sim::kGroIruZB], prev), -576);
    prev = s.counts[sim::kGroIruZB];
  }
}

TEST(GroSensIru, FractionalCarrySumsExactly) {  // GRO-4.2.4.1-R2 (accumulated angle), digest B sec 6.1
  // 0.3141 counts per tick: after k ticks the counter must read floor(0.3141 k) (the fraction of k * 0.3141 stays
  // >= 1e-4 away from an integer for k < 10000, far above the rounding of the sum).
  const double per_tick = 0.3141;
  const double w = per_tick * sim::kGroIruHighLsbRad / kDt;
  sim::GroIru up(quiet_iru(), Rng(3));
  sim::GroIru down(quiet_iru(), Rng(3));
  long sum_diff = 0;
  uint16_t prev = 0;
  for (int k = 1; k <= 5000; ++k) {
    const sim::GroIruSample su = up.sample(Eigen::Vector3d(w, 0.0, 0.0), kDt);
    const sim::GroIruSample sd = down.sample(Eigen::Vector3d(-w, 0.0, 0.0), kDt);
    const long expect = static_cast<long>(std::floor(per_tick * k));
    ASSERT_EQ(su.counts[0], static_cast<uint16_t>(expect)) << k;
    const long expect_down = static_cast<long>(std::floor(-per_tick * k));  // negative: modulo 65536
    ASSERT_EQ(sd.counts[0], static_cast<uint16_t>(expect_down & 0xFFFF)) << k;
    sum_diff += wrap_diff(su.counts[0], prev);
    prev = su.counts[0];
  }
  EXPECT_EQ(sum_diff, 1570);  // floor(0.3141 * 5000) = floor(1570.5)
}

TEST(GroSensIru, LowRangeLsbPerGyro) {  // GRO-1.2.1.2-R1 (range status), digest I K2/K3 (per gyro, 1 = low)
  sim::GroIru iru(quiet_iru(), Rng(4));
  iru.set_low_range(0, true);  // gyro 1: channels XA and ZA
  // 100"/s on every axis for 0.128 s = 12.8" = 256 low counts (0.05") or 16 high counts (0.8").
  const sim::GroIruSample s = iru.sample(Eigen::Vector3d::Constant(100.0 * kArcsec), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 256);
  EXPECT_EQ(s.counts[sim::kGroIruZA], 256);
  EXPECT_EQ(s.counts[sim::kGroIruXB], 16);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 16);
  EXPECT_EQ(s.counts[sim::kGroIruYB], 16);
  EXPECT_EQ(s.counts[sim::kGroIruZB], 16);
  EXPECT_EQ(s.low_range[0], 1);
  EXPECT_EQ(s.low_range[1], 0);
  EXPECT_EQ(s.low_range[2], 0);
  EXPECT_TRUE(iru.low_range(0));
}

TEST(GroSensIru, RangeSwitchAtTickBoundaryLosesNoAngle) {  // GRO-1.2.1.2-R1, digest I sec 1.1 (single LSB per tick)
  sim::GroIru iru(quiet_iru(), Rng(5));
  const double w = 0.5 * sim::kGroIruHighLsbRad / kDt;  // 0.4" per tick = 0.5 high count = 8 low counts
  sim::GroIruSample s = iru.sample(Eigen::Vector3d(w, 0.0, 0.0), kDt);
  EXPECT_EQ(s.counts[0], 0);  // 0.5 count carried
  iru.set_low_range(0, true);
  s = iru.sample(Eigen::Vector3d(w, 0.0, 0.0), kDt);
  // The carried 0.4" (8 low counts) plus this tick's 8 low counts: 16 counts = 0.8" = the angle of both ticks.
  EXPECT_EQ(s.counts[0], 16);
  EXPECT_EQ(s.counts[1], 1);  // XB (gyro 3) stayed high: 0.5 + 0.5 = 1 count
  // Back to high: carry 0 low counts -> 0; 0.5 high per tick again: 16 + 0 = 16, then 17.
  iru.set_low_range(0, false);
  s = iru.sample(Eigen::Vector3d(w, 0.0, 0.0), kDt);
  EXPECT_EQ(s.counts[0], 16);
  s = iru.sample(Eigen::Vector3d(w, 0.0, 0.0), kDt);
  EXPECT_EQ(s.counts[0], 17);
}

TEST(GroSensIru, RateIsClampedToTheRange) {  // GRO-1.2.1.2-R1 (ranges), digest I sec 1.1 (SIM clamps)
  sim::GroIru iru(quiet_iru(), Rng(6));
  sim::GroIruSample s = iru.sample(Eigen::Vector3d(3.0 * kDeg, -3.0 * kDeg, 0.0), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 1152);                               // 2 deg/s
  EXPECT_EQ(s.counts[sim::kGroIruYA], static_cast<uint16_t>(65536 - 1152));  // -2 deg/s
  iru.set_low_range(2, true);  // gyro 3: XB, YB
  const uint16_t xb0 = s.counts[sim::kGroIruXB];
  s = iru.sample(Eigen::Vector3d(500.0 * kArcsec, 0.0, 0.0), kDt);
  EXPECT_EQ(wrap_diff(s.counts[sim::kGroIruXB], xb0), 1024);  // 400"/s in low range
}

TEST(GroSensIru, BiasAddsBiasTimesDt) {  // GRO-4.2.4.1-R2 (dtheta = (r + b) dt), V-IRU-2
  sim::GroIruConfig c = quiet_iru();
  c.bias_high_rad_s[sim::kGroIruYA] = 100.0 * sim::kGroIruHighLsbRad / kDt;  // 100 high counts per tick
  c.bias_low_rad_s[sim::kGroIruYA] = 7.0 * sim::kGroIruLowLsbRad / kDt;      // 7 low counts per tick
  sim::GroIru iru(c, Rng(7));
  sim::GroIruSample s = iru.sample(Eigen::Vector3d::Zero(), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 100);
  EXPECT_EQ(s.counts[sim::kGroIruYB], 0);
  iru.set_low_range(1, true);  // gyro 2 carries YA
  s = iru.sample(Eigen::Vector3d::Zero(), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 107);
}

TEST(GroSensIru, IntegratedIncrementMatchesClosedForm) {  // GRO-4.2.4.1-R3, V-IRU-4
  // w(t) = A sin(2 pi t / T) about X, A = 1 deg/s, T = 12.8 s. theta(t) = A T / (2 pi) (1 - cos(2 pi t / T)).
  // At k = 10, 25, 50 ticks: 1750.80, 9167.32, 18334.65 counts of 0.8" -> 1750, 9167, 18334.
  const double A = 1.0 * kDeg;
  const double T = 12.8;
  auto theta = [&](double t) { return A * T / (2.0 * kPi) * (1.0 - std::cos(2.0 * kPi * t / T)); };
  sim::GroIru exact(quiet_iru(), Rng(8));
  sim::GroIru rect(quiet_iru(), Rng(8));
  for (int k = 1; k <= 50; ++k) {
    const double t0 = (k - 1) * kDt;
    const double t1 = k * kDt;
    const sim::GroIruSample se = exact.sample_increment(Eigen::Vector3d(theta(t1) - theta(t0), 0.0, 0.0), kDt);
    const sim::GroIruSample sr = rect.sample(Eigen::Vector3d(A * std::sin(2.0 * kPi * t0 / T), 0.0, 0.0), kDt);
    if (k == 10) {
      EXPECT_EQ(se.counts[0], 1750);
    }
    if (k == 25) {
      EXPECT_EQ(se.counts[0], 9167);
      // Negative control: the left rectangle rule lags by about A dt / 2 / 0.8" = 288 counts.
      EXPECT_GT(static_cast<int>(se.counts[0]) - static_cast<int>(sr.counts[0]), 200);
    }
    if (k == 50) {
      EXPECT_EQ(se.counts[0], 18334);
    }
  }
}

TEST(GroSensIru, InputAxisProjection) {  // GRO-4.2.4.1-R1 (r = G . w)
  sim::GroIruConfig c = quiet_iru();
  c.input_axis_b[sim::kGroIruXA] = Eigen::Vector3d(1.0, 0.01, 0.0);  // normalised by the model
  sim::GroIru iru(c, Rng(9));
  // w = 1 deg/s about Y: r = 0.01 / sqrt(1.0001) deg/s -> 576 * 0.0099995 = 5.7597 -> 5 counts.
  const sim::GroIruSample s = iru.sample(Eigen::Vector3d(0.0, 1.0 * kDeg, 0.0), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 5);
  EXPECT_EQ(s.counts[sim::kGroIruXB], 0);
}

TEST(GroSensIru, AngleNoiseSigma) {  // GRO-4.2.4.1-R4 (dtheta_v = sigma_v sqrt(dt) Z), V-IRU-3
  sim::GroIruConfig c = quiet_iru();
  c.angle_noise_rad_sqrt_s = 10.0 * sim::kGroIruHighLsbRad / std::sqrt(kDt);  // 10 counts per tick, 1 sigma
  sim::GroIru iru(c, Rng::stream(11, "gro.iru"));
  std::vector<double> d;
  uint16_t prev = 0;
  for (int k = 0; k < 20000; ++k) {
    const sim::GroIruSample s = iru.sample(Eigen::Vector3d::Zero(), kDt);
    d.push_back(wrap_diff(s.counts[sim::kGroIruZB], prev));
    prev = s.counts[sim::kGroIruZB];
  }
  const Stats st = stats(d);
  // Quantisation of a difference adds 1/6 count^2: sqrt(100 + 1/6) = 10.008.
  EXPECT_NEAR(st.sigma, 10.0, 1.0);
  EXPECT_NEAR(st.mean, 0.0, 0.5);
  // The default sigma_v is 0.47 low-range counts per tick: 3.1623e-7 * sqrt(0.128) / 2.4241e-7 = 0.4667.
  EXPECT_NEAR(sim::kGroIruAngleNoiseRadSqrtS * std::sqrt(kDt) / sim::kGroIruLowLsbRad, 0.4667, 0.0005);
}

TEST(GroSensIru, RateRandomWalk) {  // GRO-4.2.4.1-R5 (Farrenkopf random walk, digest B sec 6.1)
  sim::GroIruConfig c = quiet_iru();
  c.rate_random_walk_rad_s15 = 1e-6;
  sim::GroIru iru(c, Rng::stream(12, "gro.iru"));
  std::vector<double> steps;
  double w_prev = iru.rate_random_walk(sim::kGroIruXA);
  for (int k = 0; k < 20000; ++k) {
    const sim::GroIruSample s = iru.sample(Eigen::Vector3d::Zero(), kDt);
    const double w = iru.rate_random_walk(sim::kGroIruXA);
    steps.push_back(w - w_prev);
    // The increment uses the mean of b_u over the cycle (trapezoid).
    ASSERT_NEAR(s.rate_bias_rad_s[sim::kGroIruXA], 0.5 * (w + w_prev), 1e-18);
    w_prev = w;
  }
  const Stats st = stats(steps);
  EXPECT_NEAR(st.sigma, 1e-6 * std::sqrt(kDt), 0.1e-6 * std::sqrt(kDt));
}

TEST(GroSensIru, PowerOffReadsZeroAndResets) {  // GRO-1.2.1.2-R1 (power / valid), digest I sec 1.1
  sim::GroIru iru(quiet_iru(), Rng(13));
  (void)iru.sample(Eigen::Vector3d::Constant(1.0 * kDeg), kDt);
  iru.set_power(1, false);  // gyro 2: YA, ZB
  sim::GroIruSample s = iru.sample(Eigen::Vector3d::Constant(1.0 * kDeg), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 0);
  EXPECT_EQ(s.counts[sim::kGroIruZB], 0);
  EXPECT_EQ(s.counts[sim::kGroIruZA], 1152);
  EXPECT_EQ(s.power[1], 0);
  EXPECT_EQ(s.valid, 0);
  iru.set_power(1, true);
  s = iru.sample(Eigen::Vector3d::Constant(1.0 * kDeg), kDt);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 576);  // counts again from 0
  EXPECT_EQ(s.valid, 1);
}

TEST(GroSensIru, FaultModes) {  // GRO-4.2.4-R1 (failure modes, DESIGN sec 6)
  sim::GroIruConfig c = quiet_iru();
  sim::GroIru iru(c, Rng(14));
  const Eigen::Vector3d w(1.0 * kDeg, 1.0 * kDeg, 1.0 * kDeg);
  (void)iru.sample(w, kDt);  // all 576
  iru.set_fault(sim::kGroIruXA, DeviceFault::stuck());
  iru.set_fault(sim::kGroIruXB, DeviceFault::dead());
  iru.set_fault(sim::kGroIruYA, DeviceFault::biased(10.0 * sim::kGroIruHighLsbRad / kDt));  // +10 counts/tick
  sim::GroIruSample s = iru.sample(w, kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 576);   // frozen
  EXPECT_EQ(iru.counter(sim::kGroIruXA), 1152);  // still counting underneath
  EXPECT_EQ(s.counts[sim::kGroIruXB], 0);
  EXPECT_EQ(s.counts[sim::kGroIruYA], 576 + 586);
  EXPECT_EQ(s.counts[sim::kGroIruYB], 1152);  // untouched
  s = iru.sample(w, kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 576);
  iru.set_fault(sim::kGroIruXA, DeviceFault::none());
  s = iru.sample(w, kDt);
  EXPECT_EQ(s.counts[sim::kGroIruXA], 4 * 576);  // live again: one jump for the consumer
  EXPECT_EQ(iru.fault(sim::kGroIruXB).mode, FaultMode::kDead);
  EXPECT_THROW(iru.set_fault(0, DeviceFault::intermittent(1.5)), std::invalid_argument);
  EXPECT_THROW(iru.set_fault(6, DeviceFault::dead()), std::out_of_range);
}

TEST(GroSensIru, NoisyAndIntermittentFaults) {  // GRO-4.2.4-R1
  sim::GroIru iru(quiet_iru(), Rng::stream(15, "gro.iru"));
  // kNoisy: extra rate noise 20 counts/tick worth -> sigma of the increment 20 counts.
  iru.set_fault(sim::kGroIruZA, DeviceFault::noisy(20.0 * sim::kGroIruHighLsbRad / kDt));
  iru.set_fault(sim::kGroIruZB, DeviceFault::intermittent(0.3));
  std::vector<double> d;
  uint16_t prev = 0;
  int lost = 0;
  const int n = 10000;
  const double w = 100.0 * sim::kGroIruHighLsbRad / kDt;  // 100 counts per tick on ZB: a loss reads 0
  for (int k = 1; k <= n; ++k) {
    const sim::GroIruSample s = iru.sample(Eigen::Vector3d(0.0, 0.0, w), kDt);
    d.push_back(wrap_diff(s.counts[sim::kGroIruZA], prev) - 100.0);
    prev = s.counts[sim::kGroIruZA];
    if (s.counts[sim::kGroIruZB] == 0) {
      ++lost;
    } else {
      ASSERT_EQ(s.counts[sim::kGroIruZB], iru.counter(sim::kGroIruZB));
    }
  }
  EXPECT_NEAR(stats(d).sigma, 20.0, 2.0);
  EXPECT_NEAR(static_cast<double>(lost) / n, 0.3, 0.03);  // binomial sigma 0.0046
}

TEST(GroSensIru, FaultsDoNotShiftOtherChannelsNoise) {  // GRO-4.2.4-R1; DESIGN sec 6 (one stream per device)
  sim::GroIruConfig c;  // default noise
  sim::GroIru a(c, Rng::stream(16, "gro.iru"));
  sim::GroIru b(c, Rng::stream(16, "gro.iru"));
  b.set_fault(sim::kGroIruXA, DeviceFault::noisy(1e-3));
  b.set_fault(sim::kGroIruXB, DeviceFault::intermittent(0.5));
  b.set_power(0, false);
  b.set_low_range(2, true);  // gyro 3: XB, YB - leave YA (gyro 2) and compare it
  for (int k = 0; k < 200; ++k) {
    const sim::GroIruSample sa = a.sample(Eigen::Vector3d(0.001, 0.002, 0.003), kDt);
    const sim::GroIruSample sb = b.sample(Eigen::Vector3d(0.001, 0.002, 0.003), kDt);
    ASSERT_EQ(sa.counts[sim::kGroIruYA], sb.counts[sim::kGroIruYA]) << k;
  }
  sim::GroIru other(c, Rng::stream(17, "gro.iru"));
  sim::GroIru again(c, Rng::stream(16, "gro.iru"));
  int differ = 0;
  for (int k = 0; k < 200; ++k) {
    differ += other.sample(Eigen::Vector3d::Zero(), kDt).delta_theta_rad[0] !=
              again.sample(Eigen::Vector3d::Zero(), kDt).delta_theta_rad[0];
  }
  EXPECT_GT(differ, 190);
}

TEST(GroSensIru, UnitErrorDraws) {  // GRO-1.2.1.2-R1 (AIDR, scale-factor stability)
  sim::GroIruConfig c;
  Rng r = Rng::stream(18, "gro.iru.unit");
  std::vector<double> bh;
  std::vector<double> bl;
  for (int rep = 0; rep < 1000; ++rep) {
    sim::draw_gro_iru_unit_errors(c, r);
    for (int j = 0; j < 6; ++j) {
      bh.push_back(c.bias_high_rad_s[static_cast<size_t>(j)]);
      bl.push_back(c.bias_low_rad_s[static_cast<size_t>(j)]);
    }
  }
  EXPECT_NEAR(stats(bh).sigma, 0.001 * kDeg, 0.0001 * kDeg);
  EXPECT_NEAR(stats(bl).sigma, 0.04 * kArcsec, 0.004 * kArcsec);
}

TEST(GroSensIru, RejectsBadArguments) {  // GRO-4.2.4.1-R1 (input checks)
  sim::GroIruConfig c;
  c.input_axis_b[2] = Eigen::Vector3d::Zero();
  EXPECT_THROW({ const sim::GroIru bad(c, Rng(1)); }, std::invalid_argument);
  sim::GroIru iru(sim::GroIruConfig{}, Rng(1));
  EXPECT_THROW(iru.sample(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(iru.set_low_range(3, true), std::out_of_range);
}

}  // namespace
