// Unit tests: sim/core/rng (SplitMix64 seeding, xoshiro256**, uniform and Gaussian draws, streams).
// Expected values come from published reference vectors, closed-form solutions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace {

using sim::Rng;

// ----------------------------------------------------------------------------------------------- RNG

TEST(SimRng, SplitMix64ReferenceVector) {
  // Vigna's splitmix64.c, seed 0.
  std::uint64_t s = 0;
  EXPECT_EQ(sim::splitmix64_next(s), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(sim::splitmix64_next(s), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(sim::splitmix64_next(s), 0x06C45D188009454FULL);
  EXPECT_EQ(sim::splitmix64_next(s), 0xF88BB8A8724C81ECULL);
}

TEST(SimRng, SeedingUsesSplitMix64) {
  const Rng r(0);
  const Rng::State expected = {0xE220A8397B1DCDAFULL, 0x6E789E6AA1B965F4ULL, 0x06C45D188009454FULL,
                               0xF88BB8A8724C81ECULL};
  EXPECT_EQ(r.state(), expected);
}

TEST(SimRng, Xoshiro256StarStarHandComputed) {
  // State {1,2,3,4}, by hand: out0 = rotl(2*5,7)*9 = 1280*9 = 11520; after one update s1 = 0 -> out1 = 0;
  // after two updates s1 = 262149 -> out2 = rotl(262149*5,7)*9 = 1310745*128*9 = 1509978240.
  Rng r = Rng::from_state({1, 2, 3, 4});
  EXPECT_EQ(r.next_u64(), 11520ULL);
  EXPECT_EQ(r.next_u64(), 0ULL);
  EXPECT_EQ(r.next_u64(), 1509978240ULL);
}

TEST(SimRng, UniformIsTop53BitsScaled) {
  // First output of state {1,2,3,4} is 11520 -> (11520 >> 11) * 2^-53 = 5 * 2^-53.
  Rng r = Rng::from_state({1, 2, 3, 4});
  EXPECT_EQ(r.uniform(), 5.0 / 9007199254740992.0);
}

TEST(SimRng, SameSeedSameSequence) {
  Rng a(123456789);
  Rng b(123456789);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.next_u64(), b.next_u64());
  }
  Rng ga = Rng::stream(42, "mag");
  Rng gb = Rng::stream(42, "mag");
  for (int i = 0; i < 1001; ++i) {  // odd count: exercises the cached spare
    ASSERT_EQ(ga.gaussian(), gb.gaussian());  // bit-identical
  }
  Rng ia = Rng::stream(42, std::uint64_t{3});
  Rng ib = Rng::stream(42, std::uint64_t{3});
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(ia.next_u64(), ib.next_u64());
  }
}

TEST(SimRng, CopyContinuesSequence) {
  Rng a(7);
  (void)a.gaussian();  // leaves a cached spare
  Rng b = a;
  for (int i = 0; i < 11; ++i) {
    ASSERT_EQ(a.gaussian(), b.gaussian());
  }
}

double correlation(Rng a, Rng b, int n) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int i = 0; i < n; ++i) {
    const double x = a.uniform();
    const double y = b.uniform();
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
  }
  const double dn = n;
  const double cov = sab / dn - (sa / dn) * (sb / dn);
  return cov / std::sqrt((saa / dn - (sa / dn) * (sa / dn)) * (sbb / dn - (sb / dn) * (sb / dn)));
}

