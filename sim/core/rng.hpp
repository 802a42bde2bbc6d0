// Deterministic random-number streams for the simulator (DESIGN.md §6: "Sensor noise comes from seeded
// streams, one per device"; §4: "The same seed, scenario and build reproduce the same bus log").
//
// Generator: xoshiro256** 1.0 (Blackman & Vigna, 2018), state seeded by SplitMix64. Nothing here uses the
// standard library's <random> engines or distributions, whose output is implementation-defined.
//
// Reproducibility:
//  - next_u64() and uniform() are pure 64-bit integer arithmetic: bit-identical on every platform and build.
//  - gaussian() uses the Marsaglia polar method (no sin/cos) and a natural logarithm written here with IEEE-754
//    +, -, *, / only, plus std::sqrt (correctly rounded by IEEE-754). It is therefore bit-identical on every
//    IEEE-754 build that does not contract a*b+c into FMA (GCC/Clang with -std=c++17 use -ffp-contract=off;
//    plain x86-64 has no FMA anyway).
//
// Streams: Rng::stream(seed, "mag") / Rng::stream(seed, index) derive an independent generator per device from
// the scenario seed. The derived 64-bit key goes through SplitMix64 into the 256-bit state, so distinct keys give
// statistically independent sequences; for provably disjoint sub-sequences of one stream use jump() (2^128 steps).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace sim {

/// SplitMix64 (Steele, Lea, Flood 2014; Vigna's public-domain reference). Advances `state` and returns the next
/// output. Seed 0 gives 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F, 0xF88BB8A8724C81EC.
std::uint64_t splitmix64_next(std::uint64_t& state);

/// Stafford "Mix13" finaliser used by SplitMix64 (a bijection on 64-bit words).
std::uint64_t mix64(std::uint64_t z);

/// 64-bit FNV-1a hash of a byte string (stable device-name -> key mapping).
std::uint64_t fnv1a64(std::string_view text);

/// Natural logarithm built from IEEE-754 basic operations only (bit-reproducible), |error| <= ~2 ulp.
/// Defined for finite x > 0; returns -inf for x == 0 and NaN for x < 0 or NaN.
double deterministic_log(double x);

/// xoshiro256** generator with uniform and Gaussian draws. Copyable (a copy continues the same sequence).
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  /// Seeds the 256-bit state with four SplitMix64 outputs started at `seed`.
  explicit Rng(std::uint64_t seed = 0);

  /// Generator with an explicit state (must not be all zero; an all-zero state is replaced by Rng(0)'s state).
  static Rng from_state(const State& state);

  /// Independent stream for a named device: key = mix64(seed ^ mix64(fnv1a64(name))).
  static Rng stream(std::uint64_t seed, std::string_view device_name);

  /// Independent stream for a numbered device: key = mix64(seed ^ mix64(index ^ 0xD1B54A32D192ED03)).
  /// (The constant separates the index domain from the name domain.)
  static Rng stream(std::uint64_t seed, std::uint64_t device_index);

  /// Next raw 64-bit output.
  std::uint64_t next_u64();

  /// Uniform double in [0, 1): (next_u64() >> 11) * 2^-53.
  double uniform();

  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi);

  /// Standard normal N(0, 1), Marsaglia polar method; the second value of each pair is cached.
  double gaussian();

  /// Normal N(mean, sigma^2).
  double gaussian(double mean, double sigma);

  /// Advances the state by 2^128 outputs (reference xoshiro256 jump polynomial); clears the Gaussian cache.
  void jump();

  /// Current state (for checkpointing); the cached Gaussian spare is not part of it.
  const State& state() const { return s_; }

 private:
  State s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace sim
