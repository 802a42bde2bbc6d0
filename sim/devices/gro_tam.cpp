// GRO three-axis magnetometer device model. See gro_tam.hpp.
#include "devices/gro_tam.hpp"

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
static_assert(dbc_range_matches(-kGroTamMaxCount * kGroTamLsbT, GRO_ICD_TAM1_TAM1_X_MAX) &&
                  dbc_range_matches(kGroTamMaxCount * kGroTamLsbT, GRO_ICD_TAM1_TAM1_X_MIN),
              "TAM: +-4095 counts of CMS = the DBC range");

void check_unit(int unit) {
  if (unit < 0 || unit >= kGroTams) {
    throw std::out_of_range("GroTam: unit index out of range");
  }
}

void check_axis(int axis) {
  if (axis < 0 || axis >= 3) {
    throw std::out_of_range("GroTam: axis index out of range");
  }
}

}  // namespace

Eigen::Matrix3d gro_tam_kb_table() {
  Eigen::Matrix3d kb;
  kb << -5.662e-5, -4.426e-6, -3.901e-6,  //
      0.0, 1.923e-5, -1.835e-5,           //
      1.656e-5, 2.184e-5, 2.083e-5;
  return kb;
}

Eigen::Matrix3d gro_tam_coupling_from_kb(const Eigen::Matrix3d& kb_gauss_per_count, double xtde_counts_per_Am2) {
  return -1e-4 * xtde_counts_per_Am2 * kb_gauss_per_count;
}

Eigen::Vector3d gro_torquer_bar_field(const Eigen::Vector3d& r_m, const Eigen::Vector3d& d_m, double K,
                                      double dipole_Am2) {
  const double d = d_m.norm();
  if (!(d > 0.0)) {
    throw std::invalid_argument("gro_torquer_bar_field: pole separation must be non-zero");
  }
  const Eigen::Vector3d a = r_m - 0.5 * d_m;  // from the + pole to the magnetometer
  const Eigen::Vector3d b = r_m + 0.5 * d_m;  // from the - pole to the magnetometer
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) {
    throw std::invalid_argument("gro_torquer_bar_field: magnetometer on a pole");
  }
  return 1e-7 * (K / d) * (a / (na * na * na) - b / (nb * nb * nb)) * dipole_Am2;
}

Eigen::Matrix3d gro_torquer_coupling(const std::array<Eigen::Vector3d, 3>& r_m,
                                     const std::array<Eigen::Vector3d, 3>& d_m, const std::array<double, 3>& K) {
  Eigen::Matrix3d c;
  for (int i = 0; i < 3; ++i) {
    const auto u = static_cast<std::size_t>(i);
    c.col(i) = gro_torquer_bar_field(r_m[u], d_m[u], K[u], 1.0);
  }
  return c;
}

Eigen::Matrix3d gro_tam_misalignment(double phi_rad, double theta_rad, double psi_rad) {
  const double c1 = std::cos(phi_rad);
  const double s1 = std::sin(phi_rad);
  const double c2 = std::cos(theta_rad);
  const double s2 = std::sin(theta_rad);
  const double c3 = std::cos(psi_rad);
  const double s3 = std::sin(psi_rad);
  Eigen::Matrix3d r1;
  r1 << 1.0, 0.0, 0.0, 0.0, c1, s1, 0.0, -s1, c1;
  Eigen::Matrix3d r2;
  r2 << c2, 0.0, -s2, 0.0, 1.0, 0.0, s2, 0.0, c2;
  Eigen::Matrix3d r3;
  r3 << c3, s3, 0.0, -s3, c3, 0.0, 0.0, 0.0, 1.0;
  return r3 * r2 * r1;
}

GroTamUnitConfig::GroTamUnitConfig() : coupling_T_per_Am2(gro_tam_coupling_from_kb(gro_tam_kb_table())) {}

GroTam::GroTam(const GroTamConfig& config, Rng rng) : config_(config), rng_(rng) {
  if (!(config.lsb_T != 0.0) || !std::isfinite(config.lsb_T) || config.max_count <= 0 ||
      config.max_count > kGroTamFieldMaxCount) {
    throw std::invalid_argument("GroTam: LSB must be non-zero and max count in 1..32767 (the TAMn field)");
  }
  for (int t = 0; t < kGroTams; ++t) {
    const auto u = static_cast<std::size_t>(t);
    if (!(config.units[u].noise_sigma_T >= 0.0)) {
      throw std::invalid_argument("GroTam: noise sigma must be >= 0");
    }
    power_[u] = config.units[u].initial_power;
  }
}

void GroTam::set_power(int unit, bool on) {
  check_unit(unit);
  power_[static_cast<std::size_t>(unit)] = on;
}

bool GroTam::power(int unit) const {
  check_unit(unit);
  return power_[static_cast<std::size_t>(unit)];
}

void GroTam::set_fault(int unit, int axis, const DeviceFault& fault) {
  check_unit(unit);
  check_axis(axis);
  check_fault(fault, "GroTam");
  fault_[static_cast<std::size_t>(unit)][static_cast<std::size_t>(axis)] = fault;
}

const DeviceFault& GroTam::fault(int unit, int axis) const {
  check_unit(unit);
  check_axis(axis);
  return fault_[static_cast<std::size_t>(unit)][static_cast<std::size_t>(axis)];
}

GroTamSample GroTam::sample(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& dipole_Am2) {
  GroTamSample s;
  const double lim = static_cast<double>(config_.max_count);
  for (int t = 0; t < kGroTams; ++t) {
    const auto ut = static_cast<std::size_t>(t);
    const GroTamUnitConfig& uc = config_.units[ut];
    GroTamUnitSample& us = s.units[ut];
    const Eigen::Vector3d h0 = uc.body_to_tam * (B_b_T + uc.coupling_T_per_Am2 * dipole_Am2) + uc.bias_T;
    us.on = power_[ut] ? 1U : 0U;
    for (int j = 0; j < 3; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      // Fixed draw order and count, whatever the state.
      const double z_n = rng_.gaussian();
      const double z_f = rng_.gaussian();
      const double u_f = rng_.uniform();

      const double h = fault_perturb(fault_[ut][uj], h0[j] + uc.noise_sigma_T * z_n, z_f);
      us.field_T[j] = h;
      std::int16_t count = 0;
      std::uint8_t sat = 0;
      if (power_[ut]) {
        const double c = std::round(h / config_.lsb_T);
        if (!std::isnan(c)) {
          count = static_cast<std::int16_t>(std::clamp(c, -lim, lim));
          sat = std::fabs(c) >= lim ? 1U : 0U;
        }
      }
      switch (fault_output(fault_[ut][uj], u_f)) {
        case FaultOutput::kLive:
          break;
        case FaultOutput::kFrozen:
          count = reported_counts_[ut][uj];
          sat = reported_sat_[ut][uj];
          break;
        case FaultOutput::kZero:
          count = 0;
          sat = 0;
          break;
      }
      reported_counts_[ut][uj] = count;
      reported_sat_[ut][uj] = sat;
      us.counts[uj] = count;
      us.saturated[uj] = sat;
    }
  }
  return s;
}

}  // namespace sim
