// GRO fine Sun sensor device model. See gro_fss.hpp.
#include "devices/gro_fss.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

// The device's count limit times the DBC factor is the DBC field's stated range (gro.dbc [min|max], printed to ~9
// digits): the register and the interface contract agree.
constexpr bool dbc_range_matches(double limit_physical, double dbc_bound) {
  const double d = limit_physical - dbc_bound, tol = 1e-8 * (dbc_bound < 0 ? -dbc_bound : dbc_bound);
  return d <= tol && -d <= tol;
}
static_assert(dbc_range_matches(kGroFssTanOffset + kGroFssMaxCount * kGroFssTanLsb, GRO_ICD_FSS_FSS_H1_ALPHA_MAX),
              "FSS: counts 0..16383 = the DBC range");

}  // namespace

Eigen::Matrix3d gro_fss_mounting(int head) {
  Eigen::Matrix3d m;
  if (head == 0) {
    // App. A.9.1: Z_F1 in the X_B-Z_B plane 60 deg from +X_B, 30 deg from +Z_B; X_F1 = +Y_B; Y_F1 = Z x X.
    const double c60 = 0.5;
    const double s60 = std::sqrt(3.0) / 2.0;
    m << 0.0, 1.0, 0.0, -s60, 0.0, c60, c60, 0.0, s60;
  } else if (head == 1) {
    // App. A.9.2: Z_F2 in the X_B-Z_B plane 2 deg from +X_B toward -Z_B; X_F2 = +Y_B; Y_F2 = Z x X.
    const double a = 2.0 * 3.14159265358979323846 / 180.0;
    const double c = std::cos(a);
    const double s = std::sin(a);
    m << 0.0, 1.0, 0.0, s, 0.0, c, c, 0.0, -s;
  } else {
    throw std::out_of_range("gro_fss_mounting: head must be 0 or 1");
  }
  return m;
}

bool gro_in_earth_shadow(const Eigen::Vector3d& sun_unit, const Eigen::Vector3d& earth_unit, double R_m,
                         double Re_m) {
  if (!(R_m > Re_m) || !(Re_m > 0.0)) {
    throw std::invalid_argument("gro_in_earth_shadow: need R > Re > 0");
  }
  const double cos_c = std::sqrt(R_m * R_m - Re_m * Re_m) / R_m;
  return sun_unit.dot(earth_unit) >= cos_c;
}

std::uint16_t gro_fss_tan_count(double tan_angle, double offset, double lsb, int max_count) {
  const double c = std::round((tan_angle - offset) / lsb);
  if (std::isnan(c)) {
    return 0;
  }
  return static_cast<std::uint16_t>(std::clamp(c, 0.0, static_cast<double>(max_count)));
}

GroFssConfig::GroFssConfig() {
  for (int h = 0; h < kGroFssHeads; ++h) {
    heads[static_cast<std::size_t>(h)].body_to_head = gro_fss_mounting(h);
  }
}

GroFss::GroFss(const GroFssConfig& config, Rng rng) : config_(config), rng_(rng), power_(config.initial_power) {
  if (!(config.tan_lsb > 0.0) || config.max_count <= 0 || config.max_count > 65535) {
    throw std::invalid_argument("GroFss: tan LSB must be positive and max count in 1..65535");
  }
  for (const auto& h : config.heads) {
    if (!(h.noise_sigma_alpha_rad >= 0.0) || !(h.noise_sigma_beta_rad >= 0.0) || !(h.half_fov_alpha_rad > 0.0) ||
        !(h.half_fov_beta_rad > 0.0)) {
      throw std::invalid_argument("GroFss: sigmas must be >= 0 and half-FOVs positive");
    }
  }
}

void GroFss::set_fault(int head, const DeviceFault& fault) {
  if (head < 0 || head >= kGroFssHeads) {
    throw std::out_of_range("GroFss: head index out of range");
  }
  check_fault(fault, "GroFss");
  fault_[static_cast<std::size_t>(head)] = fault;
}

const DeviceFault& GroFss::fault(int head) const {
  if (head < 0 || head >= kGroFssHeads) {
    throw std::out_of_range("GroFss: head index out of range");
  }
  return fault_[static_cast<std::size_t>(head)];
}

GroFssSample GroFss::sample(const Eigen::Vector3d& sun_b, bool shadow) {
  GroFssSample s;
  s.on = power_ ? 1U : 0U;
  const double norm = sun_b.norm();
  const bool have_sun = norm > 0.0 && std::isfinite(norm);
  for (int h = 0; h < kGroFssHeads; ++h) {
    const auto i = static_cast<std::size_t>(h);
    const GroFssHeadConfig& hc = config_.heads[i];
    // Fixed draw order and count, whatever the state.
    const double z_a = rng_.gaussian();
    const double z_b = rng_.gaussian();
    const double z_fa = rng_.gaussian();
    const double z_fb = rng_.gaussian();
    const double u_f = rng_.uniform();

    GroFssHeadSample hs;
    bool front = false;
    if (have_sun) {
      const Eigen::Vector3d ss = hc.body_to_head * (sun_b / norm);
      front = ss.z() > 0.0;
      double alpha = std::atan2(ss.x(), ss.z()) + hc.noise_mean_alpha_rad + hc.noise_sigma_alpha_rad * z_a;
      double beta = std::atan2(ss.y(), ss.z()) + hc.noise_mean_beta_rad + hc.noise_sigma_beta_rad * z_b;
      alpha = fault_perturb(fault_[i], alpha, z_fa);
      beta = fault_perturb(fault_[i], beta, z_fb);
      hs.alpha_rad = alpha;
      hs.beta_rad = beta;
      hs.in_fov = front && std::fabs(alpha) <= hc.half_fov_alpha_rad && std::fabs(beta) <= hc.half_fov_beta_rad;
    }
    if (power_ && !shadow && hs.in_fov) {
      hs.present = 1U;
      hs.alpha_counts = gro_fss_tan_count(std::tan(hs.alpha_rad), config_.tan_offset, config_.tan_lsb,
                                          config_.max_count);
      hs.beta_counts =
          gro_fss_tan_count(std::tan(hs.beta_rad), config_.tan_offset, config_.tan_lsb, config_.max_count);
    }
    switch (fault_output(fault_[i], u_f)) {
      case FaultOutput::kLive:
        break;
      case FaultOutput::kFrozen:
        hs.alpha_counts = reported_[i].alpha_counts;
        hs.beta_counts = reported_[i].beta_counts;
        hs.present = reported_[i].present;
        break;
      case FaultOutput::kZero:
        hs.alpha_counts = 0;
        hs.beta_counts = 0;
        hs.present = 0;
        break;
    }
    reported_[i] = hs;
    s.heads[i] = hs;
  }
  return s;
}

}  // namespace sim
