// Unit tests: GRO wheel tachometer model (sim/devices/gro_tach).
// Expected values are hand calculations from the seed / gro.dbc constants (worked in the comments), closed forms
// written here, or published check values (digest B sec 9).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "devices/gro_tach.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using sim::DeviceFault;
using sim::Rng;

// =============================================================================================== Tachometer

constexpr double kRpm = 2.0 * kPi / 60.0;

TEST(GroSensTach, FullSpeedCountsAndWrapBothDirections) {  // GRO-4.2.4.5-R1, digest I K8-K10
  sim::GroTachConfig c;
  c.initial_counts = {3000, 100, 0, 4095};
  sim::GroTach tach(c, Rng(40));
  // 6000 rpm for 0.256 s = 25.6 rev = 1536 counts.
  const Eigen::Vector4d w(6000 * kRpm, -6000 * kRpm, 0.0, 1.0 / 60.0 * 2.0 * kPi / 0.256);  // wheel 4: 1 count
  const sim::GroTachSample s = tach.sample(w, 0.256);
  EXPECT_EQ(s.counts[0], 440);   // 3000 + 1536 - 4096
  EXPECT_EQ(s.counts[1], 2660);  // 100 - 1536 + 4096
  EXPECT_EQ(s.counts[2], 0);
  EXPECT_EQ(s.counts[3], 0);     // 4095 + 1 wraps to 0
  EXPECT_EQ(sim::gro_tach_difference(s.counts[0], 3000), 1536);
  EXPECT_EQ(sim::gro_tach_difference(s.counts[1], 100), -1536);
  EXPECT_EQ(sim::gro_tach_difference(s.counts[3], 4095), 1);
}

TEST(GroSensTach, ConsumerDifferenceWindow) {  // GRO-4.2.4.5-R1; Sec 5.2.1.4 (|NW| > 2047), digest I K9
  EXPECT_EQ(sim::gro_tach_difference(2047, 0), 2047);
  EXPECT_EQ(sim::gro_tach_difference(2048, 0), -2048);
  EXPECT_EQ(sim::gro_tach_difference(0, 4095), 1);
  EXPECT_EQ(sim::gro_tach_difference(4095, 0), -1);
  EXPECT_EQ(sim::gro_tach_difference(10, 10), 0);
}

TEST(GroSensTach, FractionalCarryAndPolarity) {  // GRO-4.2.4.5-R1 (C = S K_wh dt, fraction carried)
  sim::GroTachConfig c;
  c.polarity = {1, -1, 1, 1};
  sim::GroTach tach(c, Rng(41));
  const double per = 0.3141;                     // counts per cycle
  const double w = per * (2.0 * kPi / 60.0) / 0.256;  // rad/s
  for (int k = 1; k <= 3000; ++k) {
    const sim::GroTachSample s = tach.sample(Eigen::Vector4d(w, w, -w, 0.0), 0.256);
    const long up = static_cast<long>(std::floor(per * k));
    const long dn = static_cast<long>(std::floor(-per * k));
    ASSERT_EQ(s.counts[0], static_cast<uint16_t>(up & 4095)) << k;
    ASSERT_EQ(s.counts[1], static_cast<uint16_t>(dn & 4095)) << k;  // reversed tach
    ASSERT_EQ(s.counts[2], static_cast<uint16_t>(dn & 4095)) << k;  // reversed spin
  }
}

TEST(GroSensTach, SpeedFromMomentumAndVTach1) {  // GRO-4.2.4.5-R1 (S = H / I), V-TACH-1
  EXPECT_DOUBLE_EQ(sim::gro_wheel_speed(86.31, 0.8631), 100.0);
  EXPECT_THROW(sim::gro_wheel_speed(1.0, 0.0), std::invalid_argument);
  // S = 100 rad/s over 0.256 s: 25.6 rad * 60 / (2 pi) = 244.46 counts -> 244, carry 0.46; twice -> 488.92 -> 488.
  sim::GroTach tach(sim::GroTachConfig{}, Rng(42));
  EXPECT_EQ(tach.sample(Eigen::Vector4d::Constant(100.0), 0.256).counts[0], 244);
  EXPECT_EQ(tach.sample_angle(Eigen::Vector4d::Constant(25.6), 0.256).counts[0], 488);
}

TEST(GroSensTach, FaultsAndStatus) {  // GRO-4.2.4-R1
  sim::GroTach tach(sim::GroTachConfig{}, Rng(43));
  const Eigen::Vector4d w = Eigen::Vector4d::Constant(10.0 * (2.0 * kPi / 60.0) / 0.256);  // 10 counts/cycle
  (void)tach.sample(w, 0.256);
  tach.set_fault(0, DeviceFault::stuck());
  tach.set_fault(1, DeviceFault::dead());
  tach.set_fault(2, DeviceFault::biased(5.0 * (2.0 * kPi / 60.0) / 0.256));  // +5 counts/cycle
  tach.set_status(3, false, true, true);
  sim::GroTachSample s = tach.sample(w, 0.256);
  EXPECT_EQ(s.counts[0], 10);
  EXPECT_EQ(tach.counter(0), 20);
  EXPECT_EQ(s.counts[1], 0);
  EXPECT_EQ(s.counts[2], 25);
  EXPECT_EQ(s.counts[3], 20);
  EXPECT_EQ(s.rw_on[3], 0);
  EXPECT_EQ(s.os_enable[3], 1);
  EXPECT_EQ(s.trip[3], 1);
  EXPECT_EQ(s.rw_on[0], 1);
  tach.set_fault(3, DeviceFault::intermittent(0.5));
  int lost = 0;
  for (int k = 0; k < 2000; ++k) {
    s = tach.sample(w, 0.256);
    if (s.counts[3] == 0 && tach.counter(3) != 0) {
      ++lost;
    }
  }
  EXPECT_NEAR(lost / 2000.0, 0.5, 0.05);
  sim::GroTachConfig bad;
  bad.polarity[0] = 2;
  EXPECT_THROW({ const sim::GroTach t(bad, Rng(1)); }, std::invalid_argument);
}

}  // namespace