TEST(SimRng, StreamsAreDistinctAndUncorrelated) {
  constexpr int kN = 100000;
  const double bound = 5.0 / std::sqrt(static_cast<double>(kN));  // 5 sigma of a sample correlation
  const std::vector<Rng> streams = {Rng::stream(42, "mag"),        Rng::stream(42, "css"),
                                    Rng::stream(43, "mag"),        Rng::stream(42, std::uint64_t{0}),
                                    Rng::stream(42, std::uint64_t{1}), Rng(42)};
  for (std::size_t i = 0; i < streams.size(); ++i) {
    for (std::size_t j = i + 1; j < streams.size(); ++j) {
      Rng a = streams[i];
      Rng b = streams[j];
      int equal = 0;
      for (int k = 0; k < 64; ++k) {
        equal += (a.next_u64() == b.next_u64()) ? 1 : 0;
      }
      EXPECT_EQ(equal, 0) << i << "," << j;
      EXPECT_LT(std::abs(correlation(streams[i], streams[j], kN)), bound) << i << "," << j;
    }
  }
  // Lagged correlation inside one stream is also negligible.
  Rng s = Rng::stream(42, "fss");
  Rng lag = s;
  (void)lag.next_u64();
  EXPECT_LT(std::abs(correlation(s, lag, kN)), bound);
}

TEST(SimRng, JumpGivesDisjointDeterministicStream) {
  Rng a(99);
  Rng b = a;
  b.jump();
  Rng c(99);
  c.jump();
  EXPECT_NE(a.state(), b.state());
  EXPECT_EQ(b.state(), c.state());
  EXPECT_LT(std::abs(correlation(a, b, 100000)), 5.0 / std::sqrt(100000.0));
}

TEST(SimRng, UniformMoments) {
  Rng r = Rng::stream(2024, "uniform");
  constexpr int kN = 200000;
  double s = 0, ss = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
    ss += u * u;
  }
  const double mean = s / kN;
  const double var = ss / kN - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / kN));
  // Var of the sample variance of U(0,1): (mu4 - sigma^4)/N = (1/80 - 1/144)/N.
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / kN));
}

TEST(SimRng, GaussianMomentsWithinStatisticalBounds) {
  Rng r = Rng::stream(31337, "gauss");
  constexpr int kN = 200000;
  double s1 = 0, s2 = 0, s4 = 0;
  int inside1 = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = r.gaussian();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    inside1 += (std::abs(x) < 1.0) ? 1 : 0;
  }
  const double n = kN;
  const double mean = s1 / n;
  const double var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));                // sd(mean) = 1/sqrt(N)
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));           // sd(var) = sqrt(2/N)
  EXPECT_NEAR(s4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));       // E x^8 = 105 -> sd(m4) = sqrt((105-9)/N)
  const double p1 = 0.6826894921370859;                      // P(|x| < 1) = erf(1/sqrt 2)
  EXPECT_NEAR(inside1 / n, p1, 5.0 * std::sqrt(p1 * (1 - p1) / n));
  // Scaled form.
  Rng r2 = Rng::stream(31337, "gauss");
  Rng r3 = Rng::stream(31337, "gauss");
  EXPECT_EQ(r2.gaussian(3.0, 0.5), 3.0 + 0.5 * r3.gaussian());
}

TEST(SimRng, DeterministicLogAccuracy) {
  EXPECT_EQ(sim::deterministic_log(1.0), 0.0);
  EXPECT_NEAR(sim::deterministic_log(2.0), 0.69314718055994530942, 2e-16);
  EXPECT_NEAR(sim::deterministic_log(0.5), -0.69314718055994530942, 2e-16);
  EXPECT_NEAR(sim::deterministic_log(10.0), 2.30258509299404568402, 5e-16);
  EXPECT_NEAR(sim::deterministic_log(std::exp(1.0)), 1.0, 3e-16);
  EXPECT_TRUE(std::isinf(sim::deterministic_log(0.0)));
  EXPECT_TRUE(std::isnan(sim::deterministic_log(-1.0)));
  Rng r(5);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::ldexp(0.5 + r.uniform(), static_cast<int>(r.next_u64() % 200) - 100);
    const double ref = std::log(x);
    ASSERT_NEAR(sim::deterministic_log(x), ref, 4e-16 * std::max(1.0, std::abs(ref))) << x;
  }
}

}  // namespace
