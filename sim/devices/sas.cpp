// Solar aspect system device model. See sas.hpp.
#include "devices/sas.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

std::int8_t angle_count(double angle_rad, double lsb_deg) {
  const double c = std::round(angle_rad * kRadToDeg / lsb_deg);
  if (std::isnan(c)) {
    return kSasNoSolution;
  }
  return static_cast<std::int8_t>(std::clamp(c, -127.0, 127.0));
}

}  // namespace

SolarAspectSystem::SolarAspectSystem(const SasConfig& config) : config_(config) {
  if (!(config.lsb_deg > 0.0) || !(config.fov_half_rad > 0.0) || !(config.noise_sigma_rad >= 0.0)) {
    throw std::invalid_argument("SolarAspectSystem: LSB and FOV must be positive, sigma >= 0");
  }
  if (config.delivery_delay_us % kSasSamplePeriodUs != 0 ||
      config.delivery_delay_us < static_cast<std::uint64_t>(kSasPairs - 1) * kSasSamplePeriodUs) {
    throw std::invalid_argument("SolarAspectSystem: delivery delay must be a multiple of 125 ms and >= 875 ms");
  }
}

std::array<std::int8_t, 2> SolarAspectSystem::sample_pair(const Eigen::Vector3d& S_b, double sunlit, double n_x,
                                                          double n_y) const {
  const Eigen::Vector3d s = config_.body_to_sensor * S_b;
  if (!(sunlit >= config_.min_sunlit) || !(s.z() > 0.0)) {
    return {kSasNoSolution, kSasNoSolution};
  }
  const double ax = std::atan2(s.x(), s.z());
  const double ay = std::atan2(s.y(), s.z());
  if (!(std::abs(ax) <= config_.fov_half_rad) || !(std::abs(ay) <= config_.fov_half_rad)) {
    return {kSasNoSolution, kSasNoSolution};
  }
  const double sigma = config_.noise_sigma_rad;
  return {angle_count(ax + sigma * n_x, config_.lsb_deg), angle_count(ay + sigma * n_y, config_.lsb_deg)};
}

void SolarAspectSystem::finish_current() {
  InFlight f;
  f.packet = current_;
  // Due time in simulation microseconds; a packet whose T0 precedes t = 0 (epoch not on a second) is due earlier.
  const std::int64_t due = current_.t0_us + static_cast<std::int64_t>(config_.delivery_delay_us);
  f.due_us = due > 0 ? static_cast<std::uint64_t>(due) : 0U;
  pending_.push_back(f);
  has_current_ = false;
}

std::optional<SasPacket> SolarAspectSystem::tick(std::uint64_t t_us, const Eigen::Vector3d& S_b, double sunlit,
                                                 Rng& rng) {
  if (t_us % kSasSamplePeriodUs != 0 || (started_ && t_us <= last_t_us_)) {
    throw std::invalid_argument("SolarAspectSystem::tick: t_us must be on the 125 ms grid and increasing");
  }
  started_ = true;
  last_t_us_ = t_us;

  const std::uint64_t k = t_us / kSasSamplePeriodUs;                 // simulation tick
  const std::uint64_t sc_ticks = config_.time_epoch_ticks + k;       // SC_time, 1/8-s ticks
  const std::uint64_t slot = sc_ticks % static_cast<std::uint64_t>(kSasPairs);                 // pair index i - 1
  const std::uint64_t t0_ticks = sc_ticks - slot;

  if (has_current_ && current_t0_ticks_ != t0_ticks) {
    finish_current();  // ticks were skipped past the end of that second
  }
  if (!has_current_) {
    current_ = SasPacket{};
    current_.x.fill(kSasNoSolution);
    current_.y.fill(kSasNoSolution);
    current_.time_ticks = static_cast<std::uint32_t>(t0_ticks);
    current_.t0_us = static_cast<std::int64_t>(t_us) - static_cast<std::int64_t>(slot * kSasSamplePeriodUs);
    current_t0_ticks_ = t0_ticks;
    has_current_ = true;
  }

  const double nx = rng.gaussian();
  const double ny = rng.gaussian();
  const std::array<std::int8_t, 2> xy = sample_pair(S_b, sunlit, nx, ny);
  current_.x[slot] = xy[0];
  current_.y[slot] = xy[1];
  if (slot == static_cast<std::uint64_t>(kSasPairs - 1)) {
    finish_current();
  }

  if (!pending_.empty() && pending_.front().due_us <= t_us) {
    SasPacket p = pending_.front().packet;
    pending_.pop_front();
    p.counter = delivered_++;
    return p;
  }
  return std::nullopt;
}

}  // namespace sim
