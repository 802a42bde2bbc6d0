// GRO coarse Sun sensor device model. See gro_css.hpp.
#include "devices/gro_css.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void check_cell(int cell) {
  if (cell < 0 || cell >= kGroCssCells) {
    throw std::out_of_range("GroCss: cell index out of range");
  }
}

}  // namespace

Eigen::Vector3d gro_css_normal(double array_angle_rad, double azimuth_B_rad, double dA_rad, double dE_rad) {
  const double ca = std::cos(array_angle_rad);
  const double sa = std::sin(array_angle_rad);
  const double cb = std::cos(azimuth_B_rad);
  const double sb = std::sin(azimuth_B_rad);
  const Eigen::Vector3d c(-ca * dE_rad + sa * sb + sa * cb * dA_rad, cb - sb * dA_rad,
                          sa * dE_rad + ca * sb + ca * cb * dA_rad);
  return c.normalized();
}

GroCssConfig::GroCssConfig() { azimuth_B_rad = {-45.0 * kDeg, 45.0 * kDeg, 135.0 * kDeg, 225.0 * kDeg}; }

void draw_gro_css_unit_errors(GroCssConfig& cfg, Rng& rng) {
  for (auto& e : cfg.scale_factor_error) {
    e = rng.uniform(-kGroCssScaleHalfSpread, kGroCssScaleHalfSpread);
  }
}

GroCss::GroCss(const GroCssConfig& config, Rng rng) : config_(config), rng_(rng), enabled_(config.initial_enabled) {
  if (!(config.counts_at_normal > 0.0) || config.max_count <= 0 || config.max_count > kGroCssMaxCount) {
    throw std::invalid_argument("GroCss: K_c must be positive and max count in 1..4095 (the 12-bit CSSn_COUNT)");
  }
  for (const double s : config.noise_sigma_rad) {
    if (!(s >= 0.0)) {
      throw std::invalid_argument("GroCss: noise sigma must be >= 0");
    }
  }
}

void GroCss::set_enabled(int cell, bool on) {
  check_cell(cell);
  enabled_[static_cast<std::size_t>(cell)] = on;
}

bool GroCss::enabled(int cell) const {
  check_cell(cell);
  return enabled_[static_cast<std::size_t>(cell)];
}

void GroCss::set_fault(int cell, const DeviceFault& fault) {
  check_cell(cell);
  check_fault(fault, "GroCss");
  fault_[static_cast<std::size_t>(cell)] = fault;
}

const DeviceFault& GroCss::fault(int cell) const {
  check_cell(cell);
  return fault_[static_cast<std::size_t>(cell)];
}

GroCssSample GroCss::sample(const Eigen::Vector3d& sun_b, bool shadow, double array_angle_rad) {
  return sample(sun_b, shadow, std::array<double, 2>{{array_angle_rad, array_angle_rad}});
}

GroCssSample GroCss::sample(const Eigen::Vector3d& sun_b, bool shadow, const std::array<double, 2>& array_angle_rad) {
  GroCssSample s;
  const double norm = sun_b.norm();
  const bool have_sun = norm > 0.0 && std::isfinite(norm);
  for (int c = 0; c < kGroCssCells; ++c) {
    const auto i = static_cast<std::size_t>(c);
    // Fixed draw order and count, whatever the state.
    const double z_n = rng_.gaussian();
    const double z_f = rng_.gaussian();
    const double u_f = rng_.uniform();

    const double a = array_angle_rad[c < 2 ? 0 : 1];
    const Eigen::Vector3d n =
        gro_css_normal(a, config_.azimuth_B_rad[i], config_.misalign_updown_rad[i], config_.misalign_lateral_rad[i]);
    s.normal_b[i] = n;
    std::uint16_t live = 0;
    if (have_sun) {
      const double cos_t = std::clamp(n.dot(sun_b / norm), -1.0, 1.0);
      const double theta = std::acos(cos_t) + config_.noise_mean_rad[i] + config_.noise_sigma_rad[i] * z_n;
      s.incidence_rad[i] = theta;
      double x = config_.counts_at_normal * (1.0 + config_.scale_factor_error[i]) * std::max(0.0, std::cos(theta));
      x = fault_perturb(fault_[i], x, z_f);
      if (enabled_[i] && !shadow) {
        const double r = std::round(x);
        live = std::isnan(r) ? 0 : static_cast<std::uint16_t>(std::clamp(r, 0.0, double(config_.max_count)));
      }
    }
    std::uint16_t out = live;
    switch (fault_output(fault_[i], u_f)) {
      case FaultOutput::kLive:
        break;
      case FaultOutput::kFrozen:
        out = reported_[i];
        break;
      case FaultOutput::kZero:
        out = 0;
        break;
    }
    reported_[i] = out;
    s.counts[i] = out;
    s.on[i] = enabled_[i] ? 1U : 0U;
  }
  return s;
}

}  // namespace sim
