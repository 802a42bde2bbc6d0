// Unit tests: sim/devices/sas (HESSI solar aspect system). Expected values come from closed forms written out
// here (1/128-deg SAS counts, Gaussian tail probabilities) -- never from running the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "devices/sas.hpp"
#include "sim/devices/sun_sensor_testutil.hpp"

namespace {

using sun_sensor_testutil::sun_from_angles_deg;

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
