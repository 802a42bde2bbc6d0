// GRO IRU device model. See gro_iru.hpp.
#include "devices/gro_iru.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gro_icd_scales.h"

// The pulse counters wrap modulo 2^16 through std::uint16_t: the width of gro.dbc IRU_CH1..6.
static_assert(GRO_ICD_IRU_A_IRU_CH1_BITS == 16 && GRO_ICD_IRU_A_IRU_CH4_BITS == 16 &&
                  GRO_ICD_IRU_B_IRU_CH5_BITS == 16 && GRO_ICD_IRU_B_IRU_CH6_BITS == 16,
              "IRU_CHn are 16-bit counters");

namespace sim {

namespace {

constexpr double kCountGuard = 1e-9;  // counts; see the header

void check_index(int i, int n, const char* what) {
  if (i < 0 || i >= n) {
    throw std::out_of_range(std::string("GroIru: ") + what + " index out of range");
  }
}

}  // namespace

GroIruConfig::GroIruConfig() {
  input_axis_b = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
}

void draw_gro_iru_unit_errors(GroIruConfig& cfg, Rng& rng) {
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    cfg.bias_high_rad_s[u] = kGroIruHighBiasSigmaRadS * rng.gaussian();
    cfg.bias_low_rad_s[u] = kGroIruLowBiasSigmaRadS * rng.gaussian();
    cfg.scale_error_high[u] = kGroIruHighScaleSigma * rng.gaussian();
    cfg.scale_error_low[u] = kGroIruLowScaleSigma * rng.gaussian();
  }
}

GroIru::GroIru(const GroIruConfig& config, Rng rng) : config_(config), rng_(rng) {
  if (!(config.high_lsb_rad > 0.0) || !(config.low_lsb_rad > 0.0) || !(config.high_range_rad_s > 0.0) ||
      !(config.low_range_rad_s > 0.0) || !(config.angle_noise_rad_sqrt_s >= 0.0) ||
      !(config.rate_random_walk_rad_s15 >= 0.0)) {
    throw std::invalid_argument("GroIru: LSBs and ranges must be positive, sigmas >= 0");
  }
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const double n = config.input_axis_b[u].norm();
    if (!(n > 0.0) || !std::isfinite(n)) {
      throw std::invalid_argument("GroIru: input axis must be a finite non-zero vector");
    }
    config_.input_axis_b[u] = config.input_axis_b[u] / n;
    counter_[u] = config.initial_counts[u];
    reported_[u] = config.initial_counts[u];
    walk_[u] = config.initial_rate_walk_rad_s[u];
  }
  low_ = config.initial_low_range;
  power_ = config.initial_power;
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (!power_[static_cast<std::size_t>(kGroIruChannelGyro[u])]) {
      counter_[u] = 0;
      reported_[u] = 0;
    }
  }
}

double GroIru::lsb(int gyro) const {
  return low_[static_cast<std::size_t>(gyro)] ? config_.low_lsb_rad : config_.high_lsb_rad;
}

double GroIru::range(int gyro) const {
  return low_[static_cast<std::size_t>(gyro)] ? config_.low_range_rad_s : config_.high_range_rad_s;
}

void GroIru::set_low_range(int gyro, bool low) {
  check_index(gyro, kGroIruGyros, "gyro");
  const auto g = static_cast<std::size_t>(gyro);
  if (low_[g] == low) {
    return;
  }
  const double old_lsb = lsb(gyro);
  low_[g] = low;
  const double ratio = old_lsb / lsb(gyro);
  for (int j = 0; j < kGroIruChannels; ++j) {
    if (kGroIruChannelGyro[static_cast<std::size_t>(j)] == gyro) {
      carry_[static_cast<std::size_t>(j)] *= ratio;  // the uncounted angle, in the new LSB
    }
  }
}

bool GroIru::low_range(int gyro) const {
  check_index(gyro, kGroIruGyros, "gyro");
  return low_[static_cast<std::size_t>(gyro)];
}

void GroIru::set_power(int gyro, bool on) {
  check_index(gyro, kGroIruGyros, "gyro");
  const auto g = static_cast<std::size_t>(gyro);
  if (power_[g] == on) {
    return;
  }
  power_[g] = on;
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (kGroIruChannelGyro[u] == gyro) {
      counter_[u] = 0;  // power-on reset of the pulse counter
      carry_[u] = 0.0;
    }
  }
}

