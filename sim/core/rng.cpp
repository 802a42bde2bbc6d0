// Deterministic RNG: SplitMix64 seeding, xoshiro256**, polar-method Gaussian. See rng.hpp.
#include "core/rng.hpp"

#include <cmath>
#include <limits>

// Bit-reproducibility of gaussian() across builds needs every a*b+c to be rounded twice, as written: forbid the
// compiler from contracting them into FMA (GCC contracts by default in C++ whenever the target has FMA, e.g.
// -march=native; Clang contracts within expressions). -ffast-math would still break it: do not use it here.
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace sim {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kIndexDomain = 0xD1B54A32D192ED03ULL;

inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += kGolden;
  return mix64(state);
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : text) {
    h ^= static_cast<std::uint64_t>(static_cast<unsigned char>(c));
    h *= 0x00000100000001B3ULL;
  }
  return h;
}

double deterministic_log(double x) {
  if (std::isnan(x) || x < 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!(x > 0.0)) {
    return -std::numeric_limits<double>::infinity();
  }
  if (std::isinf(x)) {
    return x;
  }
  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)); frexp and ldexp are exact.
  int e = 0;
  double m = std::frexp(x, &e);  // m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --e;
  }
  // log(m) = 2 atanh(s), s = (m-1)/(m+1), |s| <= 0.1716, s^2 <= 0.02944: the odd series to s^23 leaves a
  // truncation error below 1e-18 relative.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double p = 1.0 / 23.0;
  p = 1.0 / 21.0 + s2 * p;
  p = 1.0 / 19.0 + s2 * p;
  p = 1.0 / 17.0 + s2 * p;
  p = 1.0 / 15.0 + s2 * p;
  p = 1.0 / 13.0 + s2 * p;
  p = 1.0 / 11.0 + s2 * p;
  p = 1.0 / 9.0 + s2 * p;
  p = 1.0 / 7.0 + s2 * p;
  p = 1.0 / 5.0 + s2 * p;
  p = 1.0 / 3.0 + s2 * p;
  const double log_m = 2.0 * s + 2.0 * s * (s2 * p);
  // ln 2 split as in fdlibm: hi has trailing zero bits, so e * kLn2Hi is exact for |e| < 2^11.
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + log_m);
}

Rng::Rng(std::uint64_t seed) {
  std::uint64_t sm = seed;
  for (auto& w : s_) {
    w = splitmix64_next(sm);
  }
}

Rng Rng::from_state(const State& state) {
  Rng r(0);
  if ((state[0] | state[1] | state[2] | state[3]) != 0U) {
    r.s_ = state;
  }
  return r;
}

Rng Rng::stream(std::uint64_t seed, std::string_view device_name) {
  return Rng(mix64(seed ^ mix64(fnv1a64(device_name))));
}

Rng Rng::stream(std::uint64_t seed, std::uint64_t device_index) {
  return Rng(mix64(seed ^ mix64(device_index ^ kIndexDomain)));
}

std::uint64_t Rng::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(next_u64() >> 11) * kTwoPowMinus53;
}

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double Rng::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (!(s > 0.0 && s < 1.0));
  const double f = std::sqrt(-2.0 * deterministic_log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

double Rng::gaussian(double mean, double sigma) { return mean + sigma * gaussian(); }

void Rng::jump() {
  static constexpr std::uint64_t kJump[4] = {0x180EC6D33CFD0ABAULL, 0xD5A61266F0C9392CULL,
                                             0xA9582618E03FC9AAULL, 0x39ABDC4529B1661CULL};
  State acc{};
  for (const std::uint64_t word : kJump) {
    for (int b = 0; b < 64; ++b) {
      if ((word & (std::uint64_t{1} << b)) != 0U) {
        for (std::size_t i = 0; i < 4; ++i) {
          acc[i] ^= s_[i];
        }
      }
      (void)next_u64();
    }
  }
  s_ = acc;
  has_spare_ = false;
}

}  // namespace sim