bool GroIru::power(int gyro) const {
  check_index(gyro, kGroIruGyros, "gyro");
  return power_[static_cast<std::size_t>(gyro)];
}

void GroIru::set_fault(int channel, const DeviceFault& fault) {
  check_index(channel, kGroIruChannels, "channel");
  check_fault(fault, "GroIru");
  fault_[static_cast<std::size_t>(channel)] = fault;
}

const DeviceFault& GroIru::fault(int channel) const {
  check_index(channel, kGroIruChannels, "channel");
  return fault_[static_cast<std::size_t>(channel)];
}

std::uint16_t GroIru::counter(int channel) const {
  check_index(channel, kGroIruChannels, "channel");
  return counter_[static_cast<std::size_t>(channel)];
}

double GroIru::rate_random_walk(int channel) const {
  check_index(channel, kGroIruChannels, "channel");
  return walk_[static_cast<std::size_t>(channel)];
}

GroIruSample GroIru::sample(const Eigen::Vector3d& omega_b, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("GroIru::sample: dt must be positive and finite");
  }
  return sample_increment(omega_b * dt, dt);
}

GroIruSample GroIru::sample_increment(const Eigen::Vector3d& dtheta_b, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("GroIru::sample_increment: dt must be positive and finite");
  }
  std::array<double, kGroIruChannels> dtheta{};
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    dtheta[u] = config_.input_axis_b[u].dot(dtheta_b);
  }
  return step(dtheta, dt);
}

GroIruSample GroIru::step(const std::array<double, kGroIruChannels>& dtheta_true, double dt) {
  GroIruSample s;
  const double sqrt_dt = std::sqrt(dt);
  for (int j = 0; j < kGroIruChannels; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const int gyro = kGroIruChannelGyro[u];
    const auto g = static_cast<std::size_t>(gyro);
    // Fixed draw order and count, whatever the state.
    const double z_v = rng_.gaussian();
    const double z_u = rng_.gaussian();
    const double z_f = rng_.gaussian();
    const double u_f = rng_.uniform();

    const double walk_next = walk_[u] + config_.rate_random_walk_rad_s15 * sqrt_dt * z_u;
    const bool low = low_[g];
    const double range_bias = low ? config_.bias_low_rad_s[u] : config_.bias_high_rad_s[u];
    const double scale = 1.0 + (low ? config_.scale_error_low[u] : config_.scale_error_high[u]);
    const double bias = range_bias + 0.5 * (walk_[u] + walk_next);
    walk_[u] = walk_next;
    s.rate_bias_rad_s[u] = bias;

    std::uint16_t live = 0;
    if (power_[g]) {
      double m = scale * (dtheta_true[u] / dt) + bias;
      m = fault_perturb(fault_[u], m, z_f);
      const double lim = range(gyro);
      m = std::clamp(m, -lim, lim);  // NaN passes through
      const double dtheta = m * dt + config_.angle_noise_rad_sqrt_s * sqrt_dt * z_v;
      s.delta_theta_rad[u] = dtheta;
      const double x = carry_[u] + dtheta / lsb(gyro);
      if (std::isfinite(x) && std::fabs(x) < 1e15) {
        const double n = std::floor(x + kCountGuard);
        carry_[u] = x - n;
        // Modulo 2^16: unsigned arithmetic wraps (well defined for negative n too).
        const auto step_counts = static_cast<std::uint64_t>(static_cast<std::int64_t>(n));
        counter_[u] = static_cast<std::uint16_t>(static_cast<std::uint64_t>(counter_[u]) + step_counts);
      }
      live = counter_[u];
    }

    std::uint16_t out = live;
    switch (fault_output(fault_[u], u_f)) {
      case FaultOutput::kLive:
        break;
      case FaultOutput::kFrozen:
        out = reported_[u];
        break;
      case FaultOutput::kZero:
        out = 0;
        break;
    }
    reported_[u] = out;
    s.counts[u] = out;
  }
  bool all_on = true;
  for (int k = 0; k < kGroIruGyros; ++k) {
    const auto g = static_cast<std::size_t>(k);
    s.low_range[g] = low_[g] ? 1U : 0U;
    s.power[g] = power_[g] ? 1U : 0U;
    all_on = all_on && power_[g];
  }
  s.valid = all_on ? 1U : 0U;
  s.temperature_degC = config_.temperature_degC;
  return s;
}

}  // namespace sim
